// SPDX-License-Identifier: Apache-2.0
// Reads one TOML table whose keys are all known: typed getters that check type and range in the
// file's units, remember which keys were read, and report every other key as unknown, each error
// with its line and dotted key path. Nothing throws; errors go to an ErrorList.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "daemon/config/config_error.hpp"

namespace navd {

/// Interval a number from the file must lie in, in the file's units (degrees stay degrees).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  static Range above(double lo, double hi) { return {lo, hi, true, false}; }
  /// (lo, hi)
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }

  bool contains(double v) const;
  std::string describe() const;  ///< "> 0", ">= 0", "in [a, b]", ...
};

class TableReader {
 public:
  /// table may be null: an absent section reads as all defaults.
  TableReader(const toml::table* table, std::string path, ErrorList& errors);

  bool present() const { return table_ != nullptr; }
  bool has(std::string_view key) const;
  /// Dotted path of a key in this table, for messages.
  std::string path_of(std::string_view key) const;
  const std::string& path() const { return path_; }
  int line() const;
  /// Where a key is (its value's position), or this table's start when absent.
  std::pair<int, int> position_of(std::string_view key) const;

  /// Each returns true when the key was present and valid (out is then set); false leaves out alone.
  bool real(std::string_view key, double& out, Range range = Range::any(), double scale = 1.0);
  bool real(std::string_view key, std::optional<double>& out, Range range = Range::any(), double scale = 1.0);
  bool integer(std::string_view key, std::int64_t& out, std::int64_t lo, std::int64_t hi);
  template <class Int>
  bool integer(std::string_view key, Int& out, std::int64_t lo, std::int64_t hi) {
    std::int64_t v = 0;
    if (!integer(key, v, lo, hi)) return false;
    out = static_cast<Int>(v);
    return true;
  }
  bool boolean(std::string_view key, bool& out);
  bool text(std::string_view key, std::string& out, bool allow_empty = false);
  /// A string from a closed set: parse maps a name to a value, allowed lists the names for the message.
  template <class E, class Parse>
  bool choice(std::string_view key, E& out, Parse parse, std::string_view allowed) {
    std::string name;
    if (!text(key, name)) return false;
    const std::optional<E> v = parse(name);
    if (!v) {
      error(key, "unknown value '" + name + "' (one of: " + std::string(allowed) + ")");
      return false;
    }
    out = *v;
    return true;
  }
  bool triple(std::string_view key, std::array<double, 3>& out, Range range = Range::any(), double scale = 1.0);

  /// Error "missing required key" at this table's header unless the key is present.
  bool require(std::string_view key);
  /// A sub-table (absent: a reader of nothing); a non-table value is a type error.
  TableReader table(std::string_view key);
  /// An array of tables ([[key]]); each element's path is key[i].
  std::vector<TableReader> tables(std::string_view key);

  /// Report a problem with a key (at its value, or at the table when the key is absent).
  void error(std::string_view key, const std::string& message);
  /// Mark a key as read without reading it (a key handled elsewhere).
  void mark_used(std::string_view key) { used_.insert(std::string(key)); }
  /// Every key not read so far is reported as unknown; call once, after all reads.
  void finish();
  /// Report a present key as not applicable here (e.g. baud on a tcp transport) and mark it used.
  void reject_if_present(std::string_view key, const std::string& why);

 private:
  const toml::node* fetch(std::string_view key);

  const toml::table* table_;
  std::string path_;
  ErrorList* errors_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace navd
