// SPDX-License-Identifier: Apache-2.0
// One control connection: reads request lines (bounded), queues output lines (bounded backlog;
// reading pauses while the client is behind on replies), closes itself on error. Owned by the
// ControlServer through shared_ptr; every callback runs on the I/O thread.
#pragma once
#include <array>
#include <cstddef>
#include <deque>
#include <memory>
#include <string>

#include <boost/asio/local/stream_protocol.hpp>

#include "daemon/control/line_buffer.hpp"
#include "daemon/control/peer_credentials.hpp"

namespace navd {

class ControlSession;

/// The server side of a session's events.
class SessionOwner {
 public:
  virtual ~SessionOwner() = default;
  virtual void on_line(const std::shared_ptr<ControlSession>& s, const std::string& line) = 0;
  virtual void on_oversize(const std::shared_ptr<ControlSession>& s) = 0;
  virtual void on_closed(const std::shared_ptr<ControlSession>& s) = 0;
};

class ControlSession : public std::enable_shared_from_this<ControlSession> {
 public:
  using Socket = boost::asio::local::stream_protocol::socket;

  ControlSession(Socket socket, SessionOwner& owner, PeerInfo peer, std::size_t max_line_bytes, std::size_t max_backlog_bytes);

  void start();
  /// Queue a line for writing. Replies are always queued; reading pauses while over the backlog.
  void send(std::shared_ptr<const std::string> line);
  /// Write what is queued, then close (and read nothing more).
  void close_after_flush();
  /// Close now; the owner hears on_closed once.
  void close();
  /// Detach from the owner (server going away): no more callbacks.
  void detach() { owner_ = nullptr; }

  const PeerInfo& peer() const { return peer_; }
  bool subscribed() const { return subscribed_; }
  void set_subscribed(bool s) { subscribed_ = s; }
  /// Over max_clients: told so and closed, not counted as a client.
  bool refused() const { return refused_; }
  void set_refused() { refused_ = true; }
  bool open() const { return !closed_; }
  std::size_t backlog_bytes() const { return backlog_bytes_; }
  std::size_t max_backlog_bytes() const { return max_backlog_bytes_; }

 private:
  void read_more();
  void on_read(std::size_t n);
  void write_next();
  void on_written(std::size_t n);

  Socket socket_;
  SessionOwner* owner_;
  PeerInfo peer_;
  LineBuffer lines_;
  std::size_t max_backlog_bytes_;
  std::array<char, 8192> read_buf_{};
  std::deque<std::shared_ptr<const std::string>> out_;
  std::size_t backlog_bytes_ = 0;
  bool writing_ = false;
  bool reading_ = false;
  bool stop_reading_ = false;
  bool close_after_flush_ = false;
  bool closed_ = false;
  bool subscribed_ = false;
  bool refused_ = false;
};

}  // namespace navd
