// SPDX-License-Identifier: Apache-2.0
// `navsim export --wire` (sim/wire_export.hpp): every wire file decodes back with the drivers'
// own parsers, with zero rejects, one message per CSV row, and the CSV values to the protocol's
// resolution. Also through navdecode (the command-line decoder) and through the navsim CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/depth/prvat.hpp"
#include "drivers/dvl/wl_json.hpp"
#include "drivers/kvh/kvh_parser.hpp"
#include "drivers/nmea/parser.hpp"
#include "sim/cli_options.hpp"
#include "sim/export_csv.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/wire_export.hpp"

namespace {

using Rows = std::vector<std::vector<double>>;

Rows read_csv(const std::string& path) {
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

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// Feeds `bytes` in chunks of an odd size (frames split across chunk boundaries).
template <class F>
void chunked(const std::vector<std::uint8_t>& bytes, F&& feed) {
  constexpr std::size_t kChunk = 997;
  for (std::size_t off = 0; off < bytes.size(); off += kChunk)
    feed(std::span<const std::uint8_t>(bytes.data() + off, std::min(kChunk, bytes.size() - off)));
}

std::int64_t t_ns_of(double t_s) { return std::llround(t_s * 1e3) * 1'000'000LL; }  // CSV t_s: ms grid

struct Exported {
  std::string dir;
  sim::Scenario sc;
  sim::SensorStreams st;
  sim::WireCounts counts;
};

/// 60 s straight trajectory, fixed seed, GNSS velocity on (RMC speed/course), a 10 s GNSS outage
/// at 20 s, DVL bottom-lock loss 40..45 s and 10 % random dropouts (invalid DVL reports).
const Exported& exported() {
  static const Exported e = [] {
    Exported x;
    x.dir = (std::filesystem::temp_directory_path() / ("navsim_wire_test_" + std::to_string(getpid()))).string();
    std::filesystem::remove_all(x.dir);
    sim::CliOverrides o;
    o.trajectory = "straight";
    o.seed = 11;
    o.duration_s = 60.0;
    o.gnss_outages = {"20,10"};
    o.gnss_velocity = "on";
    x.sc = sim::build_scenario(o);
    x.sc.dvl.bottom_lock_loss = {{40.0, 5.0}};
    x.sc.dvl.dropout_probability = 0.1;
    const sim::Truth truth = sim::make_truth(x.sc);
    x.st = sim::generate_streams(x.sc, truth);
    sim::export_csv(x.sc, truth, x.st, x.dir);
    x.counts = sim::export_wire(x.sc, x.st, x.dir);  // default UTC start 2026-01-01T00:00:00Z
    return x;
  }();
  return e;
}

class WireExport : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { std::filesystem::remove_all(exported().dir); }
};

TEST(WireUtcStart, IsoAndUnixSeconds) {
  EXPECT_EQ(sim::parse_wire_utc_start("2026-01-01T00:00:00Z"), sim::kDefaultWireUtcStartNs);
  EXPECT_EQ(sim::parse_wire_utc_start("1767225600"), sim::kDefaultWireUtcStartNs);
  EXPECT_EQ(sim::parse_wire_utc_start("1767225600.25"), sim::kDefaultWireUtcStartNs + 250'000'000);
  EXPECT_EQ(sim::parse_wire_utc_start("2026-01-01T00:00:00.125Z"), sim::kDefaultWireUtcStartNs + 125'000'000);
  EXPECT_EQ(sim::parse_wire_utc_start("2024-02-29T12:34:56Z"), 1'709'210'096LL * 1'000'000'000LL);
  for (const char* bad : {"", "2026-02-30T00:00:00Z", "2026-01-01T24:00:00Z", "2026-01-01 00:00:00", "-5", "12x", "1.2.3"})
    EXPECT_THROW(sim::parse_wire_utc_start(bad), std::invalid_argument) << bad;
}

TEST_F(WireExport, KvhFramesDecodeToTheImuCsv) {
  const Exported& e = exported();
  const Rows csv = read_csv(e.dir + "/imu.csv");
  const std::vector<std::uint8_t> bytes = read_bytes(e.dir + "/imu.kvh");
  ASSERT_EQ(bytes.size(), csv.size() * drivers::kKvhLenA);

  std::vector<drivers::kvh::KvhSample> samples;
  drivers::kvh::KvhParser parser(sim::wire_kvh_config(e.st));
  chunked(bytes, [&](std::span<const std::uint8_t> c) {
    parser.feed({c, 0}, [&](const drivers::kvh::KvhMessage& m) {
      if (const auto* s = std::get_if<drivers::kvh::KvhSample>(&m)) samples.push_back(*s);
    });
  });
  parser.finish();

  EXPECT_EQ(parser.counters().total_rejected(), 0u);  // no bad frame and no BIT message
  EXPECT_EQ(parser.stats().bytes_skipped, 0u);
  EXPECT_EQ(parser.stats().lost_samples, 0u);
  ASSERT_EQ(samples.size(), csv.size());
  ASSERT_EQ(csv.size(), e.st.imu.size());
  ASSERT_EQ(csv.size(), 6000u);  // 100 Hz over (0, 60]
  // The wire carries IEEE-754 float32: the decoded value is exactly float(x) of the simulated
  // increment, so |decoded - x| <= |x| 2^-24 (half an ulp, round to nearest); the CSV prints x
  // with 13 significant digits (%.12e, relative error <= 5e-13).
  const double rel = std::ldexp(1.0, -24) + 1e-12;
  for (std::size_t k = 0; k < csv.size(); ++k) {
    const drivers::KvhSample& s = samples[k];
    ASSERT_EQ(s.raw.seq, k % 128) << k;
    ASSERT_EQ(s.raw.status, drivers::kKvhStatusAllGood);
    ASSERT_EQ(s.lost_before, 0u);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(s.dtheta_rad[i], static_cast<double>(static_cast<float>(e.st.imu[k].dtheta_b_rad[i]))) << k;
      ASSERT_EQ(s.dv_mps[i], static_cast<double>(static_cast<float>(e.st.imu[k].dvel_b_mps[i]))) << k;
      ASSERT_LE(std::fabs(s.dtheta_rad[i] - csv[k][1 + i]), rel * std::fabs(csv[k][1 + i])) << k << " gyro " << i;
      ASSERT_LE(std::fabs(s.dv_mps[i] - csv[k][4 + i]), rel * std::fabs(csv[k][4 + i])) << k << " accel " << i;
    }
  }
}

TEST_F(WireExport, NmeaDecodesToTheGnssCsv) {
  namespace nmea = drivers::nmea;
  const Exported& e = exported();
  const Rows csv = read_csv(e.dir + "/gnss.csv");
  const Rows vel = read_csv(e.dir + "/gnss_velocity.csv");
  const std::vector<std::uint8_t> bytes = read_bytes(e.dir + "/gnss.nmea");
  nmea::NmeaParser parser;
  std::vector<nmea::Message> msgs;
  chunked(bytes, [&](std::span<const std::uint8_t> c) {
    parser.feed({c, 0}, [&](const nmea::Message& m, const nmea::Sentence&) { msgs.push_back(m); });
  });
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(parser.counters().good(), msgs.size());
  EXPECT_EQ(msgs.size(), e.counts.nmea_sentences);

  // Epoch = GGA, RMC, [GST if fixed], ZDA.
  const nmea::Date day{2026, 1, 1};  // 60 s after the default start 2026-01-01T00:00:00Z
  std::size_t row = 0, no_fix = 0, i = 0;
  while (i < msgs.size()) {
    const auto* gga = std::get_if<nmea::Gga>(&msgs[i++]);
    ASSERT_NE(gga, nullptr) << "sentence " << i;
    ASSERT_LT(i + 1, msgs.size());
    const auto* rmc = std::get_if<nmea::Rmc>(&msgs[i++]);
    ASSERT_NE(rmc, nullptr);
    EXPECT_EQ(gga->talker, nmea::TalkerId::from("GP"));
    ASSERT_TRUE(gga->utc && rmc->utc);
    EXPECT_EQ(rmc->utc, gga->utc);
    EXPECT_EQ(rmc->date, day);
    if (gga->fix_quality == 0) {  // outage epoch: no position, RMC void, no GST
      const double t_s = static_cast<double>(gga->utc->ns) * 1e-9;
      EXPECT_TRUE(t_s >= 20.0 && t_s < 30.0) << t_s;
      EXPECT_FALSE(gga->position);
      EXPECT_FALSE(rmc->valid);
      EXPECT_FALSE(rmc->position);
      ++no_fix;
    } else {
      ASSERT_LT(row, csv.size());
      const std::vector<double>& g = csv[row];
      // UTC: hhmmss.ss (10 ms); the fix times are on the 10 ms IMU grid, so exact.
      EXPECT_EQ(gga->utc->ns, t_ns_of(g[0]));
      EXPECT_EQ(gga->fix_quality, 1);
      EXPECT_EQ(gga->satellites, 10u);
      ASSERT_TRUE(gga->position && rmc->position && rmc->valid);
      // Lat/lon: minutes with 5 decimals, rounded once: <= 0.5e-5 min = 8.33e-8 deg, plus the
      // CSV's 10 decimals (5e-11 deg).
      constexpr double kLatLonTol = 0.5e-5 / 60.0 + 5e-11 + 1e-12;
      EXPECT_NEAR(gga->position->lat_deg, g[1], kLatLonTol);
      EXPECT_NEAR(gga->position->lon_deg, g[2], kLatLonTol);
      EXPECT_NEAR(rmc->position->lat_deg, g[1], kLatLonTol);
      EXPECT_NEAR(rmc->position->lon_deg, g[2], kLatLonTol);
      // Altitude (MSL + the scenario's geoid separation = ellipsoidal height): 2 decimals (0.005 m) + CSV
      // 4 decimals (5e-5 m).
      ASSERT_TRUE(gga->alt_msl_m && gga->geoid_sep_m);
      EXPECT_NEAR(*gga->alt_msl_m + *gga->geoid_sep_m, g[3], 0.005 + 5e-5 + 1e-9);
      // RMC speed: knots with 2 decimals (0.005 kn = 2.57e-3 m/s) + CSV vn, ve at 5 decimals
      // (|d speed| <= sqrt(2) 5e-6 m/s).
      ASSERT_LT(row, vel.size());
      const double vn = vel[row][1], ve = vel[row][2], speed = std::hypot(vn, ve);
      ASSERT_TRUE(rmc->speed_mps && rmc->course_deg);
      EXPECT_NEAR(*rmc->speed_mps, speed, 0.005 * nmea::kKnotToMps + 7.1e-6 + 1e-9);
      // Course: 2 decimals (0.005 deg) + CSV rounding seen as an angle (7.1e-6 m/s / speed rad).
      if (speed > 0.05) {
        double course = std::atan2(ve, vn) * 180.0 / M_PI;
        if (course < 0.0) course += 360.0;
        double d = std::fabs(*rmc->course_deg - course);
        d = std::min(d, 360.0 - d);
        EXPECT_LE(d, 0.005 + 7.1e-6 / speed * 180.0 / M_PI + 1e-9) << "row " << row;
      }
      const auto* gst = std::get_if<nmea::Gst>(&msgs[i++]);
      ASSERT_NE(gst, nullptr);
      EXPECT_EQ(gst->utc, gga->utc);
      // Sigmas: 2 decimals (0.005 m) + CSV 3 decimals (5e-4 m).
      ASSERT_TRUE(gst->sigma_lat_m && gst->sigma_lon_m && gst->sigma_alt_m);
      EXPECT_NEAR(*gst->sigma_lat_m, g[4], 0.0055);
      EXPECT_NEAR(*gst->sigma_lon_m, g[5], 0.0055);
      EXPECT_NEAR(*gst->sigma_alt_m, g[6], 0.0055);
      ++row;
    }
    const auto* zda = i < msgs.size() ? std::get_if<nmea::Zda>(&msgs[i]) : nullptr;
    ASSERT_NE(zda, nullptr);
    ++i;
    EXPECT_EQ(zda->utc, gga->utc);
    EXPECT_EQ(zda->date, day);
    EXPECT_EQ(zda->zone_hours, 0);
    EXPECT_EQ(zda->zone_minutes, 0);
  }
  EXPECT_EQ(row, csv.size());
  EXPECT_EQ(row, e.counts.gnss_fixes);
  EXPECT_EQ(csv.size(), 50u);   // 1 Hz over (0, 60] minus the 10 s outage
  EXPECT_EQ(no_fix, 10u);       // epochs 20 .. 29 s
  EXPECT_EQ(no_fix, e.counts.gnss_no_fix);
}

TEST_F(WireExport, DvlJsonDecodesToTheDvlCsv) {
  namespace dvl = drivers::dvl;
  const Exported& e = exported();
  const Rows csv = read_csv(e.dir + "/dvl.csv");
  const std::vector<std::uint8_t> bytes = read_bytes(e.dir + "/dvl.jsonl");
  dvl::WlJsonParser parser;
  std::vector<dvl::WlVelocity> v;
  std::size_t others = 0;
  chunked(bytes, [&](std::span<const std::uint8_t> c) {
    parser.feed({c, 0}, [&](const dvl::WlMessage& m, std::string_view) {
      if (const auto* p = std::get_if<dvl::WlVelocity>(&m)) v.push_back(*p);
      else ++others;
    });
  });
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(others, 0u);
  ASSERT_EQ(v.size(), csv.size());
  ASSERT_EQ(csv.size(), 120u);  // 2 Hz over (0, 60]
  std::size_t invalid = 0;
  for (std::size_t k = 0; k < csv.size(); ++k) {
    const bool valid = csv[k][4] != 0.0;
    EXPECT_EQ(v[k].velocity_valid, valid) << k;
    invalid += valid ? 0 : 1;
    for (int i = 0; i < 3; ++i) {
      // JSON numbers are printed round-trip exact (nlohmann: shortest repr): equal to the
      // simulated double; the CSV has 6 decimals (5e-7 m/s).
      EXPECT_EQ(v[k].velocity_mps[static_cast<std::size_t>(i)], e.st.dvl[k].v_d_mps[i]) << k;
      EXPECT_NEAR(v[k].velocity_mps[static_cast<std::size_t>(i)], csv[k][1 + static_cast<std::size_t>(i)], 5e-7 + 1e-12);
    }
    // Times: Unix microseconds of 2026-01-01T00:00:00Z + t (t on the 10 ms grid: exact).
    ASSERT_TRUE(v[k].time_of_validity_us);
    EXPECT_EQ(*v[k].time_of_validity_us,
              static_cast<std::uint64_t>((sim::kDefaultWireUtcStartNs + t_ns_of(csv[k][0])) / 1000));
    EXPECT_TRUE(v[k].has_covariance);
    if (valid) {
      EXPECT_GT(v[k].fom_mps, 0.0);
      EXPECT_NEAR(v[k].covariance_m2ps2[0], v[k].fom_mps * v[k].fom_mps, 1e-15);
    }
    if (valid) {
      // The default seabed 40 m below the surface; the head 1 m below the IMU of a vehicle on
      // the surface, lever arm turned by roll and pitch and the vehicle heaving: within 1 m.
      ASSERT_TRUE(v[k].altitude_m) << k;
      EXPECT_EQ(*v[k].altitude_m, e.st.dvl[k].altitude_m) << k;
      EXPECT_NEAR(*v[k].altitude_m, 39.0, 1.0) << k;
    } else {
      EXPECT_FALSE(v[k].altitude_m) << k;  // no bottom lock, no altitude: sent as -1
    }
  }
  EXPECT_GE(invalid, 10u);  // 40..45 s bottom-lock loss plus dropouts
  EXPECT_LT(invalid, csv.size());
}

TEST_F(WireExport, PrvatDecodesToTheDepthCsv) {
  namespace depth = drivers::depth;
  const Exported& e = exported();
  const Rows csv = read_csv(e.dir + "/depth.csv");
  const std::vector<std::uint8_t> bytes = read_bytes(e.dir + "/depth.prvat");
  depth::DepthParser parser(sim::wire_depth_config());
  std::vector<depth::Prvat> p;
  std::size_t others = 0;
  chunked(bytes, [&](std::span<const std::uint8_t> c) {
    parser.feed({c, 0}, [&](const depth::DepthMessage& m, const drivers::nmea::Sentence&) {
      if (const auto* x = std::get_if<depth::Prvat>(&m)) p.push_back(*x);
      else ++others;
    });
  });
  parser.finish();
  EXPECT_EQ(parser.counters().total_rejected(), 0u);
  EXPECT_EQ(others, 0u);
  ASSERT_EQ(p.size(), csv.size());
  ASSERT_EQ(csv.size(), 60u);
  const depth::DepthConfig cfg = sim::wire_depth_config();
  // Pressure in dbar with 4 decimals: <= 0.5 Pa, i.e. 0.5 / (rho g) = 5.0e-5 m of depth; plus the
  // CSV's 4 decimals (5e-5 m).
  const double tol = 0.5 / (cfg.water_density_kgpm3 * cfg.gravity_mps2) + 5e-5 + 1e-9;
  for (std::size_t k = 0; k < csv.size(); ++k) {
    ASSERT_TRUE(p[k].depth_m);
    EXPECT_FALSE(p[k].altitude_m);
    EXPECT_NEAR(*p[k].depth_m, csv[k][1], tol) << k;
  }
}

/// Runs navdecode on a file; returns its last line's "stats" object.
nlohmann::json navdecode_stats(const std::string& args, const std::string& file, std::size_t& lines) {
  const std::string out = file + ".navdecode.jsonl";
  const std::string cmd = std::string(NAVDECODE_EXE) + " " + args + " " + file + " > " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(out);
  std::string line, last;
  lines = 0;
  while (std::getline(f, line)) {
    ++lines;
    last = line;
  }
  const nlohmann::json j = nlohmann::json::parse(last, nullptr, false);
  return j.is_object() && j.contains("stats") ? j["stats"] : nlohmann::json::object();
}

void expect_no_rejects(const nlohmann::json& stats, const std::string& what) {
  for (std::size_t r = 1; r < drivers::kRejectReasonCount; ++r) {
    const std::string name(drivers::reject_reason_name(static_cast<drivers::RejectReason>(r)));
    ASSERT_TRUE(stats.contains(name)) << what << ": " << name << " in " << stats.dump();
    EXPECT_EQ(stats[name].get<std::uint64_t>(), 0u) << what << ": " << name;
  }
}

TEST_F(WireExport, NavdecodeDecodesEveryFile) {
  const Exported& e = exported();
  std::size_t lines = 0;
  nlohmann::json s = navdecode_stats("--protocol kvh1750 --format A", e.dir + "/imu.kvh", lines);
  expect_no_rejects(s, "kvh1750");
  EXPECT_EQ(s.value("samples", 0u), e.st.imu.size());
  EXPECT_EQ(s.value("lost_samples", 1u), 0u);
  EXPECT_EQ(lines, e.st.imu.size() + 1);  // one object per frame + stats
  {
    // With the export's settings (100 Hz, delta angle in rad, delta velocity in m/s) navdecode's
    // SI increments are the simulated ones to float32 resolution (2^-24 relative).
    const std::string out = e.dir + "/imu.si.jsonl";
    const std::string cmd = std::string(NAVDECODE_EXE) + " --protocol kvh1750 --format A --rate-hz 100 --kvh-accel dv " +
                            e.dir + "/imu.kvh > " + out;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream f(out);
    std::string line;
    std::size_t i = 0;
    while (std::getline(f, line) && i < e.st.imu.size()) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (!j.contains("gyro")) continue;
      for (int k = 0; k < 3; ++k) {
        const double g = e.st.imu[i].dtheta_b_rad[k], a = e.st.imu[i].dvel_b_mps[k];
        EXPECT_NEAR(j["gyro"][k].get<double>(), g, std::fabs(g) * 1.2e-7 + 1e-15);
        EXPECT_NEAR(j["accel"][k].get<double>(), a, std::fabs(a) * 1.2e-7 + 1e-15);
      }
      ++i;
    }
    EXPECT_EQ(i, e.st.imu.size());
  }

  s = navdecode_stats("--protocol nmea", e.dir + "/gnss.nmea", lines);
  expect_no_rejects(s, "nmea");
  EXPECT_EQ(s.value("good", 0u), e.counts.nmea_sentences);
  EXPECT_EQ(lines, e.counts.nmea_sentences + 1);

  s = navdecode_stats("--protocol wl-dvl", e.dir + "/dvl.jsonl", lines);
  expect_no_rejects(s, "wl-dvl");
  EXPECT_EQ(s.value("good", 0u), e.st.dvl.size());

  s = navdecode_stats("--protocol depth-prvat", e.dir + "/depth.prvat", lines);
  expect_no_rejects(s, "depth-prvat");
  EXPECT_EQ(s.value("good", 0u), e.st.depth.size());
}

/// The CLI flag: --wire writes the four files; --wire-utc-start moves the UTC (across midnight
/// and a year boundary here).
TEST(WireExportCli, FlagWritesFilesAndUtcStart) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("navsim_wire_cli_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(NAVSIM_EXE) +
                          " export --trajectory straight --seed 2 --duration-s 3 --wire --wire-utc-start "
                          "2026-12-31T23:59:58Z --out " + dir + " 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"imu.kvh", "gnss.nmea", "dvl.jsonl", "depth.prvat", "imu.csv", "gnss.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  std::ifstream f(dir + "/gnss.nmea");
  std::vector<std::string> zda;
  for (std::string l; std::getline(f, l);)
    if (l.rfind("$GPZDA,", 0) == 0) zda.push_back(l.substr(0, l.find('*')));
  ASSERT_EQ(zda.size(), 3u);
  EXPECT_EQ(zda[0], "$GPZDA,235959.00,31,12,2026,000,00");
  EXPECT_EQ(zda[1], "$GPZDA,000000.00,01,01,2027,000,00");
  EXPECT_EQ(zda[2], "$GPZDA,000001.00,01,01,2027,000,00");
  const std::string bad = std::string(NAVSIM_EXE) + " export --trajectory straight --duration-s 1 --wire --wire-utc-start "
                          "yesterday --out " + dir + "/bad 2> /dev/null";
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad/imu.csv"));  // refused before writing anything
  std::filesystem::remove_all(dir);
}

}  // namespace
