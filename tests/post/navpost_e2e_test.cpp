// SPDX-License-Identifier: Apache-2.0
// navpost smooth end to end: the simulator's wire bytes (traj03 with a GNSS outage in the middle)
// recorded as navd records them, smoothed by the navpost program, its outputs read back:
// the CSV contract columns, smoothed sigma <= forward everywhere and == at the end, errors
// against truth.csv within the smoothed sigma, the smoothed error in the outage below the
// forward one, GeoJSON through a JSON parser, KML through gpsbabel (or python3's XML parser
// when gpsbabel is missing), calibration.toml's keys, and a damaged recording smoothed up to the
// damage with the place named.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "daemon/app/start_marker.hpp"
#include "daemon/record/recorder.hpp"
#include "nav/config.hpp"
#include "process_util.hpp"
#include "wire_timeline.hpp"

namespace {

using navd_test::read_file;
using navd_test::run_command;
using navd_test::TempDir;

constexpr double kOutageStart_s = 150.0, kOutage_s = 150.0;

/// The simulator's seed: 5, or NAVPOST_E2E_SEED (to check locally that the bounds below are not
/// fitted to one seed's noise); empty when that is not a plain non-negative integer.
std::string seed() {
  const char* s = std::getenv("NAVPOST_E2E_SEED");
  if (!s || !*s) return "5";
  const std::string v = s;
  return v.size() <= 9 && v.find_first_not_of("0123456789") == std::string::npos ? v : "";
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};
Csv read_csv(const std::string& path) {
  Csv c;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) c.header.push_back(f);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) r.push_back(f.empty() ? NAN : std::stod(f));
    c.rows.push_back(r);
  }
  return c;
}

class Navpost : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const std::string streams = *dir_ / "streams";
    ASSERT_FALSE(seed().empty()) << "NAVPOST_E2E_SEED must be a non-negative integer";
    const std::string cmd = std::string(NAVSIM_EXE) +
                            " export --trajectory traj03 --seed " + seed() + " --duration-s 420 --gnss-velocity on --wire --gnss-outage " +
                            std::to_string(kOutageStart_s) + "," + std::to_string(kOutage_s) + " --out " + streams +
                            " > /dev/null";
    ASSERT_EQ(run_command(cmd), 0) << cmd;
    const std::vector<navd_test::WireChunk> chunks = navd_test::wire_timeline(streams);
    navd::RecordingOptions ro;
    ro.max_file_bytes = 1ull << 20;  // several files
    navd::record::Recorder rec(ro);
    navd::record::LogHeader h;
    h.navd_version = "test";
    h.config_text = navd_test::kWireNavdConfig;
    h.sources = {{0, "imu", "imu", "kvh1750"}, {1, "gnss", "gnss", "nmea"}, {2, "dvl", "dvl", "wl-dvl"},
                 {3, "depth", "depth", "prvat"}};
    ASSERT_TRUE(rec.open(*dir_ / "log", h));
    nav::DvlCalibration cal;
    cal.sigma_misalignment_rad = Eigen::Vector3d::Constant(1.0 * nav::kDegToRad);
    cal.sigma_scale_factor = 0.005;
    rec.write_marker(0xFFFF, navd_test::kWireMonoOrigin, navd::start_marker(cal));
    for (const navd_test::WireChunk& c : chunks)
      rec.write_chunk(c.source, c.t_ns,
                      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()));
    rec.close();
    const std::string run = std::string(NAVPOST_EXE) + " smooth " + (*dir_ / "log") + " --out " + (*dir_ / "out") + " > " +
                            (*dir_ / "stdout.txt") + " 2> " + (*dir_ / "stderr.txt");
    exit_code_ = run_command(run);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
  static int exit_code_;
};
TempDir* Navpost::dir_ = nullptr;
int Navpost::exit_code_ = -1;

TEST_F(Navpost, SmoothsWithinItsSigmaAndBetterThanForwardInTheOutage) {
  ASSERT_EQ(exit_code_, 0) << read_file(*dir_ / "stderr.txt");
  EXPECT_NE(read_file(*dir_ / "stdout.txt").find("navpost smooth:"), std::string::npos);
  const Csv c = read_csv(*dir_ / "out/trajectory.csv");
  for (const char* k : {"utc_unix_s", "lat_deg", "lon_deg", "h_m", "vn_mps", "ve_mps", "vd_mps", "roll_deg", "pitch_deg",
                        "heading_deg", "sigma_n_m", "sigma_e_m", "sigma_d_m", "fwd_lat_deg", "fwd_lon_deg", "fwd_h_m",
                        "fwd_sigma_n_m", "fwd_sigma_e_m", "fwd_sigma_d_m"})
    ASSERT_GE(c.col(k), 0) << k;
  ASSERT_GT(c.rows.size(), 300u);
  const int t = c.col("t_s"), lat = c.col("lat_deg"), lon = c.col("lon_deg"), flat = c.col("fwd_lat_deg"),
            flon = c.col("fwd_lon_deg"), sn = c.col("sigma_n_m"), se = c.col("sigma_e_m"), fsn = c.col("fwd_sigma_n_m"),
            fse = c.col("fwd_sigma_e_m");
  for (const auto& r : c.rows) {
    EXPECT_LE(r[sn], r[fsn] + 1e-4);
    EXPECT_LE(r[se], r[fse] + 1e-4);
  }
  const auto& last = c.rows.back();
  EXPECT_EQ(last[lat], last[flat]);
  EXPECT_EQ(last[sn], last[fsn]);

  // Truth at the rows' times (filter time = recording time - the recording's origin).
  std::map<long, std::pair<double, double>> truth;
  std::istringstream in(read_file(*dir_ / "streams/truth.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string a, b, d;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    std::getline(ss, d, ',');
    truth[std::lround(std::stod(a) * 100)] = {std::stod(b), std::stod(d)};
  }
  double z2 = 0, fwd_mid = 0, sm_mid = 0;
  int n = 0;
  for (const auto& r : c.rows) {
    const double ts = r[t] - static_cast<double>(navd_test::kWireMonoOrigin) * 1e-9;
    const auto it = truth.find(std::lround(ts * 100));
    if (it == truth.end() || ts < 60) continue;
    const double k = nav::kDegToRad * 6.371e6;
    const double dn = (r[lat] - it->second.first) * k, de = (r[lon] - it->second.second) * k * std::cos(r[lat] * nav::kDegToRad);
    const double fdn = (r[flat] - it->second.first) * k,
                 fde = (r[flon] - it->second.second) * k * std::cos(r[lat] * nav::kDegToRad);
    z2 += 0.5 * (dn * dn / (r[sn] * r[sn]) + de * de / (r[se] * r[se]));
    ++n;
    if (std::fabs(ts - (kOutageStart_s + 0.5 * kOutage_s)) < 10) {
      fwd_mid = std::max(fwd_mid, std::hypot(fdn, fde));
      sm_mid = std::max(sm_mid, std::hypot(dn, de));
    }
  }
  ASSERT_GT(n, 200);
  const double rms_z = std::sqrt(z2 / n);
  RecordProperty("rms_normalised_error", std::to_string(rms_z));
  RecordProperty("outage_mid_error_m", std::to_string(sm_mid) + " smoothed, " + std::to_string(fwd_mid) + " forward");
  // The 90 % interval of this rms for a consistent sigma. The rows are not independent: the INS
  // and DVL keep the track's shape to centimetres, so the smoothed error is the run's average
  // GNSS error, nearly one offset per axis (measured over 20 seeds: autocorrelation 0.93 at 300 s
  // lag, north and east correlated 0.09). So N = 1 per axis, rms^2 ~ chi2(2) / 2, whose quantiles
  // are -ln(1 - p): [0.23, 1.73]. Measured: 0.39 (seed 5); seeds 1-20 from 0.24 to 2.23, 3 of
  // them above (the pooled mean square 1.54: sigma somewhat optimistic on this short run).
  const double lo = std::sqrt(-std::log(0.95)), hi = std::sqrt(-std::log(0.05));
  EXPECT_LT(rms_z, hi) << "smoothed errors beyond their sigma";
  EXPECT_GT(rms_z, lo) << "smoothed sigma too pessimistic";
  EXPECT_LE(sm_mid, fwd_mid + 0.05) << "smoothed " << sm_mid << " forward " << fwd_mid;
}

// The attitude within its sigma (a few microradians of tilt): each row is one IMU sample, and
// navd's time of it is the frame's receive time (kWireImuDelayNs after the sample), so a row's
// t_s must keep that to the microsecond to find its truth sample at all.
TEST_F(Navpost, SmoothedTiltWithinItsSigmaAtTheRowsExactTime) {
  ASSERT_EQ(exit_code_, 0) << read_file(*dir_ / "stderr.txt");
  const Csv c = read_csv(*dir_ / "out/trajectory.csv");
  const int t = c.col("t_s"), roll = c.col("roll_deg"), pitch = c.col("pitch_deg"), stn = c.col("sigma_tilt_n_deg"),
            ste = c.col("sigma_tilt_e_deg");
  std::map<long, std::array<double, 3>> truth;  // 10 ms index -> roll, pitch, yaw (deg)
  std::istringstream in(read_file(*dir_ / "streams/truth.csv"));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
    truth[std::lround(v[0] * 100)] = {v[7], v[8], v[9]};
  }
  double z2 = 0;
  int n = 0;
  for (const auto& r : c.rows) {
    const double ts = r[t] - static_cast<double>(navd_test::kWireMonoOrigin + navd_test::kWireImuDelayNs) * 1e-9;
    const auto it = truth.find(std::lround(ts * 100));
    if (ts < 60 || it == truth.end() || std::fabs(ts * 100 - static_cast<double>(it->first)) > 1e-3) continue;
    const double d_roll = r[roll] - it->second[0], d_pitch = r[pitch] - it->second[1];
    const double psi = it->second[2] * nav::kDegToRad;  // body roll/pitch errors as NED tilt
    const double tn = std::cos(psi) * d_roll - std::sin(psi) * d_pitch, te = std::sin(psi) * d_roll + std::cos(psi) * d_pitch;
    z2 += 0.5 * (tn * tn / (r[stn] * r[stn]) + te * te / (r[ste] * r[ste]));
    ++n;
  }
  ASSERT_GT(n, 200) << "rows whose t_s falls on an IMU sample";
  const double rms_z = std::sqrt(z2 / n);
  RecordProperty("rms_normalised_tilt_error", std::to_string(rms_z));
  EXPECT_LT(rms_z, 2.5) << "smoothed tilt beyond its sigma";
  EXPECT_GT(rms_z, 0.1) << "smoothed tilt sigma far too pessimistic";
}

TEST_F(Navpost, OutputFormatsReadByIndependentReaders) {
  ASSERT_EQ(exit_code_, 0) << read_file(*dir_ / "stderr.txt");
  const std::size_t rows = read_csv(*dir_ / "out/trajectory.csv").rows.size();
  const nlohmann::json g = nlohmann::json::parse(read_file(*dir_ / "out/trajectory.geojson"));
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  const auto& line = g.at("features").at(0).at("geometry");
  EXPECT_EQ(line.at("type"), "LineString");
  EXPECT_EQ(line.at("coordinates").size(), rows);
  EXPECT_TRUE(g.at("features").at(1).at("properties").contains("sigma_n_m"));
  const std::string kml = *dir_ / "out/trajectory.kml", count = *dir_ / "kml_points.txt";
  std::string reader;
  if (run_command("command -v gpsbabel > /dev/null 2>&1") == 0) {
    reader = "gpsbabel -i kml -f " + kml + " -x transform,wpt=trk,del -o csv -F - 2>/dev/null | grep -c . > " + count;
  } else {
    reader = "python3 -c \"import sys, xml.etree.ElementTree as E; n = E.parse(sys.argv[1]).getroot().find('.//{http://www.opengis.net/kml/2.2}coordinates'); print(len(n.text.split()))\" " + kml + " > " + count;
  }
  ASSERT_EQ(run_command(reader), 0) << reader;
  EXPECT_EQ(std::stoul(read_file(count)), rows) << reader;
  const std::string cal = read_file(*dir_ / "out/calibration.toml");
  for (const char* k : {"\nmisalignment_deg = [", "\nscale_factor = ", "\nsigma_misalignment_deg = [", "\nsigma_scale_factor = ",
                        "\nforward_misalignment_deg = [", "\nforward_scale_factor = ", "\nforward_sigma_misalignment_deg = [",
                        "\nforward_sigma_scale_factor = "})
    EXPECT_NE(cal.find(k), std::string::npos) << k;
  const std::string report = read_file(*dir_ / "out/report.md");
  EXPECT_NE(report.find("Horizontal position sigma"), std::string::npos);
  if (run_command("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* png : {"track.png", "sigma.png", "calibration.png"})
      EXPECT_GT(std::filesystem::file_size(*dir_ / (std::string("out/") + png)), 1000u) << png;
  }
}

TEST_F(Navpost, ADamagedRecordingIsSmoothedUpToTheDamage) {
  ASSERT_EQ(exit_code_, 0);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(*dir_ / "log")) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 2u);
  const std::string cut = *dir_ / "cut";
  std::filesystem::create_directories(cut);
  const std::string first = cut + "/" + std::filesystem::path(files[0]).filename().string();
  std::filesystem::copy_file(files[0], first);
  std::filesystem::resize_file(first, std::filesystem::file_size(first) - 77);  // a torn last record
  const int rc = run_command(std::string(NAVPOST_EXE) + " smooth " + first + " --out " + (*dir_ / "cut_out") + " > /dev/null 2> " +
                             (*dir_ / "cut_err.txt"));
  const std::string err = read_file(*dir_ / "cut_err.txt");
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("damaged recording"), std::string::npos) << err;
  EXPECT_NE(err.find(first), std::string::npos) << err;
  EXPECT_NE(read_file(*dir_ / "cut_out/report.md").find("damaged recording"), std::string::npos);
  EXPECT_EQ(run_command(std::string(NAVPOST_EXE) + " smooth " + (*dir_ / "nothing_here") + " --out " + (*dir_ / "x") +
                        " > /dev/null 2>&1"),
            1);
}

}  // namespace

namespace {

TEST(NavpostCli, HelpVersionAndUsageErrors) {
  TempDir d;
  const std::string exe = NAVPOST_EXE;
  EXPECT_EQ(run_command(exe + " --version > " + (d / "v.txt")), 0);
  EXPECT_EQ(read_file(d / "v.txt").rfind("navpost ", 0), 0u) << read_file(d / "v.txt");
  EXPECT_EQ(run_command(exe + " smooth --help > " + (d / "h.txt")), 0);
  EXPECT_NE(read_file(d / "h.txt").find("--out"), std::string::npos);
  EXPECT_NE(run_command(exe + " smooth > /dev/null 2>&1"), 0);  // no recording, no --out
  EXPECT_EQ(run_command(exe + " smooth " + d.path() + " --out " + (d / "o") + " --from yesterday 2> " + (d / "e.txt")), 2);
  EXPECT_NE(read_file(d / "e.txt").find("not a UTC time"), std::string::npos);
}

}  // namespace
