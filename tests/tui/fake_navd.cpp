// SPDX-License-Identifier: Apache-2.0
#include "fake_navd.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "protocol/parameters.hpp"
#include "protocol/reply.hpp"
#include "protocol/status_json.hpp"

namespace navd::tui::test {

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "navtui-test-XXXXXX").string();
  if (char* p = ::mkdtemp(tmpl.data())) path = p;
}
TempDir::~TempDir() {
  std::error_code ec;
  if (!path.empty()) std::filesystem::remove_all(path, ec);
}

FakeNavd::FakeNavd(std::string socket_path, protocol::Status telemetry, protocol::History history)
    : path_(std::move(socket_path)), telemetry_(std::move(telemetry)), history_(std::move(history)) {
  listen_now();
  thread_ = std::thread([this] { run(); });
}

FakeNavd::~FakeNavd() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  for (Peer& p : peers_) ::close(p.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  ::unlink(path_.c_str());
}

bool FakeNavd::listen_now() {
  ::unlink(path_.c_str());
  listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(listen_fd_, 8) != 0) {
    ::close(listen_fd_);
    listen_fd_ = -1;
    return false;
  }
  return true;
}

void FakeNavd::refuse_commands(std::string reason) {
  std::lock_guard lock(mu_);
  refuse_ = std::move(reason);
}

void FakeNavd::restart(std::chrono::milliseconds down) {
  std::lock_guard lock(mu_);
  restart_down_ = down;
  restart_pending_ = true;
}

void FakeNavd::come_back() {
  std::lock_guard lock(mu_);
  come_back_pending_ = true;
}

std::vector<protocol::Request> FakeNavd::requests() const {
  std::lock_guard lock(mu_);
  return requests_;
}

int FakeNavd::count(protocol::Command c) const {
  std::lock_guard lock(mu_);
  int n = 0;
  for (const auto& r : requests_) n += r.cmd == c;
  return n;
}

protocol::CalibrationValues FakeNavd::stored() const {
  std::lock_guard lock(mu_);
  return telemetry_.calibration.stored;
}

static void send_all(int fd, const std::string& s) {
  std::size_t sent = 0;
  while (sent < s.size()) {
    const ssize_t n = ::send(fd, s.data() + sent, s.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

void FakeNavd::serve_line(int fd, const std::string& line) {
  const protocol::ParsedRequest p = protocol::parse_request(line);
  if (!p.request) {
    send_all(fd, protocol::reply_line(protocol::error_reply(p.id, p.error)));
    return;
  }
  const protocol::Request& r = *p.request;
  std::lock_guard lock(mu_);
  requests_.push_back(r);
  using protocol::Command;
  if (r.cmd == Command::subscribe) {
    for (Peer& peer : peers_)
      if (peer.fd == fd) peer.subscribed = r.telemetry;
    send_all(fd, protocol::reply_line(protocol::ok_reply(r.id, {{"telemetry", r.telemetry}, {"rate_hz", 10}})));
    return;
  }
  if (r.cmd == Command::history) {
    history_.generation = telemetry_.calibration.generation;
    send_all(fd, protocol::reply_line(protocol::ok_reply(r.id, protocol::to_json(history_))));
    return;
  }
  if (protocol::is_read_only(r.cmd)) {
    send_all(fd, protocol::reply_line(protocol::ok_reply(r.id, protocol::to_json(telemetry_))));
    return;
  }
  if (!refuse_.empty()) {
    send_all(fd, protocol::reply_line(protocol::error_reply(r.id, refuse_)));
    return;
  }
  nlohmann::json result = nlohmann::json::object();
  if (r.cmd == Command::calibration_accept) {
    // As navd's handler: take the selected parameters of the estimate into the stored calibration.
    protocol::CalibrationInfo& c = telemetry_.calibration;
    nlohmann::json names = nlohmann::json::array();
    for (std::size_t i = 0; i < 4; ++i) {
      if (!r.accept.only[i]) continue;
      names.push_back(protocol::kParameterNames[i]);
      if (i < 3) c.stored.misalignment_deg[i] = c.estimate.misalignment_deg[i];
      else c.stored.scale_factor = c.estimate.scale_factor;
    }
    c.store.history += 1;
    c.generation += 1;
    result = {{"saved", true}, {"accepted", names}, {"stored", protocol::to_json(c.stored)}};
  }
  send_all(fd, protocol::reply_line(protocol::ok_reply(r.id, result)));
}

void FakeNavd::run() {
  auto next_telemetry = std::chrono::steady_clock::now();
  auto down_until = std::chrono::steady_clock::time_point{};
  while (!stop_) {
    {
      std::lock_guard lock(mu_);
      if (restart_pending_) {
        restart_pending_ = false;
        for (Peer& p : peers_) ::close(p.fd);
        peers_.clear();
        if (listen_fd_ >= 0) ::close(listen_fd_);
        listen_fd_ = -1;
        ::unlink(path_.c_str());
        down_until = std::chrono::steady_clock::now() + restart_down_;
      }
      if (come_back_pending_ && !restart_pending_) {
        come_back_pending_ = false;
        down_until = std::chrono::steady_clock::now();
      }
    }
    if (listen_fd_ < 0 && std::chrono::steady_clock::now() >= down_until) listen_now();
    std::vector<pollfd> fds;
    fds.push_back({listen_fd_, POLLIN, 0});
    for (const Peer& p : peers_) fds.push_back({p.fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), 20);
    if (listen_fd_ >= 0 && (fds[0].revents & POLLIN)) {
      const int c = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (c >= 0) peers_.push_back({c, {}, false});
    }
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = ::recv(fds[i].fd, buf, sizeof buf, MSG_DONTWAIT);
      Peer* peer = nullptr;
      for (Peer& p : peers_)
        if (p.fd == fds[i].fd) peer = &p;
      if (!peer) continue;
      if (n <= 0) {
        ::close(peer->fd);
        peer->fd = -1;
        continue;
      }
      peer->in.append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = peer->in.find('\n')) != std::string::npos;) {
        const std::string line = peer->in.substr(0, nl);
        peer->in.erase(0, nl + 1);
        serve_line(peer->fd, line);
      }
    }
    std::erase_if(peers_, [](const Peer& p) { return p.fd < 0; });
    if (std::chrono::steady_clock::now() >= next_telemetry) {
      next_telemetry += std::chrono::milliseconds(100);
      std::string line;
      {
        std::lock_guard lock(mu_);
        telemetry_.t_s += 0.1;
        line = protocol::telemetry_line(telemetry_);
      }
      for (const Peer& p : peers_)
        if (p.subscribed) send_all(p.fd, line);
    }
  }
}

}  // namespace navd::tui::test
