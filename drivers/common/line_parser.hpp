// SPDX-License-Identifier: Apache-2.0
// The parser shell shared by navd's protocol parsers.
//
// feed_chunk(): the feed() loop of every parser -- step() over a whole RxChunk
// (the framer contract of README.md: each step consumes > 0 bytes), calling
// on_good() after every good step. A parser's feed() forwards to it with the
// arguments its callback takes (message, line/sentence, ...).
//
// LineParser<Capacity, Message, Decode>: a complete parser for a protocol of
// one text line per message (LineAccumulator framing, then one decode
// function): counts every rejection and every good message, no allocation
// beyond what Decode itself does. Used by the Water Linked (JSON, serial) and
// PD6 parsers, which derive from it only to name it and set LineOptions.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "drivers/common/frame_result.hpp"
#include "drivers/common/line_accumulator.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"

namespace drivers {

/// Runs parser.step() over the whole chunk; on_good() after every good step.
template <class Parser, class F>
void feed_chunk(Parser& parser, const RxChunk& chunk, F&& on_good) {
  auto in = chunk.bytes;
  while (!in.empty()) {
    const FrameResult r = parser.step(in, chunk.t_rx_ns);
    in = in.subspan(r.consumed);
    if (r.status == FrameStatus::good) on_good();
  }
}

template <class Message>
using LineDecodeFn = RejectReason (*)(std::string_view line, MonoTimeNs t_rx_ns, Message& out) noexcept;

template <std::size_t Capacity, class Message, LineDecodeFn<Message> Decode>
class LineParser {
 public:
  explicit LineParser(LineOptions opt) noexcept : lines_(opt) {}

  /// One framing step; on good, message() holds the decoded message.
  FrameResult step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept;

  /// Runs step() over the whole chunk, calling on_message(const Message&,
  /// std::string_view line) for every good message.
  template <class F>
  void feed(const RxChunk& chunk, F&& on_message) {
    feed_chunk(*this, chunk, [&] { on_message(message_, lines_.line()); });
  }

  /// End of the byte stream: counts a truncated last line or trailing garbage.
  void finish() noexcept;

  const Message& message() const noexcept { return message_; }
  const RejectCounters& counters() const noexcept { return counters_; }

 private:
  LineAccumulator<Capacity> lines_;
  Message message_;
  RejectCounters counters_;
};

// step() and finish() are not inline: each protocol's .cpp instantiates its
// parser next to its decode function (`template class LineParser<...>;`) and
// its header declares that instantiation `extern template`.
template <std::size_t Capacity, class Message, LineDecodeFn<Message> Decode>
FrameResult LineParser<Capacity, Message, Decode>::step(std::span<const std::uint8_t> in,
                                                        MonoTimeNs t_rx_ns) noexcept {
  const FrameResult r = lines_.step(in);
  if (r.status == FrameStatus::bad) { counters_.add(r.reason); return r; }
  if (r.status != FrameStatus::good) return r;
  const RejectReason why = Decode(lines_.line(), t_rx_ns, message_);
  if (why != RejectReason::none) {
    counters_.add(why);
    return FrameResult::bad(why, r.consumed);
  }
  counters_.add_good();
  return r;
}

template <std::size_t Capacity, class Message, LineDecodeFn<Message> Decode>
void LineParser<Capacity, Message, Decode>::finish() noexcept {
  const RejectReason r = lines_.end_of_stream();
  if (r != RejectReason::none) counters_.add(r);
}

}  // namespace drivers
