// SPDX-License-Identifier: Apache-2.0
#include "daemon/bridge/gnss_bridge.hpp"

#include <chrono>
#include <cmath>

#include "nav/config.hpp"

namespace navd {

namespace nmea = drivers::nmea;

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000LL;
constexpr std::int64_t kNsPerDay = 86'400LL * kNsPerS;

/// (later - earlier) on the time-of-day circle, in [0, 1 day): a GGA just after midnight
/// matches a GST just before it.
std::int64_t tod_diff_ns(std::int64_t later, std::int64_t earlier) {
  std::int64_t d = (later - earlier) % kNsPerDay;
  return d < 0 ? d + kNsPerDay : d;
}

bool usable_sigma(const std::optional<double>& s) { return s && std::isfinite(*s) && *s >= 0.0; }

}  // namespace

std::optional<std::int64_t> utc_unix_ns(const nmea::Date& d, const nmea::TimeOfDay& t) {
  if (!nmea::valid_date(d) || t.ns < 0 || t.ns > kNsPerDay) return std::nullopt;  // ss = 60: leap second
  const std::chrono::year_month_day ymd{std::chrono::year{d.year}, std::chrono::month{static_cast<unsigned>(d.month)},
                                        std::chrono::day{static_cast<unsigned>(d.day)}};
  const std::int64_t days = std::chrono::sys_days{ymd}.time_since_epoch().count();
  return days * kNsPerDay + t.ns;
}

GnssAssembler::GnssAssembler(const SensorOptions& sensor, GnssAssemblerOptions opt)
    : noise_(sensor.gnss), latency_s_(sensor.latency_s), opt_(opt) {}

GnssOutput GnssAssembler::feed(const nmea::Message& m) {
  GnssOutput out;
  auto take = [&out](auto r, auto& slot) {
    if (r) slot = std::move(*r.value);
    else out.reject = r.reject;
  };
  if (const auto* g = std::get_if<nmea::Gga>(&m)) {
    take(on_gga(*g), out.position);
  } else if (const auto* r = std::get_if<nmea::Rmc>(&m)) {
    take(on_rmc(*r), out.velocity);
    out.utc_time = utc_time(*r);
  } else if (const auto* v = std::get_if<nmea::Vtg>(&m)) {
    take(on_vtg(*v), out.velocity);
  } else if (const auto* h = std::get_if<nmea::Hdt>(&m)) {
    take(on_hdt(*h), out.heading);
  } else if (const auto* s = std::get_if<nmea::Gst>(&m)) {
    on_gst(*s);
  } else if (const auto* z = std::get_if<nmea::Zda>(&m)) {
    out.utc_time = utc_time(*z);
  }
  return out;
}

ValidityTime GnssAssembler::hint(std::int64_t t_rx_ns, const std::optional<nmea::TimeOfDay>& utc) const {
  ValidityTime w = rx_minus_latency(t_rx_ns, latency_s_);
  if (utc) {
    w.source = ValidityTime::Source::utc_time_of_day;
    w.utc_ns = utc->ns;
  }
  return w;
}

const nmea::Gst* GnssAssembler::matching_gst(const nmea::Gga& g) const {
  if (!last_gst_) return nullptr;
  const nmea::Gst& s = *last_gst_;
  const double max_age_s = noise_.gst_max_age_s;
  const double rx_age_s = static_cast<double>(g.t_rx_ns - s.t_rx_ns) * 1e-9;
  if (!(rx_age_s >= 0.0 && rx_age_s <= max_age_s)) return nullptr;
  if (g.utc && s.utc) {
    const std::int64_t age_ns = tod_diff_ns(g.utc->ns, s.utc->ns);
    const std::int64_t seconds_apart = tod_diff_ns(g.utc->ns / kNsPerS * kNsPerS, s.utc->ns / kNsPerS * kNsPerS) / kNsPerS;
    if (seconds_apart > 1 || static_cast<double>(age_ns) * 1e-9 > max_age_s) return nullptr;
  }
  return &s;
}

BridgeResult<Bridged<nav::GnssPosition>> GnssAssembler::on_gga(const nmea::Gga& g) const {
  using R = BridgeResult<Bridged<nav::GnssPosition>>;
  const auto q = static_cast<nmea::FixQuality>(g.fix_quality);
  if (q == nmea::FixQuality::invalid || q == nmea::FixQuality::dead_reckoning || q == nmea::FixQuality::manual ||
      g.fix_quality > static_cast<std::uint8_t>(nmea::FixQuality::simulator) || !g.position)
    return R::refused(BridgeReject::no_fix);
  if (!g.alt_msl_m) return R::refused(BridgeReject::missing_field);
  const double sep_m = g.geoid_sep_m ? *g.geoid_sep_m : noise_.default_geoid_separation_m;
  const double lat_deg = g.position->lat_deg, lon_deg = g.position->lon_deg, h_m = *g.alt_msl_m + sep_m;
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg) || !std::isfinite(h_m)) return R::refused(BridgeReject::non_finite);
  if (std::fabs(lat_deg) > 90.0 || std::fabs(lon_deg) > 180.0 || h_m < nmea::kMinAltitudeM || h_m > nmea::kMaxAltitudeM)
    return R::refused(BridgeReject::implausible_value);

  nav::GnssPosition p;
  p.antenna = nav::Geodetic{lat_deg * nav::kDegToRad, lon_deg * nav::kDegToRad, h_m};
  p.fix_quality = g.fix_quality;
  p.satellites = g.satellites ? static_cast<int>(*g.satellites) : -1;
  p.hdop = g.hdop && std::isfinite(*g.hdop) && *g.hdop >= 0.0 ? *g.hdop : -1.0;
  p.geoid_separation_m = sep_m;

  double sh = noise_.sigma_horizontal_m, sv = noise_.sigma_vertical_m;
  if (noise_.scale_sigma_by_hdop && p.hdop > 1.0) {
    sh *= p.hdop;
    sv *= p.hdop;
  }
  nav::Vec3 sigma(sh, sh, sv);
  if (const nmea::Gst* s = matching_gst(g)) {
    if (usable_sigma(s->sigma_lat_m)) sigma.x() = *s->sigma_lat_m;
    if (usable_sigma(s->sigma_lon_m)) sigma.y() = *s->sigma_lon_m;
    if (usable_sigma(s->sigma_alt_m)) sigma.z() = *s->sigma_alt_m;
  }
  p.sigma_ned_m = sigma.cwiseMax(opt_.min_sigma_m);
  return R::ok({p, hint(g.t_rx_ns, g.utc)});
}

BridgeResult<Bridged<nav::GnssVelocity>> GnssAssembler::velocity(double speed_mps, double course_deg,
                                                                  ValidityTime when) const {
  using R = BridgeResult<Bridged<nav::GnssVelocity>>;
  if (!std::isfinite(speed_mps) || !std::isfinite(course_deg)) return R::refused(BridgeReject::non_finite);
  if (speed_mps < 0.0 || speed_mps > nmea::kMaxSpeedMps || course_deg < 0.0 || course_deg > 360.0)
    return R::refused(BridgeReject::implausible_value);
  if (speed_mps < noise_.min_speed_for_course_mps) return R::refused(BridgeReject::course_undefined);
  const double c = course_deg * nav::kDegToRad;
  nav::GnssVelocity v;
  v.v_n_mps = nav::Vec3(speed_mps * std::cos(c), speed_mps * std::sin(c), 0.0);
  v.sigma_ned_mps = nav::Vec3::Constant(noise_.sigma_velocity_mps);
  v.has_vertical = false;
  return R::ok({v, when});
}

BridgeResult<Bridged<nav::GnssVelocity>> GnssAssembler::on_rmc(const nmea::Rmc& r) const {
  using R = BridgeResult<Bridged<nav::GnssVelocity>>;
  if (!noise_.use_velocity) return R::refused(BridgeReject::unused_by_config);
  if (!r.valid) return R::refused(BridgeReject::status_void);
  if (!r.speed_mps || !r.course_deg) return R::refused(BridgeReject::missing_field);
  return velocity(*r.speed_mps, *r.course_deg, hint(r.t_rx_ns, r.utc));
}

BridgeResult<Bridged<nav::GnssVelocity>> GnssAssembler::on_vtg(const nmea::Vtg& v) const {
  using R = BridgeResult<Bridged<nav::GnssVelocity>>;
  if (!noise_.use_velocity) return R::refused(BridgeReject::unused_by_config);
  if (v.mode == 'N') return R::refused(BridgeReject::status_void);
  if (!v.speed_mps || !v.course_true_deg) return R::refused(BridgeReject::missing_field);
  return velocity(*v.speed_mps, *v.course_true_deg, rx_minus_latency(v.t_rx_ns, latency_s_));
}

BridgeResult<Bridged<nav::GnssHeading>> GnssAssembler::on_hdt(const nmea::Hdt& h) const {
  using R = BridgeResult<Bridged<nav::GnssHeading>>;
  if (!noise_.use_heading) return R::refused(BridgeReject::unused_by_config);
  if (!h.heading_deg) return R::refused(BridgeReject::missing_field);
  if (!std::isfinite(*h.heading_deg)) return R::refused(BridgeReject::non_finite);
  if (*h.heading_deg < 0.0 || *h.heading_deg > 360.0) return R::refused(BridgeReject::implausible_value);
  nav::GnssHeading m;
  m.heading_rad = nav::wrap_pi(*h.heading_deg * nav::kDegToRad);
  m.sigma_rad = noise_.sigma_heading_rad;
  return R::ok({m, rx_minus_latency(h.t_rx_ns, latency_s_)});
}

std::optional<UtcTimeSentence> GnssAssembler::utc_time(const nmea::Zda& z) {
  if (!z.utc || !z.date) return std::nullopt;
  const auto ns = utc_unix_ns(*z.date, *z.utc);
  if (!ns) return std::nullopt;
  return UtcTimeSentence{UtcTimeSentence::Kind::zda, *ns, z.t_rx_ns};
}

std::optional<UtcTimeSentence> GnssAssembler::utc_time(const nmea::Rmc& r) {
  if (!r.valid || !r.utc || !r.date) return std::nullopt;
  const auto ns = utc_unix_ns(*r.date, *r.utc);
  if (!ns) return std::nullopt;
  return UtcTimeSentence{UtcTimeSentence::Kind::rmc, *ns, r.t_rx_ns};
}

}  // namespace navd
