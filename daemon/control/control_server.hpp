// SPDX-License-Identifier: Apache-2.0
// The control/telemetry socket (docs/protocol.md): a Unix stream socket of JSON lines. Accepts
// up to max_clients connections (one more is told "too many clients" and closed), reads
// bounded request lines, answers status/history from the handler, forwards commands from
// permitted peers (SO_PEERCRED, see peer_credentials.hpp) and writes telemetry to
// subscribers; a subscriber that stops reading is dropped when its backlog passes the limit,
// never blocking the loop or the others. Everything runs on the caller's io_context thread;
// no exception leaves a handler.
#pragma once
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/steady_timer.hpp>

#include "daemon/config/options.hpp"
#include "daemon/control/control_counters.hpp"
#include "daemon/control/control_handler.hpp"
#include "daemon/control/control_session.hpp"
#include "protocol/status.hpp"

namespace navd {

struct ControlStartResult {
  bool ok = false;
  std::string error;                  ///< why the socket could not be opened
  std::vector<std::string> warnings;  ///< mode/group could not be applied: logged, not fatal
};

class ControlServer : private SessionOwner {
 public:
  ControlServer(boost::asio::io_context& io, ControlOptions options, ControlHandler& handler);
  ~ControlServer() override;
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  /// Remove a stale socket file, bind, listen, apply mode and group, start accepting.
  ControlStartResult start();
  /// Close every connection and the listening socket, remove the socket file.
  void stop();

  /// Serialise once, queue to every subscriber.
  void publish_telemetry(const protocol::Status& status);

  const ControlCounters& counters() const { return counters_; }
  std::size_t clients() const;
  std::size_t subscribers() const;
  const ControlOptions& options() const { return options_; }

 private:
  void accept_next();
  void on_accepted(boost::asio::local::stream_protocol::socket socket);
  void on_line(const std::shared_ptr<ControlSession>& s, const std::string& line) override;
  void on_oversize(const std::shared_ptr<ControlSession>& s) override;
  void on_closed(const std::shared_ptr<ControlSession>& s) override;
  void dispatch(const std::shared_ptr<ControlSession>& s, const protocol::Request& request);
  void reply(const std::shared_ptr<ControlSession>& s, const protocol::Reply& reply);
  ControlStartResult prepare_path();

  boost::asio::io_context& io_;
  ControlOptions options_;
  ControlHandler& handler_;
  CommandPermission permission_;
  boost::asio::local::stream_protocol::acceptor acceptor_;
  boost::asio::steady_timer retry_timer_;
  std::unordered_set<std::shared_ptr<ControlSession>> sessions_;
  std::size_t refusing_ = 0;          ///< sessions being told "too many clients"
  ControlCounters counters_;
  bool listening_ = false;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace navd
