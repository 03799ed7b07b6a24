// SPDX-License-Identifier: Apache-2.0
// The calibration wizard's text panels: the pause banner, the pre-checks, the pilot's
// instruction with the information bar, the per-loop coverage and the verdict.
#include <algorithm>
#include <cmath>

#include "protocol/parameters.hpp"
#include "tui/model/convergence_eta.hpp"
#include "tui/model/figure_eight.hpp"
#include "tui/model/format.hpp"
#include "tui/model/panels.hpp"
#include "tui/model/words.hpp"

namespace navd::tui::detail {

namespace {

// Below this the DVL's velocity carries little calibration information (the errors scale with
// speed: ../shared/docs/calibration-ux.md, "What the manoeuvre excites").
constexpr double kMinUnderWaySpeed_mps = kUnderWaySpeed_mps;

const protocol::SensorStatus* sensor(const protocol::Status& s, const char* kind) {
  for (const auto& x : s.sensors)
    if (x.kind == kind) return &x;
  return nullptr;
}

const protocol::AidingStatus* aiding(const protocol::Status& s, const char* kind) {
  for (const auto& x : s.aiding)
    if (x.kind == kind) return &x;
  return nullptr;
}

Line check(bool ok, const std::string& what, const std::string& why) {
  Line l;
  l.add(ok ? "[ok]     " : "[not yet]", ok ? Style::ok : Style::warn);
  l.add(" " + pad_right(what, 21));
  l.add(why, ok ? Style::normal : Style::warn);
  return l;
}

// The progress line: the bar on the time scale of convergence_eta.hpp, its percent, and the
// time and distance still to go (the limiting parameter named), or why there is no estimate.
Line progress_line(const Ctx& ctx, int width) {
  const protocol::CalibrationInfo& c = ctx.s->calibration;
  const ConvergenceEta e = estimate_convergence(*ctx.store, c);
  const bool u = ctx.utf8;
  const std::string who = e.limiting < 4 ? " (" + param_symbol(e.limiting, u) + ")" : "";
  std::string rest;
  Style rest_style = Style::normal;
  switch (e.state) {
    case ConvergenceEta::State::converged: rest = "converged"; rest_style = Style::ok; break;
    case ConvergenceEta::State::at_threshold:
      // Every sigma is there: what navd waits for now, in its own words' short form.
      rest = sigma_sign(u) + (c.reason == "stability_window_not_filled" ? " ok: filling stability window"
                              : c.reason == "estimate_not_stable"       ? " ok: estimate still moving"
                                                                         : " at threshold: settling");
      break;
    case ConvergenceEta::State::converging:
      if (e.remaining_s > kEtaPlannable_s) rest = "over 4 h at this rate" + who;
      else
        rest = "~" + duration(std::round(e.remaining_s)) + (std::isfinite(e.remaining_m) ? ", ~" + fixed(e.remaining_m, 0) + " m" : "") +
               " to go" + who;
      break;
    case ConvergenceEta::State::stalled: rest = sigma_sign(u) + " not falling" + who; rest_style = Style::warn; break;
    case ConvergenceEta::State::estimating: rest = "estimating the time to go"; rest_style = Style::dim; break;
    case ConvergenceEta::State::not_collecting: rest = "not collecting"; rest_style = Style::dim; break;
  }
  const std::string pct = std::to_string(static_cast<int>(std::floor(e.fraction * 100.0))) + " %";
  // "Progress " + bar + " " + percent (5) + "  " + the rest, in `width` columns.
  const int bar_w = std::max(8, width - 9 - 6 - 2 - display_width(rest));
  Line l("Progress ");
  l.add(bar(e.fraction, bar_w, u), e.state == ConvergenceEta::State::converged ? Style::ok : Style::warn);
  l.add(" " + pad_left(pct, 5) + "  ");
  // Below 80 columns the words may not fit next to the shortest bar: cut with a mark.
  const int room = std::max(0, width - 9 - bar_w - 8);
  const std::string dots = u ? "…" : "...";
  if (display_width(rest) > room) rest = truncate(rest, std::max(0, room - display_width(dots))) + dots;
  l.add(rest, rest_style);
  return l;
}

Panel waiting(Panel p, const Ctx& ctx) {
  p.lines.emplace_back(ctx.in.conn.state == Connection::State::reconnecting ? "reconnecting to navd..." : "waiting for telemetry",
                       Style::dim);
  return p;
}

}  // namespace

bool paused(const Ctx& ctx) { return ctx.s && ctx.s->calibration.paused; }

PanelSpec pause_panel() {
  return {4, 5, -1, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("pause", "PAUSED", r);
            const std::string advice = pause_advice(ctx.s->calibration.reason);
            for (const std::string& l : wrap(advice.empty() ? "estimation paused: " + reason_text(ctx.s->calibration.reason) : advice, inner_w(r)))
              p.lines.emplace_back(l, Style::bad);
            p.lines.emplace_back("gaps so far: " + std::to_string(ctx.s->calibration.manoeuvre.gaps) + " (marked in the plots)",
                                 Style::dim);
            return p;
          }};
}

PanelSpec prechecks_panel() {
  // Six checks, the state, a notice of up to two lines.
  return {11, 11, 1, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("prechecks", "Pre-checks", r);
            if (!ctx.s) return waiting(std::move(p), ctx);
            const protocol::Status& s = *ctx.s;
            const std::string& why = s.calibration.reason;
            const bool u = ctx.utf8;

            const bool aligned = (s.phase == "fine" || s.phase == "navigating") && why != "ins_not_fine_aligned";
            p.lines.push_back(check(aligned, "INS aligned", aligned ? phase_text(s.phase) + ", heading " + sigma_sign(u) + " " +
                                                                          fixed(s.sigma_attitude_deg[2], 3) + degree_sign(u)
                                                                    : phase_text(s.phase) + ": wait for fine alignment"));

            const protocol::SensorStatus* g = sensor(s, "gnss");
            const protocol::AidingStatus* gp = aiding(s, "gnss_position");
            const bool gnss_reason = why == "no_gnss" || why == "gnss_reacquiring" || why == "gnss_poor_quality";
            const bool gnss = g && !g->stale && !gnss_reason && (!gp || gp->ever_accepted);
            std::string gtext;
            if (!g) gtext = "no GNSS receiver configured";
            else if (g->stale) gtext = "no GNSS data (" + g->name + " " + g->state + ")";
            // Short forms: the reason's long text does not fit after the check's name at 80 columns.
            else if (why == "gnss_reacquiring") gtext = "just came back: settling before it is trusted";
            else if (gnss_reason) gtext = reason_text(why);
            else if (gp && !gp->ever_accepted) gtext = "no fix accepted by the filter yet";
            else
              gtext = g->name + " " + fixed(g->rate_hz, 1) + " Hz" + (gp ? ", fix " + gp->status : "") + ", " + sigma_sign(u) + " " +
                      fixed(std::hypot(s.sigma_position_ned_m[0], s.sigma_position_ned_m[1]), 2) + " m";
            p.lines.push_back(check(gnss, "GNSS fix and quality", gtext));

            const protocol::SensorStatus* d = sensor(s, "dvl");
            const protocol::AidingStatus* da = aiding(s, "dvl");
            const bool dvl_says_lock = !d || d->altitude_m < 0.0 || d->bottom_lock;
            const bool lock = d && !d->stale && why != "no_bottom_lock" && dvl_says_lock && (!da || da->status == "accepted");
            std::string dtext;
            // The DVL's own altitude report (navd passes it on; unknown from older navd).
            const std::string altitude = d && d->altitude_m >= 0.0 ? "altitude " + fixed(d->altitude_m, 1) + " m" : "";
            if (!d) dtext = "no DVL configured";
            else if (d->stale) dtext = "no DVL data (" + d->name + " " + d->state + ")";
            else if (why == "no_bottom_lock" || (d->altitude_m >= 0.0 && !d->bottom_lock))
              dtext = reason_text("no_bottom_lock") + (altitude.empty() ? std::string() : " (" + altitude + ")");
            else if (da && da->status != "accepted") dtext = (altitude.empty() ? "" : altitude + ", ") + "velocity " + da->status;
            else dtext = "bottom lock, " + (altitude.empty() ? std::string() : altitude + ", ") + d->name + " " + fixed(d->rate_hz, 1) + " Hz";
            p.lines.push_back(check(lock, "DVL bottom lock", dtext));

            // Before the coarse alignment ends navd's speed is a placeholder, not a measurement.
            const bool speed_known = attitude_known(s) && std::isfinite(s.speed_mps);
            const bool moving = speed_known && s.speed_mps >= kMinUnderWaySpeed_mps && s.calibration.instruction.code != "get_under_way";
            p.lines.push_back(check(moving, "Speed", !speed_known ? "not known yet (" + phase_text(s.phase) + ")"
                                                                  : fixed(s.speed_mps, 2) + " m/s" +
                                                                        (moving ? "" : ": get under way (at least " + fixed(kMinUnderWaySpeed_mps, 1) + " m/s)")));

            const bool synced = s.time_sync.state != "none";
            p.lines.push_back(check(synced, "Time sync", synced ? s.time_sync.state : "none: UTC unknown (GNSS time or PPS needed)"));

            const protocol::StoreInfo& st = s.calibration.store;
            std::string stext;
            // navd's message (with the file's path) is in the Stored calibration panel.
            if (!st.loaded) stext = "none stored: the zero calibration is used";
            else if (st.accepted_unix_s <= 0) stext = "loaded, never accepted here";
            else {
              stext = "accepted " + fixed((ctx.in.now_unix_s - static_cast<double>(st.accepted_unix_s)) / 86400.0, 1) + " days ago";
              stext += ", " + std::to_string(st.history) + " in history";
            }
            p.lines.push_back(check(st.loaded, "Stored calibration", stext));

            const std::string& state = s.calibration.state;
            if (state == "idle") p.lines.emplace_back("No calibration running: press s to start one.", Style::title);
            else if (state == "waiting_for_preconditions")
              p.lines.emplace_back("navd starts collecting by itself as soon as these are ok.", Style::title);
            else if (state == "collecting") p.lines.emplace_back("Collecting: see step 2 (manoeuvre).", Style::ok);
            else if (state == "converged") p.lines.emplace_back("Converged: see step 3 and decide in step 4.", Style::ok);
            // The answer to the pilot's last command (s starts from here).
            if (const auto& n = ctx.in.ui->notice)
              for (const std::string& l : wrap(n->text, inner_w(r))) p.lines.emplace_back(l, n->style);
            return p;
          }};
}

PanelSpec instruction_panel(bool with_coverage) {
  return {with_coverage ? 5 : 3, with_coverage ? 6 : 3, 0, [with_coverage](const Ctx& ctx, Rect r) {
            Panel p = make_panel("now", "Now", r);
            if (!ctx.s) return waiting(std::move(p), ctx);
            const protocol::CalibrationInfo& c = ctx.s->calibration;
            // The code goes in the title, so navd's longest instruction keeps its line at 80
            // columns (tests/tui/layout_test.cpp renders every one).
            if (c.resumed) p.title += ", resumed after a navd restart";  // calibration.resumed
            p.title += " [" + (c.instruction.code.empty() ? std::string("none") : c.instruction.code) + "]";
            p.lines.push_back(Line("> ", Style::title).add(instruction_text(c.instruction.code, c.instruction.text), Style::title));
            if (!with_coverage) return p;
            p.lines.push_back(progress_line(ctx, inner_w(r)));
            const protocol::Manoeuvre& m = c.manoeuvre;
            const std::string deg = degree_sign(ctx.utf8);
            p.lines.emplace_back("Turned port " + fixed(m.port_turned_deg, 0) + deg + "  starboard " + fixed(m.starboard_turned_deg, 0) + deg +
                                 "  loops " + fixed(m.loops, 1) + "  legs " + std::to_string(m.straight_legs) + "  " +
                                 fixed(m.min_speed_mps, 1) + "-" + fixed(m.max_speed_mps, 1) + " m/s");
            p.lines.emplace_back("Distance " + fixed(m.distance_m, 0) + " m  elapsed " + duration(m.elapsed_s) + "  collecting " +
                                 duration(m.collecting_s) + "  gaps " + std::to_string(m.gaps) +
                                 (c.weakest.empty() ? "" : "  weakest " + param_symbol(static_cast<std::size_t>(protocol::parameter_index(c.weakest).value_or(4)), ctx.utf8)));
            return p;
          }};
}

PanelSpec loops_panel(const Ctx& ctx) {
  const int rows = ctx.store ? static_cast<int>(ctx.store->loops.size()) : 0;
  return {4, rows + 4, 2, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("loops", "Per loop", r);
            const std::string deg = ctx.utf8 ? "°" : "";
            p.lines.emplace_back(pad_right("loop", 6) + pad_left("port" + deg, 9) + pad_left("stbd" + deg, 9) + pad_left("dist m", 9) +
                                     pad_left("time", 9),
                                 Style::dim);
            auto row = [&](const std::string& name, double port, double stbd, double dist, double t) {
              return pad_right(name, 6) + fixed_w(port, 0, 9) + fixed_w(stbd, 0, 9) + fixed_w(dist, 0, 9) + pad_left(duration(t), 9);
            };
            const auto& loops = ctx.store->loops;
            const int room = std::max(0, inner_h(r) - 2);
            const std::size_t first = loops.size() > static_cast<std::size_t>(room) ? loops.size() - static_cast<std::size_t>(room) : 0;
            for (std::size_t i = first; i < loops.size(); ++i)
              p.lines.emplace_back(row(std::to_string(loops[i].loop), loops[i].port_turned_deg, loops[i].starboard_turned_deg,
                                       loops[i].distance_m, loops[i].elapsed_s));
            if (ctx.s) {
              const protocol::Manoeuvre& m = ctx.s->calibration.manoeuvre;
              const protocol::Manoeuvre& b = ctx.store->at_last_loop;
              p.lines.emplace_back(row("now", m.port_turned_deg - b.port_turned_deg, m.starboard_turned_deg - b.starboard_turned_deg,
                                       m.distance_m - b.distance_m, m.elapsed_s - b.elapsed_s),
                                   Style::title);
            }
            return p;
          }};
}

PanelSpec verdict_panel() {
  return {5, 6, 0, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("verdict", "Verdict", r);
            if (!ctx.s) return waiting(std::move(p), ctx);
            const protocol::CalibrationInfo& c = ctx.s->calibration;
            const bool converged = c.state == "converged";
            const std::string word = converged ? "CONVERGED" : "NOT CONVERGED";
            const std::string rest = converged ? " after " + duration(c.convergence_time_s) + ": review the values and decide in step 4"
                                               : " (" + state_text(c.state) + "): " + reason_text(c.reason);
            // The longest reasons take a second line rather than being cut.
            const std::vector<std::string> rows = wrap(word + rest, inner_w(r));
            p.lines.push_back(Line(word, converged ? Style::ok : Style::warn).add(rows[0].substr(std::min(word.size(), rows[0].size()))));
            for (std::size_t i = 1; i < rows.size(); ++i) p.lines.emplace_back(rows[i]);
            // Two parameters a line, so the verdicts fit 80 columns.
            Line l;
            int on_line = 0;
            for (const protocol::CalibrationParameter& q : c.parameters) {
              const auto i = protocol::parameter_index(q.name);
              l.add(pad_right(param_symbol(static_cast<std::size_t>(i.value_or(4)), ctx.utf8), 6));
              l.add(pad_right(verdict_tag(q.verdict) + " " + verdict_text(q.verdict), 17), verdict_style(q.verdict));
              l.add(q.required ? pad_right("", 16) : pad_right("(not required)", 16), Style::dim);
              if (++on_line == 2) {
                p.lines.push_back(l);
                l = Line();
                on_line = 0;
              }
            }
            if (on_line) p.lines.push_back(l);
            return p;
          }};
}

}  // namespace navd::tui::detail
