// SPDX-License-Identifier: Apache-2.0
// Rate limiting of repeated log messages: the same key at most once per interval. A device
// that keeps failing must not flood the journal, yet the count of what was held back is not
// lost: it is reported with the next emission of that key.
// Not thread-safe by itself (the Logger serialises it).
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace navd::log {

class RepeatLimiter {
 public:
  using Clock = std::chrono::steady_clock;

  /// max_keys bounds memory when keys are built from data (e.g. a sensor name per key).
  explicit RepeatLimiter(std::size_t max_keys = 1024) : max_keys_(max_keys) {}

  /// nullopt: suppress this occurrence. Otherwise emit it, with the number of occurrences
  /// suppressed since the key was last emitted (0 if none).
  std::optional<std::uint64_t> admit(std::string_view key, Clock::time_point now, Clock::duration interval);

  /// Occurrences suppressed so far, over all keys.
  std::uint64_t suppressed_total() const noexcept { return suppressed_total_; }
  std::size_t tracked_keys() const noexcept { return entries_.size(); }

 private:
  struct Entry {
    Clock::time_point last_emitted;
    Clock::duration interval;
    std::uint64_t suppressed = 0;
  };
  void forget_expired(Clock::time_point now);

  std::size_t max_keys_;
  std::unordered_map<std::string, Entry> entries_;
  std::uint64_t suppressed_total_ = 0;
};

}  // namespace navd::log
