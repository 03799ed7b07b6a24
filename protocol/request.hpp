// SPDX-License-Identifier: Apache-2.0
// Requests to navd over the control socket (docs/protocol.md, "Requests"):
// {"protocol":"navd.v1","id":N,"cmd":"...", ...arguments}.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "protocol/status.hpp"

namespace navd::protocol {

enum class Command : std::uint8_t {
  status,
  subscribe,
  unsubscribe,
  history,
  calibration_start,
  calibration_abort,
  calibration_accept,
  calibration_reject,
  calibration_set_stored,
  alignment_restart,
  record_start,
  record_stop,
};
inline constexpr std::size_t kCommandCount = 12;

/// The wire name ("calibration.start").
const char* to_string(Command c);
std::optional<Command> command_from_string(std::string_view name);
/// Read-only requests are answered for anyone who can connect; the others need permission.
bool is_read_only(Command c);

struct AcceptArgs {
  std::array<bool, 4> only{true, true, true, true};  ///< alpha, beta, gamma, k
  bool force = false;
  bool operator==(const AcceptArgs&) const = default;
};

struct SetStoredArgs {
  CalibrationValues calibration;
  std::optional<Vec3> sigma_misalignment_deg;
  std::optional<double> sigma_scale_factor;
  bool operator==(const SetStoredArgs&) const = default;
};

struct Request {
  std::int64_t id = 0;
  Command cmd = Command::status;
  bool telemetry = true;    ///< subscribe
  AcceptArgs accept;        ///< calibration.accept
  SetStoredArgs set_stored; ///< calibration.set_stored
  bool operator==(const Request&) const = default;
};

nlohmann::json to_json(const Request& r);
/// One line, '\n'-terminated.
std::string request_line(const Request& r);

enum class RequestError : std::uint8_t { none, malformed_json, invalid, unknown_command };

struct ParsedRequest {
  std::optional<Request> request;   ///< set when valid
  RequestError kind = RequestError::none;
  std::optional<std::int64_t> id;   ///< the id when it could be read (for the error reply)
  std::string error;
};
ParsedRequest parse_request(const std::string& line);
/// The same for an already parsed JSON value.
ParsedRequest parse_request_object(const nlohmann::json& j);

}  // namespace navd::protocol
