// SPDX-License-Identifier: Apache-2.0
// Keller pressure transmitters (Series 30 digital, RS-485 "KELLER bus"),
// function 73: read one channel as an IEEE-754 float.
// Source: KELLER "Communication protocol KELLER bus" (S30/S40 series),
// summarised in shared/docs/protocols.md. 9600 8N1, master/slave.
//   request : [addr][73][channel][CRC16 hi][CRC16 lo]                      5 bytes
//   reply   : [addr][73][B3][B2][B1][B0][STAT][CRC16 hi][CRC16 lo]        9 bytes
//   error   : [addr][73 | 0x80][exception code][CRC16 hi][CRC16 lo]       5 bytes
// The value is a big-endian float32 (B3 first). CRC is CRC-16/MODBUS (poly
// 0x8005 reflected, init 0xFFFF) over every preceding byte, sent HIGH byte
// first -- unlike Modbus RTU, which sends the low byte first.
// Channels: 0 CH0, 1 P1 (bar), 2 P2 (bar), 3 T (deg C), 4 TOB1, 5 TOB2 (deg C).
// The reply does not name its channel: the parser is told which channel the
// master asked for (KellerOptions::channel). Whether P1 is absolute (PAA
// types) or gauge (PR types) depends on the transmitter: configure it in
// DepthConfig::pressure_is_absolute.
// Framing on a byte stream: candidates are [addr][73] with 9 bytes or
// [addr][0xC9] with 5 bytes and a matching CRC; on a mismatch the framer
// slides by one byte (resynchronises): a corrupted frame counts once as
// bad_checksum, and the run of bytes skipped to resynchronise once as garbage.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <variant>

#include "drivers/common/frame_buffer.hpp"
#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"
#include "drivers/depth/pressure_depth.hpp"

namespace drivers::depth {

inline constexpr std::uint8_t kKellerReadChannel = 73;

enum class KellerChannel : std::uint8_t { ch0 = 0, p1 = 1, p2 = 2, t = 3, tob1 = 4, tob2 = 5 };

struct KellerOptions {
  KellerChannel channel = KellerChannel::p1;  ///< the channel the master requests
  std::optional<std::uint8_t> address;        ///< accept only this slave (1..250), or any
  DepthConfig depth;
};

struct KellerReading {
  MonoTimeNs t_rx_ns = 0;
  std::uint8_t address = 0;
  KellerChannel channel = KellerChannel::p1;
  float value = 0;                  ///< bar for P1/P2, deg C for T/TOB
  std::uint8_t status = 0;          ///< STAT byte as sent
  std::optional<double> pressure_pa;  ///< P1/P2 only
  std::optional<double> depth_m;      ///< P1/P2 only, from DepthConfig
};

struct KellerException {
  MonoTimeNs t_rx_ns = 0;
  std::uint8_t address = 0;
  std::uint8_t code = 0;
};

using KellerMessage = std::variant<std::monostate, KellerReading, KellerException>;

class KellerParser {
 public:
  explicit KellerParser(KellerOptions opt = {}) noexcept;
  FrameResult step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept;

  template <class F>
  void feed(const RxChunk& chunk, F&& on_message) {
    feed_chunk(*this, chunk, [&] { on_message(message_); });
  }
  void finish() noexcept;
  const KellerMessage& message() const noexcept { return message_; }
  const RejectCounters& counters() const noexcept { return counters_; }

 private:
  /// Tries to take one frame from buf_; returns true if something was decided.
  bool scan(MonoTimeNs t_rx_ns, FrameResult& r, std::size_t consumed) noexcept;

  KellerOptions opt_;
  FrameBuffer<64> buf_;
  KellerMessage message_;
  RejectCounters counters_;
  bool in_garbage_ = false;
};

/// Master request for function 73 (5 bytes).
std::array<std::uint8_t, 5> encode_keller_f73_request(std::uint8_t address, KellerChannel ch) noexcept;
/// Slave reply (9 bytes), for the simulator and tests.
std::array<std::uint8_t, 9> encode_keller_f73_reply(std::uint8_t address, float value, std::uint8_t status) noexcept;

}  // namespace drivers::depth
