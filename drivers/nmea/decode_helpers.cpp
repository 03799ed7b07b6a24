// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/decode.hpp"

namespace drivers::nmea {

RejectReason opt_decimal(std::string_view f, std::optional<double>& out) noexcept {
  out.reset();
  if (f.empty()) return RejectReason::none;
  double v = 0;
  if (!parse_decimal(f, v)) return RejectReason::malformed;
  out = v;
  return RejectReason::none;
}

RejectReason opt_time(std::string_view f, std::optional<TimeOfDay>& out) noexcept {
  out.reset();
  if (f.empty()) return RejectReason::none;
  TimeOfDay t;
  if (!parse_time_of_day(f, t)) return RejectReason::malformed;
  out = t;
  return RejectReason::none;
}

RejectReason check_range(const std::optional<double>& v, double lo, double hi) noexcept {
  if (v && !(*v >= lo && *v <= hi)) return RejectReason::implausible_value;
  return RejectReason::none;
}

}  // namespace drivers::nmea
