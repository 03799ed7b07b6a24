// SPDX-License-Identifier: Apache-2.0
#include "drivers/kvh/kvh_framer.hpp"

#include <algorithm>
#include <cstring>

#include "drivers/common/crc.hpp"
#include "drivers/kvh/big_endian.hpp"
#include "drivers/kvh/kvh_wire.hpp"

namespace drivers::kvh {
namespace {

constexpr std::uint8_t kSync0 = 0xFE;

// Offset of the next possible header start after position 0 (or size()).
std::size_t next_candidate(std::span<const std::uint8_t> buf) noexcept {
  if (buf.size() <= 1) return buf.size();
  const void* hit = std::memchr(buf.data() + 1, kSync0, buf.size() - 1);
  return hit ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - buf.data()) : buf.size();
}

KvhCandidate bad(std::span<const std::uint8_t> buf, RejectReason why) noexcept {
  return {FrameResult::bad(why, next_candidate(buf)), KvhFrameKind::none};
}

bool prefix_of(std::span<const std::uint8_t> buf, const std::array<std::uint8_t, 4>& h) noexcept {
  const std::size_t n = std::min<std::size_t>(buf.size(), h.size());
  return std::equal(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n), h.begin());
}

KvhCandidate bit_message(std::span<const std::uint8_t> buf, KvhFrameKind kind, std::size_t len,
                         bool verify) noexcept {
  if (buf.size() < len) return {FrameResult::need_more(0), kind};
  if (verify && kvh_bit_checksum(buf.first(len)) != buf[len - 1]) return bad(buf, RejectReason::bad_checksum);
  return {FrameResult::good(len), kind};
}

KvhCandidate data_frame(std::span<const std::uint8_t> buf, std::size_t len) noexcept {
  if (buf.size() < len) return {FrameResult::need_more(0), KvhFrameKind::data};
  const std::uint32_t sent = be::load_u32(buf.data() + len - 4);
  if (Crc32Mpeg2::compute(buf.first(len - 4)) != sent) return bad(buf, RejectReason::bad_checksum);
  return {FrameResult::good(len), KvhFrameKind::data};
}

}  // namespace

KvhCandidate kvh_frame_at(std::span<const std::uint8_t> buf, const KvhConfig& cfg) noexcept {
  if (buf.empty()) return {};
  if (buf[0] != kSync0) return bad(buf, RejectReason::garbage);
  const bool maybe_data = prefix_of(buf, kvh_header(cfg.format));
  const bool maybe_aa = prefix_of(buf, kKvhHeaderBitAA);
  const bool maybe_ab = prefix_of(buf, kKvhHeaderBitAB);
  if (buf.size() < 4) {
    if (maybe_data || maybe_aa || maybe_ab) return {};
    return bad(buf, RejectReason::garbage);
  }
  if (maybe_data) return data_frame(buf, kvh_frame_len(cfg.format));
  if (maybe_aa) return bit_message(buf, KvhFrameKind::bit_aa, kKvhLenBitAA, true);
  if (maybe_ab) return bit_message(buf, KvhFrameKind::bit_ab, kKvhLenBitAB, cfg.verify_bit_ab_checksum);
  return bad(buf, RejectReason::garbage);
}

FrameResult KvhFramer::finish(const KvhCandidate& c, std::span<const std::uint8_t> at) noexcept {
  kind_ = c.kind;
  if (c.result.status == FrameStatus::good) {
    std::memcpy(copy_.data(), at.data(), c.result.consumed);  // survives buf_.discard()
    frame_ = std::span<const std::uint8_t>(copy_.data(), c.result.consumed);
  }
  return c.result;
}

FrameResult KvhFramer::step(std::span<const std::uint8_t> in) noexcept {
  frame_ = {};
  discarded_ = 0;
  if (in.empty()) return FrameResult::need_more(0);
  if (buf_.empty()) {  // fast path: frame in place
    const KvhCandidate c = kvh_frame_at(in, cfg_);
    if (c.result.status == FrameStatus::need_more) {
      buf_.append(in);  // < one frame: always fits
      return FrameResult::need_more(in.size());
    }
    kind_ = c.kind;
    if (c.result.status == FrameStatus::good) frame_ = in.first(c.result.consumed);
    if (c.result.status == FrameStatus::bad) discarded_ = c.result.consumed;
    return c.result;
  }
  // Slow path: complete the buffered tail with bytes from `in`.
  const std::size_t old = buf_.size();
  const std::size_t n = buf_.append(in);
  const KvhCandidate c = kvh_frame_at(buf_.view(), cfg_);
  if (c.result.status == FrameStatus::need_more) return FrameResult::need_more(n);
  FrameResult r = finish(c, buf_.view());
  const std::size_t used = c.result.consumed;
  if (c.result.status == FrameStatus::bad) discarded_ = used;
  if (used > old) {
    // Past the old bytes: give the unused part of `in` back to the caller so
    // the fast path can frame it in place.
    buf_.clear();
    r.consumed = used - old;
  } else {
    buf_.discard(used);
    r.consumed = n;  // > 0: there is always free space on entry
  }
  return r;
}

}  // namespace drivers::kvh
