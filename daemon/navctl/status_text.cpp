// SPDX-License-Identifier: Apache-2.0
#include "daemon/navctl/status_text.hpp"

#include <cmath>

#include <fmt/format.h>

#include "protocol/parameters.hpp"

namespace navd::navctl {

namespace {
std::string num(double v, int decimals, const char* unit = "") {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}f}{}", v, decimals, unit);
}

std::string horizontal_sigma(const protocol::Status& s) {
  return num(std::hypot(s.sigma_position_ned_m[0], s.sigma_position_ned_m[1]), 1, " m");
}

std::string calibration_line(const protocol::CalibrationInfo& c) {
  std::string line = fmt::format("{} {}", c.mode, c.state);
  if (c.reason != "none") line += fmt::format(" ({})", c.reason);
  if (c.mode == "calibrate") line += fmt::format(", progress {:.0f} %", 100.0 * c.progress);
  if (c.paused) line += ", paused";
  return line;
}
}  // namespace

std::string status_summary(const protocol::Status& s) {
  std::string out;
  out += fmt::format("mode        {} (phase {})\n", s.mode, s.phase);
  out += fmt::format("time        t {} s, UTC {}\n", num(s.t_s, 1), s.utc ? *s.utc : "unknown");
  out += fmt::format("position    {} {} h {} (sigma horizontal {}, vertical {})\n", num(s.position.lat_deg, 7, " deg"),
                     num(s.position.lon_deg, 7, " deg"), num(s.position.h_m, 2, " m"), horizontal_sigma(s),
                     num(s.sigma_position_ned_m[2], 1, " m"));
  out += fmt::format("velocity    speed {} course {}\n", num(s.speed_mps, 2, " m/s"), num(s.course_deg, 1, " deg"));
  out += fmt::format("attitude    roll {} pitch {} heading {} (sigma heading {})\n", num(s.attitude.roll_deg, 2, " deg"),
                     num(s.attitude.pitch_deg, 2, " deg"), num(s.attitude.heading_deg, 2, " deg"),
                     num(s.sigma_attitude_deg[2], 3, " deg"));
  const protocol::CalibrationInfo& c = s.calibration;
  out += fmt::format("calibration {}\n", calibration_line(c));
  if (!c.instruction.text.empty()) out += fmt::format("            next: {}\n", c.instruction.text);
  for (const protocol::CalibrationParameter& p : c.parameters) {
    const int d = p.unit == "deg" ? 3 : 5;
    out += fmt::format("  {:<6} {:>10} +- {:<9} (threshold {}) {}\n", p.name, num(p.estimate, d), num(p.sigma, d),
                       num(p.threshold, d), p.verdict);
  }
  out += fmt::format("  stored misalignment {} {} {} deg, scale factor {}\n", num(c.stored.misalignment_deg[0], 3),
                     num(c.stored.misalignment_deg[1], 3), num(c.stored.misalignment_deg[2], 3), num(c.stored.scale_factor, 5));
  if (!c.store.entries.empty()) {
    const protocol::StoreEntry& e = c.store.entries.back();
    std::string taken;
    for (std::size_t i = 0; i < 4; ++i)
      if (e.parameters[i]) taken += (taken.empty() ? "" : ",") + std::string(protocol::kParameterNames[i]);
    out += fmt::format("  last {} {} {} ({} in history)\n", e.source, taken, e.accepted_utc.value_or("(UTC unknown)"), c.store.history);
  }
  out += "sensors\n";
  for (const protocol::SensorStatus& sen : s.sensors)
    out += fmt::format("  {:<12} {:<5} {:<13} {:<12} {:>7} Hz  age {}{}{}\n", sen.name, sen.kind, sen.protocol, sen.state,
                       num(sen.rate_hz, 1), num(sen.age_s, 1, " s"),
                       sen.altitude_m >= 0.0 ? fmt::format("  altitude {} m{}", num(sen.altitude_m, 1), sen.bottom_lock ? "" : " NO LOCK")
                                             : std::string(),
                       sen.stale ? "  STALE" : "");
  out += fmt::format("time sync   {}\n", s.time_sync.state);
  for (const protocol::OutputStatus& o : s.outputs)
    out += fmt::format("output      {} {} {} clients, {} sentences\n", o.name, o.endpoint, o.clients, o.sentences);
  out += fmt::format("recording   {}\n", s.recording.active ? s.recording.file : std::string("off"));
  for (const std::string& w : s.warnings) out += fmt::format("WARNING     {}\n", w);
  return out;
}

std::string status_line(const protocol::Status& s) {
  std::string line = fmt::format("t {} {} {} {} sigma {} speed {} hdg {} | cal {}", num(s.t_s, 1), s.mode,
                                 num(s.position.lat_deg, 6), num(s.position.lon_deg, 6), horizontal_sigma(s),
                                 num(s.speed_mps, 2, " m/s"), num(s.attitude.heading_deg, 1), calibration_line(s.calibration));
  if (!s.calibration.instruction.code.empty() && s.calibration.instruction.code != "none")
    line += " | " + s.calibration.instruction.code;
  if (!s.warnings.empty()) line += fmt::format(" | {} warning{}", s.warnings.size(), s.warnings.size() == 1 ? "" : "s");
  return line;
}

}  // namespace navd::navctl
