// SPDX-License-Identifier: Apache-2.0
// Inside the view model: one builder per panel, and the stacking layout that gives rows to
// panels by priority and drops the least important ones when the terminal is short.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "tui/model/view_model.hpp"

namespace navd::tui::detail {

struct Ctx {
  const ViewInputs& in;
  bool utf8;
  const protocol::Status* s;
  const PlotStore* store;
};

struct Rect {
  int row = 0, col = 0, width = 0, height = 0;
};

/// A panel asks for rows: at least `min_h`, ideally `want_h` (-1: all that is left); a smaller
/// `priority` is kept longer; the rows above `min_h` go by `extra_priority` (-1: `priority`),
/// so a panel kept first can still give its least needed line to another's content.
struct PanelSpec {
  int min_h = 3;
  int want_h = 3;
  int priority = 0;
  std::function<Panel(const Ctx&, Rect)> build;
  int extra_priority = -1;
};

/// Stack panels top to bottom in `area` (in the order given), dropping by priority.
std::vector<Panel> stack(const Ctx& ctx, const std::vector<PanelSpec>& specs, Rect area);
Panel make_panel(std::string id, std::string title, Rect r);
/// The attitude and the solution's sigmas mean something: not before the coarse alignment ends
/// (navd's numbers are placeholders until the filter starts from its result).
inline bool attitude_known(const protocol::Status& s) { return s.phase != "uninitialised" && s.phase != "coarse"; }
/// Rows inside the border.
inline int inner_h(const Rect& r) { return r.height - 2; }
inline int inner_w(const Rect& r) { return r.width - 2; }

// Overview
std::vector<PanelSpec> overview_panels(const Ctx& ctx, bool wide_column);
PanelSpec solution_panel();
PanelSpec sensors_panel(const Ctx& ctx);
/// `width`: the panel's columns, border included (its rows depend on the wrapping).
PanelSpec warnings_panel(const Ctx& ctx, int width);
PanelSpec timing_panel(const Ctx& ctx, int width);

// Wizard
PanelSpec pause_panel();
bool paused(const Ctx& ctx);
PanelSpec prechecks_panel();
PanelSpec instruction_panel(bool with_coverage);
PanelSpec track_panel();
PanelSpec loops_panel(const Ctx& ctx);
PanelSpec verdict_panel();
PanelSpec convergence_panel(int columns);
/// `width`: the panel's columns, border included (its rows depend on the wrapping).
PanelSpec decision_panel(const Ctx& ctx, int width);
PanelSpec stored_panel(const Ctx& ctx);
PanelSpec history_panel();

/// "expected drift with this calibration: 0.12 % of distance (1 sigma); keep manoeuvring to
/// lower it" from calibration.predicted_drift_percent_dt, or that it is not known yet.
std::string drift_text(const protocol::CalibrationInfo& c, bool utf8);
/// The text of the accept confirmation: exactly what will be written, and what is kept; with
/// `force`, first that (and why) it is not converged.
std::vector<Line> accept_confirmation(const Ctx& ctx, const UiState& ui, bool force = false);

}  // namespace navd::tui::detail
