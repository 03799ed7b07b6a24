// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/dvl_tcp_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <stdexcept>

#include "drivers/common/errno_text.hpp"

namespace sim::emulate {

DvlTcpServer::DvlTcpServer(std::uint16_t port) : port_(port) {
  if (const std::string why = listen_on(port_); !why.empty())
    throw std::runtime_error("navsim emulate: cannot serve the DVL on 127.0.0.1:" + std::to_string(port) + ": " + why +
                             " (--dvl-port 0 picks a free port)");
}

DvlTcpServer::~DvlTcpServer() { stop(); }

std::string DvlTcpServer::listen_on(std::uint16_t port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) return drivers::errno_text(errno);
  // SO_REUSEADDR: the connections closed by stop() sit in TIME_WAIT on this port.
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 8) != 0) {
    const std::string why = drivers::errno_text(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    return why;
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  return {};
}

void DvlTcpServer::stop() {
  for (Client& c : clients_) ::close(c.fd);
  clients_.clear();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

void DvlTcpServer::cut(std::string_view part) {
  broadcast(part);
  stop();
}

std::string DvlTcpServer::restart() {
  if (listening()) return {};
  std::string why = listen_on(port_);
  if (why.empty()) ++restarts_;
  return why;
}

void DvlTcpServer::drop(std::size_t i) {
  ::close(clients_[i].fd);
  clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
  ++dropped_;
}

bool DvlTcpServer::flush(Client& c) {
  while (!c.backlog.empty()) {
    const ssize_t n = ::send(c.fd, c.backlog.data(), c.backlog.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      c.backlog.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return true;
}

void DvlTcpServer::service() {
  while (listening()) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    if (clients_.size() >= kMaxClients) {
      ::close(fd);
      ++dropped_;
      continue;
    }
    clients_.push_back({fd, {}});
    ++accepted_;
  }
  std::array<char, 1024> junk{};
  for (std::size_t i = clients_.size(); i-- > 0;) {
    bool alive = true;
    for (;;) {
      const ssize_t n = ::recv(clients_[i].fd, junk.data(), junk.size(), MSG_DONTWAIT);
      if (n > 0) continue;
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) alive = false;
      if (n < 0 && errno == EINTR) continue;
      break;
    }
    if (!alive || !flush(clients_[i])) drop(i);
  }
}

void DvlTcpServer::broadcast(std::string_view line) {
  for (std::size_t i = clients_.size(); i-- > 0;) {
    Client& c = clients_[i];
    c.backlog.append(line);
    if (!flush(c) || c.backlog.size() > kMaxBacklogBytes) drop(i);
  }
}

}  // namespace sim::emulate
