// SPDX-License-Identifier: Apache-2.0
// The overview screen: solution, sensors, warnings, time sync / outputs / recording.
#include <cmath>

#include "tui/model/format.hpp"
#include "tui/model/panels.hpp"
#include "tui/model/words.hpp"

namespace navd::tui::detail {

namespace {

std::string lat_lon(double lat, double lon, bool utf8) {
  if (!std::isfinite(lat) || !std::isfinite(lon)) return "n/a";
  const std::string d = utf8 ? "°" : " ";
  return fixed(std::fabs(lat), 6) + d + (lat >= 0 ? "N " : "S ") + fixed(std::fabs(lon), 6) + d + (lon >= 0 ? "E" : "W");
}

std::string vec3(const protocol::Vec3& v, int decimals) {
  return fixed(v[0], decimals) + " " + fixed(v[1], decimals) + " " + fixed(v[2], decimals);
}

Panel no_data(Panel p, const Ctx& ctx) {
  p.lines.emplace_back(ctx.in.conn.state == Connection::State::connected || ctx.in.conn.state == Connection::State::replay
                           ? "waiting for the first telemetry line"
                           : "no telemetry: not connected to navd",
                       Style::dim);
  return p;
}

}  // namespace

PanelSpec solution_panel() {
  return {6, 7, 0, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("solution", "Solution", r);
            if (!ctx.s) return no_data(std::move(p), ctx);
            const protocol::Status& s = *ctx.s;
            const bool u = ctx.utf8;
            const std::string deg = degree_sign(u), sig = sigma_sign(u);
            p.lines.push_back(Line("Phase ").add(pad_right(phase_text(s.phase), 18), s.phase == "navigating" ? Style::ok : Style::warn)
                                  .add("Mode ").add(pad_right(mode_text(s.mode), 16), s.mode == "navigating" ? Style::ok : Style::warn)
                                  .add("UTC " + (s.utc ? *s.utc : std::string("unknown"))));
            p.lines.emplace_back("Position " + lat_lon(s.position.lat_deg, s.position.lon_deg, u) + "  h " + fixed(s.position.h_m, 2) +
                                 " m  " + sig + " NED " + vec3(s.sigma_position_ned_m, 2) + " m");
            // Each with its sigma, short enough for 80 columns in ASCII too: one horizontal
            // velocity sigma, and the attitude's three in the order of the values.
            p.lines.emplace_back("Speed " + fixed(s.speed_mps, 2) + " m/s " + sig + " " +
                                 fixed(std::hypot(s.sigma_velocity_ned_mps[0], s.sigma_velocity_ned_mps[1]), 2) + "  course " +
                                 fixed(s.course_deg, 1) + deg + "  v NED " + vec3(s.velocity_ned_mps, 2) + " m/s");
            p.lines.emplace_back("Roll " + fixed(s.attitude.roll_deg, 2) + deg + "  pitch " + fixed(s.attitude.pitch_deg, 2) + deg +
                                 "  heading " + fixed(s.attitude.heading_deg, 2) + deg + "  " + sig + " " +
                                 fixed(s.sigma_attitude_deg[0], 3) + "/" + fixed(s.sigma_attitude_deg[1], 3) + "/" +
                                 fixed(s.sigma_attitude_deg[2], 3));
            p.lines.emplace_back("Calibration " + s.calibration.state + " (" + s.calibration.mode + ")  uptime " + duration(s.uptime_s),
                                 Style::dim);
            return p;
          }};
}

PanelSpec sensors_panel(const Ctx& ctx) {
  const int n = ctx.s ? static_cast<int>(ctx.s->sensors.size()) : 1;
  return {3, n + 3, 1, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("sensors", "Sensors", r);
            if (!ctx.s) return no_data(std::move(p), ctx);
            p.lines.emplace_back(pad_right("name", 10) + pad_right("kind", 6) + pad_right("state", 13) + pad_left("rate Hz", 8) +
                                     pad_left("age s", 8) + pad_left("rejects", 8) + pad_left("reopens", 8),
                                 Style::dim);
            for (const protocol::SensorStatus& s : ctx.s->sensors) {
              std::uint64_t rejects = 0;
              for (const auto& [why, count] : s.rejects) rejects += count;
              const bool bad = s.stale || s.state == "reconnecting" || s.state == "closed";
              p.lines.push_back(Line(pad_right(s.name, 10) + pad_right(s.kind, 6))
                                    .add(pad_right(s.state + (s.stale ? " stale" : ""), 13), bad ? Style::bad : Style::ok)
                                    .add(fixed_w(s.rate_hz, 1, 8) + (s.age_s < 0 ? pad_left("never", 8) : fixed_w(s.age_s, 1, 8)) +
                                         pad_left(std::to_string(rejects), 8) + pad_left(std::to_string(s.reopens), 8)));
            }
            if (ctx.s->sensors.empty()) p.lines.emplace_back("no sensors configured", Style::warn);
            return p;
          }};
}

PanelSpec warnings_panel(const Ctx& ctx) {
  const int n = ctx.s ? static_cast<int>(ctx.s->warnings.size()) : 1;
  return {3, std::max(1, n) + 2, 2, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("warnings", "Warnings", r);
            if (!ctx.s) return no_data(std::move(p), ctx);
            for (const std::string& w : ctx.s->warnings) p.lines.emplace_back("! " + w, Style::warn);
            if (ctx.s->warnings.empty()) p.lines.emplace_back("none", Style::ok);
            return p;
          }};
}

PanelSpec timing_panel(const Ctx& ctx) {
  const int n = ctx.s ? static_cast<int>(ctx.s->outputs.size()) : 0;
  return {3, n + 4, 3, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("timing", "Time sync, outputs, recording", r);
            if (!ctx.s) return no_data(std::move(p), ctx);
            const protocol::TimeSyncStatus& t = ctx.s->time_sync;
            p.lines.push_back(Line("Time sync ").add(t.state, t.state == "none" ? Style::bad : Style::ok)
                                  .add("  offset " + fixed(t.offset_s * 1e3, 3) + " ms  jitter " + fixed(t.jitter_s * 1e6, 1) +
                                       " us  PPS edges " + std::to_string(t.pps_edges) + "  IMU gaps " + std::to_string(t.imu_gaps)));
            for (const protocol::OutputStatus& o : ctx.s->outputs)
              p.lines.emplace_back("Output " + pad_right(o.name, 10) + pad_right(o.sink, 11) + pad_right(o.endpoint, 22) +
                                   std::to_string(o.clients) + " clients  " + std::to_string(o.sentences) + " sentences" +
                                   (o.errors ? "  " + std::to_string(o.errors) + " errors" : ""));
            if (ctx.s->outputs.empty()) p.lines.emplace_back("Outputs none", Style::dim);
            const protocol::RecordingStatus& rec = ctx.s->recording;
            p.lines.emplace_back(rec.active ? "Recording " + rec.file + "  " + std::to_string(rec.bytes / 1000000) + " MB" +
                                                  (rec.dropped ? "  " + std::to_string(rec.dropped) + " dropped" : "")
                                            : "Recording off");
            return p;
          }};
}

std::vector<PanelSpec> overview_panels(const Ctx& ctx, bool) {
  return {solution_panel(), sensors_panel(ctx), warnings_panel(ctx), timing_panel(ctx)};
}

}  // namespace navd::tui::detail
