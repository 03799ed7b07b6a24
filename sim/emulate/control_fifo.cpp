// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/control_fifo.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "drivers/common/errno_text.hpp"

namespace sim::emulate {

ControlFifo::ControlFifo(std::string path) : path_(std::move(path)) {
  ::unlink(path_.c_str());
  if (::mkfifo(path_.c_str(), 0600) != 0)
    throw std::runtime_error("navsim emulate: mkfifo " + path_ + ": " + drivers::errno_text(errno));
  read_fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  keep_fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (read_fd_ < 0 || keep_fd_ < 0) {
    const std::string why = drivers::errno_text(errno);
    if (read_fd_ >= 0) ::close(read_fd_);
    if (keep_fd_ >= 0) ::close(keep_fd_);
    ::unlink(path_.c_str());
    throw std::runtime_error("navsim emulate: open " + path_ + ": " + why);
  }
}

ControlFifo::~ControlFifo() {
  ::close(read_fd_);
  ::close(keep_fd_);
  ::unlink(path_.c_str());
}

std::vector<std::string> ControlFifo::poll_lines() {
  char buf[1024];
  for (;;) {
    const ssize_t n = ::read(read_fd_, buf, sizeof buf);
    if (n <= 0) break;
    partial_.append(buf, static_cast<std::size_t>(n));
  }
  std::vector<std::string> lines;
  for (std::size_t nl; (nl = partial_.find('\n')) != std::string::npos;) {
    lines.push_back(partial_.substr(0, nl));
    partial_.erase(0, nl + 1);
  }
  if (partial_.size() > 4096) partial_.clear();  // a line that never ends is not a command
  return lines;
}

std::string noise_bytes(std::size_t n, unsigned seed) {
  std::string s(n, '\0');
  unsigned x = seed * 2654435761u + 1u;
  for (auto& c : s) {
    x = x * 1664525u + 1013904223u;  // Numerical Recipes LCG
    unsigned char b = static_cast<unsigned char>(x >> 24);
    if (b == '$' || b == '\n' || b == '\r' || b == 0xFE) b = 0x55;
    c = static_cast<char>(b);
  }
  return s;
}

}  // namespace sim::emulate
