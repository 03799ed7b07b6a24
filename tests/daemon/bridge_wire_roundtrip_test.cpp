// SPDX-License-Identifier: Apache-2.0
// The proof of the mappings: `navsim export --wire` writes the sensor streams both as CSV (the
// simulated nav:: measurements) and as the sensors' wire bytes (the drivers' encoders). Here the
// wire bytes go through the drivers' parsers and the bridges, and must come back as the CSV
// measurements, to the resolution of each wire format, with the time hints pointing at the
// simulated times of validity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "daemon/bridge/depth_bridge.hpp"
#include "daemon/bridge/dvl_bridge.hpp"
#include "daemon/bridge/gnss_bridge.hpp"
#include "daemon/bridge/kvh_bridge.hpp"
#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/kvh/kvh_parser.hpp"
#include "drivers/nmea/parser.hpp"

namespace {

namespace fs = std::filesystem;
using Rows = std::vector<std::vector<double>>;

constexpr std::int64_t kS = 1'000'000'000LL;
constexpr std::int64_t kUtcStartNs = 1'767'225'600LL * kS;  // 2026-01-01T00:00:00Z, passed to navsim
constexpr double kDeg = M_PI / 180.0;

Rows read_csv(const fs::path& path) {
  std::ifstream f(path);
  Rows rows;
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l + "\n");
  return lines;
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::int64_t t_ns_of(double t_s) { return std::llround(t_s * 1e3) * 1'000'000LL; }  // CSV t_s: ms grid

/// The export, once per test program, in a private directory removed at the end.
class WireRoundTrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char tmpl[] = "/tmp/navd_bridge_wire_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    // traj03 with GNSS velocity (RMC speed/course) and a 5 s GNSS outage (GGA quality 0).
    const std::string cmd = std::string(NAVSIM_EXE) +
                            " export --trajectory traj03 --seed 1 --duration-s 60 --gnss-velocity on "
                            "--gnss-outage 20,5 --wire --wire-utc-start 2026-01-01T00:00:00Z --out " +
                            dir_.string() + " > " + (dir_ / "navsim.log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path WireRoundTrip::dir_;

TEST_F(WireRoundTrip, KvhFramesBridgeToTheImuCsv) {
  const Rows csv = read_csv(dir_ / "imu.csv");
  const std::vector<std::uint8_t> bytes = read_bytes(dir_ / "imu.kvh");
  ASSERT_GE(csv.size(), 2u);
  ASSERT_EQ(bytes.size(), csv.size() * drivers::kKvhLenA);

  // sim/wire_export.hpp: format A, delta angle in rad, delta velocity in m/s, DR = IMU rate.
  navd::SensorOptions s;
  s.kvh.format = drivers::KvhFormat::A;
  s.kvh.gyro_mode = drivers::KvhGyroMode::delta;
  s.kvh.angle_unit = drivers::KvhAngleUnit::rad;
  s.kvh.accel_mode = drivers::KvhAccelMode::delta_velocity_mps;
  const double dt_s = csv[1][0] - csv[0][0];
  s.kvh.data_rate_hz = 1.0 / dt_s;
  const navd::KvhBridge straight(s);
  s.mounting_rpy_rad = {0, 0, 90 * kDeg};
  const navd::KvhBridge yawed(s);

  std::vector<drivers::kvh::KvhSample> samples;
  const auto keep = [&](const drivers::kvh::KvhMessage& m) {
    if (const auto* x = std::get_if<drivers::kvh::KvhSample>(&m)) samples.push_back(*x);
  };
  drivers::kvh::KvhParser parser(s.kvh);
  for (std::size_t k = 0; k < csv.size(); ++k)  // one frame per read, stamped at its sample time
    parser.feed({std::span(bytes.data() + k * drivers::kKvhLenA, drivers::kKvhLenA), t_ns_of(csv[k][0])}, keep);
  parser.finish();
  ASSERT_EQ(parser.counters().total_rejected(), 0u);  // no bad frame and no BIT message
  ASSERT_EQ(samples.size(), csv.size());

  // float32 on the wire: |decoded - x| <= |x| 2^-24; the CSV prints 13 significant digits.
  const double rel = std::ldexp(1.0, -24) + 1e-12;
  for (std::size_t k = 0; k < csv.size(); ++k) {
    const nav::Time t{samples[k].t_rx_ns};
    const auto r = straight.map(samples[k], t, dt_s);
    ASSERT_TRUE(r) << k << " " << navd::to_string(r.reject);
    EXPECT_EQ(r.value->t.ns, t_ns_of(csv[k][0]));
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::fabs(r.value->dtheta_b_rad[i] - csv[k][1 + i]), rel * std::fabs(csv[k][1 + i])) << k;
      ASSERT_LE(std::fabs(r.value->dvel_b_mps[i] - csv[k][4 + i]), rel * std::fabs(csv[k][4 + i])) << k;
    }
    // The same bytes from an IMU mounted with its x axis to starboard: body = Rz(90) case.
    // Rz(90) has cos(pi/2) = 6e-17 off the permutation: 1e-16 relative slack.
    const auto y = yawed.map(samples[k], t, dt_s);
    ASSERT_TRUE(y);
    const nav::Vec3& a = r.value->dvel_b_mps;
    const nav::Vec3& b = y.value->dvel_b_mps;
    const double tol = 1e-16 * a.norm();
    ASSERT_NEAR(b.x(), -a.y(), tol) << k;
    ASSERT_NEAR(b.y(), a.x(), tol) << k;
    ASSERT_NEAR(b.z(), a.z(), tol) << k;
  }
}

TEST_F(WireRoundTrip, NmeaBridgesToTheGnssCsv) {
  namespace nmea = drivers::nmea;
  const Rows csv = read_csv(dir_ / "gnss.csv");
  std::map<std::int64_t, std::vector<double>> vel;  // t_ns -> gnss_velocity.csv row
  for (const auto& r : read_csv(dir_ / "gnss_velocity.csv")) vel[t_ns_of(r[0])] = r;
  ASSERT_FALSE(csv.empty());

  navd::SensorOptions s;
  s.kind = navd::SensorKind::gnss;
  s.latency_s = 0.05;
  s.gnss.sigma_horizontal_m = 3.0;  // distinct from the simulated 10/10/15 m of the GST
  s.gnss.sigma_vertical_m = 6.0;
  s.gnss.min_speed_for_course_mps = 0.0;  // every RMC velocity, to compare them all
  navd::GnssAssembler a(s);

  nmea::NmeaParser parser;
  std::size_t fix = 0, no_fix = 0, velocities = 0, zda = 0, rmc_times = 0;
  std::int64_t prev_fix_utc_ns = -10 * kS;
  for (const std::string& line : read_lines(dir_ / "gnss.nmea")) {
    // Every exported sentence has hhmmss.ss as field 1: received 50 ms after that UTC.
    nmea::TimeOfDay tod;
    ASSERT_TRUE(nmea::parse_time_of_day(line.substr(7, 9), tod)) << line;
    const std::int64_t t_rx = tod.ns + 50'000'000;
    parser.feed({bytes_of(line), t_rx}, [&](const nmea::Message& m, const nmea::Sentence&) {
      const navd::GnssOutput o = a.feed(m);
      if (std::holds_alternative<nmea::Gga>(m)) {
        if (!o.position) {
          EXPECT_EQ(o.reject, navd::BridgeReject::no_fix);
          ++no_fix;
          return;
        }
        ASSERT_LT(fix, csv.size());
        const std::vector<double>& g = csv[fix++];
        const nav::GnssPosition& p = o.position->m;
        // ddmm.mmmmm: <= 0.5e-5 min = 8.3e-8 deg (~1 cm) + the CSV's 10 decimals.
        constexpr double kLatLonTolDeg = 0.5e-5 / 60.0 + 5e-11 + 1e-12;
        EXPECT_NEAR(p.antenna.lat_rad / kDeg, g[1], kLatLonTolDeg);
        EXPECT_NEAR(p.antenna.lon_rad / kDeg, g[2], kLatLonTolDeg);
        // Altitude 2 decimals + geoid 0.00 (the export's ellipsoid-as-geoid) + CSV 4 decimals.
        EXPECT_NEAR(p.antenna.h_m, g[3], 0.005 + 5e-5 + 1e-9);
        EXPECT_EQ(p.fix_quality, 1);
        // Sigma: the previous epoch's GST (1 s before) when that epoch had a fix, else the
        // configuration (the first fix, the first after the outage). GST: 2 decimals.
        const std::int64_t utc_ns = o.position->when.utc_ns;
        const bool gst_before = utc_ns - prev_fix_utc_ns == kS;
        prev_fix_utc_ns = utc_ns;
        const nav::Vec3 expect = gst_before ? nav::Vec3(g[4], g[5], g[6]) : nav::Vec3(3.0, 3.0, 6.0);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.sigma_ned_m[i], expect[i], 0.0055) << "fix " << fix;
        // Time: the fix's UTC of day = simulated time (the export starts at midnight).
        EXPECT_EQ(o.position->when.source, navd::ValidityTime::Source::utc_time_of_day);
        EXPECT_EQ(utc_ns, t_ns_of(g[0]));
      } else if (const auto* rmc = std::get_if<nmea::Rmc>(&m)) {
        if (!rmc->valid) {
          EXPECT_EQ(o.reject, navd::BridgeReject::status_void);
          EXPECT_FALSE(o.utc_time);
          return;
        }
        ASSERT_TRUE(o.utc_time);
        EXPECT_EQ(o.utc_time->utc_unix_ns, kUtcStartNs + rmc->utc->ns);
        ++rmc_times;
        ASSERT_TRUE(o.velocity) << navd::to_string(o.reject);
        const auto it = vel.find(o.velocity->when.utc_ns);
        ASSERT_NE(it, vel.end()) << o.velocity->when.utc_ns;
        const double vn = it->second[1], ve = it->second[2], speed = std::hypot(vn, ve);
        // Speed in knots with 2 decimals (2.6e-3 m/s), course with 2 decimals (0.005 deg as a
        // transverse error of speed * 8.7e-5), CSV 5 decimals per component.
        const double tol = 0.005 * nmea::kKnotToMps + speed * 0.005 * kDeg + 1e-5;
        EXPECT_NEAR(o.velocity->m.v_n_mps.x(), vn, tol);
        EXPECT_NEAR(o.velocity->m.v_n_mps.y(), ve, tol);
        EXPECT_FALSE(o.velocity->m.has_vertical);
        ++velocities;
      } else if (std::holds_alternative<nmea::Zda>(m)) {
        ASSERT_TRUE(o.utc_time);
        EXPECT_EQ(o.utc_time->kind, navd::UtcTimeSentence::Kind::zda);
        EXPECT_EQ(o.utc_time->utc_unix_ns + 50'000'000, kUtcStartNs + o.utc_time->t_rx_ns);
        ++zda;
      }
    });
  }
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(fix, csv.size());
  EXPECT_EQ(fix, 55u);  // 1 Hz over (0, 60] minus the 5 s outage
  EXPECT_EQ(no_fix, 5u);
  EXPECT_EQ(velocities, vel.size());
  EXPECT_EQ(rmc_times, fix);
  EXPECT_EQ(zda, fix + no_fix);  // ZDA also during the outage: the clock keeps its labels
}

TEST_F(WireRoundTrip, DvlJsonBridgesToTheDvlCsv) {
  namespace dvl = drivers::dvl;
  const Rows csv = read_csv(dir_ / "dvl.csv");
  const std::vector<std::string> lines = read_lines(dir_ / "dvl.jsonl");
  ASSERT_EQ(lines.size(), csv.size());

  navd::SensorOptions s;
  s.kind = navd::SensorKind::dvl;
  s.dvl.tov_policy = navd::DvlOptions::TovPolicy::auto_detect;
  s.dvl.transport_latency_s = 0.1;  // received 100 ms after the (unmodelled-latency) transmission
  const navd::DvlBridge b(s);

  dvl::WlJsonParser parser;
  std::size_t k = 0, invalid = 0;
  for (const std::string& line : lines) {
    const std::int64_t t_valid = t_ns_of(csv[k][0]);
    parser.feed({bytes_of(line), t_valid + 100'000'000}, [&](const dvl::WlMessage& m, std::string_view) {
      const auto* v = std::get_if<dvl::WlVelocity>(&m);
      ASSERT_NE(v, nullptr);
      const auto r = b.map(*v);
      ASSERT_TRUE(r) << navd::to_string(r.reject);
      const nav::DvlVelocity& d = r.value->m;
      const bool valid = csv[k][4] != 0.0;
      EXPECT_EQ(d.valid, valid) << k;
      invalid += valid ? 0 : 1;
      // JSON round-trip exact numbers; the CSV prints 6 decimals.
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.v_d_mps[i], csv[k][1 + static_cast<std::size_t>(i)], 5e-7 + 1e-12) << k;
      EXPECT_EQ(d.has_covariance, valid);  // invalid reports carry a zero covariance
      if (valid) {
        EXPECT_NEAR(d.cov_d(0, 0), v->fom_mps * v->fom_mps, 1e-15);
      }
      // The simulator's flat seabed 40 m below the surface, the head 1 m below the IMU of a vehicle
      // in waves: the bridge passes the altitude through; without bottom lock there is none.
      if (valid) {
        EXPECT_NEAR(d.altitude_m, 39.0, 1.0) << k;
      } else {
        EXPECT_EQ(d.altitude_m, -1.0) << k;
      }
      // Time: tov = UTC of the simulated time; tot = tov, so the rx-based fallback is
      // rx - (0 + transport) = the same instant, and the agreement check passes.
      const navd::ValidityTime& w = r.value->when;
      EXPECT_EQ(w.source, navd::ValidityTime::Source::utc_unix);
      EXPECT_EQ(w.utc_ns, kUtcStartNs + t_valid);
      EXPECT_EQ(w.rx_based().ns, t_valid);
      const navd::ResolvedTime t = navd::resolve_validity(w, w.utc_ns - kUtcStartNs);  // a perfect UTC mapping
      EXPECT_TRUE(t.from_utc);
      EXPECT_EQ(t.t.ns, t_valid);
      ++k;
    });
  }
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(k, csv.size());
  EXPECT_EQ(csv.size(), 120u);  // 2 Hz over (0, 60]
  EXPECT_LT(invalid, csv.size());
}

TEST_F(WireRoundTrip, PrvatBridgesToTheDepthCsv) {
  namespace depth = drivers::depth;
  const Rows csv = read_csv(dir_ / "depth.csv");
  const std::vector<std::string> lines = read_lines(dir_ / "depth.prvat");
  ASSERT_EQ(lines.size(), csv.size());

  navd::SensorOptions s;
  s.kind = navd::SensorKind::depth;
  s.depth_sigma_m = 0.03;
  s.latency_s = 0.02;
  const navd::DepthBridge b(s);
  const depth::DepthConfig cfg;  // sim/wire_export.hpp: wire_depth_config() = the defaults
  depth::DepthParser parser(cfg);
  // Pressure in dbar with 4 decimals: 0.5 Pa = 5e-5 m of depth; + the CSV's 4 decimals.
  const double tol = 0.5 / (cfg.water_density_kgpm3 * cfg.gravity_mps2) + 5e-5 + 1e-9;
  std::size_t k = 0;
  for (const std::string& line : lines) {
    const std::int64_t t_valid = t_ns_of(csv[k][0]);
    parser.feed({bytes_of(line), t_valid + 20'000'000}, [&](const depth::DepthMessage& m, const drivers::nmea::Sentence&) {
      const auto r = b.map(m);
      ASSERT_TRUE(r) << navd::to_string(r.reject);
      EXPECT_NEAR(r.value->m.depth_m, csv[k][1], tol) << k;
      EXPECT_EQ(r.value->m.sigma_m, 0.03);
      EXPECT_EQ(r.value->when.rx_based().ns, t_valid);
      ++k;
    });
  }
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(k, csv.size());
  EXPECT_EQ(csv.size(), 60u);
}

}  // namespace
