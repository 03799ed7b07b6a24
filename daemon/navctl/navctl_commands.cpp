// SPDX-License-Identifier: Apache-2.0
#include "daemon/navctl/navctl_commands.hpp"

#include <cstdio>
#include <iostream>

#include "daemon/navctl/exit_codes.hpp"
#include "daemon/navctl/status_text.hpp"
#include "protocol/client.hpp"
#include "protocol/json_reader.hpp"
#include "protocol/status_json.hpp"

namespace navd::navctl {

namespace {

using Clock = std::chrono::steady_clock;

/// No telemetry for this long while watching: navd is stuck or gone.
constexpr std::chrono::seconds kWatchSilence{10};

std::optional<protocol::Client> open(const Connection& c, int& exit_code) {
  protocol::Result<protocol::Client> client = protocol::Client::connect(c.socket_path, c.timeout);
  if (!client) {
    std::cerr << "navctl: " << client.error() << "\n";
    exit_code = kExitNoConnect;
    return std::nullopt;
  }
  return std::move(client).value();
}

/// Sends, waits, reports failures; the reply when navd said ok.
std::optional<protocol::Reply> call(protocol::Client& client, const protocol::Request& r, const Connection& c, int& exit_code) {
  protocol::Result<protocol::Reply> reply = client.call(r, c.timeout);
  if (!reply) {
    std::cerr << "navctl: " << to_string(r.cmd) << ": " << reply.error() << "\n";
    exit_code = kExitProtocol;
    return std::nullopt;
  }
  if (!reply->ok) {
    std::cerr << "navctl: " << to_string(r.cmd) << " refused: " << reply->error << "\n";
    exit_code = kExitRefused;
    return std::nullopt;
  }
  return std::move(reply).value();
}

protocol::Request request_of(protocol::Command cmd) {
  protocol::Request r;
  r.cmd = cmd;
  return r;
}

}  // namespace

int run_status(const Connection& c, bool json) {
  int code = kExitOk;
  std::optional<protocol::Client> client = open(c, code);
  if (!client) return code;
  std::optional<protocol::Reply> reply = call(*client, request_of(protocol::Command::status), c, code);
  if (!reply) return code;
  protocol::Result<protocol::Status> status = protocol::parse_status(reply->result);
  if (!status) {
    std::cerr << "navctl: unreadable status from navd: " << status.error() << "\n";
    return kExitProtocol;
  }
  std::cout << (json ? protocol::dump_compact(reply->result) + "\n" : status_summary(status.value())) << std::flush;
  return kExitOk;
}

int run_watch(const Connection& c, bool json) {
  int code = kExitOk;
  std::optional<protocol::Client> client = open(c, code);
  if (!client) return code;
  protocol::Request sub = request_of(protocol::Command::subscribe);
  sub.telemetry = true;
  if (!call(*client, sub, c, code)) return code;
  Clock::time_point next_print = Clock::now();
  for (;;) {
    protocol::Result<std::string> line = client->read_line(kWatchSilence);
    if (!line) {
      std::cerr << "navctl: watch: " << line.error() << "\n";
      return kExitProtocol;
    }
    protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line.value());
    if (!m) {
      std::cerr << "navctl: unreadable line from navd: " << m.error() << "\n";
      return kExitProtocol;
    }
    if (m->type != protocol::ServerMessage::Type::telemetry) continue;
    if (json) {
      std::cout << line.value() << "\n" << std::flush;
    } else if (Clock::now() >= next_print) {
      next_print = Clock::now() + std::chrono::seconds(1);
      std::cout << status_line(m->telemetry) << "\n" << std::flush;
    }
  }
}

int run_command(const Connection& c, const protocol::Request& request) {
  int code = kExitOk;
  std::optional<protocol::Client> client = open(c, code);
  if (!client) return code;
  std::optional<protocol::Reply> reply = call(*client, request, c, code);
  if (!reply) return code;
  std::cout << to_string(request.cmd) << ": done";
  if (reply->result.is_object() && !reply->result.empty()) std::cout << " " << protocol::dump_compact(reply->result);
  std::cout << "\n" << std::flush;
  return kExitOk;
}

}  // namespace navd::navctl
