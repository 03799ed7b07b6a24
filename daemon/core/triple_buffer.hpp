// SPDX-License-Identifier: Apache-2.0
// Latest-value channel from one writer thread to one reader thread (the navigation thread's
// published snapshot): three slots, the writer fills its back slot and swaps it with the middle
// one; the reader swaps the middle one with its front slot when a newer value is there. Neither
// side ever waits for the other, and the reader always sees a complete value.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>

namespace navd {

template <class T>
class TripleBuffer {
 public:
  /// Writer: the slot to fill.
  T& back() { return slots_[back_]; }
  /// Writer: make back() the latest value.
  void publish() {
    const std::uint8_t prev = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = prev & kIndex;
  }

  /// Reader: fetch the latest value if one was published since the last call; true if so.
  bool update() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t prev = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = prev & kIndex;
    return true;
  }
  /// Reader: the value fetched by the last update().
  const T& front() const { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;                 // writer's
  std::atomic<std::uint8_t> middle_{1};   // shared: index | fresh flag
  std::uint8_t front_ = 2;                // reader's
};

}  // namespace navd
