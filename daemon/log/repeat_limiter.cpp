// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/repeat_limiter.hpp"

namespace navd::log {

std::optional<std::uint64_t> RepeatLimiter::admit(std::string_view key, Clock::time_point now,
                                                  Clock::duration interval) {
  const std::string k(key);
  const auto it = entries_.find(k);
  if (it != entries_.end()) {
    Entry& e = it->second;
    if (now - e.last_emitted < e.interval) {
      ++e.suppressed;
      ++suppressed_total_;
      return std::nullopt;
    }
    const std::uint64_t held_back = e.suppressed;
    e = Entry{now, interval, 0};
    return held_back;
  }
  if (entries_.size() >= max_keys_) forget_expired(now);
  // Still full: emit untracked. Losing the limit for a key beats losing the message.
  if (entries_.size() < max_keys_) entries_.emplace(k, Entry{now, interval, 0});
  return 0;
}

void RepeatLimiter::forget_expired(Clock::time_point now) {
  // Only entries with nothing held back: dropping one with a count would lose that count.
  for (auto it = entries_.begin(); it != entries_.end();) {
    const bool expired = now - it->second.last_emitted >= it->second.interval;
    it = expired && it->second.suppressed == 0 ? entries_.erase(it) : std::next(it);
  }
}

}  // namespace navd::log
