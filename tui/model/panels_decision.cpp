// SPDX-License-Identifier: Apache-2.0
// The wizard's decision: old versus new with sigma and the difference, the per-parameter accept
// toggles, what an accept will write, and the stored calibration with its history.
#include <algorithm>
#include <cmath>
#include <ctime>

#include "protocol/parameters.hpp"
#include "tui/model/format.hpp"
#include "tui/model/panels.hpp"
#include "tui/model/words.hpp"

namespace navd::tui::detail {

namespace {

double stored_value(const protocol::CalibrationValues& v, std::size_t i) {
  return i < 3 ? v.misalignment_deg[i] : v.scale_factor;
}

const protocol::CalibrationParameter* param(const protocol::Status& s, std::size_t i) {
  for (const auto& p : s.calibration.parameters)
    if (p.name == protocol::kParameterNames[i]) return &p;
  return nullptr;
}

std::string utc_date(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  if (!gmtime_r(&t, &tm)) return "n/a";
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

/// "12:05" of an ISO 8601 UTC text ("2026-01-01T12:05:07.250Z"), the text itself otherwise.
std::string hhmm(const std::string& iso) { return iso.size() >= 16 && iso[10] == 'T' ? iso.substr(11, 5) : iso; }

/// The data window in 11 columns: UTC clock times, or monotonic seconds when UTC was unknown.
std::string window_text(const protocol::StoreEntry& e) {
  if (!e.has_window) return "-";
  if (e.window_start_utc && e.window_end_utc) return hhmm(*e.window_start_utc) + "-" + hhmm(*e.window_end_utc);
  return "t " + fixed(e.window_start_t_s, 0) + "-" + fixed(e.window_end_t_s, 0);
}

std::string taken_text(const protocol::StoreEntry& e, bool utf8) {
  std::string t;
  for (std::size_t i = 0; i < 4; ++i)
    t += (i ? " " : "") + (e.parameters[i] ? (utf8 ? param_symbol(i, true) : std::string(1, "abgk"[i])) : std::string("."));
  return t;
}

/// A value column of the history table: degrees for the angles, percent for k, no unit.
std::string value_cell(std::size_t i, double v, bool sign) {
  const double shown = i == 3 ? v * 100.0 : v;
  std::string t = fixed(shown, 3);
  if (sign && std::isfinite(shown) && shown >= 0) t = "+" + t;
  return pad_left(t, 8);
}

}  // namespace

namespace {

struct Tail {
  Line line;
  int keep;  ///< smaller: kept longer
};

// Under the decision's table, most needed first: the last notice, the state, the drift this
// calibration implies, read-only, the hint; when rows are short the hint, then read-only (the
// header says it too) give way (decision_panel).
std::vector<Tail> decision_tail(const Ctx& ctx, int width) {
  const protocol::Status& s = *ctx.s;
  const UiState& ui = *ctx.in.ui;
  std::vector<Tail> tail;
  auto add = [&](const std::string& text, Style style, int keep) {
    for (const std::string& l : wrap(text, width)) tail.push_back({Line(l, style), keep});
  };
  const std::string& st = s.calibration.state;
  if (st == "converged") add("Converged. Tick what to keep (a b g k), Enter to accept, x to reject.", Style::ok, 1);
  else if (st == "idle") add("No calibration running: s starts one.", Style::dim, 1);
  else add("Not converged: " + reason_text(s.calibration.reason) + ".", Style::warn, 1);
  if (s.calibration.mode == "calibrate")
    add(drift_text(s.calibration, ctx.utf8), std::isfinite(s.calibration.predicted_drift_percent_dt) ? Style::title : Style::dim, 2);
  if (st != "converged" && st != "idle" && !ui.notice) add("navd refuses Enter until then; F forces an accept (asks first).", Style::warn, 4);
  // Once: the notice of a key pressed while read-only says the same as the standing line.
  const std::string read_only = "read-only: " + ctx.in.conn.read_only_reason;
  if (ctx.in.conn.read_only && !(ui.notice && ui.notice->text == read_only)) add(read_only, Style::warn, 3);
  if (ui.notice) add(ui.notice->text, ui.notice->style, 0);
  return tail;
}

}  // namespace

std::string drift_text(const protocol::CalibrationInfo& c, bool utf8) {
  const double d = c.predicted_drift_percent_dt;
  if (!std::isfinite(d)) return "expected drift with this calibration: not known yet (navd has not computed it)";
  return "expected drift with this calibration: " + fixed(d, 2) + " % of distance (1 " + sigma_sign(utf8) +
         "); keep manoeuvring to lower it";
}

PanelSpec history_panel() {
  return {4, 11, 3, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("history", "History (newest first)", r);
            if (!ctx.s) {
              p.lines.emplace_back("waiting for telemetry", Style::dim);
              return p;
            }
            const protocol::StoreInfo& st = ctx.s->calibration.store;
            const bool u = ctx.utf8;
            if (st.entries.empty()) {
              p.lines.emplace_back(st.history == 0 ? "no calibration accepted yet" : "navd sends no history entries (older navd)", Style::dim);
              return p;
            }
            // A table that fits 80 columns: when (UTC), what was taken (. = kept), the data
            // window (UTC, or monotonic seconds), the distance driven, the values; sigma below.
            auto column = [u](std::size_t i) {
              if (i == 3) return std::string("k %");
              return u ? param_symbol(i, true) + "°" : std::string(1, "abg"[i]) + " deg";
            };
            p.lines.emplace_back(pad_right("accepted (UTC)", 18) + pad_right("taken", 9) + pad_right("data", 12) + pad_left("dist", 7) +
                                     pad_left(column(0), 8) + pad_left(column(1), 8) + pad_left(column(2), 8) + pad_left(column(3), 8),
                                 Style::dim);
            for (auto it = st.entries.rbegin(); it != st.entries.rend() && static_cast<int>(p.lines.size()) + 2 <= inner_h(r); ++it) {
              const protocol::StoreEntry& e = *it;
              Line row;
              row.add(pad_right(e.accepted_unix_s > 0 ? utc_date(e.accepted_unix_s).substr(0, 16) : std::string("date unknown"), 18));
              row.add(pad_right(taken_text(e, u), 9), Style::title);
              row.add(pad_right(window_text(e), 12) + pad_left(e.has_manoeuvre ? fixed(e.distance_m, 0) + " m" : std::string("-"), 7));
              Line sig(pad_right(e.source == "accept" ? "" : "  (" + e.source + ")", 30) + pad_left(sigma_sign(u), 16));
              for (std::size_t i = 0; i < 4; ++i) {
                const double v = i < 3 ? e.calibration.misalignment_deg[i] : e.calibration.scale_factor;
                const double sg = i < 3 ? e.sigma.misalignment_deg[i] : e.sigma.scale_factor;
                row.add(value_cell(i, v, true), e.parameters[i] ? Style::normal : Style::dim);
                sig.add(value_cell(i, sg, false), Style::dim);
              }
              p.lines.push_back(row);
              p.lines.push_back(sig);
            }
            if (st.history > st.entries.size())
              p.lines.emplace_back(std::to_string(st.history - st.entries.size()) + " older in navd's calibration file", Style::dim);
            return p;
          }};
}

PanelSpec decision_panel(const Ctx& ctx, int width) {
  // The table's header and rows, a spacer, what is under it: no empty rows kept from History.
  const int want = ctx.s ? 2 + 5 + 1 + static_cast<int>(decision_tail(ctx, width - 2).size()) : 10;
  return {10, std::max(10, want), 0, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("decision", "Decision: old vs new", r);
            if (!ctx.s) {
              p.lines.emplace_back("waiting for telemetry", Style::dim);
              return p;
            }
            const protocol::Status& s = *ctx.s;
            const bool u = ctx.utf8;
            const UiState& ui = *ctx.in.ui;
            // Values without units in the cells (degrees for the angles, percent for k), so the
            // table fits 80 columns in ASCII too.
            const int vw = 9, sw = 8;
            auto num = [](std::size_t i, double v, bool sign) {
              const double shown = i == 3 ? v * 100.0 : v;
              std::string t = fixed(shown, 3);
              if (sign && std::isfinite(shown) && shown >= 0) t = "+" + t;
              return t;
            };
            p.lines.emplace_back(pad_right("accept", 7) + pad_right("param", 6) + pad_left("stored", vw) + pad_left(sigma_sign(u), sw) +
                                     pad_left("new", vw) + pad_left(sigma_sign(u), sw) + pad_left("diff", vw) + " unit  verdict",
                                 Style::dim);
            // Outside a calibration the parameters are not an estimate: no "new" column then.
            const bool running = s.calibration.mode == "calibrate";
            for (std::size_t i = 0; i < 4; ++i) {
              const protocol::CalibrationParameter* q = running ? param(s, i) : nullptr;
              const double old_v = stored_value(s.calibration.stored, i), old_s = stored_value(s.calibration.stored_sigma, i);
              const double new_v = q ? q->estimate : protocol::kUnknown, new_s = q ? q->sigma : protocol::kUnknown;
              Line l;
              l.add(ui.accept[i] ? "[x]    " : "[ ]    ", ui.accept[i] ? Style::selected : Style::normal);
              l.add(pad_right(param_symbol(i, u), 6));
              l.add(pad_left(num(i, old_v, true), vw) + pad_left(num(i, old_s, false), sw));
              l.add(pad_left(num(i, new_v, true), vw) + pad_left(num(i, new_s, false), sw));
              l.add(pad_left(num(i, new_v - old_v, true), vw));
              l.add(" " + pad_right(i == 3 ? "%" : (u ? "°" : "deg"), 4));
              if (q) l.add(" " + verdict_tag(q->verdict) + " " + verdict_text(q->verdict), verdict_style(q->verdict));
              p.lines.push_back(l);
            }
            std::vector<Tail> tail = decision_tail(ctx, inner_w(r));
            const int room = inner_h(r) - static_cast<int>(p.lines.size());
            for (int drop = 4; static_cast<int>(tail.size()) > room && drop >= 1; --drop)
              std::erase_if(tail, [drop](const Tail& t) { return t.keep == drop; });
            if (static_cast<int>(tail.size()) < room) p.lines.emplace_back("");
            for (Tail& t : tail) p.lines.push_back(std::move(t.line));
            return p;
          }};
}

PanelSpec stored_panel(const Ctx& ctx) {
  // Loaded, its last row (the file's path) is optional: a History entry gets a row first. Not
  // loaded, navd's message says why and is never cut.
  const int extra = ctx.s && ctx.s->calibration.store.loaded ? 4 : -1;
  return {5, 6, 2, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("stored", "Stored calibration", r);
            if (!ctx.s) {
              p.lines.emplace_back("waiting for telemetry", Style::dim);
              return p;
            }
            const protocol::CalibrationInfo& c = ctx.s->calibration;
            const bool u = ctx.utf8;
            Line v, sg;
            for (std::size_t i = 0; i < 4; ++i) {
              v.add(param_symbol(i, u) + " " + param_value(i, stored_value(c.stored, i), u, true) + "  ");
              sg.add(sigma_sign(u) + " " + param_value(i, stored_value(c.stored_sigma, i), u) + "  ");
            }
            p.lines.push_back(v);
            p.lines.push_back(sg);
            // navd's store message carries the file's path: wrapped, never cut.
            if (!c.store.loaded)
              for (const std::string& l : wrap("not loaded: " + (c.store.message.empty() ? std::string("no file") : c.store.message), inner_w(r)))
                p.lines.emplace_back(l, Style::warn);
            else if (c.store.accepted_unix_s <= 0) p.lines.emplace_back("loaded; never accepted by navd", Style::dim);
            else {
              std::string age;
              if (std::isfinite(ctx.in.now_unix_s))
                age = " (" + fixed((ctx.in.now_unix_s - static_cast<double>(c.store.accepted_unix_s)) / 86400.0, 1) + " days ago)";
              p.lines.emplace_back("accepted " + utc_date(c.store.accepted_unix_s) + age + ", " + std::to_string(c.store.history) +
                                   (c.store.history == 1 ? " calibration" : " calibrations") + " in its history");
            }
            // The file's path is the first to give way when rows are short.
            if (!c.store.message.empty() && c.store.loaded) {
              const std::vector<std::string> rows = wrap(c.store.message, inner_w(r));
              if (static_cast<int>(p.lines.size() + rows.size()) <= inner_h(r))
                for (const std::string& l : rows) p.lines.emplace_back(l, Style::dim);
            }
            return p;
          }, extra};
}

std::vector<Line> force_reasons(const Ctx& ctx, const UiState& ui) {
  std::vector<Line> out;
  if (!ctx.s) return out;
  const protocol::Status& s = *ctx.s;
  const bool u = ctx.utf8;
  const protocol::CalibrationInfo& c = s.calibration;
  if (c.state != "converged")
    out.emplace_back("NOT CONVERGED (" + state_text(c.state) + "): " + reason_text(c.reason), Style::bad);
  else
    out.emplace_back("Converged, but not every ticked parameter is good:", Style::bad);
  // Per ticked parameter that navd would refuse without force: its verdict and why.
  for (std::size_t i = 0; i < 4; ++i) {
    const protocol::CalibrationParameter* q = param(s, i);
    if (!ui.accept[i] || !q || (q->verdict == "good" && !q->excluded && q->required)) continue;
    std::string why;
    // The core keeps an unexcited parameter's stored value even when forced (nav/calibration_manager.hpp).
    if (!q->required) why = "navd keeps the stored value even when forced (the manoeuvre did not excite it)";
    else if (q->excluded || q->verdict == "insufficient_excitation") why = "not excited by the manoeuvre: the data say little about it";
    else if (std::isfinite(q->sigma) && std::isfinite(q->threshold) && q->sigma > q->threshold)
      why = sigma_sign(u) + " " + param_value(i, q->sigma, u) + " above the threshold " + param_value(i, q->threshold, u);
    else why = "estimate not stable yet (spread " + param_value(i, q->spread, u) + ")";
    out.emplace_back("  " + pad_right(param_symbol(i, u), 6) + verdict_text(q->verdict) + ": " + why, Style::warn);
  }
  out.emplace_back("Forcing stores the others as they are; the next calibration can replace them.");
  out.emplace_back("");
  return out;
}

std::vector<Line> accept_confirmation(const Ctx& ctx, const UiState& ui, bool force) {
  std::vector<Line> out;
  if (!ctx.s) return out;
  if (force) out = force_reasons(ctx, ui);
  const protocol::Status& s = *ctx.s;
  const bool u = ctx.utf8;
  out.emplace_back("This writes to navd's stored calibration file:");
  std::string kept;
  for (std::size_t i = 0; i < 4; ++i) {
    const protocol::CalibrationParameter* q = param(s, i);
    const double old_v = stored_value(s.calibration.stored, i);
    if (ui.accept[i] && q)
      out.emplace_back("  " + pad_right(param_symbol(i, u), 6) + param_value(i, q->estimate, u, true) + " " + plus_minus(u) + " " +
                           param_value(i, q->sigma, u) + "  (was " + param_value(i, old_v, u, true) + ")",
                       Style::selected);
    else kept += (kept.empty() ? "" : ", ") + param_symbol(i, u) + " " + param_value(i, old_v, u, true);
  }
  if (!kept.empty()) out.emplace_back("Kept as stored: " + kept);
  if (std::isfinite(s.calibration.predicted_drift_percent_dt))
    out.emplace_back("Expected dead-reckoning drift: " + fixed(s.calibration.predicted_drift_percent_dt, 2) + " % of distance (1 " +
                     sigma_sign(u) + ")");
  std::string names;
  for (std::size_t i = 0; i < 4; ++i)
    if (ui.accept[i]) names += (names.empty() ? "" : ",") + std::string(protocol::kParameterNames[i]);
  out.emplace_back("Request: calibration.accept only=" + names + (force ? " force=true" : ""), Style::dim);
  return out;
}

}  // namespace navd::tui::detail
