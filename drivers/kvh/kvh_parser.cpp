#include "drivers/kvh/kvh_parser.hpp"

#include <algorithm>

#include "drivers/kvh/kvh_convert.hpp"
#include "drivers/kvh/kvh_wire.hpp"

namespace drivers {

void KvhParser::reset() noexcept {
  framer_.reset();
  hunting_ = false;
  seq_.reset();
}

void KvhParser::finish(KvhSink& sink) {
  if (framer_.buffered() > 0) {
    stats_.bytes_skipped += framer_.buffered();
    reject(RejectReason::bad_length, sink);
  }
  framer_.reset();
  hunting_ = false;
}

void KvhParser::feed(std::span<const std::uint8_t> chunk, std::int64_t t_rx_ns, KvhSink& sink) {
  stats_.bytes_in += chunk.size();
  while (!chunk.empty()) {
    const FrameResult r = framer_.step(chunk);
    if (r.status == FrameStatus::bad) {
      stats_.bytes_skipped += framer_.discarded();
      // A bad checksum is its own event; a run of header-less bytes counts once.
      if (r.reason != RejectReason::garbage || !hunting_) reject(r.reason, sink);
      hunting_ = true;
    } else if (r.status == FrameStatus::good) {
      hunting_ = false;
      deliver(framer_.frame(), framer_.kind(), t_rx_ns, sink);
    }
    chunk = chunk.subspan(r.consumed);
  }
}

void KvhParser::deliver(std::span<const std::uint8_t> frame, KvhFrameKind kind, std::int64_t t_rx_ns,
                        KvhSink& sink) {
  if (kind != KvhFrameKind::data) {
    KvhBitMessage m;
    m.t_rx_ns = t_rx_ns;
    m.kind = kind == KvhFrameKind::bit_aa ? KvhBitKind::aa : KvhBitKind::ab;
    m.length = static_cast<std::uint8_t>(frame.size());
    std::copy(frame.begin(), frame.end(), m.bytes.begin());
    ++stats_.bit_messages;
    stats_.rejects.add(RejectReason::unsupported);  // recognised, never data
    sink.on_bit(m);
    return;
  }
  KvhSample s;
  if (auto why = kvh_to_si(kvh_decode_fields(frame, config().format), config(), s)) {
    reject(*why, sink);  // the sample is lost: the next delivered one reports the gap
    return;
  }
  s.t_rx_ns = t_rx_ns;
  s.lost_before = seq_.update(s.raw.seq);
  if (s.lost_before) {
    ++stats_.sequence_gaps;
    stats_.lost_samples += s.lost_before;
  }
  ++stats_.samples;
  stats_.rejects.add_good();
  sink.on_sample(s);
}

void KvhParser::reject(RejectReason why, KvhSink& sink) {
  stats_.rejects.add(why);
  sink.on_reject(why);
}

}  // namespace drivers
