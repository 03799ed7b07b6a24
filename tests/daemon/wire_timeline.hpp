// SPDX-License-Identifier: Apache-2.0
// The simulator's wire bytes (navsim export --wire) as a vehicle would deliver them: one chunk per
// KVH frame, NMEA epoch, DVL report and depth sentence, each stamped with a receive time after its
// time of validity, in receive order. Shared by the replay test and the daemon benchmark.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace navd_test {

struct WireChunk {
  std::int64_t t_ns;     ///< receive stamp
  std::uint16_t source;  ///< 0 imu, 1 gnss, 2 dvl, 3 depth
  std::string bytes;
};

inline constexpr std::int64_t kWireMonoOrigin = 1'000'000'000'000LL;  // an arbitrary boot time
inline constexpr std::int64_t kWireImuDelayNs = 1'500'000;             // serial frame + USB latency
inline constexpr std::int64_t kWireAidingDelayNs = 60'000'000;         // sentence/report after validity

namespace wire_detail {
inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
inline std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(slurp(path));
  std::string l;
  while (std::getline(in, l)) out.push_back(l + "\n");
  return out;
}
/// First column (t_s) of every data row of a navsim export CSV.
inline std::vector<double> times(const std::string& path) {
  std::vector<double> out;
  std::istringstream in(slurp(path));
  std::string l;
  std::getline(in, l);
  while (std::getline(in, l)) out.push_back(std::stod(l.substr(0, l.find(','))));
  return out;
}
inline std::int64_t ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }
}  // namespace wire_detail

/// Reads `dir` (a navsim export --wire output with its CSVs) into receive-ordered chunks.
inline std::vector<WireChunk> wire_timeline(const std::string& dir) {
  using namespace wire_detail;
  std::vector<WireChunk> chunks;
  const std::string imu = slurp(dir + "/imu.kvh");
  const auto imu_t = times(dir + "/imu.csv");
  if (imu.size() != imu_t.size() * 36) throw std::runtime_error("imu.kvh does not match imu.csv");
  for (std::size_t k = 0; k < imu_t.size(); ++k)
    chunks.push_back({kWireMonoOrigin + ns(imu_t[k]) + kWireImuDelayNs, 0, imu.substr(k * 36, 36)});
  // GNSS: one chunk per epoch (a GGA starts one), received after its UTC second. navsim's wire UTC
  // starts at 00:00:00, so the time of day is the simulated time.
  std::string epoch;
  double epoch_t = 0;
  auto flush = [&] {
    if (!epoch.empty()) chunks.push_back({kWireMonoOrigin + ns(epoch_t) + kWireAidingDelayNs, 1, epoch});
    epoch.clear();
  };
  for (const std::string& l : lines(dir + "/gnss.nmea")) {
    if (l.size() > 16 && l.compare(3, 3, "GGA") == 0) {
      flush();
      epoch_t = std::stod(l.substr(7, 2)) * 3600 + std::stod(l.substr(9, 2)) * 60 + std::stod(l.substr(11, 5));
    }
    epoch += l;
  }
  flush();
  auto add = [&](const std::string& csv, const std::string& data, std::uint16_t src) {
    const auto t = times(dir + "/" + csv);
    const auto l = lines(dir + "/" + data);
    if (t.size() != l.size()) throw std::runtime_error(data + " does not match " + csv);
    for (std::size_t i = 0; i < l.size(); ++i) chunks.push_back({kWireMonoOrigin + ns(t[i]) + kWireAidingDelayNs, src, l[i]});
  };
  add("dvl.csv", "dvl.jsonl", 2);
  add("depth.csv", "depth.prvat", 3);
  std::stable_sort(chunks.begin(), chunks.end(), [](const WireChunk& a, const WireChunk& b) { return a.t_ns < b.t_ns; });
  return chunks;
}

/// A navd configuration for the export's sensors (the simulator's default lever arms).
inline constexpr const char* kWireNavdConfig = R"(
state_directory = "/nonexistent/navd-wire"
[[sensor]]
name = "imu"
kind = "imu"
protocol = "kvh1750"
[sensor.transport]
kind = "serial"
device = "/dev/ttyIMU"
baud = 921600
[sensor.kvh]
gyro = "delta"
angle_unit = "rad"
accel = "delta-velocity"
data_rate_hz = 100.0
[[sensor]]
name = "gnss"
kind = "gnss"
protocol = "nmea"
lever_arm_m = [0.0, 0.0, -2.5]
[sensor.transport]
kind = "serial"
device = "/dev/ttyGNSS"
[[sensor]]
name = "dvl"
kind = "dvl"
protocol = "wl-dvl"
lever_arm_m = [1.5, 0.0, 1.0]
[sensor.transport]
kind = "tcp"
host = "127.0.0.1"
port = 16171
[sensor.dvl]
time_of_validity = "always"
[[sensor]]
name = "depth"
kind = "depth"
protocol = "prvat"
lever_arm_m = [0.0, 0.0, 1.0]
[sensor.transport]
kind = "serial"
device = "/dev/ttyDEPTH"
[[output]]
name = "nmea"
sink = "udp"
host = "127.0.0.1"
port = 10110
)";

}  // namespace navd_test
