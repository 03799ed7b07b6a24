// SPDX-License-Identifier: Apache-2.0
// $PRDID attitude sentence (Teledyne RDI proprietary; read by survey packages and sent by
// PHINS/POS MV-class INS): $PRDID,PPP.PP,RRR.RR,HHH.HH*hh<CR><LF>
// Layout and ranges as documented in the Applanix POS MV V5 Installation and Operation Guide,
// table 21 "$PRDID Sentence Format": pitch -90.00..+90.00 deg, roll -90.00..+90.00 deg,
// heading 0..359.99 deg, comma separated, NMEA checksum. Conventions (QPS's PRDID driver
// documentation: roll positive heeling to starboard, pitch positive bow up) match navd's
// Tait-Bryan Z-Y-X angles, so no sign change: roll > 0 starboard down, pitch > 0 bow up,
// heading true, clockwise from north.
// An angle outside those ranges or not finite is refused (implausible_value), never clamped.
#pragma once

#include "drivers/nmea/encoder.hpp"

namespace navd {

struct Prdid {
  double pitch_deg = 0;
  double roll_deg = 0;
  double heading_deg = 0;
};

drivers::nmea::Encoded encode_prdid(const Prdid& m) noexcept;

}  // namespace navd
