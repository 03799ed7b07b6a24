// SPDX-License-Identifier: Apache-2.0
// A plot rasterised into terminal cells: braille (each cell a 2x4 dot grid, U+2800 + 8 bits,
// as ttyplot and btop draw; docs/tui.md) when the terminal is UTF-8, one glyph per cell
// otherwise. A cell belongs to the last series that touched it, so styles never mix in a cell.
// Pure: the renderer and the text captures both use it.
#pragma once
#include <string>
#include <vector>

#include "tui/model/frame.hpp"

namespace navd::tui {

struct Cell {
  std::string glyph = " ";
  Style style = Style::normal;
};
using CellGrid = std::vector<std::vector<Cell>>;  ///< [row][column]

/// The plot's `height` rows of `width` cells, y labels included.
CellGrid rasterize(const Plot& plot, bool utf8);
/// The braille glyph for a dot pattern (bit 0 top-left ... bit 7 bottom-right, Unicode order).
std::string braille(unsigned bits);

}  // namespace navd::tui
