// SPDX-License-Identifier: Apache-2.0
// The wizard's plots: the track in local metres with the suggested figure-eight, and each
// parameter's estimate with its +/-1 sigma band against time (the paper's figures 17-18, live).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "protocol/parameters.hpp"
#include "tui/model/figure_eight.hpp"
#include "tui/model/format.hpp"
#include "tui/model/panels.hpp"
#include "tui/model/words.hpp"

namespace navd::tui::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The suggested figure-eight: two loops of ~1200 m, the ~2400 m pattern the calibration's
// defaults are derived for (../shared/docs/calibration-ux.md, "Implications").
constexpr double kFigureEightRadius_m = 1200.0 / (2.0 * kPi);

std::string heading_arrow(double heading_deg, bool utf8) {
  static constexpr std::array<const char*, 8> arrows{"↑", "↗", "→", "↘", "↓", "↙", "←", "↖"};
  static constexpr std::array<const char*, 8> ascii{"^", "/", ">", "\\", "v", "/", "<", "\\"};
  if (!std::isfinite(heading_deg)) return utf8 ? "●" : "@";
  const int octant = static_cast<int>(std::lround(std::fmod(std::fmod(heading_deg, 360.0) + 360.0, 360.0) / 45.0)) % 8;
  return utf8 ? arrows[static_cast<std::size_t>(octant)] : ascii[static_cast<std::size_t>(octant)];
}

std::string restart_glyph(bool utf8) { return utf8 ? "⡇" : "|"; }

const protocol::CalibrationParameter* find_param(const protocol::Status* s, std::size_t i) {
  if (!s) return nullptr;
  for (const auto& p : s->calibration.parameters)
    if (p.name == protocol::kParameterNames[i]) return &p;
  return nullptr;
}

std::string param_title(std::size_t i) {
  static constexpr std::array<const char*, 4> what{"roll misalignment", "pitch misalignment", "heading misalignment",
                                                   "scale factor"};
  return what[i];
}

}  // namespace

PanelSpec track_panel() {
  return {6, -1, 1, [](const Ctx& ctx, Rect r) {
            Panel p = make_panel("track", "Track (north up, local metres)", r);
            const auto& track = ctx.store->track;
            const int rows = inner_h(r) - 1, cols = inner_w(r);
            if (rows < 2 || cols < 8) return p;
            // Anchored where the pilot started the manoeuvre, along the heading there.
            const double heading_now = ctx.s && attitude_known(*ctx.s) ? ctx.s->attitude.heading_deg : protocol::kUnknown;
            const EightAnchor anchor = figure_eight_anchor(track, heading_now);
            Series eight{Series::Kind::dashes, Style::dim, '.', figure_eight_points(anchor, kFigureEightRadius_m)};
            Series path{Series::Kind::line, Style::ok, '*', {}};
            for (const auto& t : track) path.points.emplace_back(t.east_m, t.north_m);
            double e_min = 1e300, e_max = -1e300, n_min = 1e300, n_max = -1e300;
            for (const Series* s : {&eight, &path})
              for (const auto& [e, n] : s->points) {
                if (!std::isfinite(e) || !std::isfinite(n)) continue;
                e_min = std::min(e_min, e); e_max = std::max(e_max, e);
                n_min = std::min(n_min, n); n_max = std::max(n_max, n);
              }
            // Equal metres per dot both ways: a cell is about twice as tall as it is wide.
            const double m_per_col = std::max((e_max - e_min) / cols, (n_max - n_min) / (2.0 * rows)) * 1.08;
            const double ce = (e_min + e_max) / 2, cn = (n_min + n_max) / 2;
            Plot plot;
            plot.row = r.row + 2;
            plot.col = r.col + 1;
            plot.width = cols;
            plot.height = rows;
            plot.x_min = ce - m_per_col * cols / 2;
            plot.x_max = ce + m_per_col * cols / 2;
            plot.y_min = cn - m_per_col * rows;
            plot.y_max = cn + m_per_col * rows;
            plot.series = {eight, path};
            if (!track.empty())
              plot.markers.push_back({track.back().east_m, track.back().north_m,
                                      heading_arrow(ctx.s ? heading_now : track.back().heading_deg, ctx.utf8), Style::selected});
            p.lines.emplace_back("one column = " + fixed(m_per_col, 0) + " m  " + (ctx.utf8 ? "━" : "*") + " path  " +
                                     (ctx.utf8 ? "┄" : ".") + " suggested figure-eight 2 x " + fixed(kFigureEightRadius_m, 0) + " m radius",
                                 Style::dim);
            p.plots.push_back(std::move(plot));
            if (track.empty()) p.lines.emplace_back("no track yet", Style::dim);
            return p;
          }};
}

namespace {

/// One parameter's numbers now: navd's live ones, else the newest kept point's.
struct ParamNow {
  const protocol::CalibrationParameter* live;
  double est, sig, thr;
};

ParamNow param_now(const Ctx& ctx, std::size_t i) {
  const auto& pts = ctx.store->params[i];
  const protocol::CalibrationParameter* live = find_param(ctx.s, i);
  const double est = live ? live->estimate : (pts.empty() ? protocol::kUnknown : pts.back().estimate);
  const double sig = live ? live->sigma : (pts.empty() ? protocol::kUnknown : pts.back().sigma);
  const double thr = live ? live->threshold : protocol::kUnknown;
  return {live, est, sig, thr};
}

/// The plot's title row: what it is, the live estimate, sigma, threshold and verdict.
Line param_label(std::size_t i, const ParamNow& v, bool utf8) {
  Line label;
  label.add(param_symbol(i, utf8) + " " + param_title(i) + " ", Style::title);
  label.add(param_value(i, v.est, utf8, true) + " " + sigma_sign(utf8) + " " + param_value(i, v.sig, utf8) + " thr " +
            param_value(i, v.thr, utf8));
  if (v.live) label.add(" " + verdict_tag(v.live->verdict) + " " + verdict_text(v.live->verdict), verdict_style(v.live->verdict));
  return label;
}

/// The estimate with its sigma band and the threshold against time since t0 (the plot's area
/// and position are set by the caller).
void draw_param(Plot& plot, std::size_t i, const ParamNow& v, const std::vector<ParamPoint>& pts, double t0,
                const std::optional<double>& resumed_t_s) {
  // Zoomed on the current estimate: the early prior band leaves the frame, as it does in
  // the paper's figures once the estimate has settled.
  const double scale = i == 3 ? 100.0 : 1.0;  // k in percent on the axis
  double half = 0.0;
  if (std::isfinite(v.sig)) half = std::max(half, 3.0 * v.sig);
  if (std::isfinite(v.thr)) half = std::max(half, 2.0 * v.thr);
  if (!(half > 0)) half = i == 3 ? 1e-3 : 0.1;
  const double centre = std::isfinite(v.est) ? v.est : 0.0;
  plot.y_min = (centre - half) * scale;
  plot.y_max = (centre + half) * scale;
  const double t_end = pts.empty() ? 1.0 : std::max(1.0, pts.back().t_s - t0);
  plot.x_min = 0.0;
  plot.x_max = t_end;
  plot.y_top_label = fixed(plot.y_max, 3);
  plot.y_bottom_label = fixed(plot.y_min, 3);
  // Told apart by pattern as well as colour: the estimate bold, its sigma edges dotted,
  // the threshold dashed (ASCII: * : -).
  Series lo{Series::Kind::dotted, Style::dim, ':', {}}, hi{Series::Kind::dotted, Style::dim, ':', {}};
  Series mid{Series::Kind::bold, Style::ok, '*', {}};
  for (const ParamPoint& q : pts) {
    const double t = q.t_s - t0;
    mid.points.emplace_back(t, q.estimate * scale);
    lo.points.emplace_back(t, (q.estimate - q.sigma) * scale);
    hi.points.emplace_back(t, (q.estimate + q.sigma) * scale);
  }
  Series th_lo{Series::Kind::dashes, Style::warn, '-', {}}, th_hi{Series::Kind::dashes, Style::warn, '-', {}};
  if (std::isfinite(v.thr) && std::isfinite(v.est)) {
    th_lo.points = {{0.0, (v.est - v.thr) * scale}, {t_end, (v.est - v.thr) * scale}};
    th_hi.points = {{0.0, (v.est + v.thr) * scale}, {t_end, (v.est + v.thr) * scale}};
  }
  plot.series = {th_lo, th_hi, lo, hi, mid};
  // Where navd restarted and resumed: the samples left of it came from its checkpoint.
  if (resumed_t_s && *resumed_t_s - t0 >= plot.x_min && *resumed_t_s - t0 <= plot.x_max) {
    const double x = *resumed_t_s - t0;
    plot.series.push_back({Series::Kind::line, Style::warn, '|', {{x, plot.y_min}, {x, plot.y_max}}});
  }
  if (pts.empty()) plot.y_bottom_label = "no data";
}

/// The label on the panel's content row line_index, in column cell cc of cell_w columns,
/// cut to the cell.
void place_label(Panel& p, const Line& label, int line_index, int cc, int cell_w) {
  if (static_cast<int>(p.lines.size()) <= line_index) p.lines.resize(static_cast<std::size_t>(line_index) + 1);
  Line& target = p.lines[static_cast<std::size_t>(line_index)];
  if (cc > 0) target.add(std::string(static_cast<std::size_t>(std::max(0, cc * cell_w - display_width(target.text()))), ' '));
  int room = cell_w - 1;
  for (const Span& s : label.spans) {
    const std::string t = truncate(s.text, room);
    room -= display_width(t);
    target.add(t, s.style);
  }
}

}  // namespace

PanelSpec convergence_panel(int columns) {
  return {10, -1, 1, [columns](const Ctx& ctx, Rect r) {
            const std::optional<double>& resumed_t_s = ctx.store->resumed_t_s;
            Panel p = make_panel("convergence", "Convergence vs time: bold estimate, dotted " + plus_minus(ctx.utf8) + "1" +
                                                    sigma_sign(ctx.utf8) + ", dashed threshold" +
                                                    (resumed_t_s ? std::string(", ") + restart_glyph(ctx.utf8) + " navd restart" : ""),
                                 r);
            // Nothing to plot: no calibration since navd started (its history is in memory only)
            // and none kept from before. navd's parameters are then not an estimate.
            const bool never = !ctx.s || !std::isfinite(ctx.s->calibration.started_t_s);
            if (never && std::all_of(ctx.store->params.begin(), ctx.store->params.end(), [](const auto& v) { return v.empty(); })) {
              p.lines.emplace_back(ctx.s ? "No calibration has run since navd started: s starts one." : "waiting for telemetry", Style::dim);
              return p;
            }
            const int ncol = std::clamp(columns, 1, 2);
            const int nrow = 4 / ncol;
            const int cell_w = inner_w(r) / ncol, cell_h = inner_h(r) / nrow;
            const double t0 = std::isfinite(ctx.store->started_t_s) ? ctx.store->started_t_s : 0.0;
            for (std::size_t i = 0; i < 4; ++i) {
              const int cr = static_cast<int>(i) / ncol, cc = static_cast<int>(i) % ncol;
              const int top = r.row + 1 + cr * cell_h, left = r.col + 1 + cc * cell_w;
              const ParamNow v = param_now(ctx, i);
              Plot plot;
              plot.row = top + 1;
              plot.col = left;
              plot.width = cell_w - (ncol > 1 && cc == 0 ? 1 : 0);
              plot.height = cell_h - 1;
              plot.label_width = 9;
              draw_param(plot, i, v, ctx.store->params[i], t0, resumed_t_s);
              place_label(p, param_label(i, v, ctx.utf8), top - (r.row + 1), cc, cell_w);
              if (plot.height >= 1) p.plots.push_back(std::move(plot));
            }
            return p;
          }};
}

}  // namespace navd::tui::detail
