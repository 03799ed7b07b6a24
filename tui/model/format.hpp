// SPDX-License-Identifier: Apache-2.0
// Fixed-width text for the panels: numbers with "n/a" for unknown values so columns never jump
// (docs/tui.md, cgps), the parameters' symbols and units, durations, progress bars.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace navd::tui {

/// Terminal columns of UTF-8 text (every code point we emit is one column wide).
int display_width(const std::string& s);
/// Cut to at most `width` columns (on a code point boundary).
std::string truncate(const std::string& s, int width);
/// `text` broken at spaces into lines of at most `width` columns (a word longer than that, a
/// path say, is broken inside); never empty.
std::vector<std::string> wrap(const std::string& text, int width);
/// Left-aligned in `width` columns (cut when longer).
std::string pad_right(const std::string& s, int width);
std::string pad_left(const std::string& s, int width);

/// `v` with `decimals`, "n/a" when not finite.
std::string fixed(double v, int decimals);
/// Right-aligned in `width` columns.
std::string fixed_w(double v, int decimals, int width);

/// alpha, beta, gamma, k by index 0..3: Greek letters in UTF-8, names in ASCII.
std::string param_symbol(std::size_t i, bool utf8);
/// A parameter's value in the crew's unit: degrees for the angles, percent for k (a fraction).
std::string param_value(std::size_t i, double v, bool utf8, bool with_sign = false);
std::string degree_sign(bool utf8);
std::string sigma_sign(bool utf8);
std::string plus_minus(bool utf8);

/// "1h02m" / "12m05s" / "42s"; "n/a" when not finite or negative.
std::string duration(double s);
/// A bar of `width` columns for 0..1; readable without colour (# and .).
std::string bar(double fraction, int width, bool utf8);

}  // namespace navd::tui
