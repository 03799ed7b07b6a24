// SPDX-License-Identifier: Apache-2.0
// The Frame onto ncurses: one function per part (header, panel, plot, overlay, keys, the
// too-small message), drawn into stdscr and sent in one batch per frame (wnoutrefresh +
// doupdate: ncurses sends only what changed, so a slow ssh link keeps up).
#pragma once
#include "tui/model/frame.hpp"
#include "tui/model/view_model.hpp"

namespace navd::tui {

/// Colour pairs for the styles (call after start_color()).
void init_style_colours();

void render_header(const Frame& f, const Capabilities& caps);
void render_panel(const Panel& p, const Capabilities& caps);
void render_plot(const Plot& plot, const Capabilities& caps);
void render_overlay(const Frame& f, const Capabilities& caps);
void render_keys(const Frame& f, const Capabilities& caps);
void render_too_small(const Frame& f);
/// Everything, then one doupdate().
void render_frame(const Frame& f, const Capabilities& caps);

}  // namespace navd::tui
