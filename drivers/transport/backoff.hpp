// Reconnect back-off state: initial, doubling up to max, reset after success.
#pragma once
#include <algorithm>
#include <chrono>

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

}  // namespace drivers
