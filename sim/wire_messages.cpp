// SPDX-License-Identifier: Apache-2.0
#include "sim/wire_messages.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>

#include "drivers/depth/pressure_depth.hpp"
#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/kvh/kvh_convert.hpp"
#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/nmea/encoder.hpp"
#include "nav/angle_units.hpp"
#include "sim/wire_export.hpp"

namespace sim {

namespace {

using nav::kRadToDeg;

std::uint64_t unix_us(std::int64_t unix_ns) { return static_cast<std::uint64_t>(std::max<std::int64_t>(0, unix_ns / 1000)); }

void append(std::string& out, const drivers::nmea::Encoded& e, const char* what) {
  if (!e.ok())
    throw std::runtime_error(std::string("NMEA encoder refused ") + what + ": " +
                             std::string(drivers::reject_reason_name(e.error)));
  out.append(e.text());
}

}  // namespace

std::array<std::uint8_t, drivers::kKvhLenA> kvh_frame(const nav::ImuSample& s, std::uint8_t seq,
                                                      const drivers::KvhConfig& cfg, std::int16_t temperature_c) {
  drivers::KvhRawFrame raw = drivers::kvh_from_si({s.dtheta_b_rad.x(), s.dtheta_b_rad.y(), s.dtheta_b_rad.z()},
                                                  {s.dvel_b_mps.x(), s.dvel_b_mps.y(), s.dvel_b_mps.z()}, cfg);
  raw.status = drivers::kKvhStatusAllGood;
  raw.seq = static_cast<std::uint8_t>(seq & 0x7F);
  raw.temperature = temperature_c;
  std::array<std::uint8_t, drivers::kKvhMaxFrameLen> buf{};
  if (drivers::kvh_encode(raw, buf) != drivers::kKvhLenA) throw std::runtime_error("KVH encoder failed");
  std::array<std::uint8_t, drivers::kKvhLenA> out{};
  std::copy_n(buf.begin(), out.size(), out.begin());
  return out;
}

std::string gnss_epoch(std::int64_t utc_unix_ns, const nav::GnssPosition* fix,
                       const std::optional<nav::Vec3>& velocity_n_mps, WithVtg with_vtg) {
  using namespace drivers::nmea;
  const TalkerId gp = TalkerId::from("GP");
  const WireUtc u = wire_utc(utc_unix_ns);
  std::optional<LatLon> pos;
  if (fix) pos = LatLon{fix->antenna.lat_rad * kRadToDeg, std::remainder(fix->antenna.lon_rad * kRadToDeg, 360.0)};
  std::optional<double> speed_mps, course_deg;
  if (fix && velocity_n_mps) {
    speed_mps = std::hypot(velocity_n_mps->x(), velocity_n_mps->y());
    double c = std::atan2(velocity_n_mps->y(), velocity_n_mps->x()) * kRadToDeg;
    course_deg = c < 0.0 ? c + 360.0 : c;
  }
  std::string out;

  Gga gga;
  gga.talker = gp;
  gga.utc = u.tod;
  gga.position = pos;
  gga.fix_quality = 0;
  gga.satellites = 0;
  if (fix) {
    gga.fix_quality = static_cast<std::uint8_t>(fix->fix_quality > 0 ? fix->fix_quality : 1);
    gga.satellites = fix->satellites >= 0 ? std::optional<std::uint32_t>(static_cast<std::uint32_t>(fix->satellites))
                                          : std::nullopt;
    if (fix->hdop >= 0.0) gga.hdop = fix->hdop;
    // MSL altitude and the place's geoid separation (GGA fields 9 and 11): they add up to the
    // antenna's ellipsoidal height.
    const double sep_m = std::isfinite(fix->geoid_separation_m) ? fix->geoid_separation_m : 0.0;
    gga.alt_msl_m = fix->antenna.h_m - sep_m;
    gga.geoid_sep_m = sep_m;
  }
  append(out, encode(gga), "GGA");

  Rmc rmc;
  rmc.talker = gp;
  rmc.utc = u.tod;
  rmc.valid = fix != nullptr;
  rmc.position = pos;
  rmc.date = u.date;
  rmc.mode = fix ? 'A' : 'N';
  rmc.speed_mps = speed_mps;
  rmc.course_deg = course_deg;
  append(out, encode(rmc), "RMC");

  if (with_vtg == WithVtg::yes) {
    Vtg vtg;
    vtg.talker = gp;
    vtg.course_true_deg = course_deg;
    vtg.speed_mps = speed_mps;
    vtg.mode = fix ? 'A' : 'N';
    append(out, encode(vtg), "VTG");
  }

  if (fix) {
    Gst gst;
    gst.talker = gp;
    gst.utc = u.tod;
    const double sn = fix->sigma_ned_m.x(), se = fix->sigma_ned_m.y();
    gst.sigma_major_m = std::max(sn, se);
    gst.sigma_minor_m = std::min(sn, se);
    gst.orientation_deg = sn >= se ? 0.0 : 90.0;
    gst.sigma_lat_m = sn;
    gst.sigma_lon_m = se;
    gst.sigma_alt_m = fix->sigma_ned_m.z();
    append(out, encode(gst), "GST");
  }

  Zda zda;
  zda.talker = gp;
  zda.utc = u.tod;
  zda.date = u.date;
  zda.zone_hours = 0;
  zda.zone_minutes = 0;
  append(out, encode(zda), "ZDA");
  return out;
}

std::string dvl_report(const nav::DvlVelocity& d, const DvlOptions& spec, std::int64_t validity_utc_unix_ns,
                       std::int64_t transmission_utc_unix_ns, double time_since_last_ms) {
  drivers::dvl::WlVelocity w;
  w.velocity_mps = {d.v_d_mps.x(), d.v_d_mps.y(), d.v_d_mps.z()};
  w.velocity_valid = d.valid;
  w.has_covariance = true;
  if (d.valid) {
    if (d.has_covariance) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) w.covariance_m2ps2[static_cast<std::size_t>(r * 3 + c)] = d.cov_d(r, c);
    } else {
      const double sigma = spec.sigma_fraction_of_speed * d.v_d_mps.norm() + spec.sigma_floor_mps;
      for (std::size_t k = 0; k < 3; ++k) w.covariance_m2ps2[k * 4] = sigma * sigma;
    }
    w.fom_mps = std::sqrt(std::max({w.covariance_m2ps2[0], w.covariance_m2ps2[4], w.covariance_m2ps2[8]}));
  }
  if (d.altitude_m >= 0.0) w.altitude_m = d.altitude_m;
  w.time_since_last_ms = time_since_last_ms;
  w.time_of_validity_us = unix_us(validity_utc_unix_ns);
  w.time_of_transmission_us = unix_us(transmission_utc_unix_ns);
  w.tracking_mode = drivers::dvl::TrackingMode::bottom;
  return drivers::dvl::encode_wl_velocity(w);
}

std::string depth_sentence(const nav::Depth& d) {
  drivers::depth::Prvat m;
  m.pressure_pa = drivers::depth::pressure_from_depth_pa(d.depth_m, wire_depth_config());
  return drivers::depth::encode_prvat(m);
}

}  // namespace sim
