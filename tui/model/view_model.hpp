// SPDX-License-Identifier: Apache-2.0
// The pure view model: telemetry (Status), the plots' history, the terminal's size and
// capabilities and the UI state in, a Frame (what to draw where) out. Everything navtui shows is
// decided here, so it is unit-tested without a terminal.
#pragma once
#include <string>
#include <vector>

#include "protocol/status.hpp"
#include "tui/model/frame.hpp"
#include "tui/model/plot_store.hpp"
#include "tui/model/ui_state.hpp"

namespace navd::tui {

/// Below this the screen says "terminal too small: need WxH".
inline constexpr int kMinWidth = 60;
inline constexpr int kMinHeight = 18;
/// From this width the wizard shows two columns.
inline constexpr int kWideWidth = 120;

struct Capabilities {
  bool utf8 = false;
  bool colour = false;
};

struct ViewInputs {
  const protocol::Status* status = nullptr;  ///< the latest telemetry; null before the first
  const PlotStore* store = nullptr;
  int width = 80, height = 24;
  Capabilities caps;
  const UiState* ui = nullptr;
  Connection conn;
  double now_unix_s = protocol::kUnknown;    ///< for the stored calibration's age
};

Frame build_frame(const ViewInputs& in);
/// The frame as the rows of text a person reads (no colour): the tests' and docs' view.
std::vector<std::string> frame_text(const Frame& f);

}  // namespace navd::tui
