// GNSS sentence decoders: GGA, RMC, GST, ZDA, VTG, HDT (any talker), and
// the $PASHR attitude sentence (layout and signs: see Pashr in messages.hpp).
// Field layouts: NMEA 0183 v4.11 (summarised in shared/docs/protocols.md).
// Quirks: empty fields are "unknown", not errors; old (NMEA 1.x) VTG without
// unit letters is accepted; RMC without the 2.3 mode field is accepted.
#include "drivers/nmea/decode.hpp"

namespace drivers::nmea {
namespace {

#define NAVD_TRY(expr)                                   \
  do {                                                   \
    const RejectReason navd_r_ = (expr);                 \
    if (navd_r_ != RejectReason::none) return navd_r_;   \
  } while (0)

RejectReason opt_char(std::string_view f, char& out) noexcept {
  out = '\0';
  if (f.empty()) return RejectReason::none;
  if (!parse_char(f, out)) return RejectReason::malformed;
  return RejectReason::none;
}

}  // namespace

RejectReason decode_gga(const Sentence& s, Gga& out) noexcept {
  if (s.field_count < 9) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  NAVD_TRY(opt_time(s.field(0), out.utc));
  NAVD_TRY(opt_position(s.field(1), s.field(2), s.field(3), s.field(4), out.position));
  std::optional<std::uint32_t> q;
  NAVD_TRY(opt_uint(s.field(5), q));
  if (q && *q > 9) return RejectReason::implausible_value;
  out.fix_quality = static_cast<std::uint8_t>(q.value_or(0));
  NAVD_TRY(opt_uint(s.field(6), out.satellites));
  NAVD_TRY(opt_decimal(s.field(7), out.hdop));
  NAVD_TRY(opt_decimal(s.field(8), out.alt_msl_m));
  NAVD_TRY(opt_decimal(s.field(10), out.geoid_sep_m));
  NAVD_TRY(opt_decimal(s.field(12), out.dgps_age_s));
  NAVD_TRY(opt_uint(s.field(13), out.dgps_station));
  if (out.satellites && *out.satellites > 999) return RejectReason::implausible_value;
  NAVD_TRY(check_range(out.hdop, 0.0, 100.0));
  NAVD_TRY(check_range(out.alt_msl_m, kMinAltitudeM, kMaxAltitudeM));
  NAVD_TRY(check_range(out.geoid_sep_m, -200.0, 200.0));
  NAVD_TRY(check_range(out.dgps_age_s, 0.0, 1e6));
  return RejectReason::none;
}

RejectReason decode_rmc(const Sentence& s, Rmc& out) noexcept {
  if (s.field_count < 9) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  NAVD_TRY(opt_time(s.field(0), out.utc));
  char status = '\0';
  NAVD_TRY(opt_char(s.field(1), status));
  if (status != 'A' && status != 'V' && status != '\0') return RejectReason::malformed;
  NAVD_TRY(opt_position(s.field(2), s.field(3), s.field(4), s.field(5), out.position));
  std::optional<double> knots;
  NAVD_TRY(opt_decimal(s.field(6), knots));
  out.speed_mps.reset();
  if (knots) out.speed_mps = *knots * kKnotToMps;
  NAVD_TRY(check_range(out.speed_mps, 0.0, kMaxSpeedMps));
  NAVD_TRY(opt_decimal(s.field(7), out.course_deg));
  NAVD_TRY(check_range(out.course_deg, 0.0, 360.0));
  out.date.reset();
  if (!s.field(8).empty()) {
    Date d;
    if (!parse_date_ddmmyy(s.field(8), d)) return RejectReason::malformed;
    out.date = d;
  }
  NAVD_TRY(opt_decimal(s.field(9), out.mag_var_deg));
  NAVD_TRY(check_range(out.mag_var_deg, 0.0, 180.0));
  if (out.mag_var_deg) {
    if (s.field(10) == "W") *out.mag_var_deg = -*out.mag_var_deg;
    else if (s.field(10) != "E") return RejectReason::malformed;
  }
  NAVD_TRY(opt_char(s.field(11), out.mode));
  NAVD_TRY(opt_char(s.field(12), out.nav_status));
  out.valid = status == 'A' && out.mode != 'N';
  return RejectReason::none;
}

RejectReason decode_gst(const Sentence& s, Gst& out) noexcept {
  if (s.field_count < 8) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  NAVD_TRY(opt_time(s.field(0), out.utc));
  NAVD_TRY(opt_decimal(s.field(1), out.rms_m));
  NAVD_TRY(opt_decimal(s.field(2), out.sigma_major_m));
  NAVD_TRY(opt_decimal(s.field(3), out.sigma_minor_m));
  NAVD_TRY(opt_decimal(s.field(4), out.orientation_deg));
  NAVD_TRY(opt_decimal(s.field(5), out.sigma_lat_m));
  NAVD_TRY(opt_decimal(s.field(6), out.sigma_lon_m));
  NAVD_TRY(opt_decimal(s.field(7), out.sigma_alt_m));
  for (const auto* v : {&out.rms_m, &out.sigma_major_m, &out.sigma_minor_m, &out.sigma_lat_m,
                        &out.sigma_lon_m, &out.sigma_alt_m})
    NAVD_TRY(check_range(*v, 0.0, 1e7));
  NAVD_TRY(check_range(out.orientation_deg, -360.0, 360.0));
  return RejectReason::none;
}

RejectReason decode_zda(const Sentence& s, Zda& out) noexcept {
  if (s.field_count < 4) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  NAVD_TRY(opt_time(s.field(0), out.utc));
  out.date.reset();
  if (!s.field(1).empty() || !s.field(2).empty() || !s.field(3).empty()) {
    std::uint32_t d = 0, m = 0, y = 0;
    if (!parse_uint(s.field(1), d) || !parse_uint(s.field(2), m) || !parse_uint(s.field(3), y) ||
        s.field(3).size() != 4)
      return RejectReason::malformed;
    const Date date{static_cast<int>(y), static_cast<int>(m), static_cast<int>(d)};
    if (!valid_date(date)) return RejectReason::implausible_value;
    out.date = date;
  }
  out.zone_hours.reset();
  out.zone_minutes.reset();
  std::int32_t v = 0;
  if (!s.field(4).empty()) {
    if (!parse_int(s.field(4), v)) return RejectReason::malformed;
    if (v < -13 || v > 13) return RejectReason::implausible_value;
    out.zone_hours = v;
  }
  if (!s.field(5).empty()) {
    if (!parse_int(s.field(5), v)) return RejectReason::malformed;
    if (v < -59 || v > 59) return RejectReason::implausible_value;
    out.zone_minutes = v;
  }
  return RejectReason::none;
}

RejectReason decode_vtg(const Sentence& s, Vtg& out) noexcept {
  out.talker = TalkerId::from(s.talker);
  out.mode = '\0';
  std::optional<double> knots, kmh;
  if (s.field_count >= 8 && s.field(1) == "T") {  // NMEA 2.x+: value, unit letter pairs
    NAVD_TRY(opt_decimal(s.field(0), out.course_true_deg));
    NAVD_TRY(opt_decimal(s.field(2), out.course_mag_deg));
    NAVD_TRY(opt_decimal(s.field(4), knots));
    NAVD_TRY(opt_decimal(s.field(6), kmh));
    NAVD_TRY(opt_char(s.field(8), out.mode));
  } else if (s.field_count == 4) {  // NMEA 1.x: true, magnetic, knots, km/h
    NAVD_TRY(opt_decimal(s.field(0), out.course_true_deg));
    NAVD_TRY(opt_decimal(s.field(1), out.course_mag_deg));
    NAVD_TRY(opt_decimal(s.field(2), knots));
    NAVD_TRY(opt_decimal(s.field(3), kmh));
  } else if (s.field_count >= 8 && s.field(0).empty() && s.field(1).empty()) {
    NAVD_TRY(opt_decimal(s.field(2), out.course_mag_deg));
    NAVD_TRY(opt_decimal(s.field(4), knots));
    NAVD_TRY(opt_decimal(s.field(6), kmh));
    NAVD_TRY(opt_char(s.field(8), out.mode));
  } else {
    return RejectReason::malformed;
  }
  out.speed_mps.reset();
  if (knots) out.speed_mps = *knots * kKnotToMps;
  else if (kmh) out.speed_mps = *kmh * kKmhToMps;
  NAVD_TRY(check_range(out.speed_mps, 0.0, kMaxSpeedMps));
  NAVD_TRY(check_range(out.course_true_deg, 0.0, 360.0));
  NAVD_TRY(check_range(out.course_mag_deg, 0.0, 360.0));
  return RejectReason::none;
}

RejectReason decode_hdt(const Sentence& s, Hdt& out) noexcept {
  if (s.field_count < 1) return RejectReason::malformed;
  out.talker = TalkerId::from(s.talker);
  NAVD_TRY(opt_decimal(s.field(0), out.heading_deg));
  if (s.field_count >= 2 && !s.field(1).empty() && s.field(1) != "T") return RejectReason::malformed;
  NAVD_TRY(check_range(out.heading_deg, 0.0, 360.0));
  return RejectReason::none;
}

RejectReason decode_pashr(const Sentence& s, Pashr& out) noexcept {
  if (s.field_count < 10) return RejectReason::malformed;
  NAVD_TRY(opt_time(s.field(0), out.utc));
  NAVD_TRY(opt_decimal(s.field(1), out.heading_deg));
  if (!s.field(2).empty() && s.field(2) != "T") return RejectReason::malformed;
  NAVD_TRY(opt_decimal(s.field(3), out.roll_deg));
  NAVD_TRY(opt_decimal(s.field(4), out.pitch_deg));
  NAVD_TRY(opt_decimal(s.field(5), out.heave_m));
  NAVD_TRY(opt_decimal(s.field(6), out.roll_sigma_deg));
  NAVD_TRY(opt_decimal(s.field(7), out.pitch_sigma_deg));
  NAVD_TRY(opt_decimal(s.field(8), out.heading_sigma_deg));
  NAVD_TRY(opt_uint(s.field(9), out.gnss_quality));
  NAVD_TRY(opt_uint(s.field(10), out.ins_status));
  NAVD_TRY(check_range(out.heading_deg, 0.0, 360.0));
  NAVD_TRY(check_range(out.roll_deg, -180.0, 180.0));
  NAVD_TRY(check_range(out.pitch_deg, -90.0, 90.0));
  NAVD_TRY(check_range(out.heave_m, -100.0, 100.0));
  for (const auto* v : {&out.roll_sigma_deg, &out.pitch_sigma_deg, &out.heading_sigma_deg})
    NAVD_TRY(check_range(*v, 0.0, 360.0));
  return RejectReason::none;
}

}  // namespace drivers::nmea
