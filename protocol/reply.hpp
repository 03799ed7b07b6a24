// SPDX-License-Identifier: Apache-2.0
// What navd sends (docs/protocol.md, "Replies" and "Telemetry"): replies
// {"protocol":"navd.v1","type":"reply","id":N,"ok":...,"error":"...","result":{...}} and
// telemetry lines {"protocol":"navd.v1","type":"telemetry", ...Status}.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "protocol/result.hpp"
#include "protocol/status.hpp"

namespace navd::protocol {

struct Reply {
  std::optional<std::int64_t> id;   ///< null when the request's id could not be read
  bool ok = true;
  std::string error;                ///< "" when ok
  nlohmann::json result = nlohmann::json::object();
};

Reply ok_reply(std::int64_t id, nlohmann::json result = nlohmann::json::object());
Reply error_reply(std::optional<std::int64_t> id, std::string error);

nlohmann::json to_json(const Reply& r);
/// One line each, '\n'-terminated.
std::string reply_line(const Reply& r);
std::string telemetry_line(const Status& s);

/// One line from navd, classified.
struct ServerMessage {
  enum class Type : std::uint8_t { reply, telemetry } type = Type::reply;
  Reply reply;        ///< type reply
  Status telemetry;   ///< type telemetry
};
Result<ServerMessage> parse_server_line(const std::string& line);
Result<Reply> parse_reply(const nlohmann::json& j);

}  // namespace navd::protocol
