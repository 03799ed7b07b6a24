// SPDX-License-Identifier: Apache-2.0
// DVL typed messages -> navdecode JSON. Velocity reports are {"type":"dvl",
// "velocity_mps":[3], "valid":bool, ...} for every DVL protocol.
#pragma once

#include <nlohmann/json.hpp>

#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_messages.hpp"

namespace drivers::tools {

nlohmann::json wl_to_json(const dvl::WlMessage& m);
nlohmann::json pd6_to_json(const dvl::Pd6Message& m, std::string_view line);

}  // namespace drivers::tools
