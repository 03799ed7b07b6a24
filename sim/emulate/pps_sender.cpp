// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/pps_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "drivers/common/errno_text.hpp"

namespace sim::emulate {

namespace {
sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  return a;
}
}  // namespace

std::string pps_datagram(std::uint64_t sequence, std::int64_t utc_unix_s) {
  return "SIMPPS " + std::to_string(sequence) + " " + std::to_string(utc_unix_s) + "\n";
}

std::uint16_t free_port(bool udp) {
  const int fd = ::socket(AF_INET, (udp ? SOCK_DGRAM : SOCK_STREAM) | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("navsim emulate: socket: ") + drivers::errno_text(errno));
  sockaddr_in a = loopback(0);
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = drivers::errno_text(errno);
    ::close(fd);
    throw std::runtime_error("navsim emulate: no free port: " + why);
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

}  // namespace sim::emulate
