// SPDX-License-Identifier: Apache-2.0
#include "tui/model/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "tui/model/format.hpp"

namespace navd::tui {

std::string braille(unsigned bits) {
  const unsigned cp = 0x2800u + (bits & 0xFFu);
  std::string s;
  s += static_cast<char>(0xE0u | (cp >> 12));
  s += static_cast<char>(0x80u | ((cp >> 6) & 0x3Fu));
  s += static_cast<char>(0x80u | (cp & 0x3Fu));
  return s;
}

namespace {

// Unicode braille dot numbering: dots 1-3 and 7 in the left column, 4-6 and 8 in the right.
constexpr std::uint8_t kDotBit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};

struct Canvas {
  int cols, rows, sx, sy;  // cells and dots per cell
  std::vector<std::uint8_t> bits;
  std::vector<int> owner;
  Canvas(int c, int r, bool utf8)
      : cols(c), rows(r), sx(utf8 ? 2 : 1), sy(utf8 ? 4 : 1),
        bits(static_cast<std::size_t>(c * r), 0), owner(static_cast<std::size_t>(c * r), -1) {}
  int dots_x() const { return cols * sx; }
  int dots_y() const { return rows * sy; }
  void set(int x, int y, int series) {
    if (x < 0 || y < 0 || x >= dots_x() || y >= dots_y()) return;
    const std::size_t cell = static_cast<std::size_t>((y / sy) * cols + x / sx);
    bits[cell] |= sx == 2 ? kDotBit[y % 4][x % 2] : 1;
    owner[cell] = series;
  }
};

// A data value to a dot coordinate; far-off values are clamped so the line math stays finite.
int to_dot(double v, double lo, double hi, int n, bool flip) {
  const double f = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  const double d = std::clamp(f, -4.0, 5.0) * (n - 1);
  const int i = static_cast<int>(std::lround(d));
  return flip ? (n - 1) - i : i;
}

/// Whether the n-th dot of a line of this kind is drawn.
bool dot_on(Series::Kind k, int n) {
  if (k == Series::Kind::dashes) return n % 4 < 2;
  if (k == Series::Kind::dotted) return n % 4 == 0;
  return true;
}

void plot_dot(Canvas& c, int x, int y, int series, Series::Kind k) {
  c.set(x, y, series);
  // Bold: the dot below too (one braille row), so the estimate reads as the heaviest line.
  if (k == Series::Kind::bold && c.sy > 1) c.set(x, y + 1, series);
}

void draw_line(Canvas& c, int x0, int y0, int x1, int y1, int series, Series::Kind k, int& counter) {
  // Bresenham's line algorithm.
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int stepx = x0 < x1 ? 1 : -1, stepy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int guard = 0; guard < 100000; ++guard) {
    if (dot_on(k, counter++)) plot_dot(c, x0, y0, series, k);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x0 += stepx; }
    if (e2 <= dx) { err += dx; y0 += stepy; }
  }
}

}  // namespace

CellGrid rasterize(const Plot& p, bool utf8) {
  const int width = std::max(0, p.width), height = std::max(0, p.height);
  CellGrid grid(static_cast<std::size_t>(height), std::vector<Cell>(static_cast<std::size_t>(width)));
  const int label = std::clamp(p.label_width, 0, width);
  const int cols = width - label;
  if (cols <= 0 || height <= 0) return grid;
  Canvas c(cols, height, utf8);
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const Series& series = p.series[s];
    const bool joined = series.kind != Series::Kind::dots;
    bool have_prev = false;
    int px = 0, py = 0, counter = 0;
    for (const auto& [x, y] : series.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) {
        have_prev = false;  // a gap, never drawn as zero (docs/tui.md, bmon)
        continue;
      }
      const int dx = to_dot(x, p.x_min, p.x_max, c.dots_x(), false);
      const int dy = to_dot(y, p.y_min, p.y_max, c.dots_y(), true);
      if (joined && have_prev) draw_line(c, px, py, dx, dy, static_cast<int>(s), series.kind, counter);
      else plot_dot(c, dx, dy, static_cast<int>(s), series.kind);
      px = dx;
      py = dy;
      have_prev = true;
    }
  }
  for (int r = 0; r < height; ++r)
    for (int col = 0; col < cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(r * cols + col);
      if (c.owner[i] < 0) continue;
      const Series& s = p.series[static_cast<std::size_t>(c.owner[i])];
      Cell& cell = grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(label + col)];
      cell.glyph = utf8 ? braille(c.bits[i]) : std::string(1, s.ascii);
      cell.style = s.style;
    }
  for (const Marker& m : p.markers) {
    if (!std::isfinite(m.x) || !std::isfinite(m.y)) continue;
    const int col = to_dot(m.x, p.x_min, p.x_max, cols, false);
    const int row = to_dot(m.y, p.y_min, p.y_max, height, true);
    if (col < 0 || row < 0 || col >= cols || row >= height) continue;
    grid[static_cast<std::size_t>(row)][static_cast<std::size_t>(label + col)] = Cell{m.glyph, m.style};
  }
  auto put_label = [&](int row, const std::string& text) {
    const std::string t = pad_left(text, label);
    int col = 0;
    for (std::size_t i = 0; i < t.size() && col < label;) {
      std::size_t n = 1;
      while (i + n < t.size() && (static_cast<unsigned char>(t[i + n]) & 0xC0) == 0x80) ++n;
      grid[static_cast<std::size_t>(row)][static_cast<std::size_t>(col++)] = Cell{t.substr(i, n), Style::dim};
      i += n;
    }
  };
  if (label > 0) {
    put_label(0, p.y_top_label);
    if (height > 1) put_label(height - 1, p.y_bottom_label);
  }
  return grid;
}

}  // namespace navd::tui
