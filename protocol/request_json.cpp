// SPDX-License-Identifier: Apache-2.0
#include "protocol/request.hpp"

#include <cmath>

#include "protocol/json_reader.hpp"
#include "protocol/parameters.hpp"
#include "protocol/version.hpp"

namespace navd::protocol {

using nlohmann::json;

namespace {
constexpr std::array<const char*, kCommandCount> kNames{
    "status",          "subscribe",        "unsubscribe",         "history",
    "calibration.start", "calibration.abort", "calibration.accept", "calibration.reject",
    "calibration.set_stored", "alignment.restart", "record.start",  "record.stop"};

// Sanity bounds for an operator-set calibration: a mounting misalignment beyond half a turn or a
// scale-factor error of 50 % is a typing error, not a DVL.
constexpr double kMaxMisalignmentDeg = 180.0;
constexpr double kMaxScaleFactor = 0.5;

void read_accept(JsonReader& r, AcceptArgs& a) {
  if (r.has("only")) {
    const json* only = r.array("only");
    if (only == nullptr) return;
    if (only->empty()) {
      r.fail("only", "empty (name at least one of alpha, beta, gamma, k)");
      return;
    }
    a.only = {false, false, false, false};
    for (const json& e : *only) {
      std::optional<int> i = e.is_string() ? parameter_index(e.get<std::string>()) : std::nullopt;
      if (!i) {
        r.fail("only", "expected names among alpha, beta, gamma, k, got " + dump_compact(e));
        return;
      }
      a.only[static_cast<std::size_t>(*i)] = true;
    }
  }
  if (r.has("force")) r.boolean("force", a.force);
}

bool finite3(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void read_set_stored(JsonReader& r, SetStoredArgs& a) {
  r.vec3("misalignment_deg", a.calibration.misalignment_deg);
  r.number("scale_factor", a.calibration.scale_factor);
  if (!r.ok()) return;
  if (!finite3(a.calibration.misalignment_deg)) return r.fail("misalignment_deg", "must be numbers");
  for (double d : a.calibration.misalignment_deg)
    if (std::fabs(d) > kMaxMisalignmentDeg) return r.fail("misalignment_deg", "beyond +-180 deg");
  if (!std::isfinite(a.calibration.scale_factor) || std::fabs(a.calibration.scale_factor) > kMaxScaleFactor)
    return r.fail("scale_factor", "must be a fraction within +-0.5 (0.001 = 0.1 %)");
  if (r.has("sigma_misalignment_deg")) {
    Vec3 s{};
    r.vec3("sigma_misalignment_deg", s);
    if (!r.ok()) return;
    if (!finite3(s) || s[0] <= 0 || s[1] <= 0 || s[2] <= 0) return r.fail("sigma_misalignment_deg", "must be > 0");
    a.sigma_misalignment_deg = s;
  }
  if (r.has("sigma_scale_factor")) {
    double s = 0.0;
    r.number("sigma_scale_factor", s);
    if (!r.ok()) return;
    if (!std::isfinite(s) || s <= 0) return r.fail("sigma_scale_factor", "must be > 0");
    a.sigma_scale_factor = s;
  }
}
}  // namespace

const char* to_string(Command c) {
  const auto i = static_cast<std::size_t>(c);
  return i < kNames.size() ? kNames[i] : "?";
}

std::optional<Command> command_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<Command>(i);
  return std::nullopt;
}

bool is_read_only(Command c) {
  return c == Command::status || c == Command::subscribe || c == Command::unsubscribe || c == Command::history;
}

json to_json(const Request& r) {
  json j = {{"protocol", kVersion}, {"id", r.id}, {"cmd", to_string(r.cmd)}};
  switch (r.cmd) {
    case Command::subscribe: j["telemetry"] = r.telemetry; break;
    case Command::calibration_accept: {
      json only = json::array();
      for (std::size_t i = 0; i < 4; ++i)
        if (r.accept.only[i]) only.push_back(kParameterNames[i]);
      j["only"] = std::move(only);
      j["force"] = r.accept.force;
      break;
    }
    case Command::calibration_set_stored:
      j["misalignment_deg"] = vec3_json(r.set_stored.calibration.misalignment_deg);
      j["scale_factor"] = number_or_null(r.set_stored.calibration.scale_factor);
      if (r.set_stored.sigma_misalignment_deg) j["sigma_misalignment_deg"] = vec3_json(*r.set_stored.sigma_misalignment_deg);
      if (r.set_stored.sigma_scale_factor) j["sigma_scale_factor"] = number_or_null(*r.set_stored.sigma_scale_factor);
      break;
    default: break;
  }
  return j;
}

std::string request_line(const Request& r) { return dump_compact(to_json(r)) + "\n"; }

ParsedRequest parse_request_object(const json& j) {
  ParsedRequest out;
  JsonReader r(j);
  if (!r.ok()) {
    out.error = r.error();
    out.kind = RequestError::invalid;
    return out;
  }
  Request req;
  if (r.has("id")) {
    r.integer("id", req.id);
    if (r.ok()) out.id = req.id;
  } else {
    r.fail("id", "missing");
  }
  std::string protocol;
  r.string("protocol", protocol);
  if (r.ok() && protocol != kVersion) r.fail("protocol", "unsupported version \"" + protocol + "\" (this navd speaks " + kVersion + ")");
  std::string cmd;
  r.string("cmd", cmd);
  if (!r.ok()) {
    out.error = r.error();
    out.kind = RequestError::invalid;
    return out;
  }
  std::optional<Command> c = command_from_string(cmd);
  if (!c) {
    out.error = "unknown command \"" + cmd + "\"";
    out.kind = RequestError::unknown_command;
    return out;
  }
  req.cmd = *c;
  if (req.cmd == Command::subscribe && r.has("telemetry")) r.boolean("telemetry", req.telemetry);
  if (req.cmd == Command::calibration_accept) read_accept(r, req.accept);
  if (req.cmd == Command::calibration_set_stored) read_set_stored(r, req.set_stored);
  if (!r.ok()) {
    out.error = r.error();
    out.kind = RequestError::invalid;
    return out;
  }
  out.request = std::move(req);
  return out;
}

ParsedRequest parse_request(const std::string& line) {
  std::string error;
  std::optional<json> j = parse_json(line, error);
  if (!j) {
    ParsedRequest out;
    out.error = error;
    out.kind = RequestError::malformed_json;
    return out;
  }
  return parse_request_object(*j);
}

}  // namespace navd::protocol
