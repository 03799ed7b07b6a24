// SPDX-License-Identifier: Apache-2.0
// navd: the on-board navigation daemon.
//   navd --config FILE                 run in the foreground (logs to stderr; journald picks them up)
//   navd --check-config FILE           validate, print the resolved configuration, exit 0 or 78
//   navd --replay FILE... [--speed N|max] [--nmea-out FILE] [--json-out FILE]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "daemon/app/daemon.hpp"
#include "daemon/app/replay.hpp"
#include "daemon/app/version.hpp"
#include "daemon/config/config_loader.hpp"
#include "daemon/config/resolved_toml.hpp"
#include "daemon/log/level.hpp"
#include "daemon/log/log.hpp"

namespace {

constexpr int kExitConfig = 78;  // EX_CONFIG (sysexits.h)

std::optional<navd::DaemonConfig> load_or_report(const std::string& path) {
  navd::ConfigResult r = navd::load_config(path);
  if (!r.config) {
    for (const navd::ConfigError& e : r.errors) std::fprintf(stderr, "%s\n", e.to_string().c_str());
    std::fprintf(stderr, "navd: configuration %s refused (%zu error%s)\n", path.c_str(), r.errors.size(),
                 r.errors.size() == 1 ? "" : "s");
  }
  return r.config;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"navd: real-time INS/DVL/GNSS navigation daemon with DVL self-calibration"};
  app.set_version_flag("--version", std::string("navd ") + navd::kNavdVersion);
  std::string config, check, speed = "max", nmea_out, json_out;
  std::vector<std::string> replay;
  double time_scale = 0.0;
  auto* o_config = app.add_option("--config", config, "run with this configuration file");
  auto* o_check = app.add_option("--check-config", check, "validate FILE, print the resolved configuration");
  auto* o_replay = app.add_option("--replay", replay, "replay recording files (or directories of them)");
  app.add_option("--speed", speed, "replay speed: a factor (1 = real time) or max")->needs(o_replay);
  app.add_option("--nmea-out", nmea_out, "replay: write the NMEA output stream to this file")->needs(o_replay);
  app.add_option("--json-out", json_out, "replay: write the final summary JSON here instead of stdout")->needs(o_replay);
  app.add_option("--time-scale", time_scale,
                 "simulation only: navd's clock runs this many times faster (overrides time_scale in the file)")
      ->needs(o_config)
      ->check(CLI::Range(0.001, 10000.0));
  o_config->excludes(o_check)->excludes(o_replay);
  o_check->excludes(o_replay);
  CLI11_PARSE(app, argc, argv);

  if (!check.empty()) {
    const auto cfg = load_or_report(check);
    if (!cfg) return kExitConfig;
    std::fputs(navd::resolved_toml(*cfg).c_str(), stdout);
    return 0;
  }
  if (!replay.empty()) {
    navd::log::init(navd::log::Level::info, false);
    navd::ReplayOptions opt;
    opt.files = replay;
    opt.nmea_out = nmea_out;
    opt.json_out = json_out;
    if (speed != "max") {
      try {
        opt.speed = std::stod(speed);
      } catch (const std::exception&) {
        std::fprintf(stderr, "navd: --speed must be a number or max, not '%s'\n", speed.c_str());
        return 2;
      }
      if (!(opt.speed > 0)) {
        std::fprintf(stderr, "navd: --speed must be > 0\n");
        return 2;
      }
    }
    return navd::run_replay(opt);
  }
  if (config.empty()) {
    std::fprintf(stderr, "navd: one of --config, --check-config or --replay is required (see --help)\n");
    return 2;
  }
  auto cfg = load_or_report(config);
  if (!cfg) return kExitConfig;
  if (time_scale > 0) cfg->time_scale = time_scale;
  const auto level = navd::log::parse_level(cfg->log_level);
  navd::log::init(level.value_or(navd::log::Level::info), false);
  return navd::run_daemon(*cfg);
}
