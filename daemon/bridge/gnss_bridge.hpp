// SPDX-License-Identifier: Apache-2.0
// NMEA 0183 GNSS receiver (drivers/nmea messages) -> nav::GnssPosition / GnssVelocity /
// GnssHeading, plus the receiver's UTC time sentences for the clock model. One GnssAssembler per
// GNSS sensor: it keeps the most recent GST, the only state a fix needs from other sentences.
//
// GGA -> GnssPosition (the antenna; the navigator applies the lever arm):
//   - quality 0, or no position: no measurement, reject no_fix (the health shows "no fix").
//     Quality 6 (the receiver's own dead reckoning) and 7 (manual input) are not measurements
//     either: no_fix. 1-5 and 8 (simulator) are fixes.
//   - ellipsoidal height = altitude MSL + geoid separation (GGA fields 9 and 11, NMEA 0183
//     v4.11), or + default_geoid_separation_m when the receiver leaves field 11 empty. No
//     altitude: missing_field.
//   - sigma (N, E, D) = GST sigma lat, lon, alt of the most recent GST whose UTC second is the
//     GGA's or the one before and which is at most gst_max_age_s older (UTC and receive stamp).
//     GST usually follows its GGA, so at 1 Hz this is the previous epoch's: the receiver's
//     accuracy changes slowly next to one epoch. Without one: the configured sigma_horizontal_m /
//     sigma_vertical_m, multiplied by max(1, HDOP) when [sensor.gnss] scale_sigma_by_hdop (the configured
//     values then mean "at HDOP 1"; off by default). Each sigma is floored at min_sigma_m: RTK
//     receivers print 0.00, which would be an infinite weight.
//   - time hint utc_time_of_day from the GGA's UTC (rx_minus_latency when the field is empty).
// RMC / VTG speed + course -> horizontal GnssVelocity (has_vertical = false), v_n = speed
//   (cos course, sin course, 0); not below min_speed_for_course_mps (course is noise there:
//   course_undefined); RMC status V or VTG mode N: status_void. RMC time hint from its UTC,
//   VTG (no time field) rx_minus_latency.
// HDT -> GnssHeading (when use_heading), rx_minus_latency, sigma_heading_rad.
// UTC time sentences: ZDA with time and date, and RMC with time, date and status A (a receiver
//   without a fix may not know the time yet; ZDA has no status to tell), as UtcTimeSentence.
#pragma once
#include <cstdint>
#include <optional>

#include "daemon/bridge/validity_time.hpp"
#include "daemon/config/options.hpp"
#include "drivers/nmea/messages.hpp"
#include "nav/measurements.hpp"

namespace navd {

/// A UTC time from the receiver and when its sentence arrived: the clock model labels PPS edges
/// with it, or (without PPS) maps UTC with the configured sentence latency.
struct UtcTimeSentence {
  enum class Kind : std::uint8_t { zda, rmc };
  Kind kind = Kind::zda;
  std::int64_t utc_unix_ns = 0;
  std::int64_t t_rx_ns = 0;
};

/// Everything one sentence yields (at most one measurement, possibly a UTC time).
struct GnssOutput {
  std::optional<Bridged<nav::GnssPosition>> position;
  std::optional<Bridged<nav::GnssVelocity>> velocity;
  std::optional<Bridged<nav::GnssHeading>> heading;
  std::optional<UtcTimeSentence> utc_time;
  /// Why a GGA/RMC/VTG/HDT gave no measurement (none for GST, ZDA and other sentences).
  BridgeReject reject = BridgeReject::none;
};

struct GnssAssemblerOptions {
  double min_sigma_m = 0.01;
};

class GnssAssembler {
 public:
  explicit GnssAssembler(const SensorOptions& sensor, GnssAssemblerOptions opt = {});

  /// Dispatches one parsed sentence.
  GnssOutput feed(const drivers::nmea::Message& m);

  BridgeResult<Bridged<nav::GnssPosition>> on_gga(const drivers::nmea::Gga& g) const;
  void on_gst(const drivers::nmea::Gst& g) { last_gst_ = g; }
  const std::optional<drivers::nmea::Gst>& last_gst() const { return last_gst_; }
  BridgeResult<Bridged<nav::GnssVelocity>> on_rmc(const drivers::nmea::Rmc& r) const;
  BridgeResult<Bridged<nav::GnssVelocity>> on_vtg(const drivers::nmea::Vtg& v) const;
  BridgeResult<Bridged<nav::GnssHeading>> on_hdt(const drivers::nmea::Hdt& h) const;

  static std::optional<UtcTimeSentence> utc_time(const drivers::nmea::Zda& z);
  static std::optional<UtcTimeSentence> utc_time(const drivers::nmea::Rmc& r);

 private:
  /// The GST that sets this GGA's sigma, if any.
  const drivers::nmea::Gst* matching_gst(const drivers::nmea::Gga& g) const;
  BridgeResult<Bridged<nav::GnssVelocity>> velocity(double speed_mps, double course_deg, ValidityTime when) const;
  ValidityTime hint(std::int64_t t_rx_ns, const std::optional<drivers::nmea::TimeOfDay>& utc) const;

  GnssNoiseOptions noise_;
  double latency_s_;
  GnssAssemblerOptions opt_;
  std::optional<drivers::nmea::Gst> last_gst_;
};

/// Unix ns of a calendar date and time of day (UTC); nullopt for an invalid date.
std::optional<std::int64_t> utc_unix_ns(const drivers::nmea::Date& d, const drivers::nmea::TimeOfDay& t);

}  // namespace navd
