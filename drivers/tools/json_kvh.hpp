// SPDX-License-Identifier: Apache-2.0
// KVH typed messages -> navdecode JSON. Samples are {"type":"imu", "seq",
// "status", "gyro":[3], "accel":[3], ...}: gyro/accel are the SI increments per
// sample (rad, m/s), "gyro_raw"/"accel_raw" the values on the wire. BIT
// messages are {"type":"imu_bit", "kind":"AA"|"AB", "bytes": hex}.
#pragma once

#include <nlohmann/json.hpp>

#include "drivers/kvh/kvh_types.hpp"

namespace drivers::tools {

nlohmann::json kvh_to_json(const kvh::KvhMessage& m);

}  // namespace drivers::tools
