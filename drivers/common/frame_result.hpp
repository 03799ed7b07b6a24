// SPDX-License-Identifier: Apache-2.0
// FrameResult: what one step of a framer over a byte span returns.
// See drivers/common/README.md for the framer contract.
#pragma once

#include <cstddef>
#include <cstdint>

namespace drivers {

enum class FrameStatus : std::uint8_t {
  good,       ///< a complete, validated frame/message is available
  bad,        ///< something was discarded; `reason` says why
  need_more,  ///< every byte given was absorbed; feed the next chunk
};

/// Why a framer or parser threw bytes or a message away. Append new reasons
/// before `count_`; names live in reject_counters.cpp (keep them in step).
enum class RejectReason : std::uint8_t {
  none = 0,
  bad_checksum,       ///< checksum/CRC present and wrong
  missing_checksum,   ///< protocol requires a checksum and there is none
  bad_length,         ///< frame too long/short, or overflowed the buffer
  malformed,          ///< wrong field count, non-numeric text, bad syntax
  implausible_value,  ///< NaN/inf/out-of-range value (lat 91, DVL 40 m/s)
  unknown_sentence,   ///< well-formed but not a message type we decode
  garbage,            ///< bytes outside any frame, skipped to resynchronise
  unsupported,        ///< recognised but deliberately not decoded (e.g. BIT)
  count_
};

inline constexpr std::size_t kRejectReasonCount =
    static_cast<std::size_t>(RejectReason::count_);

struct FrameResult {
  FrameStatus status = FrameStatus::need_more;
  RejectReason reason = RejectReason::none;
  std::size_t consumed = 0;  ///< bytes of the input span used by this step

  static constexpr FrameResult good(std::size_t n) {
    return {FrameStatus::good, RejectReason::none, n};
  }
  static constexpr FrameResult bad(RejectReason r, std::size_t n) {
    return {FrameStatus::bad, r, n};
  }
  static constexpr FrameResult need_more(std::size_t n) {
    return {FrameStatus::need_more, RejectReason::none, n};
  }
};

}  // namespace drivers
