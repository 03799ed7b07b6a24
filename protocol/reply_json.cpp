// SPDX-License-Identifier: Apache-2.0
#include "protocol/reply.hpp"

#include "protocol/json_reader.hpp"
#include "protocol/status_json.hpp"
#include "protocol/version.hpp"

namespace navd::protocol {

using nlohmann::json;

Reply ok_reply(std::int64_t id, json result) {
  Reply r;
  r.id = id;
  r.result = std::move(result);
  return r;
}

Reply error_reply(std::optional<std::int64_t> id, std::string error) {
  Reply r;
  r.id = id;
  r.ok = false;
  r.error = std::move(error);
  return r;
}

json to_json(const Reply& r) {
  return {{"protocol", kVersion},
          {"type", "reply"},
          {"id", r.id ? json(*r.id) : json()},
          {"ok", r.ok},
          {"error", r.error},
          {"result", r.result.is_null() ? json::object() : r.result}};
}

std::string reply_line(const Reply& r) { return dump_compact(to_json(r)) + "\n"; }

std::string telemetry_line(const Status& s) {
  json j = to_json(s);
  j["type"] = "telemetry";
  return dump_compact(j) + "\n";
}

Result<Reply> parse_reply(const json& j) {
  Reply rep;
  JsonReader r(j);
  std::string protocol;
  r.string("protocol", protocol);
  if (r.ok() && protocol != kVersion) r.fail("protocol", "unsupported version \"" + protocol + "\"");
  if (r.ok() && r.has("id") && !r.value()["id"].is_null()) {
    std::int64_t id = 0;
    r.integer("id", id);
    rep.id = id;
  } else if (r.ok() && !r.has("id")) {
    r.fail("id", "missing");
  }
  r.boolean("ok", rep.ok);
  r.string("error", rep.error);
  JsonReader result = r.object("result");
  if (!r.ok()) return Result<Reply>::failure(r.error());
  rep.result = result.value();
  return Result<Reply>::success(std::move(rep));
}

Result<ServerMessage> parse_server_line(const std::string& line) {
  std::string error;
  std::optional<json> j = parse_json(line, error);
  if (!j) return Result<ServerMessage>::failure(error);
  JsonReader r(*j);
  std::string type;
  r.string("type", type);
  if (!r.ok()) return Result<ServerMessage>::failure(r.error());
  ServerMessage m;
  if (type == "reply") {
    Result<Reply> rep = parse_reply(*j);
    if (!rep) return Result<ServerMessage>::failure(rep.error());
    m.type = ServerMessage::Type::reply;
    m.reply = std::move(rep).value();
  } else if (type == "telemetry") {
    Result<Status> s = parse_status(*j);
    if (!s) return Result<ServerMessage>::failure(s.error());
    m.type = ServerMessage::Type::telemetry;
    m.telemetry = std::move(s).value();
  } else {
    return Result<ServerMessage>::failure("type: unknown message type \"" + type + "\"");
  }
  return Result<ServerMessage>::success(std::move(m));
}

}  // namespace navd::protocol
