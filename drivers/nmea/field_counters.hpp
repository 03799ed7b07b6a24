// SPDX-License-Identifier: Apache-2.0
// FieldCounters: how often each optional field of a decoded NMEA sentence was
// thrown away, and why. A sentence whose checksum is right is decoded even
// when one of its optional fields is malformed or out of range (gpsd's policy
// too): that field becomes absent and is counted here, so an operator sees
// "magnetic_variation out_of_range 3600" instead of losing the fix. Plain
// data, owned by the thread that runs the parser.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace drivers::nmea {

/// The optional fields of the sentences NmeaParser decodes (the sentence's
/// time is essential, never optional, so it has no entry).
enum class Field : std::uint8_t {
  position,
  fix_quality,
  satellites,
  hdop,
  altitude,
  geoid_separation,
  dgps_age,
  dgps_station,
  speed,
  course,
  course_magnetic,
  date,
  magnetic_variation,
  mode,
  nav_status,
  rms,
  sigma,
  orientation,
  zone,
  heading,
  roll,
  pitch,
  heave,
  attitude_sigma,
  gnss_quality,
  ins_status,
  depth,
  transducer_offset,
  max_range,
  count_
};

enum class FieldIssue : std::uint8_t {
  malformed,     ///< not a number/letter of the field's syntax, or a missing E/W
  out_of_range,  ///< a number outside what the field can hold (variation 999.9)
  count_
};

inline constexpr std::size_t kFieldCount = static_cast<std::size_t>(Field::count_);
inline constexpr std::size_t kFieldIssueCount = static_cast<std::size_t>(FieldIssue::count_);

/// Stable snake_case names ("magnetic_variation", "out_of_range"); JSON keys.
std::string_view field_name(Field f) noexcept;
std::string_view field_issue_name(FieldIssue i) noexcept;

class FieldCounters {
 public:
  void add(Field f, FieldIssue i) noexcept {
    const auto fi = static_cast<std::size_t>(f);
    const auto ii = static_cast<std::size_t>(i);
    if (fi < kFieldCount && ii < kFieldIssueCount) ++counts_[fi][ii];
  }
  std::uint64_t count(Field f, FieldIssue i) const noexcept {
    const auto fi = static_cast<std::size_t>(f);
    const auto ii = static_cast<std::size_t>(i);
    return fi < kFieldCount && ii < kFieldIssueCount ? counts_[fi][ii] : 0;
  }
  std::uint64_t total() const noexcept;
  void merge(const FieldCounters& o) noexcept;
  void clear() noexcept { *this = FieldCounters{}; }

  /// Calls f(field name, issue name, count) for every non-zero count.
  template <class F>
  void for_each_nonzero(F&& f) const {
    for (std::size_t a = 0; a < kFieldCount; ++a)
      for (std::size_t b = 0; b < kFieldIssueCount; ++b)
        if (counts_[a][b] != 0)
          f(field_name(static_cast<Field>(a)), field_issue_name(static_cast<FieldIssue>(b)), counts_[a][b]);
  }

 private:
  std::array<std::array<std::uint64_t, kFieldIssueCount>, kFieldCount> counts_{};
};

}  // namespace drivers::nmea
