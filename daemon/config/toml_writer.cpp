// SPDX-License-Identifier: Apache-2.0
#include "daemon/config/toml_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace navd {

std::string toml_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), r.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

double round_significant(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.12g", v);
  return std::strtod(buf.data(), nullptr);
}

void TomlWriter::open(std::string_view name, bool array) {
  if (!out_.empty()) out_ += '\n';
  out_ += array ? "[[" : "[";
  out_ += name;
  out_ += array ? "]]\n" : "]\n";
}

void TomlWriter::table(std::string_view name) { open(name, false); }
void TomlWriter::array_table(std::string_view name) { open(name, true); }

void TomlWriter::comment(std::string_view text) {
  out_ += "# ";
  out_ += text;
  out_ += '\n';
}

void TomlWriter::key(std::string_view name, double value) {
  out_ += std::string(name) + " = " + toml_float(value) + "\n";
}

void TomlWriter::key(std::string_view name, std::int64_t value) {
  out_ += std::string(name) + " = " + std::to_string(value) + "\n";
}

void TomlWriter::key(std::string_view name, bool value) {
  out_ += std::string(name) + " = " + (value ? "true" : "false") + "\n";
}

void TomlWriter::key(std::string_view name, std::string_view value) {
  std::string s = "\"";
  for (char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (u < 0x20 || u == 0x7f) {
      std::array<char, 8> esc{};
      std::snprintf(esc.data(), esc.size(), "\\u%04x", u);
      s += esc.data();
    } else {
      s += c;
    }
  }
  s += '"';
  out_ += std::string(name) + " = " + s + "\n";
}

void TomlWriter::key(std::string_view name, const std::array<double, 3>& v) {
  out_ += std::string(name) + " = [" + toml_float(v[0]) + ", " + toml_float(v[1]) + ", " + toml_float(v[2]) + "]\n";
}

void TomlWriter::octal(std::string_view name, std::int64_t value) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), value, 8);
  out_ += std::string(name) + " = 0o" + std::string(buf.data(), r.ptr) + "\n";
}

}  // namespace navd
