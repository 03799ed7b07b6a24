// SPDX-License-Identifier: Apache-2.0
#include "tui/model/format.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace navd::tui {

int display_width(const std::string& s) {
  int n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

std::string truncate(const std::string& s, int width) {
  if (width <= 0) return {};
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) {
      if (n == width) return s.substr(0, i);
      ++n;
    }
  }
  return s;
}

std::vector<std::string> wrap(const std::string& text, int width) {
  std::vector<std::string> out;
  std::string line;
  auto flush = [&] {
    out.push_back(line);
    line.clear();
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t end = std::min(text.find(' ', i), text.size());
    std::string word = text.substr(i, end - i);
    i = end == text.size() ? end : end + 1;
    const int sep = line.empty() ? 0 : 1;
    if (!line.empty() && display_width(line) + sep + display_width(word) > width) flush();
    while (width > 0 && display_width(word) > width) {  // longer than a whole line: break it
      if (!line.empty()) flush();
      line = truncate(word, width);
      word = word.substr(line.size());
      flush();
    }
    if (!line.empty()) line += ' ';
    line += word;
  }
  if (!line.empty() || out.empty()) flush();
  return out;
}

std::string pad_right(const std::string& s, int width) {
  std::string t = truncate(s, width);
  return t + std::string(static_cast<std::size_t>(std::max(0, width - display_width(t))), ' ');
}

std::string pad_left(const std::string& s, int width) {
  std::string t = truncate(s, width);
  return std::string(static_cast<std::size_t>(std::max(0, width - display_width(t))), ' ') + t;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  if (std::fabs(v) >= 1e12) return v > 0 ? ">1e12" : "<-1e12";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 9), v);
  return buf;
}

std::string fixed_w(double v, int decimals, int width) { return pad_left(fixed(v, decimals), width); }

std::string param_symbol(std::size_t i, bool utf8) {
  static constexpr std::array<const char*, 4> greek{"α", "β", "γ", "k"};
  static constexpr std::array<const char*, 4> ascii{"alpha", "beta", "gamma", "k"};
  return i < 4 ? (utf8 ? greek[i] : ascii[i]) : "?";
}

std::string degree_sign(bool utf8) { return utf8 ? "°" : " deg"; }
std::string sigma_sign(bool utf8) { return utf8 ? "σ" : "sigma"; }
std::string plus_minus(bool utf8) { return utf8 ? "±" : "+/-"; }

std::string param_value(std::size_t i, double v, bool utf8, bool with_sign) {
  std::string text = i == 3 ? fixed(v * 100.0, 3) : fixed(v, 3);
  if (with_sign && std::isfinite(v) && v >= 0) text = "+" + text;
  if (!std::isfinite(v)) return text;
  return text + (i == 3 ? " %" : degree_sign(utf8));
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "n/a";
  const long t = static_cast<long>(std::min(s, 1e9));
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

std::string bar(double fraction, int width, bool utf8) {
  if (width <= 0) return {};
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int full = static_cast<int>(std::floor(f * width));
  std::string out;
  for (int i = 0; i < width; ++i) out += i < full ? (utf8 ? "█" : "#") : (utf8 ? "░" : ".");
  return out;
}

}  // namespace navd::tui
