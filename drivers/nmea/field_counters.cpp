// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/field_counters.hpp"

namespace drivers::nmea {

std::string_view field_name(Field f) noexcept {
  switch (f) {
    case Field::position: return "position";
    case Field::fix_quality: return "fix_quality";
    case Field::satellites: return "satellites";
    case Field::hdop: return "hdop";
    case Field::altitude: return "altitude";
    case Field::geoid_separation: return "geoid_separation";
    case Field::dgps_age: return "dgps_age";
    case Field::dgps_station: return "dgps_station";
    case Field::speed: return "speed";
    case Field::course: return "course";
    case Field::course_magnetic: return "course_magnetic";
    case Field::date: return "date";
    case Field::magnetic_variation: return "magnetic_variation";
    case Field::mode: return "mode";
    case Field::nav_status: return "nav_status";
    case Field::rms: return "rms";
    case Field::sigma: return "sigma";
    case Field::orientation: return "orientation";
    case Field::zone: return "zone";
    case Field::heading: return "heading";
    case Field::roll: return "roll";
    case Field::pitch: return "pitch";
    case Field::heave: return "heave";
    case Field::attitude_sigma: return "attitude_sigma";
    case Field::gnss_quality: return "gnss_quality";
    case Field::ins_status: return "ins_status";
    case Field::depth: return "depth";
    case Field::transducer_offset: return "transducer_offset";
    case Field::max_range: return "max_range";
    case Field::count_: break;
  }
  return "invalid";
}

std::string_view field_issue_name(FieldIssue i) noexcept {
  switch (i) {
    case FieldIssue::malformed: return "malformed";
    case FieldIssue::out_of_range: return "out_of_range";
    case FieldIssue::count_: break;
  }
  return "invalid";
}

std::uint64_t FieldCounters::total() const noexcept {
  std::uint64_t s = 0;
  for (const auto& row : counts_)
    for (std::uint64_t n : row) s += n;
  return s;
}

void FieldCounters::merge(const FieldCounters& o) noexcept {
  for (std::size_t a = 0; a < kFieldCount; ++a)
    for (std::size_t b = 0; b < kFieldIssueCount; ++b) counts_[a][b] += o.counts_[a][b];
}

}  // namespace drivers::nmea
