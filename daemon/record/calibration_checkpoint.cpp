// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/calibration_checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "daemon/record/durable_file.hpp"

namespace navd::record {
namespace {

constexpr std::string_view kTempInfix = ".tmp-";
/// A checkpoint is a few hundred bytes; anything far larger is not ours.
constexpr std::uintmax_t kMaxFileBytes = 64u << 10;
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
      << root << "\n\n"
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
  if (format != kCheckpointFormat) {
    *error = "format is not \"" + std::string(kCheckpointFormat) + "\"";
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
  if (!err.empty()) {
    *error = err;
    return std::nullopt;
  }
  return c;
}

std::string save_checkpoint(const std::string& path, const CalibrationCheckpoint& c) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create " + dir.string() + ": " + ec.message();
  std::string text;
  try {
    text = checkpoint_to_toml(c);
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
