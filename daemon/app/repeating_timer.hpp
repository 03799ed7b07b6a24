// SPDX-License-Identifier: Apache-2.0
// A timer on the I/O thread that calls its tick every period until stopped; a tick already due
// when stop() runs is not called.
#pragma once
#include <chrono>
#include <functional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

namespace navd {

class RepeatingTimer {
 public:
  explicit RepeatingTimer(boost::asio::io_context& io) : timer_(io) {}

  void start(std::chrono::steady_clock::duration period, std::function<void()> tick);
  void stop();

 private:
  void arm();

  boost::asio::steady_timer timer_;
  std::chrono::steady_clock::duration period_{};
  std::function<void()> tick_;
  bool stopped_ = false;
};

}  // namespace navd
