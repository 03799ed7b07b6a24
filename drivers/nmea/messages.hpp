// SPDX-License-Identifier: Apache-2.0
// Typed NMEA 0183 messages (input side; the encoder takes the same structs).
// Units in names; angles in degrees as in NMEA; latitude north-positive,
// longitude east-positive; an empty NMEA field is an empty std::optional.
// Every message carries the chunk's CLOCK_MONOTONIC receive stamp t_rx_ns and,
// where the sentence has one, the sensor's own UTC time of day (`utc`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "drivers/common/rx_chunk.hpp"
#include "drivers/nmea/fields.hpp"

namespace drivers::nmea {

/// Two-character talker ID ("GP", "GN", "IN", ...); "P" + '\0' for proprietary.
struct TalkerId {
  std::array<char, 2> c{'I', 'N'};
  std::string_view view() const noexcept { return {c.data(), c[1] == '\0' ? 1u : 2u}; }
  static TalkerId from(std::string_view s) noexcept {
    TalkerId t;
    t.c[0] = s.size() > 0 ? s[0] : '\0';
    t.c[1] = s.size() > 1 ? s[1] : '\0';
    return t;
  }
  friend bool operator==(const TalkerId&, const TalkerId&) = default;
};

struct LatLon {
  double lat_deg = 0;  ///< north positive
  double lon_deg = 0;  ///< east positive
};

/// GGA quality indicator values (NMEA 0183 v4.11 GGA field 6).
enum class FixQuality : std::uint8_t {
  invalid = 0, gps = 1, dgps = 2, pps = 3, rtk_fixed = 4, rtk_float = 5,
  dead_reckoning = 6, manual = 7, simulator = 8,
};

struct Gga {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<TimeOfDay> utc;
  std::optional<LatLon> position;
  std::uint8_t fix_quality = 0;  ///< FixQuality value; 0 when the field is empty
  std::optional<std::uint32_t> satellites;
  std::optional<double> hdop;
  std::optional<double> alt_msl_m;    ///< antenna altitude above mean sea level
  std::optional<double> geoid_sep_m;  ///< geoid above WGS-84 ellipsoid
  std::optional<double> dgps_age_s;
  std::optional<std::uint32_t> dgps_station;
};

/// A GGA whose fix can be used: a fix quality other than invalid and a
/// readable, possible position.
bool has_fix(const Gga& g) noexcept;

struct Rmc {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<TimeOfDay> utc;
  bool valid = false;  ///< status 'A', mode indicator not 'N', and a possible position
  std::optional<LatLon> position;
  std::optional<double> speed_mps;   ///< speed over ground (sent in knots)
  std::optional<double> course_deg;  ///< course over ground, degrees true
  std::optional<Date> date;
  std::optional<double> mag_var_deg;  ///< magnetic variation, east positive
  char mode = '\0';                   ///< A/D/E/M/S/N/F/R..., '\0' if absent
  char nav_status = '\0';             ///< NMEA 4.1 field, '\0' if absent
};

struct Gst {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<TimeOfDay> utc;
  std::optional<double> rms_m;            ///< RMS of pseudorange residuals
  std::optional<double> sigma_major_m;    ///< error ellipse semi-major axis, 1 sigma
  std::optional<double> sigma_minor_m;
  std::optional<double> orientation_deg;  ///< of semi-major axis, degrees true
  std::optional<double> sigma_lat_m;
  std::optional<double> sigma_lon_m;
  std::optional<double> sigma_alt_m;
};

struct Zda {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<TimeOfDay> utc;
  std::optional<Date> date;
  std::optional<std::int32_t> zone_hours;
  std::optional<std::int32_t> zone_minutes;
};

struct Vtg {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<double> course_true_deg;
  std::optional<double> course_mag_deg;
  std::optional<double> speed_mps;  ///< from the knots field, else km/h field
  char mode = '\0';
};

struct Hdt {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<double> heading_deg;  ///< true heading
};

/// DBT: depth below transducer, sent in feet, metres and fathoms.
struct Dbt {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<double> depth_m;  ///< metres field, else feet, else fathoms
};

/// DPT: depth below transducer + transducer offset (+ to waterline, - to keel).
struct Dpt {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker;
  std::optional<double> depth_m;
  std::optional<double> offset_m;
  std::optional<double> max_range_m;
};

/// $PASHR attitude (Applanix/Hemisphere/Trimble "PASHR" layout): UTC,
/// heading true, 'T', roll, pitch, heave, roll sigma, pitch sigma, heading
/// sigma, GNSS quality (0 none, 1 GNSS, 2 RTK), INS status (0 not aligned /
/// GNSS-only, 1 aligned). Vendor sign conventions differ and are *unconfirmed*
/// (protocols.md), so navd states its own, NED / Tait-Bryan Z-Y-X:
///   roll_deg  > 0: starboard (right) side down
///   pitch_deg > 0: bow up
///   heave_m   > 0: up
///   heading_deg: true, clockwise from north, [0, 360)
struct Pashr {
  MonoTimeNs t_rx_ns = 0;
  TalkerId talker = TalkerId::from("P");
  std::optional<TimeOfDay> utc;
  std::optional<double> heading_deg;
  std::optional<double> roll_deg;
  std::optional<double> pitch_deg;
  std::optional<double> heave_m;
  std::optional<double> roll_sigma_deg;
  std::optional<double> pitch_sigma_deg;
  std::optional<double> heading_sigma_deg;
  std::optional<std::uint32_t> gnss_quality;
  std::optional<std::uint32_t> ins_status;
};

/// A sentence that split and checked fine but is not one of the above; only
/// produced when the parser passes unknown sentences on (see NmeaOptions).
struct Other {
  MonoTimeNs t_rx_ns = 0;
};

using Message = std::variant<Other, Gga, Rmc, Gst, Zda, Vtg, Hdt, Dbt, Dpt, Pashr>;

inline constexpr double kKnotToMps = 1852.0 / 3600.0;  ///< 1 kn = 1852 m/h (exact)
inline constexpr double kKmhToMps = 1000.0 / 3600.0;
inline constexpr double kFootToM = 0.3048;             ///< international foot (exact)
inline constexpr double kFathomToM = 1.8288;           ///< 6 ft (exact)

/// Plausibility limits shared by decoder and encoder.
inline constexpr double kMaxSpeedMps = 600.0;     ///< faster than any vessel/aircraft receiver limit
inline constexpr double kMinAltitudeM = -12000.0; ///< below the deepest ocean trench
inline constexpr double kMaxAltitudeM = 100000.0;
inline constexpr double kMaxDepthM = 12000.0;

}  // namespace drivers::nmea
