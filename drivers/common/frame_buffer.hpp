// SPDX-License-Identifier: Apache-2.0
// FrameBuffer<Capacity>: fixed-capacity byte buffer for binary framers
// (e.g. KVH 1750): append what fits from a chunk, inspect view(), and
// discard() a prefix once a frame was taken or garbage skipped. No allocation;
// discard() moves the remaining bytes to the front (frames are small).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace drivers {

template <std::size_t Capacity>
class FrameBuffer {
 public:
  /// Copies as many bytes of `in` as fit; returns how many were taken.
  std::size_t append(std::span<const std::uint8_t> in) noexcept {
    const std::size_t n = std::min(in.size(), Capacity - len_);
    if (n != 0) std::memcpy(buf_.data() + len_, in.data(), n);
    len_ += n;
    return n;
  }

  std::span<const std::uint8_t> view() const noexcept { return {buf_.data(), len_}; }

  /// Drops the first n bytes (n is clamped to size()).
  void discard(std::size_t n) noexcept {
    n = std::min(n, len_);
    if (n != 0 && n != len_) std::memmove(buf_.data(), buf_.data() + n, len_ - n);
    len_ -= n;
  }

  void clear() noexcept { len_ = 0; }
  std::size_t size() const noexcept { return len_; }
  bool empty() const noexcept { return len_ == 0; }
  std::size_t free_space() const noexcept { return Capacity - len_; }
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  std::array<std::uint8_t, Capacity> buf_{};
  std::size_t len_ = 0;
};

}  // namespace drivers
