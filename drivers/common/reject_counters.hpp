// SPDX-License-Identifier: Apache-2.0
// RejectCounters: per-reason counters of what a framer/parser rejected,
// plus a count of good messages. Plain data, no allocation, no locking
// (owned by the one thread that runs the parser).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "drivers/common/frame_result.hpp"

namespace drivers {

/// Stable snake_case name of a reason ("bad_checksum", ...); used as JSON key.
std::string_view reject_reason_name(RejectReason r) noexcept;

class RejectCounters {
 public:
  void add(RejectReason r, std::uint64_t n = 1) noexcept {
    const auto i = static_cast<std::size_t>(r);
    if (i < kRejectReasonCount) counts_[i] += n;
  }
  void add_good(std::uint64_t n = 1) noexcept { good_ += n; }

  std::uint64_t count(RejectReason r) const noexcept {
    const auto i = static_cast<std::size_t>(r);
    return i < kRejectReasonCount ? counts_[i] : 0;
  }
  std::uint64_t good() const noexcept { return good_; }
  /// Sum over every reason except `none`.
  std::uint64_t total_rejected() const noexcept;

  /// Adds another set of counters into this one.
  void merge(const RejectCounters& o) noexcept;
  void clear() noexcept { *this = RejectCounters{}; }

  /// Calls f(name, count) for every reason except `none`, in enum order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 1; i < kRejectReasonCount; ++i)
      f(reject_reason_name(static_cast<RejectReason>(i)), counts_[i]);
  }

 private:
  std::array<std::uint64_t, kRejectReasonCount> counts_{};
  std::uint64_t good_ = 0;
};

}  // namespace drivers
