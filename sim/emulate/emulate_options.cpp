// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/emulate_options.hpp"

#include <cmath>
#include <stdexcept>

namespace sim::emulate {

void add_emulate_options(CLI::App& app, EmulateOptions& o) {
  add_scenario_options(app, o.scenario);
  app.add_option("--speed", o.speed, "simulated seconds per wall-clock second (navd.toml gets time_scale = N)")
      ->capture_default_str();
  app.add_option("--run-dir", o.run_dir,
                 "directory for the pty links, navd.toml, truth.csv/json, navd's state (default: a new "
                 "/tmp/navsim-emulate.XXXXXX)");
  app.add_option("--nmea-port", o.nmea_port, "navd's NMEA TCP server port in navd.toml (0: pick a free one)")
      ->capture_default_str();
  app.add_option("--dvl-port", o.dvl_port, "TCP port of the emulated Water Linked DVL on 127.0.0.1 (0: pick a free one)")
      ->capture_default_str();
  app.add_option("--pps-port", o.pps_port, "UDP port on 127.0.0.1 the simulated PPS datagrams go to (0: pick a free one)")
      ->capture_default_str();
  app.add_option("--moored-s", o.moored_s, "moored in the waves before the trajectory (s)")->capture_default_str();
  app.add_option("--hold-after-s", o.hold_after_s, "at rest in the waves after the trajectory (s)")
      ->capture_default_str();
  app.add_option("--truth-rate-hz", o.truth_rate_hz, "truth.csv rows per simulated second")->capture_default_str();
}

void validate(const EmulateOptions& o) {
  // navd's time_scale key accepts (0, 1000] (config/navd.toml).
  if (!(o.speed > 0.0 && o.speed <= 1000.0)) throw std::invalid_argument("--speed: must be in (0, 1000]");
  if (!(o.moored_s >= 0.0 && o.moored_s <= 86400.0)) throw std::invalid_argument("--moored-s: must be in [0, 86400]");
  if (!(o.hold_after_s >= 0.0 && o.hold_after_s <= 86400.0))
    throw std::invalid_argument("--hold-after-s: must be in [0, 86400]");
  if (!(o.truth_rate_hz > 0.0 && o.truth_rate_hz <= 1000.0))
    throw std::invalid_argument("--truth-rate-hz: must be in (0, 1000]");
}

}  // namespace sim::emulate
