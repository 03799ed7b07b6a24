// SPDX-License-Identifier: Apache-2.0
// Streaming KVH parser: chunks in (any boundaries), samples and BIT messages
// out, with the interface of every drivers parser (drivers/common/README.md):
// step() / feed() / finish() / message() / counters().
// KvhFramer does the framing; this adds decoding, SI conversion, sequence-gap
// accounting and counters. No allocation after construction.
//
// Counting: counters().good() counts delivered samples. A BIT message is a
// good step (message() holds it, feed() passes it on) but is counted as
// `unsupported`, never as good: it is recognised and reported, not data.
// A run of header-less bytes is counted once as garbage, although every step
// that skips some of it returns bad.
#pragma once
#include <cstdint>
#include <span>

#include "drivers/common/frame_result.hpp"
#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"
#include "drivers/kvh/kvh_framer.hpp"
#include "drivers/kvh/kvh_sequence.hpp"
#include "drivers/kvh/kvh_types.hpp"

namespace drivers::kvh {

class KvhParser {
 public:
  explicit KvhParser(const KvhConfig& cfg = {}) noexcept : framer_(cfg) {}

  /// One framing step over `in`, received at `t_rx_ns` (a frame completed by
  /// these bytes gets this stamp); on good, message() holds a sample or a BIT message.
  FrameResult step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept;

  /// Runs step() over the whole chunk, calling on_message(const KvhMessage&)
  /// for every good step.
  template <class F>
  void feed(const RxChunk& chunk, F&& on_message) {
    feed_chunk(*this, chunk, [&] { on_message(message_); });
  }

  /// End of stream: a buffered, incomplete frame is counted as bad_length.
  /// The sequence history stays (reset() drops it).
  void finish() noexcept;

  const KvhMessage& message() const noexcept { return message_; }
  const RejectCounters& counters() const noexcept { return stats_.rejects; }
  /// counters() plus samples, BIT messages, bytes and sequence gaps.
  const KvhStats& stats() const noexcept { return stats_; }
  const KvhConfig& config() const noexcept { return framer_.config(); }
  /// Drops buffered bytes and the sequence history (e.g. after a reconnect).
  void reset() noexcept;

 private:
  /// Decodes the frame of a good framing step into message_; returns why it is rejected, or none.
  RejectReason deliver(std::span<const std::uint8_t> frame, KvhFrameKind kind, MonoTimeNs t_rx_ns) noexcept;

  KvhFramer framer_;
  KvhSequence seq_;
  KvhStats stats_;
  KvhMessage message_;
  bool hunting_ = false;  // inside a run of skipped bytes (counted once as garbage)
};

}  // namespace drivers::kvh
