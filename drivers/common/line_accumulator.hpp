// SPDX-License-Identifier: Apache-2.0
// LineAccumulator<Capacity>: a fixed-capacity framer for text-line protocols
// (NMEA 0183, Water Linked JSON/wrz, RDI PD6, Valeport).
//
// - A line ends at LF; trailing CRs are stripped (receivers exist that send
//   CR CR LF, e.g. gpsd's telit-pls83-w.log capture). Lines of only CR/LF are
//   skipped silently (not garbage).
// - Optional start characters (e.g. "$!" for NMEA, ":" for PD6, "{w" for Water
//   Linked): bytes before a start character are garbage, skipped and counted
//   once per run when the run ends. With `restart_on_start`, a start character
//   inside a line abandons the partial line (reported as garbage) and begins a
//   new one there -- how a receiver that truncates a sentence mid-way and
//   starts the next one is resynchronised.
// - Optionally (cr_terminates) a lone CR ends a line too; the LF of a CR LF
//   pair then reads as an empty line and is skipped.
// - A line longer than Capacity is reported once as bad_length, and the rest
//   of it is skipped up to the next LF (or start character if restarting).
// - Works on arbitrary chunk boundaries, never allocates, never reads outside
//   the span given; line() stays valid until the next step()/reset().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

#include "drivers/common/frame_result.hpp"

namespace drivers {

struct LineOptions {
  std::string_view start_chars{};  ///< empty: any non-CR/LF byte starts a line
  bool restart_on_start = false;   ///< a start char inside a line starts anew
  bool cr_terminates = false;      ///< a lone CR also ends a line (Water Linked serial)
};

template <std::size_t Capacity>
class LineAccumulator {
  static_assert(Capacity >= 8, "LineAccumulator capacity too small");

 public:
  explicit LineAccumulator(LineOptions opt = {}) noexcept {
    for (char c : opt.start_chars) is_start_[static_cast<unsigned char>(c)] = true;
    any_start_ = opt.start_chars.empty();
    restart_ = opt.restart_on_start && !any_start_;
    cr_ends_ = opt.cr_terminates;
  }

  /// One framing step over `in`. Returns good when line() holds a complete
  /// line, bad (garbage / bad_length) when bytes were thrown away, need_more
  /// when all of `in` was absorbed. consumed > 0 whenever `in` is non-empty.
  FrameResult step(std::span<const std::uint8_t> in) noexcept {
    if (state_ == State::complete) { len_ = 0; state_ = State::hunting; }
    std::size_t i = 0;
    const std::size_t n = in.size();
    while (i < n) {
      const std::uint8_t b = in[i];
      switch (state_) {
        case State::hunting:
          if (b == '\n' || b == '\r') { ++i; break; }
          if (any_start_ || is_start_[b]) {
            state_ = State::in_line;
            buf_[0] = static_cast<char>(b);
            len_ = 1;
            ++i;
            if (skipped_) {  // report the garbage run; the new line has begun
              skipped_ = false;
              return FrameResult::bad(RejectReason::garbage, i);
            }
            break;
          }
          skipped_ = true;
          ++i;
          break;
        case State::in_line: {
          if (b == '\n' || (cr_ends_ && b == '\r')) {
            ++i;
            while (len_ > 0 && buf_[len_ - 1] == '\r') --len_;
            state_ = State::complete;
            return FrameResult::good(i);
          }
          if (restart_ && is_start_[b]) {  // abandon the partial line
            buf_[0] = static_cast<char>(b);
            len_ = 1;
            return FrameResult::bad(RejectReason::garbage, i + 1);
          }
          if (len_ == Capacity) {  // this byte is part of the over-long line: drop it too
            len_ = 0;
            state_ = State::skipping;
            return FrameResult::bad(RejectReason::bad_length, i + 1);
          }
          buf_[len_++] = static_cast<char>(b);
          ++i;
          break;
        }
        case State::skipping:
          if (b == '\n' || (cr_ends_ && b == '\r')) { state_ = State::hunting; ++i; break; }
          if (restart_ && is_start_[b]) { state_ = State::hunting; break; }
          ++i;
          break;
        case State::complete:  // unreachable: handled on entry
          state_ = State::hunting;
          len_ = 0;
          break;
      }
    }
    return FrameResult::need_more(i);
  }

  /// The last complete line (without CR LF), valid after a good step.
  std::string_view line() const noexcept {
    return state_ == State::complete ? std::string_view(buf_.data(), len_)
                                     : std::string_view{};
  }

  /// Bytes of an unfinished line currently held.
  std::size_t pending() const noexcept {
    return state_ == State::in_line ? len_ : 0;
  }

  /// At end of stream: what is left over (a truncated line -> bad_length,
  /// an unreported garbage run -> garbage, else none). Then resets.
  RejectReason end_of_stream() noexcept {
    RejectReason r = RejectReason::none;
    if (state_ == State::in_line && len_ > 0) r = RejectReason::bad_length;
    else if (skipped_) r = RejectReason::garbage;
    reset();
    return r;
  }

  void reset() noexcept {
    len_ = 0;
    state_ = State::hunting;
    skipped_ = false;
  }

  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  enum class State : std::uint8_t { hunting, in_line, skipping, complete };

  std::array<char, Capacity> buf_{};
  std::array<bool, 256> is_start_{};
  std::size_t len_ = 0;
  State state_ = State::hunting;
  bool any_start_ = true;
  bool restart_ = false;
  bool cr_ends_ = false;
  bool skipped_ = false;
};

}  // namespace drivers
