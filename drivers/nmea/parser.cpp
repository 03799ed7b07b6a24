// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/parser.hpp"

namespace drivers::nmea {

NmeaParser::NmeaParser(NmeaOptions opt) noexcept
    : lines_(LineOptions{"$!", true}), opt_(opt) {}

FrameResult NmeaParser::step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept {
  FrameResult r = lines_.step(in);
  if (r.status == FrameStatus::bad) {
    counters_.add(r.reason);
    return r;
  }
  if (r.status != FrameStatus::good) return r;

  RejectReason why = split_sentence(lines_.line(), opt_.checksum, sentence_);
  if (why == RejectReason::none) {
    if (sentence_.too_many_fields) why = RejectReason::bad_length;
    else why = decode(sentence_, t_rx_ns, message_, fields_);
  }
  if (why == RejectReason::unknown_sentence && opt_.pass_unknown) {
    message_.emplace<Other>().t_rx_ns = t_rx_ns;
    return r;
  }
  if (why != RejectReason::none) {
    counters_.add(why);
    return FrameResult::bad(why, r.consumed);
  }
  counters_.add_good();
  return r;
}

void NmeaParser::finish() noexcept {
  const RejectReason r = lines_.end_of_stream();
  if (r != RejectReason::none) counters_.add(r);
}

}  // namespace drivers::nmea
