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

RejectReason opt_uint(std::string_view f, std::optional<std::uint32_t>& out) noexcept {
  out.reset();
  if (f.empty()) return RejectReason::none;
  std::uint32_t v = 0;
  if (!parse_uint(f, v)) return RejectReason::malformed;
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

RejectReason opt_position(std::string_view lat, std::string_view ns, std::string_view lon,
                          std::string_view ew, std::optional<LatLon>& out) noexcept {
  out.reset();
  if (lat.empty() && lon.empty()) return RejectReason::none;
  LatLon p;
  const AngleParse a = parse_latitude(lat, ns, p.lat_deg);
  const AngleParse b = parse_longitude(lon, ew, p.lon_deg);
  if (a == AngleParse::malformed || b == AngleParse::malformed) return RejectReason::malformed;
  if (a != AngleParse::ok || b != AngleParse::ok) return RejectReason::implausible_value;
  out = p;
  return RejectReason::none;
}

}  // namespace drivers::nmea
