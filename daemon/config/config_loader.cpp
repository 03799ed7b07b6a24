// SPDX-License-Identifier: Apache-2.0
#include "daemon/config/config_loader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <toml++/toml.h>

#include "daemon/config/config_checks.hpp"
#include "daemon/config/section_readers.hpp"
#include "daemon/config/sensor_reader.hpp"
#include "daemon/config/table_reader.hpp"
#include "drivers/common/errno_text.hpp"

namespace navd {

namespace {

constexpr std::string_view kLogLevels = "error, warning, info, debug";  // daemon/log/level.hpp

bool is_log_level(const std::string& s) { return s == "error" || s == "warning" || s == "info" || s == "debug"; }

/// The enabled sensor of a kind copies its navigator settings into the navigator's config.
void apply_sensor_nav(const SensorRead& r, nav::NavigatorConfig& nav) {
  const SensorOptions& s = r.options;
  if (!s.enabled) return;
  switch (s.kind) {
    case SensorKind::gnss: nav.gnss = r.nav.gnss; break;
    case SensorKind::dvl: nav.dvl = r.nav.dvl; break;
    case SensorKind::depth: nav.depth = r.nav.depth; break;
    case SensorKind::usbl: nav.usbl = r.nav.usbl; break;
    case SensorKind::imu:
    case SensorKind::pps:
    case SensorKind::sound_velocity:
    case SensorKind::ship_pose: break;
  }
}

void read_document(const toml::table& root, DaemonConfig& c, ErrorList& errors) {
  TableReader top(&root, "", errors);
  top.text("state_directory", c.state_directory);
  top.real("time_scale", c.time_scale, Range::above(0.0, 1000.0));
  if (top.text("log_level", c.log_level) && !is_log_level(c.log_level))
    top.error("log_level", "unknown level '" + c.log_level + "' (one of: " + std::string(kLogLevels) + ")");
  top.integer("imu_queue_capacity", c.imu_queue_capacity, 16, 1 << 20);
  top.integer("aiding_queue_capacity", c.aiding_queue_capacity, 16, 1 << 20);

  read_imu_spec(top.table("imu_spec"), c.nav.imu);
  read_calibration(top.table("calibration"), c.nav, c.calibration_resume_within_s);
  read_alignment(top.table("alignment"), c.nav.alignment);
  read_filter(top.table("filter"), c.nav);
  read_surface(top.table("surface"), c.nav.surface);
  read_uncalibrated_prior(top.table("uncalibrated_prior"), c.uncalibrated_prior);
  read_clock(top.table("clock"), c.clock);
  read_control(top.table("control"), c.control);
  read_recording(top.table("recording"), c.recording);
  read_realtime(top.table("realtime"), c.realtime);
  read_start(top.table("start"), c.start);

  const SensorNavParts defaults{c.nav.gnss, c.nav.dvl, c.nav.depth, c.nav.usbl};
  std::vector<SensorPlace> sensor_places;
  bool sensors_valid = true;
  for (TableReader& t : top.tables("sensor")) {
    SensorRead r = read_sensor(t, defaults);
    sensors_valid = sensors_valid && r.valid;
    apply_sensor_nav(r, c.nav);
    r.options.nav_parts = r.nav;
    c.sensors.push_back(std::move(r.options));
    sensor_places.push_back(std::move(r.place));
  }

  std::vector<OutputPlace> output_places;
  for (TableReader& t : top.tables("output")) {
    NmeaOutputOptions o;
    read_output(t, c.outputs.size(), o);
    OutputPlace p;
    p.path = t.path();
    p.name = t.position_of(t.has("name") ? "name" : "sink");
    const char* endpoint = o.sink == NmeaSinkKind::serial ? "device" : t.has("port") ? "port" : "sink";
    p.endpoint_key = t.path_of(endpoint);
    p.endpoint = t.position_of(endpoint);
    c.outputs.push_back(std::move(o));
    output_places.push_back(std::move(p));
  }
  top.finish();

  // Not a key: the clock model expects edges exactly when a PPS sensor is enabled.
  c.clock.pps_expected = std::any_of(c.sensors.begin(), c.sensors.end(), [](const SensorOptions& s) {
    return s.enabled && s.kind == SensorKind::pps;
  });

  // Device and kind checks only mean something once every sensor was understood.
  if (sensors_valid) check_sensors(c.sensors, sensor_places, errors);
  check_outputs(c.outputs, output_places, c.sensors, errors);
}

}  // namespace

ConfigResult parse_config(std::string_view toml_text, const std::string& source_name) {
  ConfigResult result;
  ErrorList errors(source_name);
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    errors.add(static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column), "",
               "TOML syntax error: " + std::string(e.description()));
    result.errors = errors.take();
    return result;
  }
  DaemonConfig c;
  c.uncalibrated_prior = default_uncalibrated_prior();
  c.source_path = source_name;
  c.source_text = std::string(toml_text);
  read_document(root, c, errors);
  if (errors.empty()) {
    result.config = std::move(c);
  } else {
    // In the order of the file; problems of the whole file (line 0) last.
    result.errors = errors.take();
    std::stable_sort(result.errors.begin(), result.errors.end(), [](const ConfigError& a, const ConfigError& b) {
      const auto key = [](const ConfigError& e) { return e.line > 0 ? e.line : std::numeric_limits<int>::max(); };
      return key(a) < key(b);
    });
  }
  return result;
}

ConfigResult load_config(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    ConfigResult r;
    r.errors.push_back(ConfigError{path, 0, 0, "", "cannot read configuration file: is a directory"});
    return r;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    ConfigResult r;
    r.errors.push_back(ConfigError{path, 0, 0, "", std::string("cannot read configuration file: ") + drivers::errno_text(err)});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    ConfigResult r;
    r.errors.push_back(ConfigError{path, 0, 0, "", "cannot read configuration file: read error"});
    return r;
  }
  return parse_config(text.str(), path);
}

}  // namespace navd
