// SPDX-License-Identifier: Apache-2.0
#include "drivers/dvl/wl_serial.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "drivers/common/crc.hpp"
#include "drivers/common/hex.hpp"

namespace drivers::dvl {
namespace {

/// Splits on `sep` into at most N views; returns the count, or N+1 if more.
template <std::size_t N>
std::size_t split(std::string_view s, char sep, std::array<std::string_view, N>& out) noexcept {
  std::size_t n = 0;
  for (;;) {
    const std::size_t p = s.find(sep);
    if (n == N) return N + 1;
    out[n++] = s.substr(0, p);
    if (p == std::string_view::npos) return n;
    s.remove_prefix(p + 1);
  }
}

/// Decimal number as the DVL prints it (may use exponent, e.g. "1e-07").
bool num(std::string_view s, double& out) noexcept {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  if (s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool uint64(std::string_view s, std::uint64_t& out) noexcept {
  // Timestamps may be printed as integers or (rarely) with a fraction.
  double d = 0;
  if (!num(s, d) || d < 0 || d > 1.8e19) return false;
  out = static_cast<std::uint64_t>(d);
  return true;
}

template <std::size_t N>
void copy_str(std::array<char, N>& dst, std::string_view s) noexcept {
  const std::size_t n = std::min(s.size(), N - 1);
  std::memcpy(dst.data(), s.data(), n);
  dst[n] = '\0';
}

RejectReason decode_velocity(std::string_view opts, bool water, MonoTimeNs t, WlMessage& out) noexcept {
  // wrz: vx,vy,vz,valid,altitude,fom,cov,tov,tot,time,status (11)
  // wrs: vx,vy,vz,valid,fom,cov,tov,tot,time,status (10)
  std::array<std::string_view, 12> f{};
  const std::size_t want = water ? 10 : 11;
  if (split(opts, ',', f) != want) return RejectReason::malformed;
  WlVelocity v;
  v.t_rx_ns = t;
  v.tracking_mode = water ? TrackingMode::water : TrackingMode::bottom;
  for (std::size_t i = 0; i < 3; ++i)
    if (!num(f[i], v.velocity_mps[i])) return RejectReason::malformed;
  if (f[3] != "y" && f[3] != "n") return RejectReason::malformed;
  v.velocity_valid = f[3] == "y";
  std::size_t k = 4;
  if (!water) {
    double alt = 0;
    if (!num(f[k++], alt)) return RejectReason::malformed;
    if (alt >= 0) v.altitude_m = alt;
  }
  if (!num(f[k++], v.fom_mps)) return RejectReason::malformed;
  std::array<std::string_view, 9> cov{};
  if (split(f[k++], ';', cov) != 9) return RejectReason::malformed;
  for (std::size_t i = 0; i < 9; ++i)
    if (!num(cov[i], v.covariance_m2ps2[i])) return RejectReason::malformed;
  v.has_covariance = true;
  std::uint64_t tov = 0, tot = 0, status = 0;
  if (!uint64(f[k++], tov) || !uint64(f[k++], tot)) return RejectReason::malformed;
  v.time_of_validity_us = tov;
  v.time_of_transmission_us = tot;
  if (!num(f[k++], v.time_since_last_ms)) return RejectReason::malformed;
  if (!uint64(f[k++], status) || status > 255) return RejectReason::malformed;
  v.status = static_cast<std::uint8_t>(status);
  const RejectReason r = check_wl_velocity(v);
  if (r != RejectReason::none) return r;
  out = v;
  return RejectReason::none;
}

RejectReason decode_velocity_wrx(std::string_view opts, MonoTimeNs t, WlMessage& out) noexcept {
  // wrx: time,vx,vy,vz,fom,altitude,valid,status (8)
  std::array<std::string_view, 9> f{};
  if (split(opts, ',', f) != 8) return RejectReason::malformed;
  WlVelocity v;
  v.t_rx_ns = t;
  v.tracking_mode = TrackingMode::bottom;
  if (!num(f[0], v.time_since_last_ms)) return RejectReason::malformed;
  for (std::size_t i = 0; i < 3; ++i)
    if (!num(f[1 + i], v.velocity_mps[i])) return RejectReason::malformed;
  double alt = 0;
  if (!num(f[4], v.fom_mps) || !num(f[5], alt)) return RejectReason::malformed;
  if (alt >= 0) v.altitude_m = alt;
  if (f[6] != "y" && f[6] != "n") return RejectReason::malformed;
  v.velocity_valid = f[6] == "y";
  std::uint64_t status = 0;
  if (!uint64(f[7], status) || status > 255) return RejectReason::malformed;
  v.status = static_cast<std::uint8_t>(status);
  const RejectReason r = check_wl_velocity(v);
  if (r != RejectReason::none) return r;
  out = v;
  return RejectReason::none;
}

RejectReason decode_distances_wrt(std::string_view opts, MonoTimeNs t, WlMessage& out) noexcept {
  std::array<std::string_view, 5> f{};
  if (split(opts, ',', f) != 4) return RejectReason::malformed;
  WlTransducerDistances d;
  d.t_rx_ns = t;
  for (std::size_t i = 0; i < 4; ++i) {
    double m = 0;
    if (!num(f[i], m)) return RejectReason::malformed;
    if (m > kMaxAltitudeM) return RejectReason::implausible_value;
    if (m >= 0) d.distance_m[i] = m;
  }
  out = d;
  return RejectReason::none;
}

RejectReason decode_transducer(std::string_view opts, MonoTimeNs t, WlMessage& out) noexcept {
  std::array<std::string_view, 6> f{};
  if (split(opts, ',', f) != 5) return RejectReason::malformed;
  WlTransducerReport r;
  r.t_rx_ns = t;
  double id = 0;
  if (!num(f[0], id) || !num(f[1], r.transducer.velocity_mps) || !num(f[2], r.transducer.distance_m) ||
      !num(f[3], r.transducer.rssi_dbm) || !num(f[4], r.transducer.nsd_dbm))
    return RejectReason::malformed;
  if (id < 0 || id > 3 || id != std::floor(id)) return RejectReason::implausible_value;
  if (std::fabs(r.transducer.velocity_mps) > kMaxDvlSpeedMps) return RejectReason::implausible_value;
  r.transducer.id = static_cast<std::int32_t>(id);
  r.transducer.beam_valid = r.transducer.distance_m >= 0;
  out = r;
  return RejectReason::none;
}

}  // namespace

RejectReason decode_wl_serial(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept {
  if (line.size() < 3 || line[0] != 'w') return RejectReason::malformed;
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos) return RejectReason::missing_checksum;
  if (line.size() - star != 3) return RejectReason::malformed;
  const int hi = hex_value(line[star + 1]), lo = hex_value(line[star + 2]);
  if (hi < 0 || lo < 0) return RejectReason::malformed;
  const std::string_view body = line.substr(0, star);
  for (char c : body)
    if (c < 0x20 || c > 0x7E) return RejectReason::malformed;
  if (Crc8_07::compute(body) != static_cast<std::uint8_t>(hi * 16 + lo)) return RejectReason::bad_checksum;
  if (body[1] != 'r') return RejectReason::unknown_sentence;  // a command echo, not a report
  const char cmd = body[2];
  std::string_view opts;
  if (body.size() > 3) {
    if (body[3] != ',') return RejectReason::malformed;
    opts = body.substr(4);
  }
  switch (cmd) {
    case 'z': return decode_velocity(opts, false, t_rx_ns, out);
    case 's': return decode_velocity(opts, true, t_rx_ns, out);
    case 'u': return decode_transducer(opts, t_rx_ns, out);
    case 'x': return decode_velocity_wrx(opts, t_rx_ns, out);
    case 't': return decode_distances_wrt(opts, t_rx_ns, out);
    case 'p': out = WlPositionLocal{t_rx_ns}; return RejectReason::none;
    case 'a': case 'n': case '?': case '!': {
      WlResponse r;
      r.t_rx_ns = t_rx_ns;
      r.success = cmd == 'a';
      copy_str(r.response_to, body.substr(0, 3));
      copy_str(r.error_message, cmd == 'n' ? "nak" : cmd == '?' ? "malformed request" : cmd == '!' ? "bad checksum" : "");
      out = r;
      return RejectReason::none;
    }
    default: return RejectReason::unknown_sentence;
  }
}

std::string wl_serial_frame(std::string_view body) {
  return fmt::format("{}*{:02x}\r\n", body, Crc8_07::compute(body));
}

std::string encode_wl_serial_trigger_ping() { return wl_serial_frame("wcx"); }
std::string encode_wl_serial_get_config() { return wl_serial_frame("wcc"); }

std::string encode_wl_serial_set_config(const WlConfig& c) {
  auto yn = [](const std::optional<bool>& b) { return b ? (*b ? "y" : "n") : ""; };
  const std::string sos = c.speed_of_sound_mps ? fmt::format("{:g}", *c.speed_of_sound_mps) : "";
  const std::string mro = c.mounting_rotation_offset_deg ? fmt::format("{:g}", *c.mounting_rotation_offset_deg) : "";
  return wl_serial_frame(fmt::format("wcs,{},{},{},{},{},{}", sos, mro, yn(c.acoustic_enabled),
                                     yn(c.dark_mode_enabled), c.range_mode.value_or(""),
                                     yn(c.periodic_cycling_enabled)));
}

std::string encode_wl_serial_velocity(const WlVelocity& v) {
  const auto& c = v.covariance_m2ps2;
  return wl_serial_frame(fmt::format(
      "wrz,{:.3f},{:.3f},{:.3f},{},{:.2f},{:.3f},{:g};{:g};{:g};{:g};{:g};{:g};{:g};{:g};{:g},{},{},{:.2f},{}",
      v.velocity_mps[0], v.velocity_mps[1], v.velocity_mps[2], v.velocity_valid ? 'y' : 'n',
      v.altitude_m.value_or(-1.0), v.fom_mps, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8],
      v.time_of_validity_us.value_or(0), v.time_of_transmission_us.value_or(0), v.time_since_last_ms,
      v.status));
}

std::string encode_wl_serial_velocity_wrx(const WlVelocity& v) {
  return wl_serial_frame(fmt::format("wrx,{:.2f},{:.3f},{:.3f},{:.3f},{:.3f},{:.2f},{},{}", v.time_since_last_ms,
                                     v.velocity_mps[0], v.velocity_mps[1], v.velocity_mps[2], v.fom_mps,
                                     v.altitude_m.value_or(-1.0), v.velocity_valid ? 'y' : 'n', v.status));
}

}  // namespace drivers::dvl

template class drivers::LineParser<drivers::dvl::kWlSerialMaxLine, drivers::dvl::WlMessage, drivers::dvl::decode_wl_serial>;  // WlSerialParser (see line_parser.hpp)
