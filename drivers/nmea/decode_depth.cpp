// SPDX-License-Identifier: Apache-2.0
// Depth sounder sentences DBT and DPT (NMEA 0183 v4.11; usual talkers SD, YX,
// but any talker is accepted). DBT repeats one depth in feet, metres and
// fathoms: the metres field is used when present, else feet, else fathoms.
// DPT's offset is + to the waterline, - to the keel (depth below transducer
// stays unoffset here; the consumer applies the offset it trusts).
#include "drivers/nmea/decode.hpp"
#include "drivers/nmea/field_reader.hpp"

namespace drivers::nmea {

RejectReason decode_dbt(const Sentence& s, Dbt& out, FieldCounters& issues) noexcept {
  if (s.field_count < 6) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  FieldReader f(s, issues);
  const auto ft = f.decimal(0, Field::depth, 0.0, kMaxDepthM / kFootToM);
  const auto m = f.decimal(2, Field::depth, 0.0, kMaxDepthM);
  const auto fa = f.decimal(4, Field::depth, 0.0, kMaxDepthM / kFathomToM);
  out.depth_m.reset();
  if (m) out.depth_m = *m;
  else if (ft) out.depth_m = *ft * kFootToM;
  else if (fa) out.depth_m = *fa * kFathomToM;
  return RejectReason::none;
}

RejectReason decode_dpt(const Sentence& s, Dpt& out, FieldCounters& issues) noexcept {
  if (s.field_count < 2) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  FieldReader f(s, issues);
  out.depth_m = f.decimal(0, Field::depth, 0.0, kMaxDepthM);
  out.offset_m = f.decimal(1, Field::transducer_offset, -100.0, 100.0);
  out.max_range_m = f.decimal(2, Field::max_range, 0.0, kMaxDepthM);
  return RejectReason::none;
}

}  // namespace drivers::nmea
