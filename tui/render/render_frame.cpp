// SPDX-License-Identifier: Apache-2.0
#include "tui/render/render_frame.hpp"

#include <algorithm>

#include <curses.h>

#include "tui/model/canvas.hpp"
#include "tui/model/format.hpp"

namespace navd::tui {

namespace {

short pair_of(Style s) { return static_cast<short>(static_cast<int>(s) + 1); }

attr_t attr(Style s, const Capabilities& caps) {
  // Without colour the meaning is in the words and tags; bold/reverse only mark titles, keys
  // and the selection.
  attr_t a = A_NORMAL;
  if (s == Style::title || s == Style::bad) a |= A_BOLD;
  if (s == Style::key || s == Style::selected) a |= caps.colour ? A_BOLD : A_REVERSE;
  if (s == Style::dim && !caps.colour) a |= A_DIM;
  if (caps.colour && s != Style::normal) a |= COLOR_PAIR(pair_of(s));
  return a;
}

void put(int row, int col, const std::string& text, int max_cols, Style s, const Capabilities& caps) {
  if (max_cols <= 0) return;
  const std::string t = truncate(text, max_cols);
  attrset(attr(s, caps));
  mvaddstr(row, col, t.c_str());
  attrset(A_NORMAL);
}

void put_line(int row, int col, const Line& l, int max_cols, const Capabilities& caps) {
  int c = 0;
  for (const Span& s : l.spans) {
    if (c >= max_cols) break;
    put(row, col + c, s.text, max_cols - c, s.style, caps);
    c += std::min(display_width(s.text), max_cols - c);
  }
}

void box_at(int row, int col, int w, int h, const std::string& title, const Capabilities& caps) {
  if (w < 2 || h < 2) return;
  const std::string hz = caps.utf8 ? "─" : "-", vt = caps.utf8 ? "│" : "|";
  std::string top = caps.utf8 ? "┌" : "+", bottom = caps.utf8 ? "└" : "+";
  for (int i = 0; i < w - 2; ++i) {
    top += hz;
    bottom += hz;
  }
  top += caps.utf8 ? "┐" : "+";
  bottom += caps.utf8 ? "┘" : "+";
  put(row, col, top, w, Style::dim, caps);
  put(row + h - 1, col, bottom, w, Style::dim, caps);
  for (int r = 1; r < h - 1; ++r) {
    put(row + r, col, vt, 1, Style::dim, caps);
    put(row + r, col + w - 1, vt, 1, Style::dim, caps);
  }
  if (!title.empty()) put(row, col + 2, " " + title + " ", w - 4, Style::title, caps);
}

}  // namespace

void init_style_colours() {
  init_pair(pair_of(Style::dim), COLOR_BLUE, -1);
  init_pair(pair_of(Style::title), COLOR_CYAN, -1);
  init_pair(pair_of(Style::ok), COLOR_GREEN, -1);
  init_pair(pair_of(Style::warn), COLOR_YELLOW, -1);
  init_pair(pair_of(Style::bad), COLOR_RED, -1);
  init_pair(pair_of(Style::key), COLOR_BLACK, COLOR_CYAN);
  init_pair(pair_of(Style::selected), COLOR_MAGENTA, -1);
}

void render_header(const Frame& f, const Capabilities& caps) { put_line(0, 0, f.header, f.width, caps); }

void render_keys(const Frame& f, const Capabilities& caps) { put_line(f.height - 1, 0, f.keys, f.width, caps); }

void render_plot(const Plot& plot, const Capabilities& caps) {
  const CellGrid cells = rasterize(plot, caps.utf8);
  for (std::size_t r = 0; r < cells.size(); ++r)
    for (std::size_t c = 0; c < cells[r].size(); ++c)
      if (cells[r][c].glyph != " ")
        put(plot.row + static_cast<int>(r), plot.col + static_cast<int>(c), cells[r][c].glyph, 1, cells[r][c].style, caps);
}

void render_panel(const Panel& p, const Capabilities& caps) {
  box_at(p.row, p.col, p.width, p.height, p.title, caps);
  for (std::size_t i = 0; i < p.lines.size() && static_cast<int>(i) < p.height - 2; ++i)
    put_line(p.row + 1 + static_cast<int>(i), p.col + 1, p.lines[i], p.width - 2, caps);
  for (const Plot& plot : p.plots) render_plot(plot, caps);
}

void render_overlay(const Frame& f, const Capabilities& caps) {
  if (!f.overlay) return;
  // Same geometry as frame_text(), so what the tests read is what the pilot sees.
  int w = display_width(f.overlay->title) + 6;
  for (const Line& l : f.overlay->lines) w = std::max(w, display_width(l.text()) + 4);
  w = std::min(w, f.width);
  const int h = std::min(static_cast<int>(f.overlay->lines.size()) + 2, f.height - 2);
  const int row = std::max(1, (f.height - h) / 2), col = std::max(0, (f.width - w) / 2);
  const std::string blank(static_cast<std::size_t>(w), ' ');
  for (int r = 0; r < h; ++r) mvaddstr(row + r, col, blank.c_str());
  box_at(row, col, w, h, f.overlay->title, caps);
  for (int i = 0; i < h - 2; ++i) put_line(row + 1 + i, col + 2, f.overlay->lines[static_cast<std::size_t>(i)], w - 4, caps);
}

void render_too_small(const Frame& f) { mvaddnstr(0, 0, f.too_small->c_str(), std::max(0, f.width)); }

void render_frame(const Frame& f, const Capabilities& caps) {
  erase();
  if (f.too_small) {
    render_too_small(f);
  } else {
    render_header(f, caps);
    for (const Panel& p : f.panels) render_panel(p, caps);
    render_overlay(f, caps);
    render_keys(f, caps);
  }
  wnoutrefresh(stdscr);
  doupdate();
}

}  // namespace navd::tui
