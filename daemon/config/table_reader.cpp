// SPDX-License-Identifier: Apache-2.0
#include "daemon/config/table_reader.hpp"

#include <cmath>
#include <sstream>

namespace navd {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    default: return "nothing";
  }
}

}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "finite";
  if (hi_inf) return std::string(lo_open ? "> " : ">= ") + number_text(lo);
  if (lo_inf) return std::string(hi_open ? "< " : "<= ") + number_text(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
}

TableReader::TableReader(const toml::table* table, std::string path, ErrorList& errors)
    : table_(table), path_(std::move(path)), errors_(&errors) {}

bool TableReader::has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

std::string TableReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int TableReader::line() const { return table_ != nullptr ? static_cast<int>(table_->source().begin.line) : 0; }

std::pair<int, int> TableReader::position_of(std::string_view key) const {
  const toml::node* n = table_ != nullptr ? table_->get(key) : nullptr;
  const toml::source_region& r = n != nullptr ? n->source() : (table_ != nullptr ? table_->source() : toml::source_region{});
  return {static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

const toml::node* TableReader::fetch(std::string_view key) {
  used_.insert(std::string(key));
  return table_ != nullptr ? table_->get(key) : nullptr;
}

void TableReader::error(std::string_view key, const std::string& message) {
  const auto [line, column] = position_of(key);
  errors_->add(line, column, key.empty() ? path_ : path_of(key), message);
}

bool TableReader::real(std::string_view key, double& out, Range range, double scale) {
  const toml::node* n = fetch(key);
  if (n == nullptr) return false;
  if (!n->is_number()) {
    error(key, std::string("expected a number, got ") + type_name(*n));
    return false;
  }
  const double v = n->is_integer() ? static_cast<double>(*n->value<std::int64_t>()) : *n->value<double>();
  if (!std::isfinite(v)) {
    error(key, "must be a finite number (got " + number_text(v) + ")");
    return false;
  }
  if (!range.contains(v)) {
    error(key, "out of range: must be " + range.describe() + " (got " + number_text(v) + ")");
    return false;
  }
  out = v * scale;
  return true;
}

bool TableReader::real(std::string_view key, std::optional<double>& out, Range range, double scale) {
  double v = 0.0;
  if (!real(key, v, range, scale)) return false;
  out = v;
  return true;
}

bool TableReader::integer(std::string_view key, std::int64_t& out, std::int64_t lo, std::int64_t hi) {
  const toml::node* n = fetch(key);
  if (n == nullptr) return false;
  if (!n->is_integer()) {
    error(key, std::string("expected an integer, got ") + type_name(*n));
    return false;
  }
  const std::int64_t v = *n->value<std::int64_t>();
  if (v < lo || v > hi) {
    error(key, "out of range: must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                   std::to_string(v) + ")");
    return false;
  }
  out = v;
  return true;
}

bool TableReader::boolean(std::string_view key, bool& out) {
  const toml::node* n = fetch(key);
  if (n == nullptr) return false;
  if (!n->is_boolean()) {
    error(key, std::string("expected true or false, got ") + type_name(*n));
    return false;
  }
  out = *n->value<bool>();
  return true;
}

bool TableReader::text(std::string_view key, std::string& out, bool allow_empty) {
  const toml::node* n = fetch(key);
  if (n == nullptr) return false;
  if (!n->is_string()) {
    error(key, std::string("expected a string, got ") + type_name(*n));
    return false;
  }
  std::string v = *n->value<std::string>();
  if (v.empty() && !allow_empty) {
    error(key, "must not be empty");
    return false;
  }
  out = std::move(v);
  return true;
}

bool TableReader::triple(std::string_view key, std::array<double, 3>& out, Range range, double scale) {
  const toml::node* n = fetch(key);
  if (n == nullptr) return false;
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 3) {
    error(key, "expected an array of 3 numbers [x, y, z]");
    return false;
  }
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& e = (*a)[i];
    if (!e.is_number()) {
      error(key, "element " + std::to_string(i) + ": expected a number, got " + type_name(e));
      return false;
    }
    v[i] = e.is_integer() ? static_cast<double>(*e.value<std::int64_t>()) : *e.value<double>();
    if (!std::isfinite(v[i]) || !range.contains(v[i])) {
      error(key, "element " + std::to_string(i) + " out of range: must be " + range.describe() + " (got " +
                     number_text(v[i]) + ")");
      return false;
    }
  }
  for (std::size_t i = 0; i < 3; ++i) out[i] = v[i] * scale;
  return true;
}

bool TableReader::require(std::string_view key) {
  if (has(key)) return true;
  errors_->add(line(), table_ != nullptr ? static_cast<int>(table_->source().begin.column) : 0, path_of(key),
               "missing required key");
  return false;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* n = fetch(key);
  if (n != nullptr && !n->is_table()) {
    error(key, std::string("expected a table [") + path_of(key) + "], got " + type_name(*n));
    n = nullptr;
  }
  return TableReader(n != nullptr ? n->as_table() : nullptr, path_of(key), *errors_);
}

std::vector<TableReader> TableReader::tables(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* n = fetch(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a == nullptr) {
    error(key, "expected an array of tables [[" + path_of(key) + "]], got " + std::string(type_name(*n)));
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string element = path_of(key) + "[" + std::to_string(i) + "]";
    const toml::table* t = (*a)[i].as_table();
    if (t == nullptr) {
      const toml::source_region& r = (*a)[i].source();
      errors_->add(static_cast<int>(r.begin.line), static_cast<int>(r.begin.column), element, "expected a table");
      continue;
    }
    out.emplace_back(t, element, *errors_);
  }
  return out;
}

void TableReader::reject_if_present(std::string_view key, const std::string& why) {
  used_.insert(std::string(key));
  if (has(key)) error(key, why);
}

void TableReader::finish() {
  if (table_ == nullptr) return;
  for (const auto& [k, v] : *table_) {
    if (used_.count(k.str()) == 0) {
      const toml::source_region& r = k.source().begin.line > 0 ? k.source() : v.source();
      errors_->add(static_cast<int>(r.begin.line), static_cast<int>(r.begin.column), path_of(k.str()), "unknown key");
    }
  }
}

}  // namespace navd
