// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/pty_port.hpp"

#include <fcntl.h>
#include <pty.h>
#include <sys/inotify.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <ctime>
#include <stdexcept>

#include "drivers/common/errno_text.hpp"

namespace sim::emulate {

namespace {
std::int64_t mono_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::runtime_error sys_error(const std::string& what) {
  return std::runtime_error("navsim emulate: " + what + ": " + drivers::errno_text(errno));
}
}  // namespace

PtyPort::PtyPort(std::string link_path) : link_path_(std::move(link_path)) { open_pty(); }

PtyPort::~PtyPort() { close_pty(); }

void PtyPort::open_pty() {
  std::array<char, 256> name{};
  if (::openpty(&master_, &slave_, name.data(), nullptr, nullptr) != 0) throw sys_error("openpty");
  slave_path_ = name.data();
  termios tio{};
  if (::tcgetattr(slave_, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(slave_, TCSANOW, &tio);
  }
  for (int fd : {master_, slave_}) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  }
  // Watched after our own open, so only other openers are counted.
  readers_ = 0;
  inotify_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_ >= 0 && ::inotify_add_watch(inotify_, slave_path_.c_str(), IN_OPEN | IN_CLOSE) < 0) {
    ::close(inotify_);
    inotify_ = -1;
  }
  ::unlink(link_path_.c_str());
  if (::symlink(slave_path_.c_str(), link_path_.c_str()) != 0) {
    const std::runtime_error e = sys_error("cannot link " + link_path_ + " -> " + slave_path_);
    close_pty();
    throw e;
  }
}

void PtyPort::close_pty() {
  ::unlink(link_path_.c_str());
  for (int* fd : {&inotify_, &slave_, &master_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
  readers_ = 0;
  cutting_ = false;
  unread_ += bytes_queued();
  queue_.clear();
  head_ = 0;
}

void PtyPort::hang_up() {
  if (is_open()) close_pty();
}

void PtyPort::cut(std::span<const std::uint8_t> part) {
  if (!is_open() || cutting_) return;
  write(part);
  cutting_ = true;
  cut_busy_ns_ = mono_ns();
  service();
}

bool PtyPort::reader_has_everything() const {
  int pending = 0;
  if (::ioctl(slave_, FIONREAD, &pending) != 0) pending = 0;
  return bytes_queued() == 0 && pending == 0;
}

bool PtyPort::reopen() {
  if (cutting_) close_pty();  // the reader is slow to take the cut part: the line drops anyway
  if (is_open()) return true;
  try {
    open_pty();
    ++reopens_;
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

void PtyPort::write(std::span<const std::uint8_t> bytes) {
  if (!is_open() || cutting_) {
    unread_ += bytes.size();
    return;
  }
  track_readers();
  if (inotify_ >= 0 && readers_ == 0) {
    unread_ += bytes.size();
    return;
  }
  const std::size_t room = kQueueBytes - bytes_queued();
  const std::size_t take = std::min(room, bytes.size());
  queue_.insert(queue_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(take));
  dropped_ += bytes.size() - take;
  flush_queue();
}

void PtyPort::service() {
  if (!is_open()) return;
  track_readers();
  flush_queue();
  std::array<std::uint8_t, 512> junk{};
  while (::read(master_, junk.data(), junk.size()) > 0) {
  }
  if (cutting_) {
    const std::int64_t now = mono_ns();
    if (!reader_has_everything())
      cut_busy_ns_ = now;
    else if (now - cut_busy_ns_ >= kCutSettleNs)
      close_pty();
  }
}

void PtyPort::track_readers() {
  if (inotify_ < 0) return;
  alignas(inotify_event) std::array<char, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(inotify_, buf.data(), buf.size());
    if (n <= 0) break;
    for (ssize_t off = 0; off < n;) {
      const auto* ev = reinterpret_cast<const inotify_event*>(buf.data() + off);
      if (ev->mask & IN_OPEN) ++readers_;
      if ((ev->mask & IN_CLOSE) && readers_ > 0) --readers_;
      off += static_cast<ssize_t>(sizeof(inotify_event) + ev->len);
    }
  }
  if (readers_ == 0) discard_unread();
}

void PtyPort::discard_unread() {
  int pending = 0;
  if (::ioctl(slave_, FIONREAD, &pending) != 0) pending = 0;
  if (pending > 0) ::tcflush(slave_, TCIFLUSH);
  unread_ += static_cast<std::uint64_t>(pending) + bytes_queued();
  queue_.clear();
  head_ = 0;
}

void PtyPort::flush_queue() {
  while (head_ < queue_.size()) {
    const ssize_t n = ::write(master_, queue_.data() + head_, queue_.size() - head_);
    if (n > 0) {
      head_ += static_cast<std::size_t>(n);
      sent_ += static_cast<std::uint64_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;  // EAGAIN: the kernel queue is full, the rest waits for the reader
  }
  // Compact once the sent prefix dominates, so the vector does not grow without bound.
  if (head_ == queue_.size()) {
    queue_.clear();
    head_ = 0;
  } else if (head_ > 64 * 1024 && head_ * 2 > queue_.size()) {
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
}

}  // namespace sim::emulate
