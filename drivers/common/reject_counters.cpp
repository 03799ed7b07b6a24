// SPDX-License-Identifier: Apache-2.0
#include "drivers/common/reject_counters.hpp"

namespace drivers {

std::string_view reject_reason_name(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::none: return "none";
    case RejectReason::bad_checksum: return "bad_checksum";
    case RejectReason::missing_checksum: return "missing_checksum";
    case RejectReason::bad_length: return "bad_length";
    case RejectReason::malformed: return "malformed";
    case RejectReason::implausible_value: return "implausible_value";
    case RejectReason::unknown_sentence: return "unknown_sentence";
    case RejectReason::garbage: return "garbage";
    case RejectReason::unsupported: return "unsupported";
    case RejectReason::count_: break;
  }
  return "invalid";
}

std::uint64_t RejectCounters::total_rejected() const noexcept {
  std::uint64_t s = 0;
  for (std::size_t i = 1; i < kRejectReasonCount; ++i) s += counts_[i];
  return s;
}

void RejectCounters::merge(const RejectCounters& o) noexcept {
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) counts_[i] += o.counts_[i];
  good_ += o.good_;
}

}  // namespace drivers
