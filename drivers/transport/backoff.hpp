// SPDX-License-Identifier: Apache-2.0
// Reconnect back-off state: initial, doubling up to max, reset after success; and the timed
// wait before a reconnect that every transport and the serial output share.
#pragma once
#include <algorithm>
#include <chrono>
#include <utility>

#include <boost/asio/error.hpp>
#include <boost/asio/steady_timer.hpp>

#include "drivers/transport/transport.hpp"

namespace drivers {

class Backoff {
 public:
  explicit Backoff(BackoffOptions o = {}) : opt_(o), next_(o.initial) {}
  /// The delay to wait now; the following one doubles (capped).
  std::chrono::milliseconds next() noexcept {
    const auto d = next_;
    next_ = std::min(opt_.max, next_ * 2);
    return d;
  }
  void reset() noexcept { next_ = opt_.initial; }

 private:
  BackoffOptions opt_;
  std::chrono::milliseconds next_;
};

/// Waits the next back-off delay, then calls then() unless the wait was cancelled (the owner's
/// stop()). then() checks whether its owner still runs.
template <class F>
void after_backoff(boost::asio::steady_timer& timer, Backoff& backoff, F then) {
  timer.expires_after(backoff.next());
  timer.async_wait([then = std::move(then)](const boost::system::error_code& ec) mutable {
    if (ec != boost::asio::error::operation_aborted) then();
  });
}

}  // namespace drivers
