// SPDX-License-Identifier: Apache-2.0
// A small TOML emitter for the resolved configuration: numbers in their shortest exact form
// (so the text loads back to the same doubles), strings escaped per TOML 1.0.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace navd {

class TomlWriter {
 public:
  void table(std::string_view name);        ///< [name]
  void array_table(std::string_view name);  ///< [[name]]
  void comment(std::string_view text);
  void key(std::string_view name, double value);
  void key(std::string_view name, std::int64_t value);
  void key(std::string_view name, bool value);
  void key(std::string_view name, std::string_view value);
  void key(std::string_view name, const char* value) { key(name, std::string_view(value)); }
  void key(std::string_view name, const std::array<double, 3>& value);
  void octal(std::string_view name, std::int64_t value);  ///< 0o660
  const std::string& text() const { return out_; }

 private:
  void open(std::string_view name, bool array);
  std::string out_;
};

/// Shortest decimal that reads back as exactly v, always with a '.' or exponent (a TOML float).
std::string toml_float(double v);
/// A double rounded to 12 significant digits: degrees converted back from radians print as the
/// user wrote them (0.2, not 0.19999999999999998) and still load back within 1e-12.
double round_significant(double v);

}  // namespace navd
