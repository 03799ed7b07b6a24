// SPDX-License-Identifier: Apache-2.0
// GNSS sentence decoders: GGA, RMC, GST, ZDA, VTG, HDT (any talker), and
// the $PASHR attitude sentence (layout and signs: see Pashr in messages.hpp).
// Field layouts: NMEA 0183 v4.11 (summarised in shared/docs/protocols.md).
// Which fields are essential and what happens to the others: decode.hpp.
// Quirks: empty fields are "unknown", not errors; old (NMEA 1.x) VTG without
// unit letters is accepted; RMC without the 2.3 mode field is accepted.
#include "drivers/nmea/decode.hpp"
#include "drivers/nmea/field_reader.hpp"

namespace drivers::nmea {
namespace {

constexpr double kMaxSpeedKnots = kMaxSpeedMps / kKnotToMps;
constexpr double kMaxSpeedKmh = kMaxSpeedMps / kKmhToMps;
constexpr std::uint32_t kMaxDgpsStation = 1023;  ///< NMEA 0183 GGA: reference station 0000-1023
constexpr double kMaxSigmaM = 1e7;

std::optional<double> knots_to_mps(std::optional<double> kn) noexcept {
  if (kn) return *kn * kKnotToMps;
  return std::nullopt;
}

}  // namespace

bool has_fix(const Gga& g) noexcept {
  return g.fix_quality != static_cast<std::uint8_t>(FixQuality::invalid) && g.position.has_value();
}

RejectReason decode_gga(const Sentence& s, Gga& out, FieldCounters& issues) noexcept {
  if (s.field_count < 9) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  if (const RejectReason r = opt_time(s.field(0), out.utc); r != RejectReason::none) return r;
  FieldReader f(s, issues);
  out.position = f.position(1);
  out.fix_quality = static_cast<std::uint8_t>(f.uint(5, Field::fix_quality, 9).value_or(0));
  out.satellites = f.uint(6, Field::satellites, 999);
  out.hdop = f.decimal(7, Field::hdop, 0.0, 100.0);
  out.alt_msl_m = f.decimal(8, Field::altitude, kMinAltitudeM, kMaxAltitudeM);
  out.geoid_sep_m = f.decimal(10, Field::geoid_separation, -200.0, 200.0);
  out.dgps_age_s = f.decimal(12, Field::dgps_age, 0.0, 1e6);
  out.dgps_station = f.uint(13, Field::dgps_station, kMaxDgpsStation);
  return RejectReason::none;
}

RejectReason decode_rmc(const Sentence& s, Rmc& out, FieldCounters& issues) noexcept {
  if (s.field_count < 9) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  if (const RejectReason r = opt_time(s.field(0), out.utc); r != RejectReason::none) return r;
  const std::string_view status = s.field(1);
  if (!status.empty() && status != "A" && status != "V") return RejectReason::malformed;
  FieldReader f(s, issues);
  out.position = f.position(2);
  out.speed_mps = knots_to_mps(f.decimal(6, Field::speed, 0.0, kMaxSpeedKnots));
  out.course_deg = f.decimal(7, Field::course, 0.0, 360.0);
  out.date = f.date_ddmmyy(8);
  out.mag_var_deg = f.east_west(9, 10, Field::magnetic_variation, 180.0);
  out.mode = f.letter(11, Field::mode);
  out.nav_status = f.letter(12, Field::nav_status);
  out.valid = status == "A" && out.mode != 'N' && out.position.has_value();
  return RejectReason::none;
}

RejectReason decode_gst(const Sentence& s, Gst& out, FieldCounters& issues) noexcept {
  if (s.field_count < 8) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  if (const RejectReason r = opt_time(s.field(0), out.utc); r != RejectReason::none) return r;
  FieldReader f(s, issues);
  out.rms_m = f.decimal(1, Field::rms, 0.0, kMaxSigmaM);
  out.sigma_major_m = f.decimal(2, Field::sigma, 0.0, kMaxSigmaM);
  out.sigma_minor_m = f.decimal(3, Field::sigma, 0.0, kMaxSigmaM);
  out.orientation_deg = f.decimal(4, Field::orientation, -360.0, 360.0);
  out.sigma_lat_m = f.decimal(5, Field::sigma, 0.0, kMaxSigmaM);
  out.sigma_lon_m = f.decimal(6, Field::sigma, 0.0, kMaxSigmaM);
  out.sigma_alt_m = f.decimal(7, Field::sigma, 0.0, kMaxSigmaM);
  return RejectReason::none;
}

RejectReason decode_zda(const Sentence& s, Zda& out, FieldCounters& issues) noexcept {
  if (s.field_count < 4) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  if (const RejectReason r = opt_time(s.field(0), out.utc); r != RejectReason::none) return r;
  FieldReader f(s, issues);
  out.date.reset();
  if (!s.field(1).empty() || !s.field(2).empty() || !s.field(3).empty()) {
    std::uint32_t d = 0, m = 0, y = 0;
    if (!parse_uint(s.field(1), d) || !parse_uint(s.field(2), m) || !parse_uint(s.field(3), y) ||
        s.field(3).size() != 4)
      f.count(Field::date, FieldIssue::malformed);
    else if (const Date read{static_cast<int>(y), static_cast<int>(m), static_cast<int>(d)}; !valid_date(read))
      f.count(Field::date, FieldIssue::out_of_range);
    else
      out.date = read;
  }
  out.zone_hours = f.integer(4, Field::zone, -13, 13);
  out.zone_minutes = f.integer(5, Field::zone, -59, 59);
  return RejectReason::none;
}

RejectReason decode_vtg(const Sentence& s, Vtg& out, FieldCounters& issues) noexcept {
  out.talker = TalkerId::from(s.talker);
  // Where the course, magnetic course, knots and km/h fields are, by layout.
  std::size_t course = 0, mag = 2, kn = 4, kmh = 6, mode = 8;
  bool has_true = true, has_mode = true;
  if (s.field_count >= 8 && s.field(1) == "T") {
    // NMEA 2.x+: value, unit letter pairs
  } else if (s.field_count == 4) {  // NMEA 1.x: true, magnetic, knots, km/h
    mag = 1, kn = 2, kmh = 3, has_mode = false;
  } else if (s.field_count >= 8 && s.field(0).empty() && s.field(1).empty()) {
    has_true = false;  // the true course pair left out entirely
  } else {
    return RejectReason::malformed;
  }
  FieldReader f(s, issues);
  out.course_true_deg = has_true ? f.decimal(course, Field::course, 0.0, 360.0) : std::nullopt;
  out.course_mag_deg = f.decimal(mag, Field::course_magnetic, 0.0, 360.0);
  const std::optional<double> knots = f.decimal(kn, Field::speed, 0.0, kMaxSpeedKnots);
  const std::optional<double> kmh_v = f.decimal(kmh, Field::speed, 0.0, kMaxSpeedKmh);
  out.speed_mps = knots ? knots_to_mps(knots) : kmh_v ? std::optional<double>(*kmh_v * kKmhToMps) : std::nullopt;
  out.mode = has_mode ? f.letter(mode, Field::mode) : '\0';
  return RejectReason::none;
}

RejectReason decode_hdt(const Sentence& s, Hdt& out, FieldCounters& issues) noexcept {
  if (s.field_count < 1) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  FieldReader f(s, issues);
  out.heading_deg = f.decimal(0, Field::heading, 0.0, 360.0);
  if (out.heading_deg && !s.field(1).empty() && s.field(1) != "T") {  // not a true heading
    f.count(Field::heading, FieldIssue::malformed);
    out.heading_deg.reset();
  }
  return RejectReason::none;
}

RejectReason decode_pashr(const Sentence& s, Pashr& out, FieldCounters& issues) noexcept {
  if (s.field_count < 10) return RejectReason::malformed;
  if (const RejectReason r = opt_time(s.field(0), out.utc); r != RejectReason::none) return r;
  FieldReader f(s, issues);
  out.heading_deg = f.decimal(1, Field::heading, 0.0, 360.0);
  if (out.heading_deg && !s.field(2).empty() && s.field(2) != "T") {
    f.count(Field::heading, FieldIssue::malformed);
    out.heading_deg.reset();
  }
  out.roll_deg = f.decimal(3, Field::roll, -180.0, 180.0);
  out.pitch_deg = f.decimal(4, Field::pitch, -90.0, 90.0);
  out.heave_m = f.decimal(5, Field::heave, -100.0, 100.0);
  out.roll_sigma_deg = f.decimal(6, Field::attitude_sigma, 0.0, 360.0);
  out.pitch_sigma_deg = f.decimal(7, Field::attitude_sigma, 0.0, 360.0);
  out.heading_sigma_deg = f.decimal(8, Field::attitude_sigma, 0.0, 360.0);
  out.gnss_quality = f.uint(9, Field::gnss_quality, 9);
  out.ins_status = f.uint(10, Field::ins_status, 9);
  return RejectReason::none;
}

}  // namespace drivers::nmea
