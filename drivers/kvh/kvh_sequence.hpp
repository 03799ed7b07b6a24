// SPDX-License-Identifier: Apache-2.0
// 7-bit KVH sequence counter (0..127, wraps): counts samples lost between
// delivered frames. A gap of 128 or more aliases; the clock model must use
// time stamps, not this count alone, to integrate across long outages.
#pragma once
#include <cstdint>

namespace drivers::kvh {

class KvhSequence {
 public:
  /// Returns the number of samples missing before `seq` (0 for the first one).
  std::uint32_t update(std::uint8_t seq) noexcept {
    const std::uint32_t lost = have_ ? static_cast<std::uint32_t>((seq - last_ - 1) & 0x7F) : 0u;
    have_ = true;
    last_ = seq;
    return lost;
  }
  void reset() noexcept { have_ = false; }

 private:
  bool have_ = false;
  std::uint8_t last_ = 0;
};

}  // namespace drivers::kvh

// The daemon's IMU clock tests name it in namespace drivers.
namespace drivers {
using kvh::KvhSequence;
}  // namespace drivers
