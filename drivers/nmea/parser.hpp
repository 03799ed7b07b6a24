// SPDX-License-Identifier: Apache-2.0
// NmeaParser: bytes -> checked sentences -> typed messages, for one stream.
//
// Framing: LineAccumulator with start characters "$!" and restart-on-start,
// so a sentence cut short by another one injected into it (seen in practice,
// e.g. gpsd's isync.log capture) loses only the cut one. Anything outside a
// sentence is counted once per run as garbage. Works on arbitrary chunk
// boundaries; no allocation; the message and the sentence views stay valid
// until the next step().
//
// Counting: the parser counts every rejection itself (counters()), and every
// good message (counters().good()). A sentence that checks but is not decoded
// here is unknown_sentence -- unless NmeaOptions::pass_unknown is set, in which
// case step() returns good with an `Other` message and the caller (e.g. a
// proprietary-sentence decoder such as drivers/depth's $PRVAT) decides and
// counts.
#pragma once

#include <span>

#include "drivers/common/line_accumulator.hpp"
#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"
#include "drivers/nmea/decode.hpp"
#include "drivers/nmea/field_counters.hpp"
#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::nmea {

struct NmeaOptions {
  ChecksumPolicy checksum = ChecksumPolicy::require;
  bool pass_unknown = false;
};

class NmeaParser {
 public:
  explicit NmeaParser(NmeaOptions opt = {}) noexcept;

  /// One framing step; on good, message() and sentence() hold the result.
  FrameResult step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept;

  /// Runs step() over the whole chunk, calling on_message(const Message&,
  /// const Sentence&) for every good message.
  template <class F>
  void feed(const RxChunk& chunk, F&& on_message) {
    feed_chunk(*this, chunk, [&] { on_message(message_, sentence_); });
  }

  /// End of the byte stream: counts a truncated last sentence or trailing garbage.
  void finish() noexcept;

  const Message& message() const noexcept { return message_; }
  const Sentence& sentence() const noexcept { return sentence_; }
  const RejectCounters& counters() const noexcept { return counters_; }
  RejectCounters& counters() noexcept { return counters_; }
  /// Optional fields of decoded sentences that were dropped, by field and reason.
  const FieldCounters& field_counters() const noexcept { return fields_; }

 private:
  // +1: the accumulator holds the line without LF but with a possible CR.
  LineAccumulator<kMaxSentenceLength + 1> lines_;
  NmeaOptions opt_;
  Sentence sentence_;
  Message message_;
  RejectCounters counters_;
  FieldCounters fields_;
};

}  // namespace drivers::nmea
