// SPDX-License-Identifier: Apache-2.0
// navtui's connection to navd: a non-blocking Unix-socket client for a poll() loop (no
// threads). It subscribes to telemetry, asks for the history on every (re)connect so the plots
// are restored, keeps only the latest telemetry (docs/tui.md, "Over ssh": never slow the
// daemon), sends commands, and reconnects by itself with back-off when navd goes away.
#pragma once
#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "protocol/history.hpp"
#include "protocol/reply.hpp"
#include "protocol/request.hpp"
#include "tui/model/ui_state.hpp"

namespace navd::tui {

class SocketClient {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kFirstRetry{250};
  static constexpr std::chrono::milliseconds kMaxRetry{5000};
  /// navd's history of 4 h is a few MB on one line (protocol/client.hpp uses the same bound).
  static constexpr std::size_t kMaxLineBytes = 64u << 20;
  /// Unsent requests kept while navd is slow to read; more are refused, never blocking us.
  static constexpr std::size_t kMaxOutBytes = 1u << 20;

  explicit SocketClient(std::string socket_path);
  ~SocketClient();
  SocketClient(const SocketClient&) = delete;
  SocketClient& operator=(const SocketClient&) = delete;

  /// The descriptor and events to poll (-1 while disconnected: then call tick() at the deadline).
  int fd() const { return fd_; }
  short poll_events() const;
  /// Call after poll() with the socket's revents (0 when it did not fire).
  void on_ready(short revents, Clock::time_point now);
  /// Connect when the back-off has passed; the longest the caller may sleep until the next tick.
  std::chrono::milliseconds tick(Clock::time_point now);

  /// Send a command; its reply shows up in take_reply(). False with `why` when it cannot be queued.
  bool send(protocol::Request request, std::string& why, std::int64_t& id);

  /// The newest telemetry since the last call (older ones were dropped), if any.
  std::optional<protocol::Status> take_status();
  /// The history received since the last call (after each (re)connect).
  std::optional<protocol::History> take_history();
  /// Replies to commands sent with send(), in order.
  struct CommandReply {
    protocol::Command cmd;
    protocol::Reply reply;
  };
  std::optional<CommandReply> take_reply();

  const Connection& connection() const { return conn_; }

 private:
  void try_connect(Clock::time_point now);
  void drop(const std::string& why, Clock::time_point now);
  void queue_line(const std::string& line);
  void flush(Clock::time_point now);
  void read_some(Clock::time_point now);
  void handle_line(const std::string& line);

  std::string path_;
  int fd_ = -1;
  Connection conn_;
  std::chrono::milliseconds retry_ = kFirstRetry;
  Clock::time_point next_attempt_{};
  bool ever_connected_ = false;
  std::string in_, out_;
  std::int64_t next_id_ = 1;
  std::int64_t history_id_ = 0;
  std::deque<std::pair<std::int64_t, protocol::Command>> pending_;
  std::optional<protocol::Status> status_;
  std::optional<protocol::History> history_;
  std::deque<CommandReply> replies_;
};

}  // namespace navd::tui
