// SPDX-License-Identifier: Apache-2.0
// What one frame of navtui shows, as plain data: the pure view model produces it from the
// telemetry and the UI state, the ncurses renderer draws it, and the tests read it as text.
// Positions are terminal cells (row, column) from the top-left corner of the screen.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace navd::tui {

/// Meaning, not colour: the renderer maps it to a colour pair when colour is allowed, and the
/// words/glyphs carry the meaning alone when it is not (docs/tui.md, "Degrading gracefully").
enum class Style { normal, dim, title, ok, warn, bad, key, selected };

struct Span {
  std::string text;  ///< UTF-8 when the terminal is UTF-8, ASCII otherwise
  Style style = Style::normal;
};

struct Line {
  std::vector<Span> spans;
  Line() = default;
  Line(std::string text, Style style = Style::normal) { spans.push_back({std::move(text), style}); }
  Line& add(std::string text, Style style = Style::normal) {
    spans.push_back({std::move(text), style});
    return *this;
  }
  std::string text() const;
};

/// One data series of a plot; drawn in order, a later series owns the cells it touches. The
/// kinds differ in their dot pattern, so series stay apart without colour (docs/tui.md).
struct Series {
  /// line: joined; dots: points only; dashes: 2 dots on, 2 off; dotted: one dot in 4;
  /// bold: a joined line two dots thick (braille only; as line in ASCII)
  enum class Kind { line, dots, dashes, dotted, bold } kind = Kind::line;
  Style style = Style::normal;
  char ascii = '*';  ///< its glyph when braille is not available
  std::vector<std::pair<double, double>> points;  ///< (x, y); a NaN y leaves a gap
};

/// A single glyph at a data position drawn over the plot (the vehicle and its heading).
struct Marker {
  double x = 0, y = 0;
  std::string glyph;
  Style style = Style::selected;
};

struct Plot {
  int row = 0, col = 0, width = 0, height = 0;  ///< the plot area on screen, labels included
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  int label_width = 0;  ///< columns on the left for the y labels
  std::string y_top_label, y_bottom_label;
  std::vector<Series> series;
  std::vector<Marker> markers;
};

struct Panel {
  std::string id;     ///< stable name for tests and layout ("prechecks", "track", ...)
  std::string title;
  int row = 0, col = 0, width = 0, height = 0;  ///< including the border
  std::vector<Line> lines;  ///< content rows from the top inside the border
  std::vector<Plot> plots;  ///< positioned in screen cells inside the border
};

struct Overlay {
  std::string title;
  std::vector<Line> lines;
};

struct Frame {
  int width = 0, height = 0;
  bool utf8 = false;
  std::optional<std::string> too_small;  ///< "terminal too small: need WxH" instead of panels
  Line header;                            ///< top row
  std::vector<Panel> panels;
  std::optional<Overlay> overlay;         ///< help or a confirmation, centred over the panels
  Line keys;                              ///< bottom row

  const Panel* panel(const std::string& id) const;
};

}  // namespace navd::tui
