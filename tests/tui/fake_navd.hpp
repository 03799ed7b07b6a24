// SPDX-License-Identifier: Apache-2.0
// A small stand-in for navd's control socket in the TUI tests: a Unix socket in a private
// directory that answers like navd (protocol/reply.hpp's functions), streams telemetry to
// subscribers, records every request, applies an accept to its stored calibration, can refuse
// commands (permission) and can "restart" (drop everyone, go away for a while, come back).
#pragma once
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "protocol/history.hpp"
#include "protocol/request.hpp"
#include "protocol/status.hpp"

namespace navd::tui::test {

class FakeNavd {
 public:
  FakeNavd(std::string socket_path, protocol::Status telemetry, protocol::History history);
  ~FakeNavd();

  void refuse_commands(std::string reason);
  /// Close every connection and the socket, stay away for `down`, then listen again.
  void restart(std::chrono::milliseconds down);
  /// Ends a restart's time away now (a test that waits for the client to notice it first).
  void come_back();
  std::vector<protocol::Request> requests() const;
  int count(protocol::Command c) const;
  protocol::CalibrationValues stored() const;

 private:
  void run();
  bool listen_now();
  void serve_line(int fd, const std::string& line);

  std::string path_;
  mutable std::mutex mu_;
  protocol::Status telemetry_;
  protocol::History history_;
  std::string refuse_;
  std::vector<protocol::Request> requests_;
  std::chrono::milliseconds restart_down_{0};
  bool restart_pending_ = false;
  bool come_back_pending_ = false;
  std::atomic<bool> stop_{false};
  int listen_fd_ = -1;
  struct Peer {
    int fd;
    std::string in;
    bool subscribed = false;
  };
  std::vector<Peer> peers_;
  std::thread thread_;
};

/// A private temporary directory, removed with everything in it.
struct TempDir {
  std::string path;
  TempDir();
  ~TempDir();
};

}  // namespace navd::tui::test
