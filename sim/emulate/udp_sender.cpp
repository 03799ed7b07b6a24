// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/udp_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>

#include "drivers/common/errno_text.hpp"

namespace sim::emulate {

UdpSender::UdpSender(std::uint16_t port, const char* what) : port_(port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("navsim emulate: ") + what + " socket: " + drivers::errno_text(errno));
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSender::send(std::string_view d) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port_);
  if (::sendto(fd_, d.data(), d.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&a), sizeof a) ==
      static_cast<ssize_t>(d.size()))
    ++sent_;
  else
    ++lost_;
}

}  // namespace sim::emulate
