// Streaming KVH parser: chunks in (any boundaries), samples and BIT messages out.
// KvhFramer does the framing; this adds decoding, SI conversion, sequence-gap
// accounting and counters. No allocation after construction.
#pragma once
#include <cstdint>
#include <span>

#include "drivers/common/frame_result.hpp"
#include "drivers/kvh/kvh_framer.hpp"
#include "drivers/kvh/kvh_sequence.hpp"
#include "drivers/kvh/kvh_types.hpp"

namespace drivers {

/// Receives parser output on the caller's thread, synchronously inside feed().
class KvhSink {
 public:
  virtual ~KvhSink() = default;
  virtual void on_sample(const KvhSample& s) = 0;
  virtual void on_bit(const KvhBitMessage& /*m*/) {}
  virtual void on_reject(RejectReason /*why*/) {}
};

class KvhParser {
 public:
  explicit KvhParser(const KvhConfig& cfg = {}) : framer_(cfg) {}

  /// Parses `chunk`, stamped `t_rx_ns` (a frame completed by this chunk gets
  /// this stamp), calling `sink` for every message found.
  void feed(std::span<const std::uint8_t> chunk, std::int64_t t_rx_ns, KvhSink& sink);

  /// End of stream: a buffered, incomplete frame is counted as bad_length.
  void finish(KvhSink& sink);

  const KvhStats& stats() const noexcept { return stats_; }
  const KvhConfig& config() const noexcept { return framer_.config(); }
  /// Drops buffered bytes and the sequence history (e.g. after a reconnect).
  void reset() noexcept;

 private:
  void deliver(std::span<const std::uint8_t> frame, KvhFrameKind kind, std::int64_t t_rx_ns, KvhSink& sink);
  void reject(RejectReason why, KvhSink& sink);

  KvhFramer framer_;
  KvhSequence seq_;
  KvhStats stats_;
  bool hunting_ = false;  // inside a run of skipped bytes (counted once as garbage)
};

}  // namespace drivers
