// SPDX-License-Identifier: Apache-2.0
// SIGHUP, SIGINT and SIGTERM on the I/O thread: SIGHUP reloads (told to the service manager as
// RELOADING=1 ... READY=1) and is waited for again; SIGINT and SIGTERM stop navd cleanly.
#pragma once
#include <csignal>
#include <functional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

namespace navd {

class DaemonSignals {
 public:
  DaemonSignals(boost::asio::io_context& io, std::function<void()> on_hangup, std::function<void()> on_stop)
      : signals_(io, SIGINT, SIGTERM, SIGHUP), on_hangup_(std::move(on_hangup)), on_stop_(std::move(on_stop)) {}

  void start() { arm(); }
  void stop() { signals_.cancel(); }

 private:
  void arm();
  void on_signal(int sig);

  boost::asio::signal_set signals_;
  std::function<void()> on_hangup_, on_stop_;
};

}  // namespace navd
