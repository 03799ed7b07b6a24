// SPDX-License-Identifier: Apache-2.0
// Valeport altimeter/pressure sentence $PRVAT and depth sounder DBT/DPT on
// one NMEA 0183 stream (drivers/nmea splitter and checksum).
// Format (protocols.md; Valeport VA500-style output):
//     $PRVAT,<altitude>,M,<pressure>,dBar*hh
// altitude above the bottom (m) and pressure (dbar). An empty field means no
// value. Plausibility: altitude 0..1000 m, pressure 0..1200 bar absolute,
// NaN/inf refused by the decimal parser. Depth is computed from the pressure
// with the configured DepthConfig (see pressure_depth.hpp).
#pragma once

#include <optional>
#include <variant>

#include "drivers/depth/pressure_depth.hpp"
#include "drivers/nmea/parser.hpp"

namespace drivers::depth {

struct Prvat {
  MonoTimeNs t_rx_ns = 0;
  std::optional<double> altitude_m;    ///< above the bottom
  std::optional<double> pressure_pa;   ///< as sent (dbar -> Pa)
  std::optional<double> depth_m;       ///< from pressure_pa and the config
};

using DepthMessage = std::variant<std::monostate, Prvat, nmea::Dbt, nmea::Dpt>;

/// Decodes a split sentence whose formatter is "PRVAT".
RejectReason decode_prvat(const nmea::Sentence& s, MonoTimeNs t_rx_ns, const DepthConfig& c,
                          Prvat& out) noexcept;

/// Encoder (simulator, tests): "$PRVAT,a.aa,M,p.pppp,dBar*hh\r\n".
std::string encode_prvat(const Prvat& m);

class DepthParser {
 public:
  explicit DepthParser(DepthConfig cfg = {}, nmea::NmeaOptions opt = {}) noexcept;

  FrameResult step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept;

  template <class F>
  void feed(const RxChunk& chunk, F&& on_message) {
    feed_chunk(*this, chunk, [&] { on_message(message_, nmea_.sentence()); });
  }
  void finish() noexcept;

  const DepthMessage& message() const noexcept { return message_; }
  const RejectCounters& counters() const noexcept { return counters_; }

 private:
  nmea::NmeaParser nmea_;
  DepthConfig cfg_;
  DepthMessage message_;
  RejectCounters counters_;
};

}  // namespace drivers::depth
