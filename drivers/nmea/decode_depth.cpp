// Depth sounder sentences DBT and DPT (NMEA 0183 v4.11; usual talkers SD, YX,
// but any talker is accepted). DBT repeats one depth in feet, metres and
// fathoms: the metres field is used when present, else feet, else fathoms.
// DPT's offset is + to the waterline, - to the keel (depth below transducer
// stays unoffset here; the consumer applies the offset it trusts).
#include "drivers/nmea/decode.hpp"

namespace drivers::nmea {

RejectReason decode_dbt(const Sentence& s, Dbt& out) noexcept {
  if (s.field_count < 6) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  std::optional<double> ft, m, fa;
  for (auto [f, v] : {std::pair{0, &ft}, std::pair{2, &m}, std::pair{4, &fa}}) {
    const RejectReason r = opt_decimal(s.field(static_cast<std::size_t>(f)), *v);
    if (r != RejectReason::none) return r;
  }
  out.depth_m.reset();
  if (m) out.depth_m = *m;
  else if (ft) out.depth_m = *ft * kFootToM;
  else if (fa) out.depth_m = *fa * kFathomToM;
  return check_range(out.depth_m, 0.0, kMaxDepthM);
}

RejectReason decode_dpt(const Sentence& s, Dpt& out) noexcept {
  if (s.field_count < 2) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  for (auto [f, v] : {std::pair{0, &out.depth_m}, std::pair{1, &out.offset_m},
                      std::pair{2, &out.max_range_m}}) {
    const RejectReason r = opt_decimal(s.field(static_cast<std::size_t>(f)), *v);
    if (r != RejectReason::none) return r;
  }
  if (check_range(out.depth_m, 0.0, kMaxDepthM) != RejectReason::none ||
      check_range(out.offset_m, -100.0, 100.0) != RejectReason::none ||
      check_range(out.max_range_m, 0.0, kMaxDepthM) != RejectReason::none)
    return RejectReason::implausible_value;
  return RejectReason::none;
}

}  // namespace drivers::nmea
