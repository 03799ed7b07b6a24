// SPDX-License-Identifier: Apache-2.0
// Waits on the I/O thread for the navigation thread's eventfd (written when it has published
// sentences, a snapshot or replies), clears it and calls back. The descriptor stays the
// NavThread's: it is released, never closed, here.
#pragma once
#include <functional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>

#include "daemon/core/nav_thread.hpp"

namespace navd {

class NavEventWait {
 public:
  explicit NavEventWait(boost::asio::io_context& io) : sd_(io) {}
  ~NavEventWait();
  NavEventWait(const NavEventWait&) = delete;
  NavEventWait& operator=(const NavEventWait&) = delete;

  /// False (and no wait) when the navigation thread has no eventfd.
  bool start(NavThread& nav, std::function<void()> on_event);
  void stop();

 private:
  void arm();

  boost::asio::posix::stream_descriptor sd_;
  NavThread* nav_ = nullptr;
  std::function<void()> on_event_;
  bool stopped_ = false;
};

}  // namespace navd
