// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/prdid_encoder.hpp"

#include <fmt/format.h>

#include <cmath>

namespace navd {
namespace {

/// Rounded to 2 decimals, -0.00 printed as 0.00.
double centi(double v) {
  const double r = std::round(v * 100.0) / 100.0;
  return r == 0.0 ? 0.0 : r;
}

}  // namespace

drivers::nmea::Encoded encode_prdid(const Prdid& m) noexcept {
  using drivers::RejectReason;
  drivers::nmea::Encoded e;
  const bool ok = std::isfinite(m.pitch_deg) && std::isfinite(m.roll_deg) && std::isfinite(m.heading_deg) &&
                  std::fabs(m.pitch_deg) <= 90.0 && std::fabs(m.roll_deg) <= 90.0 && m.heading_deg >= 0.0 &&
                  m.heading_deg <= 360.0;
  if (!ok) {
    e.error = RejectReason::implausible_value;
    return e;
  }
  double heading = centi(m.heading_deg);
  if (heading >= 360.0) heading = 0.0;
  char body[64];
  const auto r = fmt::format_to_n(body, sizeof body, "PRDID,{:.2f},{:.2f},{:.2f}", centi(m.pitch_deg),
                                  centi(m.roll_deg), heading);
  // '$' + body + "*hh\r\n"; the longest body (PRDID,-90.00,-90.00,359.99) is 28 chars.
  if (r.size > sizeof body || r.size + 6 > drivers::nmea::kMaxOutputLength) {
    e.error = RejectReason::bad_length;
    return e;
  }
  const std::string_view text(body, r.size);
  const auto t = fmt::format_to_n(e.buf.data(), e.buf.size(), "${}*{:02X}\r\n", text,
                                  static_cast<unsigned>(drivers::nmea::checksum(text)));
  e.size = t.size;
  return e;
}

}  // namespace navd
