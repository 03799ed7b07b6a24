// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/control_server.hpp"

#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>

#include "drivers/common/errno_text.hpp"
#include "protocol/history.hpp"
#include "protocol/reply.hpp"
#include "protocol/status_json.hpp"

namespace navd {

namespace asio = boost::asio;
using Local = asio::local::stream_protocol;

namespace {
std::string octal(unsigned mode) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%04o", mode);
  return buf;
}
}  // namespace

ControlServer::ControlServer(asio::io_context& io, ControlOptions options, ControlHandler& handler)
    : io_(io),
      options_(std::move(options)),
      handler_(handler),
      permission_(options_.group),
      acceptor_(io),
      retry_timer_(io) {}

ControlServer::~ControlServer() {
  *alive_ = false;
  stop();
}

ControlStartResult ControlServer::prepare_path() {
  ControlStartResult r;
  const std::string& path = options_.socket_path;
  sockaddr_un probe{};
  if (path.empty() || path.size() >= sizeof(probe.sun_path)) {
    r.error = "control socket path \"" + path + "\" is empty or longer than " + std::to_string(sizeof(probe.sun_path) - 1) + " bytes";
    return r;
  }
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) {
      r.error = "control socket path " + path + " exists and is not a socket; not removing it";
      return r;
    }
    Local::socket other(io_);
    boost::system::error_code ec;
    other.connect(Local::endpoint(path), ec);
    if (!ec) {
      r.error = "another process is listening on " + path + " (is navd already running?)";
      return r;
    }
    if (::unlink(path.c_str()) != 0) {
      r.error = "cannot remove the stale socket " + path + ": " + drivers::errno_text(errno);
      return r;
    }
  }
  r.ok = true;
  return r;
}

ControlStartResult ControlServer::start() {
  ControlStartResult r = prepare_path();
  if (!r.ok) return r;
  r.ok = false;
  const std::string& path = options_.socket_path;
  boost::system::error_code ec;
  acceptor_.open(Local(), ec);
  if (!ec) acceptor_.bind(Local::endpoint(path), ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    r.error = "cannot listen on " + path + ": " + ec.message();
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    return r;
  }
  if (::chmod(path.c_str(), static_cast<mode_t>(options_.socket_mode)) != 0)
    r.warnings.push_back("cannot set mode " + octal(options_.socket_mode) + " on " + path + ": " + drivers::errno_text(errno));
  if (const std::optional<gid_t> gid = permission_.group_gid()) {
    if (::chown(path.c_str(), static_cast<uid_t>(-1), *gid) != 0)
      r.warnings.push_back("cannot give " + path + " to group " + options_.group + ": " + drivers::errno_text(errno) +
                           " (members of the group may not be able to connect)");
  } else {
    r.warnings.push_back("group \"" + options_.group + "\" does not exist: commands are accepted only from root and navd's own user");
  }
  listening_ = true;
  r.ok = true;
  accept_next();
  return r;
}

void ControlServer::stop() {
  if (listening_) {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    retry_timer_.cancel();
    ::unlink(options_.socket_path.c_str());
    listening_ = false;
  }
  // Detach first: closing must not call back into a server that is going away.
  std::unordered_set<std::shared_ptr<ControlSession>> sessions;
  sessions.swap(sessions_);
  for (const auto& s : sessions) {
    s->detach();
    s->close();
    ++counters_.disconnects;
  }
  refusing_ = 0;
}

std::size_t ControlServer::clients() const { return sessions_.size() - refusing_; }

std::size_t ControlServer::subscribers() const {
  std::size_t n = 0;
  for (const auto& s : sessions_) n += s->subscribed() ? 1 : 0;
  return n;
}

void ControlServer::accept_next() {
  if (!listening_) return;
  acceptor_.async_accept([this, alive = std::weak_ptr<bool>(alive_)](const boost::system::error_code& ec, Local::socket socket) {
    if (alive.expired() || !listening_ || ec == asio::error::operation_aborted) return;
    if (ec) {
      // EMFILE and friends: wait a little instead of spinning on a failing accept.
      ++counters_.accept_errors;
      retry_timer_.expires_after(std::chrono::milliseconds(100));
      retry_timer_.async_wait([this, alive](const boost::system::error_code& tec) {
        if (!alive.expired() && !tec) accept_next();
      });
      return;
    }
    on_accepted(std::move(socket));
    accept_next();
  });
}

void ControlServer::on_accepted(Local::socket socket) {
  ++counters_.connects;
  PeerInfo peer = read_peer_credentials(socket.native_handle());
  permission_.decide(peer);
  const bool refuse = clients() >= options_.max_clients;
  auto s = std::make_shared<ControlSession>(std::move(socket), static_cast<SessionOwner&>(*this), std::move(peer), options_.max_line_bytes,
                                            options_.max_client_backlog_bytes);
  sessions_.insert(s);
  if (refuse) {
    ++counters_.refused;
    ++refusing_;
    s->set_refused();
    s->send(std::make_shared<const std::string>(protocol::reply_line(
        protocol::error_reply(std::nullopt, "too many clients (" + std::to_string(options_.max_clients) + ")"))));
    s->close_after_flush();
    return;
  }
  s->start();
}

void ControlServer::on_closed(const std::shared_ptr<ControlSession>& s) {
  auto it = sessions_.find(s);
  if (it == sessions_.end()) return;
  sessions_.erase(it);
  ++counters_.disconnects;
  if (s->refused()) --refusing_;
}

void ControlServer::on_oversize(const std::shared_ptr<ControlSession>& s) {
  ++counters_.oversize;
  reply(s, protocol::error_reply(std::nullopt, "line longer than " + std::to_string(options_.max_line_bytes) + " bytes; closing"));
  s->close_after_flush();
}

void ControlServer::reply(const std::shared_ptr<ControlSession>& s, const protocol::Reply& r) {
  s->send(std::make_shared<const std::string>(protocol::reply_line(r)));
}

void ControlServer::on_line(const std::shared_ptr<ControlSession>& s, const std::string& line) {
  if (line.find_first_not_of(" \t\r") == std::string::npos) return;  // blank lines are not requests
  protocol::ParsedRequest parsed = protocol::parse_request(line);
  switch (parsed.kind) {
    case protocol::RequestError::none: break;
    case protocol::RequestError::malformed_json: ++counters_.malformed; break;
    case protocol::RequestError::invalid: ++counters_.invalid; break;
    case protocol::RequestError::unknown_command: ++counters_.unknown_commands; break;
  }
  if (!parsed.request) {
    reply(s, protocol::error_reply(parsed.id, parsed.error));
    return;
  }
  ++counters_.requests;
  try {
    dispatch(s, *parsed.request);
  } catch (const std::exception& e) {
    reply(s, protocol::error_reply(parsed.request->id, std::string("internal error: ") + e.what()));
  }
}

void ControlServer::dispatch(const std::shared_ptr<ControlSession>& s, const protocol::Request& request) {
  using protocol::Command;
  const std::int64_t id = request.id;
  switch (request.cmd) {
    case Command::status:
      reply(s, protocol::ok_reply(id, protocol::to_json(handler_.status())));
      return;
    case Command::history:
      reply(s, protocol::ok_reply(id, protocol::to_json(handler_.history())));
      return;
    case Command::subscribe:
      s->set_subscribed(request.telemetry);
      reply(s, protocol::ok_reply(id, {{"telemetry", request.telemetry}, {"rate_hz", options_.telemetry_rate_hz}}));
      return;
    case Command::unsubscribe:
      s->set_subscribed(false);
      reply(s, protocol::ok_reply(id, {{"telemetry", false}}));
      return;
    default: break;
  }
  if (!s->peer().may_command) {
    ++counters_.permission_denied;
    reply(s, protocol::error_reply(id, s->peer().refusal));
    return;
  }
  // The reply may come much later (the navigation thread answers): deliver it only if the client
  // is still there, and only once.
  auto answered = std::make_shared<bool>(false);
  ReplyCallback done = [weak = std::weak_ptr<ControlSession>(s), id, answered](protocol::Reply r) {
    if (*answered) return;
    *answered = true;
    auto session = weak.lock();
    if (!session || !session->open()) return;
    r.id = id;
    session->send(std::make_shared<const std::string>(protocol::reply_line(r)));
  };
  handler_.command(request, s->peer(), std::move(done));
}

void ControlServer::publish_telemetry(const protocol::Status& status) {
  std::shared_ptr<const std::string> line;
  std::vector<std::shared_ptr<ControlSession>> slow;
  for (const auto& s : sessions_) {
    if (!s->subscribed() || !s->open()) continue;
    if (!line) line = std::make_shared<const std::string>(protocol::telemetry_line(status));
    if (s->backlog_bytes() + line->size() > s->max_backlog_bytes()) {
      slow.push_back(s);
      continue;
    }
    s->send(line);
    ++counters_.telemetry_lines;
  }
  for (const auto& s : slow) {
    ++counters_.dropped_subscribers;
    s->close();
  }
}

}  // namespace navd
