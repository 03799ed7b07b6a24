// SPDX-License-Identifier: Apache-2.0
// Checks across sections that no single table can make: unique names, one device per sensor,
// one enabled sensor per kind with an IMU among them, outputs on distinct ports.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "daemon/config/config_error.hpp"
#include "daemon/config/options.hpp"
#include "daemon/config/sensor_reader.hpp"

namespace navd {

/// Where an output's identifying keys are in the file.
struct OutputPlace {
  std::string path;  ///< output[i]
  std::pair<int, int> name{0, 0};
  std::string endpoint_key;  ///< output[i].port or output[i].device
  std::pair<int, int> endpoint{0, 0};
};

/// sensors[i] was read at places[i] (same for outputs).
void check_sensors(const std::vector<SensorOptions>& sensors, const std::vector<SensorPlace>& places,
                   ErrorList& errors);
void check_outputs(const std::vector<NmeaOutputOptions>& outputs, const std::vector<OutputPlace>& places,
                   const std::vector<SensorOptions>& sensors, ErrorList& errors);

/// What a sensor occupies, e.g. "serial device /dev/ttyUSB0", "tcp 10.0.0.2:16171", "udp port 5000",
/// "gpio gpiochip0 line 18"; two enabled sensors must not share one.
std::string device_identity(const TransportOptions& t);

}  // namespace navd
