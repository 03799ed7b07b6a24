// SPDX-License-Identifier: Apache-2.0
#include "tui/client/socket_client.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "drivers/common/errno_text.hpp"

namespace navd::tui {

SocketClient::SocketClient(std::string socket_path) : path_(std::move(socket_path)) {
  conn_.source = path_;
  conn_.state = Connection::State::connecting;
}

SocketClient::~SocketClient() {
  if (fd_ >= 0) ::close(fd_);
}

short SocketClient::poll_events() const {
  if (fd_ < 0) return 0;
  return static_cast<short>(POLLIN | (out_.empty() ? 0 : POLLOUT));
}

void SocketClient::drop(const std::string& why, Clock::time_point now) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  in_.clear();
  out_.clear();
  pending_.clear();
  history_id_ = 0;
  conn_.state = ever_connected_ ? Connection::State::reconnecting : Connection::State::connecting;
  // The retry first: on a narrow terminal the header keeps it and gives up the why.
  conn_.detail = "retry in " + std::to_string(retry_.count()) + " ms: " + why;
  next_attempt_ = now + retry_;
  retry_ = std::min(retry_ * 2, kMaxRetry);
}

void SocketClient::try_connect(Clock::time_point now) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path_.empty() || path_.size() >= sizeof(addr.sun_path)) {
    drop("socket path \"" + path_ + "\" is empty or too long", now);
    return;
  }
  std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1);
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) {
    drop(std::string("socket: ") + drivers::errno_text(errno), now);
    return;
  }
  // A Unix stream connect completes at once or fails (EAGAIN: backlog full; retried later).
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    drop(std::string("cannot connect: ") + drivers::errno_text(errno), now);
    return;
  }
  ever_connected_ = true;
  retry_ = kFirstRetry;
  conn_.state = Connection::State::connected;
  conn_.detail.clear();
  protocol::Request sub;
  sub.cmd = protocol::Command::subscribe;
  sub.id = next_id_++;
  pending_.emplace_back(sub.id, sub.cmd);
  queue_line(protocol::request_line(sub));
  protocol::Request hist;
  hist.cmd = protocol::Command::history;
  hist.id = next_id_++;
  history_id_ = hist.id;
  pending_.emplace_back(hist.id, hist.cmd);
  queue_line(protocol::request_line(hist));
  flush(now);
}

std::chrono::milliseconds SocketClient::tick(Clock::time_point now) {
  if (fd_ >= 0) return kMaxRetry;
  if (now >= next_attempt_) try_connect(now);
  if (fd_ >= 0) return kMaxRetry;
  return std::chrono::duration_cast<std::chrono::milliseconds>(next_attempt_ - now) + std::chrono::milliseconds(1);
}

void SocketClient::queue_line(const std::string& line) { out_ += line; }

void SocketClient::flush(Clock::time_point now) {
  while (fd_ >= 0 && !out_.empty()) {
    const ssize_t n = ::send(fd_, out_.data(), out_.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      out_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    drop(std::string("send: ") + drivers::errno_text(errno), now);
    return;
  }
}

void SocketClient::read_some(Clock::time_point now) {
  char buf[65536];
  for (int round = 0; round < 64 && fd_ >= 0; ++round) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      in_.append(buf, static_cast<std::size_t>(n));
      std::size_t start = 0;
      for (std::size_t nl; (nl = in_.find('\n', start)) != std::string::npos; start = nl + 1)
        handle_line(in_.substr(start, nl - start));
      in_.erase(0, start);
      if (in_.size() > kMaxLineBytes) {
        drop("a line from navd is longer than " + std::to_string(kMaxLineBytes) + " bytes", now);
        return;
      }
      continue;
    }
    if (n == 0) {
      drop("navd closed the connection", now);
      return;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return;
    drop(std::string("recv: ") + drivers::errno_text(errno), now);
    return;
  }
}

void SocketClient::handle_line(const std::string& line) {
  if (line.empty()) return;
  protocol::Result<protocol::ServerMessage> m = protocol::parse_server_line(line);
  if (!m) {
    conn_.detail = "unreadable line from navd: " + m.error();
    return;
  }
  if (m->type == protocol::ServerMessage::Type::telemetry) {
    status_ = std::move(m->telemetry);  // only the newest matters
    return;
  }
  const protocol::Reply& r = m->reply;
  if (!r.id) {
    conn_.detail = "navd: " + r.error;
    return;
  }
  protocol::Command cmd = protocol::Command::status;
  bool known = false;
  for (auto it = pending_.begin(); it != pending_.end(); ++it)
    if (it->first == *r.id) {
      cmd = it->second;
      known = true;
      pending_.erase(it);
      break;
    }
  if (!known) return;
  if (*r.id == history_id_) {
    history_id_ = 0;
    if (!r.ok) {
      conn_.detail = "history refused: " + r.error;
      return;
    }
    protocol::Result<protocol::History> h = protocol::parse_history(r.result);
    if (h) history_ = std::move(h).value();
    else conn_.detail = "unreadable history: " + h.error();
    return;
  }
  if (cmd == protocol::Command::subscribe) {
    if (!r.ok) conn_.detail = "subscribe refused: " + r.error;
    return;
  }
  // Commands refused for permission make the session read-only, with navd's reason.
  if (!r.ok && r.error.rfind("permission denied", 0) == 0) {
    conn_.read_only = true;
    conn_.read_only_reason = r.error;
  }
  replies_.push_back({cmd, r});
}

void SocketClient::on_ready(short revents, Clock::time_point now) {
  if (fd_ < 0 || revents == 0) return;
  if (revents & (POLLIN | POLLHUP | POLLERR)) read_some(now);
  if (fd_ >= 0 && (revents & POLLOUT)) flush(now);
}

bool SocketClient::send(protocol::Request request, std::string& why, std::int64_t& id) {
  if (fd_ < 0) {
    why = "not connected to navd";
    return false;
  }
  const std::string line = [&] {
    request.id = next_id_++;
    return protocol::request_line(request);
  }();
  if (out_.size() + line.size() > kMaxOutBytes) {
    why = "navd is not reading our requests";
    return false;
  }
  id = request.id;
  pending_.emplace_back(request.id, request.cmd);
  queue_line(line);
  flush(Clock::now());
  return true;
}

std::optional<protocol::Status> SocketClient::take_status() { return std::exchange(status_, std::nullopt); }
std::optional<protocol::History> SocketClient::take_history() { return std::exchange(history_, std::nullopt); }
std::optional<SocketClient::CommandReply> SocketClient::take_reply() {
  if (replies_.empty()) return std::nullopt;
  CommandReply r = std::move(replies_.front());
  replies_.pop_front();
  return r;
}

}  // namespace navd::tui
