// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/encoder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

namespace drivers::nmea {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

/// Builds one sentence: '$', address, fields..., '*hh', CR LF.
class Writer {
 public:
  explicit Writer(Encoded& e) : e_(e) {}

  void start(std::string_view talker, std::string_view formatter) {
    put("$");
    put(talker);
    put(formatter);
  }
  void put(std::string_view s) {
    for (char c : s) {
      if (n_ < work_.size()) work_[n_] = c;
      ++n_;
    }
  }
  void comma() { put(","); }
  template <class... A>
  void f(fmt::format_string<A...> spec, A&&... args) {
    const std::size_t room = n_ < work_.size() ? work_.size() - n_ : 0;
    const auto r = fmt::format_to_n(work_.data() + std::min(n_, work_.size()), room, spec,
                                    std::forward<A>(args)...);
    n_ += r.size;
  }
  void fail(RejectReason r) {
    if (err_ == RejectReason::none) err_ = r;
  }

  Encoded& finish() {
    if (err_ != RejectReason::none) return done(err_);
    if (n_ + 5 > kMaxOutputLength) return done(RejectReason::bad_length);
    const std::uint8_t cs = checksum(std::string_view(work_.data() + 1, n_ - 1));
    const char tail[5] = {'*', kHex[cs >> 4], kHex[cs & 0xF], '\r', '\n'};
    put(std::string_view(tail, 5));
    for (std::size_t i = 0; i < n_; ++i) e_.buf[i] = work_[i];
    e_.size = n_;
    e_.error = RejectReason::none;
    return e_;
  }

 private:
  Encoded& done(RejectReason r) {
    e_.size = 0;
    e_.error = r;
    return e_;
  }
  Encoded& e_;
  std::array<char, 128> work_{};
  std::size_t n_ = 0;
  RejectReason err_ = RejectReason::none;
};

bool finite_in(const std::optional<double>& v, double lo, double hi) {
  return !v || (std::isfinite(*v) && *v >= lo && *v <= hi);
}

/// Optional value with fixed decimals; empty field when absent.
void num(Writer& w, const std::optional<double>& v, int decimals) {
  w.comma();
  if (!v) return;
  if (!std::isfinite(*v)) { w.fail(RejectReason::implausible_value); return; }
  // Avoid "-0.00".
  const double scale = std::pow(10.0, decimals);
  const double x = std::round(*v * scale) == 0.0 ? 0.0 : *v;
  w.f("{:.{}f}", x, decimals);
}

/// Angle in [0, 360) with 2 decimals; 359.996 -> "0.00".
void course(Writer& w, const std::optional<double>& v) {
  w.comma();
  if (!v) return;
  if (!std::isfinite(*v) || *v < 0.0 || *v > 360.0) { w.fail(RejectReason::implausible_value); return; }
  double r = std::round(*v * 100.0) / 100.0;
  if (r >= 360.0) r = 0.0;
  w.f("{:06.2f}", r);
}

void uint_field(Writer& w, const std::optional<std::uint32_t>& v, int width = 0) {
  w.comma();
  if (v) w.f("{:0{}d}", *v, width);
}

// Days since 1970-01-01 <-> civil date (H. Hinnant, "chrono-Compatible
// Low-Level Date Algorithms", public domain algorithms).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}
Date civil_from_days(long z) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {static_cast<int>(yoe + era * 400 + (m <= 2)), m, d};
}

/// Rounds the time to 10 ms; returns true if it carried into the next day.
bool round_time(const TimeOfDay& t, std::int64_t& cs_of_day) {
  constexpr std::int64_t kDayCs = 86'400'00;
  cs_of_day = (t.ns + 5'000'000) / 10'000'000;
  if (cs_of_day >= kDayCs) { cs_of_day -= kDayCs; return true; }
  return false;
}

void time_field(Writer& w, const std::optional<TimeOfDay>& t, bool& carried) {
  w.comma();
  carried = false;
  if (!t) return;
  if (t->ns < 0 || t->ns >= 86'401'000'000'000LL) { w.fail(RejectReason::implausible_value); return; }
  std::int64_t cs = 0;
  carried = round_time(*t, cs);
  w.f("{:02d}{:02d}{:02d}.{:02d}", cs / 360000, cs / 6000 % 60, cs / 100 % 60, cs % 100);
}

std::optional<Date> carried_date(const std::optional<Date>& d, bool carried) {
  if (!d || !carried) return d;
  return civil_from_days(days_from_civil(d->year, d->month, d->day) + 1);
}

void position(Writer& w, const std::optional<LatLon>& p) {
  if (!p) { w.put(",,,,"); return; }
  if (!std::isfinite(p->lat_deg) || !std::isfinite(p->lon_deg) || std::fabs(p->lat_deg) > 90.0 ||
      std::fabs(p->lon_deg) > 180.0) {
    w.fail(RejectReason::implausible_value);
    return;
  }
  char buf[24];
  w.comma();
  w.put(std::string_view(buf, format_angle_ddmm(std::fabs(p->lat_deg), 2, buf, sizeof buf)));
  w.put(p->lat_deg < 0 ? ",S" : ",N");
  w.comma();
  w.put(std::string_view(buf, format_angle_ddmm(std::fabs(p->lon_deg), 3, buf, sizeof buf)));
  w.put(p->lon_deg < 0 ? ",W" : ",E");
}

void char_field(Writer& w, char c) {
  w.comma();
  if (c != '\0') w.put(std::string_view(&c, 1));
}

}  // namespace

std::size_t format_angle_ddmm(double abs_deg, int deg_digits, char* out, std::size_t cap) noexcept {
  // One rounding, in integer units of 10^-kLatLonDecimals minute.
  constexpr std::int64_t kUnitsPerMin = 100000;  // 10^kLatLonDecimals
  static_assert(kLatLonDecimals == 5);
  const auto units = static_cast<std::int64_t>(std::llround(abs_deg * 60.0 * kUnitsPerMin));
  const std::int64_t deg = units / (60 * kUnitsPerMin);
  const std::int64_t rem = units % (60 * kUnitsPerMin);
  const auto r = fmt::format_to_n(out, cap, "{:0{}d}{:02d}.{:05d}", deg, deg_digits,
                                  rem / kUnitsPerMin, rem % kUnitsPerMin);
  return r.size <= cap ? r.size : 0;
}

Encoded encode(const Gga& m) noexcept {
  Encoded e;
  Writer w(e);
  bool carried = false;
  w.start(m.talker.view(), "GGA");
  time_field(w, m.utc, carried);
  position(w, m.position);
  w.f(",{}", static_cast<unsigned>(m.fix_quality));
  if (m.fix_quality > 9) w.fail(RejectReason::implausible_value);
  uint_field(w, m.satellites, 2);
  if (!finite_in(m.hdop, 0.0, 99.9) || !finite_in(m.alt_msl_m, kMinAltitudeM, kMaxAltitudeM) ||
      !finite_in(m.geoid_sep_m, -200.0, 200.0) || !finite_in(m.dgps_age_s, 0.0, 9999.0))
    w.fail(RejectReason::implausible_value);
  num(w, m.hdop, 1);
  num(w, m.alt_msl_m, 2);
  w.put(",M");
  num(w, m.geoid_sep_m, 2);
  w.put(",M");
  num(w, m.dgps_age_s, 1);
  uint_field(w, m.dgps_station, 4);
  return w.finish();
}

Encoded encode(const Rmc& m) noexcept {
  Encoded e;
  Writer w(e);
  bool carried = false;
  w.start(m.talker.view(), "RMC");
  time_field(w, m.utc, carried);
  w.put(m.valid ? ",A" : ",V");
  position(w, m.position);
  std::optional<double> knots;
  if (m.speed_mps) {
    if (!finite_in(m.speed_mps, 0.0, kMaxSpeedMps)) w.fail(RejectReason::implausible_value);
    knots = *m.speed_mps / kKnotToMps;
  }
  num(w, knots, 2);
  course(w, m.course_deg);
  w.comma();
  if (const auto d = carried_date(m.date, carried)) {
    if (!valid_date(*d) || d->year < 1980 || d->year > 2079) w.fail(RejectReason::implausible_value);
    else w.f("{:02d}{:02d}{:02d}", d->day, d->month, d->year % 100);
  }
  if (m.mag_var_deg) {
    if (!finite_in(m.mag_var_deg, -180.0, 180.0)) w.fail(RejectReason::implausible_value);
    num(w, std::fabs(*m.mag_var_deg), 1);
    w.put(*m.mag_var_deg < 0 ? ",W" : ",E");
  } else {
    w.put(",,");
  }
  char_field(w, m.mode);
  if (m.nav_status != '\0') char_field(w, m.nav_status);
  return w.finish();
}

Encoded encode(const Vtg& m) noexcept {
  Encoded e;
  Writer w(e);
  w.start(m.talker.view(), "VTG");
  course(w, m.course_true_deg);
  w.put(",T");
  course(w, m.course_mag_deg);
  w.put(",M");
  std::optional<double> kn, kmh;
  if (m.speed_mps) {
    if (!finite_in(m.speed_mps, 0.0, kMaxSpeedMps)) w.fail(RejectReason::implausible_value);
    kn = *m.speed_mps / kKnotToMps;
    kmh = *m.speed_mps / kKmhToMps;
  }
  num(w, kn, 2);
  w.put(",N");
  num(w, kmh, 2);
  w.put(",K");
  char_field(w, m.mode);
  return w.finish();
}

Encoded encode(const Hdt& m) noexcept {
  Encoded e;
  Writer w(e);
  w.start(m.talker.view(), "HDT");
  course(w, m.heading_deg);
  w.put(",T");
  return w.finish();
}

Encoded encode(const Zda& m) noexcept {
  Encoded e;
  Writer w(e);
  bool carried = false;
  w.start(m.talker.view(), "ZDA");
  time_field(w, m.utc, carried);
  if (const auto d = carried_date(m.date, carried)) {
    if (!valid_date(*d) || d->year < 0 || d->year > 9999) w.fail(RejectReason::implausible_value);
    else w.f(",{:02d},{:02d},{:04d}", d->day, d->month, d->year);
  } else {
    w.put(",,,");
  }
  w.comma();
  if (m.zone_hours) w.f("{:03d}", *m.zone_hours);
  w.comma();
  if (m.zone_minutes) w.f("{:02d}", *m.zone_minutes);
  return w.finish();
}

Encoded encode(const Gst& m) noexcept {
  Encoded e;
  Writer w(e);
  bool carried = false;
  w.start(m.talker.view(), "GST");
  time_field(w, m.utc, carried);
  for (const auto* v : {&m.rms_m, &m.sigma_major_m, &m.sigma_minor_m})
    if (!finite_in(*v, 0.0, 99999.0)) w.fail(RejectReason::implausible_value);
  num(w, m.rms_m, 2);
  num(w, m.sigma_major_m, 2);
  num(w, m.sigma_minor_m, 2);
  course(w, m.orientation_deg);
  for (const auto* v : {&m.sigma_lat_m, &m.sigma_lon_m, &m.sigma_alt_m}) {
    if (!finite_in(*v, 0.0, 99999.0)) w.fail(RejectReason::implausible_value);
    num(w, *v, 2);
  }
  return w.finish();
}

Encoded encode(const Pashr& m) noexcept {
  Encoded e;
  Writer w(e);
  bool carried = false;
  w.put("$PASHR");
  // PASHR carries milliseconds in the receivers we have seen (hhmmss.sss).
  w.comma();
  if (m.utc) {
    if (m.utc->ns < 0 || m.utc->ns >= 86'401'000'000'000LL) w.fail(RejectReason::implausible_value);
    const std::int64_t ms = ((m.utc->ns + 500'000) / 1'000'000) % 86'400'000;
    w.f("{:02d}{:02d}{:02d}.{:03d}", ms / 3'600'000, ms / 60'000 % 60, ms / 1000 % 60, ms % 1000);
  }
  (void)carried;
  course(w, m.heading_deg);
  w.put(",T");
  if (!finite_in(m.roll_deg, -180.0, 180.0) || !finite_in(m.pitch_deg, -90.0, 90.0) ||
      !finite_in(m.heave_m, -99.0, 99.0))
    w.fail(RejectReason::implausible_value);
  for (const auto* v : {&m.roll_deg, &m.pitch_deg, &m.heave_m}) {
    w.comma();
    if (*v) w.f("{:+06.2f}", std::round(**v * 100.0) == 0.0 ? 0.0 : **v);
  }
  for (const auto* v : {&m.roll_sigma_deg, &m.pitch_sigma_deg, &m.heading_sigma_deg}) {
    if (!finite_in(*v, 0.0, 99.0)) w.fail(RejectReason::implausible_value);
    num(w, *v, 3);
  }
  uint_field(w, m.gnss_quality);
  uint_field(w, m.ins_status);
  return w.finish();
}

}  // namespace drivers::nmea
