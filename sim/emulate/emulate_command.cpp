// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/emulate_command.hpp"

#include <memory>

#include "sim/emulate/emulator.hpp"

namespace sim::emulate {

void register_emulate_command(CLI::App& app) {
  auto opt = std::make_shared<EmulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "emulate",
      "play the simulated vehicle in real time on real transports: KVH on DIR/imu, NMEA on DIR/gnss, $PRVAT on "
      "DIR/depth (ptys), Water Linked DVL on TCP, simulated PPS on UDP; writes DIR/navd.toml, DIR/truth.csv, "
      "DIR/truth.json");
  add_emulate_options(*cmd, *opt);
  cmd->callback([opt] {
    const int rc = run_emulator(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sim::emulate
