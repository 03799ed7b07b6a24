// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 framer (drivers/common framer contract: FrameResult per step).
// kvh_frame_at() is the pure core: it looks at one candidate at the start of a
// span, never reads past it, never allocates. Resync rule: a bad candidate is
// skipped only up to the next 0xFE after its first byte, so a false header
// inside data cannot swallow the real frame behind it. Known limit: the AB
// BIT message has no documented checksum, so (unless verify_bit_ab_checksum)
// a false "FE 81 00 AB" met while resynchronising consumes 13 bytes and can
// cost the one data frame that starts inside them.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/common/frame_buffer.hpp"
#include "drivers/common/frame_result.hpp"
#include "drivers/kvh/kvh_types.hpp"

namespace drivers::kvh {

enum class KvhFrameKind : std::uint8_t { none, data, bit_aa, bit_ab };

struct KvhCandidate {
  FrameResult result;  // need_more here has consumed == 0 (nothing decided)
  KvhFrameKind kind = KvhFrameKind::none;
};

/// Examines `buf` from its first byte. Only the configured data format is
/// accepted; BIT messages are always recognised.
KvhCandidate kvh_frame_at(std::span<const std::uint8_t> buf, const KvhConfig& cfg) noexcept;

/// Stateful framer over arbitrary chunks: step() consumes > 0 bytes of a
/// non-empty span; after a good step frame()/kind() describe the message
/// (valid until the next step). Frames wholly inside the caller's span are
/// returned in place; only an incomplete tail is copied into a small buffer.
class KvhFramer {
 public:
  explicit KvhFramer(const KvhConfig& cfg = {}) : cfg_(cfg) {}

  FrameResult step(std::span<const std::uint8_t> in) noexcept;
  std::span<const std::uint8_t> frame() const noexcept { return frame_; }
  KvhFrameKind kind() const noexcept { return kind_; }
  /// Bytes thrown away by the last bad step (not the same as its `consumed`
  /// when buffered bytes were involved).
  std::size_t discarded() const noexcept { return discarded_; }
  const KvhConfig& config() const noexcept { return cfg_; }
  std::size_t buffered() const noexcept { return buf_.size(); }
  void reset() noexcept { buf_.clear(); frame_ = {}; discarded_ = 0; }

 private:
  FrameResult finish(const KvhCandidate& c, std::span<const std::uint8_t> at) noexcept;

  KvhConfig cfg_;
  FrameBuffer<2 * kKvhMaxFrameLen> buf_;
  std::array<std::uint8_t, kKvhMaxFrameLen> copy_{};
  std::span<const std::uint8_t> frame_;
  KvhFrameKind kind_ = KvhFrameKind::none;
  std::size_t discarded_ = 0;
};

}  // namespace drivers::kvh
