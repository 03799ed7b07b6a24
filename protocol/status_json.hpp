// SPDX-License-Identifier: Apache-2.0
// Status <-> JSON (docs/protocol.md, "Status"). Writing never fails; parsing tolerates unknown
// extra keys and reports the first missing or mistyped key by its path.
#pragma once
#include <nlohmann/json.hpp>

#include "protocol/result.hpp"
#include "protocol/status.hpp"

namespace navd::protocol {

nlohmann::json to_json(const Status& s);
Result<Status> parse_status(const nlohmann::json& j);

nlohmann::json to_json(const CalibrationValues& v);

}  // namespace navd::protocol
