// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/repeating_timer.hpp"

namespace navd {

void RepeatingTimer::start(std::chrono::steady_clock::duration period, std::function<void()> tick) {
  period_ = period;
  tick_ = std::move(tick);
  stopped_ = false;
  arm();
}

void RepeatingTimer::stop() {
  stopped_ = true;
  timer_.cancel();
}

void RepeatingTimer::arm() {
  timer_.expires_after(period_);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    tick_();
    arm();
  });
}

}  // namespace navd
