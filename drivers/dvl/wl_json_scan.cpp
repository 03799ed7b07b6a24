// SPDX-License-Identifier: Apache-2.0
#include "drivers/dvl/wl_json_scan.hpp"

#include <charconv>
#include <cstdint>

namespace drivers::dvl::detail {
namespace {

class Scanner {
 public:
  Scanner(std::string_view s, WlCollector& c) : p_(s.data()), end_(s.data() + s.size()), c_(c) {}

  bool document() {
    skip_ws();
    if (!value()) return false;
    skip_ws();
    return p_ == end_;
  }

 private:
  // RFC 8259 section 2: insignificant whitespace.
  void skip_ws() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }

  bool literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
    p_ += word.size();
    return true;
  }

  /// A string without escapes, printable ASCII only (else undecided).
  bool string(std::string_view& out) {
    ++p_;  // '"'
    const char* start = p_;
    while (p_ != end_ && *p_ != '"') {
      const unsigned char ch = static_cast<unsigned char>(*p_);
      if (ch < 0x20 || ch > 0x7E || ch == '\\') return false;
      ++p_;
    }
    if (p_ == end_) return false;
    out = std::string_view(start, static_cast<std::size_t>(p_ - start));
    ++p_;
    return true;
  }

  static bool digit(char ch) { return ch >= '0' && ch <= '9'; }

  // RFC 8259 section 6: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
  bool number() {
    const char* start = p_;
    const bool negative = *p_ == '-';
    if (negative) ++p_;
    if (p_ == end_ || !digit(*p_)) return false;
    if (*p_ == '0') ++p_;
    else
      while (p_ != end_ && digit(*p_)) ++p_;
    bool integer = true;
    if (p_ != end_ && *p_ == '.') {
      integer = false;
      ++p_;
      if (p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integer = false;
      ++p_;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    if (integer) {
      // nlohmann: unsigned when it fits, signed when negative and it fits; "-0" left to it.
      if (negative) {
        std::int64_t x = 0;
        const auto r = std::from_chars(start, p_, x);
        if (r.ec != std::errc{} || r.ptr != p_ || x == 0) return false;
        return c_.number_integer(x);
      }
      std::uint64_t u = 0;
      const auto r = std::from_chars(start, p_, u);
      if (r.ec != std::errc{} || r.ptr != p_) return false;
      return c_.number_unsigned(u);
    }
    double x = 0;
    const auto r = std::from_chars(start, p_, x);  // correctly rounded, as glibc's strtod
    if (r.ec != std::errc{} || r.ptr != p_) return false;
    return c_.number_float(x);
  }

  bool value() {
    if (p_ == end_) return false;
    switch (*p_) {
      case '{': return object();
      case '[': return array();
      case '"': {
        std::string_view s;
        return string(s) && c_.string(s);
      }
      case 't': return literal("true") && c_.boolean(true);
      case 'f': return literal("false") && c_.boolean(false);
      case 'n': return literal("null") && c_.null();
      default: return number();
    }
  }

  bool object() {
    ++p_;
    if (!c_.start_object()) return false;
    skip_ws();
    if (p_ != end_ && *p_ == '}') {
      ++p_;
      return c_.end_object();
    }
    for (;;) {
      skip_ws();
      std::string_view k;
      if (p_ == end_ || *p_ != '"' || !string(k) || !c_.key(k)) return false;
      skip_ws();
      if (p_ == end_ || *p_ != ':') return false;
      ++p_;
      skip_ws();
      if (!value()) return false;
      skip_ws();
      if (p_ == end_) return false;
      if (*p_ == ',') {
        ++p_;
        continue;
      }
      if (*p_ != '}') return false;
      ++p_;
      return c_.end_object();
    }
  }

  bool array() {
    ++p_;
    if (!c_.start_array()) return false;
    skip_ws();
    if (p_ != end_ && *p_ == ']') {
      ++p_;
      return c_.end_array();
    }
    for (;;) {
      skip_ws();
      if (!value()) return false;
      skip_ws();
      if (p_ == end_) return false;
      if (*p_ == ',') {
        ++p_;
        continue;
      }
      if (*p_ != ']') return false;
      ++p_;
      return c_.end_array();
    }
  }

  const char* p_;
  const char* end_;
  WlCollector& c_;
};

}  // namespace

Scan scan_wl_json(std::string_view line, WlCollector& c) noexcept {
  Scanner s(line, c);
  return s.document() ? Scan::decided : Scan::undecided;
}

}  // namespace drivers::dvl::detail
