// SPDX-License-Identifier: Apache-2.0
// Teledyne RDI PD6 ASCII output (also emitted by Water Linked DVLs).
// Source: Teledyne RD Instruments Pathfinder DVL guide (2018), "PD6 output
// data format" tables; Water Linked "PD formats" page (example output).
// Sentences, one per line, ':' + two letters, fixed-width space-padded
// fields, CR LF, NO checksum:
//   :SA pitch, roll, heading (deg)
//   :TS YYMMDDHHmmsshh, salinity (ppt), temperature (C), depth (m), sound speed (m/s), BIT
//   :BI / :WI  X, Y, Z, error velocity (mm/s, INSTRUMENT frame), status A/V
//   :BS / :WS  transverse, longitudinal, normal (mm/s, SHIP frame), status
//   :BE / :WE  east, north, up (mm/s, EARTH frame), status
//   :BD / :WD  east, north, up distance (m), range to bottom (m), time since last good (s)
// B* = bottom track, W* = water-mass track.
// Invalid: a velocity of -32768 (-> absent), status 'V' (-> valid=false).
// Frames (RDI): instrument X from beam 1 toward beam 2, Y from beam 4 toward
// beam 3, Z from the transducer face away from the bottom (up); ship frame
// transverse + port->starboard, longitudinal + aft->forward, normal + away
// from the bottom (up); earth frame east, north, up. PD6 reports the VEHICLE
// moving over the bottom (PD0 reports the bottom moving past the instrument,
// the opposite sign) -- so no negation is needed, only axis changes:
//   ship_to_body_frd(BS)  = (longitudinal, transverse, -normal)  (x fwd, y stbd, z down)
//   earth_to_ned(BE)      = (north, east, -up)
// Without a checksum, plausibility is the only defence: exact field count,
// integer mm/s fields within +-kMaxPd6SpeedMmps (or -32768), status A/V only.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <variant>

#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/common/rx_chunk.hpp"

namespace drivers::dvl {

inline constexpr std::int32_t kPd6Invalid = -32768;
inline constexpr std::int32_t kMaxPd6SpeedMmps = 10000;  ///< 10 m/s

enum class Pd6Track : std::uint8_t { bottom, water };
enum class Pd6Frame : std::uint8_t { instrument, ship, earth };

/// :BI :BS :BE and :WI :WS :WE. Components in the sentence's own frame and
/// order, converted to m/s; an invalid (-32768) component is absent.
struct Pd6Velocity {
  MonoTimeNs t_rx_ns = 0;
  Pd6Track track = Pd6Track::bottom;
  Pd6Frame frame = Pd6Frame::instrument;
  std::array<std::optional<double>, 3> velocity_mps{};
  std::optional<double> error_velocity_mps;  ///< instrument frame only
  bool valid = false;                        ///< status 'A'
};

/// :BD :WD (earth-referenced distance made good since the first ping).
struct Pd6Distance {
  MonoTimeNs t_rx_ns = 0;
  Pd6Track track = Pd6Track::bottom;
  std::array<double, 3> enu_m{};  ///< east, north, up
  double range_to_bottom_m = 0;
  double time_since_last_good_s = 0;
};

/// :SA
struct Pd6Attitude {
  MonoTimeNs t_rx_ns = 0;
  double pitch_deg = 0, roll_deg = 0, heading_deg = 0;
};

/// :TS (the DVL's own clock; two-digit year -> 20yy)
struct Pd6Timing {
  MonoTimeNs t_rx_ns = 0;
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  int centiseconds = 0;  ///< seconds * 100 + hundredths
  double salinity_ppt = 0, temperature_c = 0, depth_m = 0, sound_speed_mps = 0;
  int bit = 0;
};

using Pd6Message = std::variant<std::monostate, Pd6Velocity, Pd6Distance, Pd6Attitude, Pd6Timing>;

/// BS (ship frame) -> body x forward, y starboard, z down; nullopt unless
/// every component is present.
std::optional<std::array<double, 3>> ship_to_body_frd(const Pd6Velocity& v) noexcept;
/// BE (earth frame) -> north, east, down.
std::optional<std::array<double, 3>> earth_to_ned(const Pd6Velocity& v) noexcept;

RejectReason decode_pd6(std::string_view line, MonoTimeNs t_rx_ns, Pd6Message& out) noexcept;

/// Sentences start with ':' (a ':' inside a line restarts it). See
/// drivers/common/line_parser.hpp for step() / feed() / finish().
class Pd6Parser : public LineParser<128, Pd6Message, decode_pd6> {
 public:
  Pd6Parser() noexcept : LineParser(LineOptions{":", true, false}) {}
};

}  // namespace drivers::dvl

// Pd6Parser's step()/finish() are compiled once, in pd6.cpp (see line_parser.hpp).
extern template class drivers::LineParser<128, drivers::dvl::Pd6Message, drivers::dvl::decode_pd6>;
