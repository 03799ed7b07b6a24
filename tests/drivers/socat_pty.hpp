// SPDX-License-Identifier: Apache-2.0
// Test helper: a socat-made pseudo-terminal pair
// (`socat -d -d pty,raw,echo=0[,link=A] pty,raw,echo=0[,link=B]`), the pty
// names parsed from socat's stderr. Killed (SIGTERM, then waited) on destruction.
#pragma once
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace transport_test {

class SocatPty {
 public:
  /// Empty links: anonymous ptys. Waits up to 5 s for socat to be ready.
  explicit SocatPty(const std::string& link_a = {}, const std::string& link_b = {}) {
    int err[2];
    if (pipe(err) != 0) return;
    std::string a = "pty,raw,echo=0", b = "pty,raw,echo=0";
    if (!link_a.empty()) a += ",link=" + link_a;
    if (!link_b.empty()) b += ",link=" + link_b;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(err[1], STDERR_FILENO);
      close(err[0]);
      close(err[1]);
      execlp("socat", "socat", "-d", "-d", a.c_str(), b.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(err[1]);
    err_fd_ = err[0];
    read_names(link_a, link_b);
  }
  ~SocatPty() { kill_now(); }
  SocatPty(const SocatPty&) = delete;
  SocatPty& operator=(const SocatPty&) = delete;

  bool ok() const { return ready_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

  void kill_now() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int st = 0;
      waitpid(pid_, &st, 0);
      pid_ = -1;
    }
    if (err_fd_ >= 0) { close(err_fd_); err_fd_ = -1; }
  }

 private:
  void read_names(const std::string& link_a, const std::string& link_b) {
    std::string text;
    std::vector<std::string> ptys;
    // Generous: a loaded machine only starts socat later; a socat that died ends the wait at once.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    fcntl(err_fd_, F_SETFL, O_NONBLOCK);
    while (std::chrono::steady_clock::now() < deadline) {
      char buf[512];
      const ssize_t n = read(err_fd_, buf, sizeof buf);
      if (n > 0) text.append(buf, static_cast<std::size_t>(n));
      if (n == 0) return;  // socat died
      if (text.find("starting data transfer loop") != std::string::npos) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (std::size_t p = 0; (p = text.find("PTY is ", p)) != std::string::npos;) {
      p += 7;
      const std::size_t e = text.find('\n', p);
      ptys.push_back(text.substr(p, e - p));
    }
    if (ptys.size() != 2) return;
    a_ = link_a.empty() ? ptys[0] : link_a;
    b_ = link_b.empty() ? ptys[1] : link_b;
    ready_ = true;
  }

  pid_t pid_ = -1;
  int err_fd_ = -1;
  bool ready_ = false;
  std::string a_, b_;
};

/// Opens a tty raw for writing test data.
inline int open_raw(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY);
  if (fd < 0) return fd;
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  tcsetattr(fd, TCSANOW, &t);
  return fd;
}

}  // namespace transport_test
