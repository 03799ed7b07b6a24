// SPDX-License-Identifier: Apache-2.0
#include "drivers/depth/prvat.hpp"

#include <fmt/format.h>

#include "drivers/nmea/decode.hpp"

namespace drivers::depth {

RejectReason decode_prvat(const nmea::Sentence& s, MonoTimeNs t_rx_ns, const DepthConfig& c,
                          Prvat& out) noexcept {
  if (s.field_count != 4) return RejectReason::malformed;
  if ((!s.field(1).empty() && s.field(1) != "M") || (!s.field(3).empty() && s.field(3) != "dBar"))
    return RejectReason::malformed;
  out = Prvat{};
  out.t_rx_ns = t_rx_ns;
  std::optional<double> dbar;
  if (nmea::opt_decimal(s.field(0), out.altitude_m) != RejectReason::none ||
      nmea::opt_decimal(s.field(2), dbar) != RejectReason::none)
    return RejectReason::malformed;
  if (nmea::check_range(out.altitude_m, 0.0, 1000.0) != RejectReason::none ||
      nmea::check_range(dbar, 0.0, 12000.0) != RejectReason::none)
    return RejectReason::implausible_value;
  if (dbar) {
    out.pressure_pa = *dbar * kPaPerDbar;
    out.depth_m = depth_from_pressure_m(*out.pressure_pa, c);
  }
  return RejectReason::none;
}

std::string encode_prvat(const Prvat& m) {
  const std::string body = fmt::format(
      "PRVAT,{},M,{},dBar", m.altitude_m ? fmt::format("{:.2f}", *m.altitude_m) : std::string(),
      m.pressure_pa ? fmt::format("{:.4f}", *m.pressure_pa / kPaPerDbar) : std::string());
  return fmt::format("${}*{:02X}\r\n", body, nmea::checksum(body));
}

DepthParser::DepthParser(DepthConfig cfg, nmea::NmeaOptions opt) noexcept
    : nmea_([&] { opt.pass_unknown = true; return opt; }()), cfg_(cfg) {}

FrameResult DepthParser::step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept {
  const FrameResult r = nmea_.step(in, t_rx_ns);
  if (r.status == FrameStatus::bad) { counters_.add(r.reason); return r; }
  if (r.status != FrameStatus::good) return r;
  RejectReason why = RejectReason::none;
  const nmea::Message& m = nmea_.message();
  if (const auto* dbt = std::get_if<nmea::Dbt>(&m)) {
    message_ = *dbt;
  } else if (const auto* dpt = std::get_if<nmea::Dpt>(&m)) {
    message_ = *dpt;
  } else if (std::holds_alternative<nmea::Other>(m) && nmea_.sentence().formatter == "PRVAT") {
    why = decode_prvat(nmea_.sentence(), t_rx_ns, cfg_, message_.emplace<Prvat>());
  } else {
    why = RejectReason::unknown_sentence;  // GNSS sentences etc. on a depth port
  }
  if (why != RejectReason::none) {
    counters_.add(why);
    return FrameResult::bad(why, r.consumed);
  }
  counters_.add_good();
  return r;
}

void DepthParser::finish() noexcept {
  // Carry over what the NMEA layer counts at end of stream (truncated tail).
  const RejectCounters before = nmea_.counters();
  nmea_.finish();
  for (std::size_t i = 1; i < kRejectReasonCount; ++i) {
    const auto r = static_cast<RejectReason>(i);
    counters_.add(r, nmea_.counters().count(r) - before.count(r));
  }
}

}  // namespace drivers::depth
