// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/calibration_toml.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <toml++/toml.h>

namespace navd::record {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr const char* kParamKeys[4] = {"alpha", "beta", "gamma", "k"};

toml::date_time to_toml_time(std::int64_t utc_ns) {
  std::int64_t s = utc_ns / kNsPerS, ns = utc_ns % kNsPerS;
  if (ns < 0) {
    ns += kNsPerS;
    --s;
  }
  const std::time_t t = static_cast<std::time_t>(s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return toml::date_time{
      toml::date{tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday},
      toml::time{tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<std::uint32_t>(ns)}, toml::time_offset{}};
}

toml::array deg3(const nav::Vec3& rad) {
  return toml::array{rad.x() * nav::kRadToDeg, rad.y() * nav::kRadToDeg, rad.z() * nav::kRadToDeg};
}

toml::table entry_table(const CalibrationEntry& e) {
  toml::table t;
  t.insert("misalignment_deg", deg3(e.calibration.misalignment_rad));
  t.insert("scale_factor", e.calibration.scale_factor);
  t.insert("sigma_misalignment_deg", deg3(e.calibration.sigma_misalignment_rad));
  t.insert("sigma_scale_factor", e.calibration.sigma_scale_factor);
  if (e.accepted_utc_ns) t.insert("accepted_utc", to_toml_time(*e.accepted_utc_ns));
  toml::table params;
  for (int i = 0; i < 4; ++i) params.insert(kParamKeys[i], e.accepted_parameters[static_cast<std::size_t>(i)]);
  t.insert("accepted_parameters", std::move(params));
  t.insert("source", e.source);
  t.insert("navd_version", e.navd_version);
  if (e.window) {
    toml::table w;
    if (e.window->utc) {
      w.insert("start_utc", to_toml_time(e.window->start_ns));
      w.insert("end_utc", to_toml_time(e.window->end_ns));
    } else {
      w.insert("start_monotonic_s", static_cast<double>(e.window->start_ns) * 1e-9);
      w.insert("end_monotonic_s", static_cast<double>(e.window->end_ns) * 1e-9);
    }
    t.insert("window", std::move(w));
  }
  if (e.manoeuvre) {
    const ManoeuvreSummary& m = *e.manoeuvre;
    t.insert("manoeuvre", toml::table{{"distance_m", m.distance_m},
                                      {"duration_s", m.duration_s},
                                      {"loops", m.loops},
                                      {"port_turned_deg", m.port_turned_rad * nav::kRadToDeg},
                                      {"starboard_turned_deg", m.starboard_turned_rad * nav::kRadToDeg},
                                      {"straight_legs", m.straight_legs}});
  }
  return t;
}

/// Reads the fields of one table; remembers the first problem with its key path and line.
class Reader {
 public:
  Reader(const toml::table& t, std::string path, std::string& error) : t_(t), path_(std::move(path)), error_(error) {}

  bool ok() const { return error_.empty(); }

  const toml::node* get(const char* key, bool required = true) {
    const toml::node* n = t_.get(key);
    if (!n && required) fail(key, "missing", t_);
    return n;
  }
  double number(const char* key) {
    const toml::node* n = get(key);
    if (!n) return 0.0;
    const auto v = n->value<double>();  // integers convert too
    if (!v || n->is_boolean() || n->is_string()) return fail(key, "expected a number", *n), 0.0;
    if (!std::isfinite(*v)) return fail(key, "not a finite number", *n), 0.0;
    return *v;
  }
  double bounded(const char* key, double min, double max) {
    const double v = number(key);
    if (ok() && (v < min || v > max))
      fail(key, "out of range [" + fmt(min) + ", " + fmt(max) + "]: " + fmt(v), *t_.get(key));
    return v;
  }
  nav::Vec3 deg3(const char* key, double max_abs_deg, bool nonnegative) {
    nav::Vec3 out = nav::Vec3::Zero();
    const toml::node* n = get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) return fail(key, "expected 3 numbers", *n), out;
    for (int i = 0; i < 3; ++i) {
      const toml::node& e = *a->get(static_cast<std::size_t>(i));
      const auto v = e.value<double>();
      if (!v || e.is_boolean() || e.is_string()) return fail(key, "expected 3 numbers", e), out;
      if (!std::isfinite(*v)) return fail(key, "not a finite number", e), out;
      if (std::abs(*v) > max_abs_deg || (nonnegative && *v < 0))
        return fail(key, "out of range [" + fmt(nonnegative ? 0.0 : -max_abs_deg) + ", " + fmt(max_abs_deg) +
                             "] deg: " + fmt(*v), e), out;
      out[i] = *v * nav::kDegToRad;
    }
    return out;
  }
  std::string text(const char* key) {
    const toml::node* n = get(key);
    if (!n) return {};
    const auto v = n->value<std::string>();
    if (!v || !n->is_string()) return fail(key, "expected a string", *n), std::string{};
    return *v;
  }
  bool boolean(const char* key) {
    const toml::node* n = get(key);
    if (!n) return false;
    if (!n->is_boolean()) return fail(key, "expected true or false", *n), false;
    return *n->value<bool>();
  }
  std::optional<std::int64_t> utc(const char* key, bool required) {
    const toml::node* n = get(key, required);
    if (!n) return std::nullopt;
    const toml::value<toml::date_time>* dt = n->as_date_time();
    if (!dt) return fail(key, "expected a date-time (ISO 8601, e.g. 2024-05-01T12:00:00Z)", *n), std::nullopt;
    const toml::date_time& v = dt->get();
    if (!v.offset) return fail(key, "needs a UTC offset (Z)", *n), std::nullopt;
    std::tm tm{};
    tm.tm_year = v.date.year - 1900;
    tm.tm_mon = v.date.month - 1;
    tm.tm_mday = v.date.day;
    tm.tm_hour = v.time.hour;
    tm.tm_min = v.time.minute;
    tm.tm_sec = v.time.second;
    const std::int64_t s = static_cast<std::int64_t>(timegm(&tm)) - std::int64_t{v.offset->minutes} * 60;
    if (s < 0) return fail(key, "before 1970", *n), std::nullopt;
    return s * kNsPerS + v.time.nanosecond;
  }
  const toml::table* table(const char* key, bool required) {
    const toml::node* n = get(key, required);
    if (!n) return nullptr;
    if (!n->is_table()) return fail(key, "expected a table", *n), nullptr;
    return n->as_table();
  }
  std::string child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  void fail(const char* key, const std::string& what, const toml::node& at) {
    if (!ok()) return;
    error_ = child(key) + ": " + what;
    if (at.source().begin.line > 0) error_ += " (line " + std::to_string(at.source().begin.line) + ")";
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  const toml::table& t_;
  std::string path_;
  std::string& error_;
};

std::optional<CalibrationEntry> read_entry(const toml::table& t, const std::string& path, const StoreLimits& lim,
                                           std::string& error) {
  Reader r(t, path, error);
  CalibrationEntry e;
  e.calibration.misalignment_rad = r.deg3("misalignment_deg", lim.max_abs_misalignment_rad * nav::kRadToDeg, false);
  e.calibration.scale_factor = r.bounded("scale_factor", -lim.max_abs_scale_factor, lim.max_abs_scale_factor);
  e.calibration.sigma_misalignment_rad =
      r.deg3("sigma_misalignment_deg", lim.max_sigma_misalignment_rad * nav::kRadToDeg, true);
  e.calibration.sigma_scale_factor = r.bounded("sigma_scale_factor", 0.0, lim.max_sigma_scale_factor);
  e.accepted_utc_ns = r.utc("accepted_utc", false);
  if (const toml::table* p = r.table("accepted_parameters", true)) {
    Reader pr(*p, r.child("accepted_parameters"), error);
    for (int i = 0; i < 4; ++i) e.accepted_parameters[static_cast<std::size_t>(i)] = pr.boolean(kParamKeys[i]);
  }
  e.source = r.text("source");
  if (r.ok() && e.source != "accept" && e.source != "set")
    r.fail("source", "expected \"accept\" or \"set\", not \"" + e.source + "\"", *t.get("source"));
  e.navd_version = r.text("navd_version");
  if (const toml::table* w = r.table("window", false)) {
    Reader wr(*w, r.child("window"), error);
    DataWindow win;
    if (w->contains("start_utc") || w->contains("end_utc")) {
      win.utc = true;
      win.start_ns = wr.utc("start_utc", true).value_or(0);
      win.end_ns = wr.utc("end_utc", true).value_or(0);
    } else {
      win.start_ns = static_cast<std::int64_t>(std::llround(wr.number("start_monotonic_s") * 1e9));
      win.end_ns = static_cast<std::int64_t>(std::llround(wr.number("end_monotonic_s") * 1e9));
    }
    if (r.ok() && win.end_ns < win.start_ns) r.fail("window", "ends before it starts", *w);
    e.window = win;
  }
  if (const toml::table* m = r.table("manoeuvre", false)) {
    Reader mr(*m, r.child("manoeuvre"), error);
    ManoeuvreSummary s;
    // Bounds: far beyond any calibration manoeuvre, only there to refuse garbage.
    s.distance_m = mr.bounded("distance_m", 0.0, 1e7);
    s.duration_s = mr.bounded("duration_s", 0.0, 1e7);
    s.loops = mr.bounded("loops", 0.0, 1e5);
    s.port_turned_rad = mr.bounded("port_turned_deg", 0.0, 3.6e7) * nav::kDegToRad;
    s.starboard_turned_rad = mr.bounded("starboard_turned_deg", 0.0, 3.6e7) * nav::kDegToRad;
    s.straight_legs = static_cast<int>(mr.bounded("straight_legs", 0.0, 1e6));
    e.manoeuvre = s;
  }
  if (!r.ok()) return std::nullopt;
  return e;
}

}  // namespace

std::string format_utc_iso8601(std::int64_t utc_ns) {
  std::ostringstream s;
  s << to_toml_time(utc_ns);
  return s.str();
}

std::string to_toml(const StoredCalibration& stored, std::size_t max_history) {
  toml::table root;
  root.insert("format", std::string(kCalibrationFormat));
  root.insert("current", entry_table(stored.current));
  toml::array history;
  const std::size_t skip = stored.history.size() > max_history ? stored.history.size() - max_history : 0;
  for (std::size_t i = skip; i < stored.history.size(); ++i) history.push_back(entry_table(stored.history[i]));
  const std::size_t history_entries = history.size();
  if (!history.empty()) root.insert("history", std::move(history));
  std::ostringstream out;
  out << "# navd: the stored DVL calibration (current) and every accepted one (history, oldest first).\n"
         "# Written atomically by navd; angles in degrees, scale factor k (the DVL scale is 1 + k).\n"
      << root << "\n\n"
      << "# Must stay the last table: a file cut short is detected by its absence.\n"
      << "[end]\nhistory_entries = " << history_entries << "\n";
  return out.str();
}

LoadResult from_toml(const std::string& text, const std::string& source_name, const StoreLimits& limits) {
  LoadResult result;
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    result.message = source_name + ": not valid TOML: " + std::string(e.description()) + " (line " +
                     std::to_string(e.source().begin.line) + ")";
    return result;
  } catch (const std::exception& e) {
    result.message = source_name + ": cannot parse: " + e.what();
    return result;
  }
  std::string error;
  Reader r(root, "", error);
  const std::string format = r.text("format");
  if (r.ok() && format != kCalibrationFormat)
    r.fail("format", "unsupported \"" + format + "\" (expected \"" + std::string(kCalibrationFormat) + "\")",
           *root.get("format"));
  StoredCalibration stored;
  if (const toml::table* c = r.table("current", true)) {
    if (auto e = read_entry(*c, "current", limits, error)) stored.current = std::move(*e);
  }
  if (const toml::node* h = r.get("history", false)) {
    const toml::array* a = h->as_array();
    if (!a || (!a->empty() && !a->is_array_of_tables())) {
      r.fail("history", "expected [[history]] tables", *h);
    } else {
      for (std::size_t i = 0; i < a->size() && r.ok(); ++i) {
        if (auto e = read_entry(*a->get(i)->as_table(), "history[" + std::to_string(i) + "]", limits, error))
          stored.history.push_back(std::move(*e));
      }
    }
  }
  if (const toml::table* end = r.table("end", true)) {
    Reader er(*end, "end", error);
    const double n = er.number("history_entries");
    if (er.ok() && n != static_cast<double>(stored.history.size()))
      er.fail("history_entries", "says " + std::to_string(static_cast<long long>(n)) + " but the file has " +
                                     std::to_string(stored.history.size()) + " (file cut short?)",
              *end->get("history_entries"));
  }
  if (!r.ok()) {
    result.message = source_name + ": " + error;
    return result;
  }
  result.message = "loaded the stored calibration from " + source_name + " (" +
                   std::to_string(stored.history.size()) + " in its history)";
  result.stored = std::move(stored);
  return result;
}

}  // namespace navd::record
