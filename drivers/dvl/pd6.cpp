// SPDX-License-Identifier: Apache-2.0
#include "drivers/dvl/pd6.hpp"

#include <charconv>
#include <cmath>

namespace drivers::dvl {
namespace {

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

template <std::size_t N>
std::size_t split(std::string_view s, std::array<std::string_view, N>& out) noexcept {
  std::size_t n = 0;
  for (;;) {
    const std::size_t p = s.find(',');
    if (n == N) return N + 1;
    out[n++] = trim(s.substr(0, p));
    if (p == std::string_view::npos) return n;
    s.remove_prefix(p + 1);
  }
}

bool int_field(std::string_view s, std::int32_t& v) noexcept {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

bool dec_field(std::string_view s, double& v) noexcept {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-')) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::fixed);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(v);
}

/// One mm/s velocity component: -32768 -> absent.
RejectReason mmps(std::string_view s, std::optional<double>& out) noexcept {
  std::int32_t v = 0;
  if (!int_field(s, v)) return RejectReason::malformed;
  if (v == kPd6Invalid) { out.reset(); return RejectReason::none; }
  if (v < -kMaxPd6SpeedMmps || v > kMaxPd6SpeedMmps) return RejectReason::implausible_value;
  out = v * 1e-3;
  return RejectReason::none;
}

RejectReason status(std::string_view s, bool& valid) noexcept {
  if (s == "A") { valid = true; return RejectReason::none; }
  if (s == "V") { valid = false; return RejectReason::none; }
  return RejectReason::malformed;
}

RejectReason velocity(std::string_view fields, Pd6Track track, Pd6Frame frame, MonoTimeNs t,
                      Pd6Message& out) noexcept {
  std::array<std::string_view, 6> f{};
  const std::size_t want = frame == Pd6Frame::instrument ? 5 : 4;
  if (split(fields, f) != want) return RejectReason::malformed;
  Pd6Velocity v;
  v.t_rx_ns = t;
  v.track = track;
  v.frame = frame;
  for (std::size_t i = 0; i < 3; ++i)
    if (const RejectReason r = mmps(f[i], v.velocity_mps[i]); r != RejectReason::none) return r;
  if (frame == Pd6Frame::instrument)
    if (const RejectReason r = mmps(f[3], v.error_velocity_mps); r != RejectReason::none) return r;
  if (const RejectReason r = status(f[want - 1], v.valid); r != RejectReason::none) return r;
  // 'A' with a missing component is contradictory: trust the marker, not the letter.
  if (v.valid && (!v.velocity_mps[0] || !v.velocity_mps[1] || !v.velocity_mps[2])) v.valid = false;
  out = v;
  return RejectReason::none;
}

RejectReason distance(std::string_view fields, Pd6Track track, MonoTimeNs t, Pd6Message& out) noexcept {
  std::array<std::string_view, 6> f{};
  if (split(fields, f) != 5) return RejectReason::malformed;
  Pd6Distance d;
  d.t_rx_ns = t;
  d.track = track;
  for (std::size_t i = 0; i < 3; ++i)
    if (!dec_field(f[i], d.enu_m[i])) return RejectReason::malformed;
  if (!dec_field(f[3], d.range_to_bottom_m) || !dec_field(f[4], d.time_since_last_good_s))
    return RejectReason::malformed;
  for (double x : d.enu_m)
    if (std::fabs(x) > 1e8) return RejectReason::implausible_value;
  if (d.range_to_bottom_m < 0 || d.range_to_bottom_m > 10000 || d.time_since_last_good_s < 0)
    return RejectReason::implausible_value;
  out = d;
  return RejectReason::none;
}

RejectReason attitude(std::string_view fields, MonoTimeNs t, Pd6Message& out) noexcept {
  std::array<std::string_view, 4> f{};
  if (split(fields, f) != 3) return RejectReason::malformed;
  Pd6Attitude a;
  a.t_rx_ns = t;
  if (!dec_field(f[0], a.pitch_deg) || !dec_field(f[1], a.roll_deg) || !dec_field(f[2], a.heading_deg))
    return RejectReason::malformed;
  if (std::fabs(a.pitch_deg) > 90 || std::fabs(a.roll_deg) > 180 || a.heading_deg < 0 || a.heading_deg > 360)
    return RejectReason::implausible_value;
  out = a;
  return RejectReason::none;
}

int two(std::string_view s, std::size_t at) noexcept { return (s[at] - '0') * 10 + (s[at + 1] - '0'); }

RejectReason timing(std::string_view fields, MonoTimeNs t, Pd6Message& out) noexcept {
  std::array<std::string_view, 7> f{};
  if (split(fields, f) != 6) return RejectReason::malformed;
  const std::string_view ts = f[0];
  if (ts.size() != 14) return RejectReason::malformed;
  for (char c : ts)
    if (c < '0' || c > '9') return RejectReason::malformed;
  Pd6Timing m;
  m.t_rx_ns = t;
  m.year = 2000 + two(ts, 0);
  m.month = two(ts, 2);
  m.day = two(ts, 4);
  m.hour = two(ts, 6);
  m.minute = two(ts, 8);
  m.centiseconds = two(ts, 10) * 100 + two(ts, 12);
  std::int32_t bit = 0;
  if (!dec_field(f[1], m.salinity_ppt) || !dec_field(f[2], m.temperature_c) || !dec_field(f[3], m.depth_m) ||
      !dec_field(f[4], m.sound_speed_mps) || !int_field(f[5], bit))
    return RejectReason::malformed;
  m.bit = bit;
  if (m.month < 1 || m.month > 12 || m.day < 1 || m.day > 31 || m.hour > 23 || m.minute > 59 ||
      m.centiseconds > 6099)
    return RejectReason::implausible_value;
  if (m.salinity_ppt < 0 || m.salinity_ppt > 50 || m.temperature_c < -5 || m.temperature_c > 50 ||
      m.sound_speed_mps < 0 || m.sound_speed_mps > 2000)
    return RejectReason::implausible_value;
  out = m;
  return RejectReason::none;
}

}  // namespace

std::optional<std::array<double, 3>> ship_to_body_frd(const Pd6Velocity& v) noexcept {
  if (v.frame != Pd6Frame::ship || !v.velocity_mps[0] || !v.velocity_mps[1] || !v.velocity_mps[2])
    return std::nullopt;
  // BS order: transverse (+stbd), longitudinal (+fwd), normal (+up, away from bottom).
  return std::array<double, 3>{*v.velocity_mps[1], *v.velocity_mps[0], -*v.velocity_mps[2]};
}

std::optional<std::array<double, 3>> earth_to_ned(const Pd6Velocity& v) noexcept {
  if (v.frame != Pd6Frame::earth || !v.velocity_mps[0] || !v.velocity_mps[1] || !v.velocity_mps[2])
    return std::nullopt;
  return std::array<double, 3>{*v.velocity_mps[1], *v.velocity_mps[0], -*v.velocity_mps[2]};
}

RejectReason decode_pd6(std::string_view line, MonoTimeNs t_rx_ns, Pd6Message& out) noexcept {
  if (line.size() < 4 || line[0] != ':' || line[3] != ',') return RejectReason::malformed;
  for (char c : line)
    if (c < 0x20 || c > 0x7E) return RejectReason::malformed;
  const char a = line[1], b = line[2];
  const std::string_view fields = line.substr(4);
  if (a != 'B' && a != 'W') {
    if (a == 'S' && b == 'A') return attitude(fields, t_rx_ns, out);
    if (a == 'T' && b == 'S') return timing(fields, t_rx_ns, out);
    return RejectReason::unknown_sentence;
  }
  const Pd6Track track = a == 'B' ? Pd6Track::bottom : Pd6Track::water;
  switch (b) {
    case 'I': return velocity(fields, track, Pd6Frame::instrument, t_rx_ns, out);
    case 'S': return velocity(fields, track, Pd6Frame::ship, t_rx_ns, out);
    case 'E': return velocity(fields, track, Pd6Frame::earth, t_rx_ns, out);
    case 'D': return distance(fields, track, t_rx_ns, out);
    default: return RejectReason::unknown_sentence;
  }
}

}  // namespace drivers::dvl

template class drivers::LineParser<128, drivers::dvl::Pd6Message, drivers::dvl::decode_pd6>;  // Pd6Parser (see line_parser.hpp)
