// SPDX-License-Identifier: Apache-2.0
#include "drivers/kvh/kvh_parser.hpp"

#include <algorithm>

#include "drivers/kvh/kvh_convert.hpp"
#include "drivers/kvh/kvh_wire.hpp"

namespace drivers::kvh {

void KvhParser::reset() noexcept {
  framer_.reset();
  hunting_ = false;
  seq_.reset();
  message_ = std::monostate{};
}

void KvhParser::finish() noexcept {
  if (framer_.buffered() > 0) {
    stats_.bytes_skipped += framer_.buffered();
    stats_.rejects.add(RejectReason::bad_length);
  }
  framer_.reset();
  hunting_ = false;
}

FrameResult KvhParser::step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept {
  const FrameResult r = framer_.step(in);
  stats_.bytes_in += r.consumed;
  if (r.status == FrameStatus::bad) {
    stats_.bytes_skipped += framer_.discarded();
    // A bad checksum is its own event; a run of header-less bytes counts once.
    if (r.reason != RejectReason::garbage || !hunting_) stats_.rejects.add(r.reason);
    hunting_ = true;
    return r;
  }
  if (r.status != FrameStatus::good) return r;
  hunting_ = false;
  const RejectReason why = deliver(framer_.frame(), framer_.kind(), t_rx_ns);
  if (why == RejectReason::none) return r;
  stats_.rejects.add(why);  // the sample is lost: the next delivered one reports the gap
  return FrameResult::bad(why, r.consumed);
}

RejectReason KvhParser::deliver(std::span<const std::uint8_t> frame, KvhFrameKind kind, MonoTimeNs t_rx_ns) noexcept {
  if (kind != KvhFrameKind::data) {
    KvhBitMessage& m = message_.emplace<KvhBitMessage>();
    m.t_rx_ns = t_rx_ns;
    m.kind = kind == KvhFrameKind::bit_aa ? KvhBitKind::aa : KvhBitKind::ab;
    m.length = static_cast<std::uint8_t>(frame.size());
    std::copy(frame.begin(), frame.end(), m.bytes.begin());
    ++stats_.bit_messages;
    stats_.rejects.add(RejectReason::unsupported);  // recognised, never data
    return RejectReason::none;
  }
  KvhSample& s = message_.emplace<KvhSample>();
  const RejectReason why = kvh_to_si(kvh_decode_fields(frame, config().format), config(), s);
  if (why != RejectReason::none) {
    message_ = std::monostate{};
    return why;
  }
  s.t_rx_ns = t_rx_ns;
  s.lost_before = seq_.update(s.raw.seq);
  if (s.lost_before) {
    ++stats_.sequence_gaps;
    stats_.lost_samples += s.lost_before;
  }
  ++stats_.samples;
  stats_.rejects.add_good();
  return RejectReason::none;
}

}  // namespace drivers::kvh
