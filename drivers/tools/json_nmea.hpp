// SPDX-License-Identifier: Apache-2.0
// NMEA typed messages -> navdecode JSON (keys are a contract, see decoders.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::tools {

/// {"type": formatter, "talker", "sentence", ...fields}: every field of the
/// message, an absent one (empty, malformed or out of range in the sentence)
/// as null; GGA and RMC carry "valid" (false where the fix is unusable).
nlohmann::json nmea_to_json(const nmea::Message& m, const nmea::Sentence& s);

/// "hh:mm:ss.sss" (nanoseconds kept when not whole milliseconds).
std::string utc_string(const nmea::TimeOfDay& t);

}  // namespace drivers::tools
