// SPDX-License-Identifier: Apache-2.0
// Control-socket requests that the navigation engine executes, as engine commands. One mapping
// for the live daemon and the replay (which re-applies the commands recorded as markers).
#pragma once
#include <optional>

#include "daemon/core/engine_command.hpp"
#include "protocol/request.hpp"

namespace navd {

/// The engine command for a request, or nothing for requests the I/O thread answers itself
/// (status, subscribe, history, record.*).
std::optional<EngineCommandBody> engine_command_for(const protocol::Request& r);

/// The text of a recorded command marker ("cmd " + the request line) and its inverse.
std::string command_marker(const protocol::Request& r);
std::optional<protocol::Request> parse_command_marker(std::string_view text);

}  // namespace navd
