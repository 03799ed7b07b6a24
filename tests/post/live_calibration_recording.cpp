// SPDX-License-Identifier: Apache-2.0
// A navd recording of the simulator's wire bytes (as post_wire_recording writes it) with a pilot's
// calibration session in it: `calibration start` at START_S and, when given, `calibration accept`
// at ACCEPT_S (simulation seconds), recorded as the command markers navd writes for them. Its
// `navd --replay` then calibrates the way navd does live (the session ends at the accept and the
// calibration is held from there on), for scripts/measure-navpost.sh's live-calibration set.
//   post_live_calibration_recording STREAMS_DIR LOG_DIR START_S [ACCEPT_S]
#include <cstdio>
#include <exception>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "daemon/app/command_mapping.hpp"
#include "daemon/app/start_marker.hpp"
#include "daemon/record/recorder.hpp"
#include "nav/config.hpp"
#include "wire_timeline.hpp"

namespace {

std::optional<double> seconds(const char* text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == std::string(text).size() && v >= 0.0) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::string command(navd::protocol::Command c, std::int64_t id) {
  navd::protocol::Request r;
  r.id = id;
  r.cmd = c;
  return navd::command_marker(r);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s STREAMS_DIR LOG_DIR START_S [ACCEPT_S]\n", argv[0]);
    return 2;
  }
  const std::optional<double> start = seconds(argv[3]);
  const std::optional<double> accept = argc == 5 ? seconds(argv[4]) : std::optional<double>(-1.0);
  const double start_s = start.value_or(-1.0), accept_s = accept.value_or(-2.0);
  if (start_s < 0.0 || accept_s == -2.0 || (argc == 5 && accept_s <= start_s)) {
    std::fprintf(stderr, "post_live_calibration_recording: START_S and ACCEPT_S are seconds >= 0, ACCEPT_S after START_S\n");
    return 2;
  }
  std::vector<navd_test::WireChunk> chunks;
  try {
    chunks = navd_test::wire_timeline(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "post_live_calibration_recording: %s\n", e.what());
    return 1;
  }
  // The commands in time order, each before the first byte at or after its time.
  std::vector<std::pair<std::int64_t, std::string>> markers;
  const auto at = [](double s) { return navd_test::kWireMonoOrigin + static_cast<std::int64_t>(s * 1e9); };
  markers.emplace_back(at(start_s), command(navd::protocol::Command::calibration_start, 1));
  if (argc == 5) markers.emplace_back(at(accept_s), command(navd::protocol::Command::calibration_accept, 2));

  navd::RecordingOptions ro;
  navd::record::Recorder rec(ro);
  navd::record::LogHeader h;
  h.navd_version = "post_live_calibration_recording";
  // As post_wire_recording: the timeline's GNSS sentence latency, the same sources.
  h.config_text = std::string(navd_test::kWireNavdConfig) + "\n[clock]\ngnss_sentence_latency_s = " +
                  std::to_string(static_cast<double>(navd_test::kWireAidingDelayNs) * 1e-9) + "\n";
  h.sources = {{0, "imu", "imu", "kvh1750"}, {1, "gnss", "gnss", "nmea"}, {2, "dvl", "dvl", "wl-dvl"},
               {3, "depth", "depth", "prvat"}};
  if (!rec.open(argv[2], h)) {
    std::fprintf(stderr, "post_live_calibration_recording: cannot create a recording in %s\n", argv[2]);
    return 1;
  }
  // navd without a stored calibration starts from the uncalibrated prior (config/navd.toml's
  // [uncalibrated_prior]: 1 deg, 0.005), the prior the other sets' true calibrations are drawn from.
  nav::DvlCalibration cal;
  cal.sigma_misalignment_rad = Eigen::Vector3d::Constant(1.0 * nav::kDegToRad);
  cal.sigma_scale_factor = 0.005;
  rec.write_marker(0xFFFF, navd_test::kWireMonoOrigin, navd::start_marker(cal));
  std::size_t next = 0;
  for (const navd_test::WireChunk& c : chunks) {
    for (; next < markers.size() && markers[next].first <= c.t_ns; ++next)
      rec.write_marker(0xFFFF, markers[next].first, markers[next].second);
    rec.write_chunk(c.source, c.t_ns,
                    std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()));
  }
  for (; next < markers.size(); ++next) rec.write_marker(0xFFFF, markers[next].first, markers[next].second);
  rec.close();
  std::printf("post_live_calibration_recording: %zu chunks, %zu commands -> %s\n", chunks.size(), markers.size(), argv[2]);
  return 0;
}
