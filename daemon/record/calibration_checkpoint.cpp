// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/calibration_checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <ctime>
#include <initializer_list>
#include <vector>
#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "daemon/record/durable_file.hpp"

namespace navd::record {
namespace {

constexpr std::string_view kTempInfix = ".tmp-";
/// A checkpoint with its history is about 150 bytes per history row (2 MB for the default 4 h at
/// 1 s); anything far larger is not ours.
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
/// The newest history rows written (the history's own bound at the default period is 14400; a
/// much shorter [control] history_period_s keeps more in memory than the file takes): ~15 MB,
/// well inside kMaxFileBytes, so the calibration itself always resumes.
constexpr std::size_t kMaxHistoryRows = 100'000;
/// A wall clock stepped back (NTP, RTC) may date the file slightly in the future.
constexpr double kFutureSlack_s = 60.0;

toml::array vec3(const nav::Vec3& v) { return toml::array{v.x(), v.y(), v.z()}; }

/// Reads keys of one table, remembering the first problem.
class Fields {
 public:
  Fields(const toml::table* t, std::string name, std::string& error) : t_(t), name_(std::move(name)), error_(error) {
    if (!t_) fail("missing table");
  }
  double number(const char* key) {
    if (!t_) return 0.0;
    const toml::node* n = t_->get(key);
    const std::optional<double> v = n ? n->value<double>() : std::nullopt;
    if (!v || !std::isfinite(*v)) {
      fail(std::string(key) + (n ? " is not a finite number" : " missing"));
      return 0.0;
    }
    return *v;
  }
  nav::Vec3 vec(const char* key) {
    nav::Vec3 out = nav::Vec3::Zero();
    if (!t_) return out;
    const toml::array* a = t_->get_as<toml::array>(key);
    if (!a || a->size() != 3) {
      fail(std::string(key) + " must be an array of 3 numbers");
      return out;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      const std::optional<double> v = a->get(i)->value<double>();
      if (!v || !std::isfinite(*v)) {
        fail(std::string(key) + " must be an array of 3 finite numbers");
        return out;
      }
      out[static_cast<int>(i)] = *v;
    }
    return out;
  }
  void fail(const std::string& what) {
    if (error_.empty()) error_ = (name_.empty() ? "" : "[" + name_ + "] ") + what;
  }

 private:
  const toml::table* t_;
  std::string name_;
  std::string& error_;
};

/// Shortest text that reads back to the same double, as a TOML float (the history's rows are
/// too many for toml++'s formatter every few seconds).
void put_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[64];
  const auto r = std::fabs(v) >= 1e15 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific)
                                      : std::to_chars(buf, buf + sizeof buf, v);
  const std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
  out += text;
  if (text.find_first_of(".eE") == std::string_view::npos) out += ".0";
}

void put_row(std::string& out, std::initializer_list<double> values) {
  out += '[';
  bool first = true;
  for (double v : values) {
    if (!first) out += ", ";
    first = false;
    put_number(out, v);
  }
  out += ']';
}

void put_rows(std::string& out, const char* key, const std::vector<std::string>& rows) {
  out += key;
  out += " = [\n";
  for (const std::string& r : rows) out += "  " + r + ",\n";
  out += "]\n";
}

std::string window_toml(const std::vector<std::array<double, 4>>& window) {
  std::string out = "\n[window]\n";
  std::vector<std::string> rows;
  rows.reserve(window.size());
  for (const auto& w : window) {
    std::string r;
    put_row(r, {w[0], w[1], w[2], w[3]});
    rows.push_back(std::move(r));
  }
  put_rows(out, "samples", rows);
  return out;
}

std::string history_toml(const protocol::History& h) {
  std::string out = "\n[history]\n";
  out += "generation = " + std::to_string(static_cast<std::int64_t>(h.generation)) + "\n";
  out += "started_t_s = ";
  put_number(out, h.started_t_s);
  out += "\nperiod_s = ";
  put_number(out, h.period_s);
  const std::size_t n = std::min(h.samples.size(), h.track.size());
  const std::size_t first = n > kMaxHistoryRows ? n - kMaxHistoryRows : 0;
  out += std::string("\ntruncated = ") + (h.truncated || first > 0 ? "true" : "false") + "\n";
  if (h.resumed_t_s) {
    out += "resumed_t_s = ";
    put_number(out, *h.resumed_t_s);
    out += "\n";
  }
  out += "origin = ";
  put_row(out, {h.origin.lat_deg, h.origin.lon_deg, h.origin.h_m});
  out += "\n";
  std::vector<std::string> rows;
  rows.reserve(n - first);
  for (std::size_t i = first; i < n; ++i) {
    const protocol::HistorySample& x = h.samples[i];
    const auto& p = x.params;
    std::string r;
    put_row(r, {x.t_s, p[0].estimate, p[0].sigma, p[1].estimate, p[1].sigma, p[2].estimate, p[2].sigma, p[3].estimate,
                p[3].sigma});
    rows.push_back(std::move(r));
  }
  put_rows(out, "samples", rows);
  rows.clear();
  for (std::size_t i = first; i < n; ++i) {
    const protocol::TrackPoint& x = h.track[i];
    std::string r;
    put_row(r, {x.t_s, x.north_m, x.east_m, x.heading_deg});
    rows.push_back(std::move(r));
  }
  put_rows(out, "track", rows);
  return out;
}

/// An array of arrays of `width` numbers each (NaN and inf allowed unless `finite`).
bool read_rows(const toml::table& t, const char* key, std::size_t width, bool finite,
               std::vector<std::vector<double>>& out, std::string& error) {
  const toml::array* a = t.get_as<toml::array>(key);
  if (!a) {
    error = std::string(key) + " must be an array";
    return false;
  }
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::array* row = a->get(i)->as_array();
    if (!row || row->size() != width) {
      error = std::string(key) + " row " + std::to_string(i) + " must be an array of " + std::to_string(width) + " numbers";
      return false;
    }
    std::vector<double>& r = out.emplace_back(width);
    for (std::size_t k = 0; k < width; ++k) {
      const std::optional<double> v = row->get(k)->value<double>();
      if (!v || (finite && !std::isfinite(*v))) {
        error = std::string(key) + " row " + std::to_string(i) + ": not a " + (finite ? "finite " : "") + "number";
        return false;
      }
      r[k] = *v;
    }
  }
  return true;
}

bool read_window(const toml::table& t, std::vector<std::array<double, 4>>& window, std::string& error) {
  std::vector<std::vector<double>> rows;
  if (!read_rows(t, "samples", 4, true, rows, error)) return false;
  window.reserve(rows.size());
  for (const auto& r : rows) window.push_back({r[0], r[1], r[2], r[3]});
  return true;
}

bool read_history(const toml::table& t, protocol::History& h, std::string& error) {
  const std::optional<std::int64_t> gen = t["generation"].value<std::int64_t>();
  const std::optional<double> started = t["started_t_s"].value<double>();
  const std::optional<double> period = t["period_s"].value<double>();
  const std::optional<bool> truncated = t["truncated"].value<bool>();
  if (!gen || *gen < 0 || !started || !period || !truncated) {
    error = "generation, started_t_s, period_s and truncated are required";
    return false;
  }
  h.active = true;  // checkpointed while calibrating
  h.generation = static_cast<std::uint64_t>(*gen);
  h.started_t_s = *started;
  h.period_s = *period;
  h.truncated = *truncated;
  if (const toml::node* r = t.get("resumed_t_s")) {
    const std::optional<double> v = r->value<double>();
    if (!v || !std::isfinite(*v)) {
      error = "resumed_t_s is not a finite number";
      return false;
    }
    h.resumed_t_s = *v;
  }
  const toml::array* o = t.get_as<toml::array>("origin");
  if (!o || o->size() != 3 || !o->get(0)->value<double>() || !o->get(1)->value<double>() || !o->get(2)->value<double>()) {
    error = "origin must be [lat_deg, lon_deg, h_m]";
    return false;
  }
  h.origin = {*o->get(0)->value<double>(), *o->get(1)->value<double>(), *o->get(2)->value<double>()};
  std::vector<std::vector<double>> rows;
  if (!read_rows(t, "samples", 9, false, rows, error)) return false;
  for (const auto& r : rows) {
    protocol::HistorySample& x = h.samples.emplace_back();
    x.t_s = r[0];
    for (std::size_t p = 0; p < 4; ++p) x.params[p] = {r[1 + 2 * p], r[2 + 2 * p]};
  }
  rows.clear();
  if (!read_rows(t, "track", 4, false, rows, error)) return false;
  for (const auto& r : rows) h.track.push_back({r[0], r[1], r[2], r[3]});
  if (h.samples.size() != h.track.size()) {
    error = "samples and track differ in length";
    return false;
  }
  return true;
}

}  // namespace

const char* to_string(CheckpointLoad l) {
  switch (l) {
    case CheckpointLoad::none: return "none";
    case CheckpointLoad::loaded: return "loaded";
    case CheckpointLoad::stale: return "stale";
    case CheckpointLoad::corrupt: return "corrupt";
  }
  return "?";
}

std::string checkpoint_path(const std::string& state_directory) {
  return (std::filesystem::path(state_directory) / kCheckpointFileName).string();
}

std::int64_t unix_now_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::string checkpoint_to_toml(const CalibrationCheckpoint& c) {
  return checkpoint_to_toml(c, c.history ? &*c.history : nullptr);
}

std::string checkpoint_to_toml(const CalibrationCheckpoint& c, const protocol::History* history) {
  const nav::DvlCalibration& e = c.resume.estimate;
  const nav::ManoeuvreProgress& m = c.resume.manoeuvre;
  toml::table root;
  root.insert("format", std::string(kCheckpointFormat));
  root.insert("written_unix_ns", c.written_unix_ns);
  root.insert("convergence_time_s", c.resume.convergence_time_s);
  root.insert("estimate", toml::table{{"misalignment_rad", vec3(e.misalignment_rad)},
                                      {"sigma_misalignment_rad", vec3(e.sigma_misalignment_rad)},
                                      {"scale_factor", e.scale_factor},
                                      {"sigma_scale_factor", e.sigma_scale_factor}});
  root.insert("manoeuvre", toml::table{{"elapsed_s", m.elapsed_s},
                                       {"collecting_s", m.collecting_s},
                                       {"distance_m", m.distance_m},
                                       {"heading_turned_rad", m.heading_turned_rad},
                                       {"port_turned_rad", m.port_turned_rad},
                                       {"starboard_turned_rad", m.starboard_turned_rad},
                                       {"loops", m.loops},
                                       {"straight_legs", std::int64_t{m.straight_legs}},
                                       {"min_speed_mps", m.min_speed_mps},
                                       {"max_speed_mps", m.max_speed_mps},
                                       {"gaps", std::int64_t{m.gaps}}});
  std::ostringstream out;
  out << "# navd: the DVL calibration in progress, to continue it after a restart.\n"
      << root << "\n";
  if (!c.resume.window.empty()) out << window_toml(c.resume.window);
  if (history) out << history_toml(*history);
  out << "\n"
      << "# Must stay the last table: a file cut short is detected by its absence.\n"
      << "[end]\ncomplete = true\n";
  return out.str();
}

std::optional<CalibrationCheckpoint> checkpoint_from_toml(std::string_view text, std::string* error) {
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error& e) {
    *error = "not valid TOML: " + std::string(e.description()) + " (line " + std::to_string(e.source().begin.line) + ")";
    return std::nullopt;
  } catch (const std::exception& e) {
    *error = std::string("cannot parse: ") + e.what();
    return std::nullopt;
  }
  std::string err;
  const std::optional<std::string> format = root["format"].value<std::string>();
  if (format != kCheckpointFormat && format != kCheckpointFormatV1) {
    *error = "format is not \"" + std::string(kCheckpointFormat) + "\" (nor the older \"" +
             std::string(kCheckpointFormatV1) + "\")";
    return std::nullopt;
  }
  if (root["end"]["complete"].value<bool>() != true) {
    *error = "no [end] table (file cut short?)";
    return std::nullopt;
  }
  CalibrationCheckpoint c;
  const std::optional<std::int64_t> written = root["written_unix_ns"].value<std::int64_t>();
  if (!written) err = "written_unix_ns missing";
  c.written_unix_ns = written.value_or(0);
  Fields top(&root, "", err);
  c.resume.convergence_time_s = top.number("convergence_time_s");
  Fields e(root["estimate"].as_table(), "estimate", err);
  nav::DvlCalibration& cal = c.resume.estimate;
  cal.misalignment_rad = e.vec("misalignment_rad");
  cal.sigma_misalignment_rad = e.vec("sigma_misalignment_rad");
  cal.scale_factor = e.number("scale_factor");
  cal.sigma_scale_factor = e.number("sigma_scale_factor");
  Fields m(root["manoeuvre"].as_table(), "manoeuvre", err);
  nav::ManoeuvreProgress& p = c.resume.manoeuvre;
  p.elapsed_s = m.number("elapsed_s");
  p.collecting_s = m.number("collecting_s");
  p.distance_m = m.number("distance_m");
  p.heading_turned_rad = m.number("heading_turned_rad");
  p.port_turned_rad = m.number("port_turned_rad");
  p.starboard_turned_rad = m.number("starboard_turned_rad");
  p.loops = m.number("loops");
  p.straight_legs = static_cast<int>(m.number("straight_legs"));
  p.min_speed_mps = m.number("min_speed_mps");
  p.max_speed_mps = m.number("max_speed_mps");
  p.gaps = static_cast<int>(m.number("gaps"));
  if (err.empty() && ((cal.sigma_misalignment_rad.array() <= 0).any() || !(cal.sigma_scale_factor > 0)))
    err = "[estimate] sigma must be positive";
  if (err.empty() && (p.elapsed_s < 0 || p.collecting_s < 0 || p.distance_m < 0 || p.straight_legs < 0 || p.gaps < 0))
    err = "[manoeuvre] negative counters";
  // v1 has neither: the window starts over and the plots start empty, the calibration resumes.
  if (err.empty())
    if (const toml::table* w = root["window"].as_table(); w && !read_window(*w, c.resume.window, err))
      err = "[window] " + err;
  if (err.empty())
    if (const toml::table* h = root["history"].as_table()) {
      protocol::History hist;
      if (read_history(*h, hist, err)) c.history = std::move(hist);
      else err = "[history] " + err;
    }
  if (!err.empty()) {
    *error = err;
    return std::nullopt;
  }
  return c;
}

std::string save_checkpoint(const std::string& path, const CalibrationCheckpoint& c) {
  return save_checkpoint(path, c, c.history ? &*c.history : nullptr);
}

std::string save_checkpoint(const std::string& path, const CalibrationCheckpoint& c, const protocol::History* history) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  std::string text;
  try {
    text = checkpoint_to_toml(c, history);
  } catch (const std::exception& e) {
    return std::string("cannot format the checkpoint: ") + e.what();
  }
  // One writer per process (the daemon's checkpoint thread): the pid keeps two navd on one
  // state directory from sharing a temp file.
  const std::string temp = path + std::string(kTempInfix) + std::to_string(::getpid());
  return write_durably(path, temp, text);
}

CheckpointLoadResult load_checkpoint(const std::string& path, std::int64_t now_unix_ns, double max_age_s) {
  CheckpointLoadResult r;
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) {
    r.message = "no calibration checkpoint (" + path + ")";
    return r;
  }
  r.status = CheckpointLoad::corrupt;
  if (!std::filesystem::is_regular_file(st)) {
    r.message = path + ": not a regular file";
    return r;
  }
  std::string error;
  const std::optional<std::string> text = read_small_file(path, kMaxFileBytes, &error);
  std::optional<CalibrationCheckpoint> c;
  if (text) c = checkpoint_from_toml(*text, &error);
  if (!c) {
    r.message = "calibration checkpoint " + path + " unusable: " + error;
    return r;
  }
  const double age_s = static_cast<double>(now_unix_ns - c->written_unix_ns) * 1e-9;
  if (age_s > max_age_s || age_s < -kFutureSlack_s) {
    r.status = CheckpointLoad::stale;
    std::ostringstream m;
    m << "calibration checkpoint " << path << " written " << std::lround(age_s) << " s ago, not within "
      << max_age_s << " s ([calibration] resume_within_s): not resumed";
    r.message = m.str();
    return r;
  }
  r.status = CheckpointLoad::loaded;
  std::ostringstream m;
  m << "calibration checkpoint " << path << " written " << std::lround(age_s) << " s ago ("
    << std::lround(c->resume.manoeuvre.elapsed_s) << " s into the calibration)";
  r.message = m.str();
  r.checkpoint = std::move(c);
  return r;
}

bool remove_checkpoint(const std::string& path, std::string* error) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec) {
    *error = "cannot remove " + path + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace navd::record
