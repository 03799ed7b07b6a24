// SPDX-License-Identifier: Apache-2.0
// `[start] wait_for_position_s`: navd aligns at a known position, a GNSS fix or the configured
// [start] lat/lon. Without either it cannot align at all; after waiting this long (vehicle
// seconds since start) the crew is told once, and told again when a position arrives.
#pragma once

namespace navd {

class PositionWait {
 public:
  enum class Event { none, warn, resolved };

  explicit PositionWait(double limit_s) : limit_s_(limit_s) {}

  /// One check: whether a position to align at is known, after `waited_s` since start.
  Event update(bool has_position, double waited_s) {
    if (has_position) {
      known_ = true;
      if (!warned_) return Event::none;
      warned_ = false;
      return Event::resolved;
    }
    if (known_ || warned_ || !(waited_s >= limit_s_)) return Event::none;
    warned_ = true;
    return Event::warn;
  }
  /// The warning is standing (warned, no position yet).
  bool warning() const { return warned_; }

 private:
  double limit_s_;
  bool known_ = false;
  bool warned_ = false;
};

}  // namespace navd
