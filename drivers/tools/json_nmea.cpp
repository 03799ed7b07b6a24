// SPDX-License-Identifier: Apache-2.0
#include "drivers/tools/json_nmea.hpp"

#include <fmt/format.h>

namespace drivers::tools {
namespace {

using nlohmann::json;

template <class T>
json opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

// Every field of a message is printed; an absent one (empty in the sentence,
// or dropped as malformed / out of range) as null.
json opt_time(const std::optional<nmea::TimeOfDay>& t) { return t ? json(utc_string(*t)) : json(nullptr); }

json opt_date(const std::optional<nmea::Date>& d) {
  return d ? json(fmt::format("{:04d}-{:02d}-{:02d}", d->year, d->month, d->day)) : json(nullptr);
}

void put_pos(json& j, const std::optional<nmea::LatLon>& p) {
  j["lat_deg"] = p ? json(p->lat_deg) : json(nullptr);
  j["lon_deg"] = p ? json(p->lon_deg) : json(nullptr);
}

json opt_char(char c) { return c != '\0' ? json(std::string(1, c)) : json(nullptr); }

struct Visitor {
  json& j;
  void operator()(const nmea::Other&) const {}
  void operator()(const nmea::Gga& m) const {
    j["utc"] = opt_time(m.utc);
    j["valid"] = nmea::has_fix(m);
    put_pos(j, m.position);
    j["fix_quality"] = m.fix_quality;
    j["satellites"] = opt(m.satellites);
    j["hdop"] = opt(m.hdop);
    j["alt_msl_m"] = opt(m.alt_msl_m);
    j["geoid_sep_m"] = opt(m.geoid_sep_m);
    j["dgps_age_s"] = opt(m.dgps_age_s);
    j["dgps_station"] = opt(m.dgps_station);
  }
  void operator()(const nmea::Rmc& m) const {
    j["utc"] = opt_time(m.utc);
    j["valid"] = m.valid;
    put_pos(j, m.position);
    j["speed_mps"] = opt(m.speed_mps);
    j["course_deg"] = opt(m.course_deg);
    j["date"] = opt_date(m.date);
    j["mag_var_deg"] = opt(m.mag_var_deg);
    j["mode"] = opt_char(m.mode);
    j["nav_status"] = opt_char(m.nav_status);
  }
  void operator()(const nmea::Gst& m) const {
    j["utc"] = opt_time(m.utc);
    j["rms_m"] = opt(m.rms_m);
    j["sigma_major_m"] = opt(m.sigma_major_m);
    j["sigma_minor_m"] = opt(m.sigma_minor_m);
    j["orientation_deg"] = opt(m.orientation_deg);
    j["sigma_lat_m"] = opt(m.sigma_lat_m);
    j["sigma_lon_m"] = opt(m.sigma_lon_m);
    j["sigma_alt_m"] = opt(m.sigma_alt_m);
  }
  void operator()(const nmea::Zda& m) const {
    j["utc"] = opt_time(m.utc);
    j["date"] = opt_date(m.date);
    j["zone_hours"] = opt(m.zone_hours);
    j["zone_minutes"] = opt(m.zone_minutes);
  }
  void operator()(const nmea::Vtg& m) const {
    j["course_deg"] = opt(m.course_true_deg);
    j["course_mag_deg"] = opt(m.course_mag_deg);
    j["speed_mps"] = opt(m.speed_mps);
    j["mode"] = opt_char(m.mode);
  }
  void operator()(const nmea::Hdt& m) const { j["heading_deg"] = opt(m.heading_deg); }
  void operator()(const nmea::Dbt& m) const { j["depth_m"] = opt(m.depth_m); }
  void operator()(const nmea::Dpt& m) const {
    j["depth_m"] = opt(m.depth_m);
    j["offset_m"] = opt(m.offset_m);
    j["max_range_m"] = opt(m.max_range_m);
  }
  void operator()(const nmea::Pashr& m) const {
    j["utc"] = opt_time(m.utc);
    j["heading_deg"] = opt(m.heading_deg);
    j["roll_deg"] = opt(m.roll_deg);
    j["pitch_deg"] = opt(m.pitch_deg);
    j["heave_m"] = opt(m.heave_m);
    j["roll_sigma_deg"] = opt(m.roll_sigma_deg);
    j["pitch_sigma_deg"] = opt(m.pitch_sigma_deg);
    j["heading_sigma_deg"] = opt(m.heading_sigma_deg);
    j["gnss_quality"] = opt(m.gnss_quality);
    j["ins_status"] = opt(m.ins_status);
  }
};

}  // namespace

std::string utc_string(const nmea::TimeOfDay& t) {
  const std::int64_t s = t.ns / 1'000'000'000LL;
  const std::int64_t sub = t.ns % 1'000'000'000LL;
  if (sub % 1'000'000 == 0)
    return fmt::format("{:02d}:{:02d}:{:02d}.{:03d}", s / 3600, s / 60 % 60, s % 60, sub / 1'000'000);
  return fmt::format("{:02d}:{:02d}:{:02d}.{:09d}", s / 3600, s / 60 % 60, s % 60, sub);
}

json nmea_to_json(const nmea::Message& m, const nmea::Sentence& s) {
  json j;
  j["type"] = std::string(s.formatter);
  j["talker"] = std::string(s.talker);
  j["sentence"] = std::string(s.raw);
  std::visit(Visitor{j}, m);
  return j;
}

}  // namespace drivers::tools
