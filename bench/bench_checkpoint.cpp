// SPDX-License-Identifier: Apache-2.0
// The I/O thread's share of a calibration checkpoint (CalibrationResumer::tick every 2 s of a
// running calibration) with 4 h of the plots' history behind it (14400 rows at the default 1 s
// period): what the thread that stamps the IMU bytes spends per checkpoint, the writer thread's
// TOML and fsync excluded. Each iteration is one checkpoint: the 2 rows of its 2 s observed,
// then the tick (BM_TwoRowsObserved is the observing alone).
//   build/bench/bench_checkpoint
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "daemon/app/calibration_resume.hpp"
#include "daemon/control/calibration_history.hpp"
#include "nav/earth.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kFourHoursOfRows = 4 * 3600;
const nav::Geodetic kOrigin{43.5 * kDeg, 10.25 * kDeg, 0.0};

navd::NavSnapshot calibrating(double t_s) {
  navd::NavSnapshot s;
  s.mode = navd::NavMode::navigating;
  s.solution.phase = nav::AlignPhase::Navigating;
  s.solution.t = nav::Time::from_s(t_s);
  s.solution.position =
      nav::Earth::wgs84().geodetic_from_ned(kOrigin, nav::Vec3(100.0 * std::sin(t_s * 1e-2), 100.0 * std::cos(t_s * 1e-2), 0.0));
  s.calibration.mode = nav::CalibrationMode::Calibrate;
  s.calibration.state = nav::CalibrationState::Collecting;
  s.calibration.generation = 1;
  s.calibration.started = nav::Time::from_s(0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    s.calibration.params[i].estimate = 1e-3 * static_cast<double>(i + 1);
    s.calibration.params[i].sigma = 1e-2 / (1.0 + t_s * 1e-3);
  }
  return s;
}

struct StateDir {
  std::filesystem::path path;
  StateDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "bench_checkpoint.XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();
    path = tmpl;
  }
  ~StateDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

void BM_CheckpointTickAt4hOfHistory(benchmark::State& state) {
  StateDir dir;
  navd::DaemonConfig cfg;
  cfg.state_directory = dir.path.string();
  cfg.calibration_resume_within_s = 1800.0;
  navd::CalibrationHistory history(1.0);
  double t_s = 1.0;
  for (int i = 0; i < kFourHoursOfRows; ++i, t_s += 1.0) history.observe(calibrating(t_s));
  navd::CalibrationResumer resumer(cfg);
  for (auto _ : state) {
    history.observe(calibrating(t_s));
    t_s += 1.0;
    const navd::NavSnapshot s = calibrating(t_s);
    history.observe(s);
    t_s += 1.0;
    resumer.tick(s, t_s, history);
  }
  state.counters["history_rows"] = static_cast<double>(history.size());
}
BENCHMARK(BM_CheckpointTickAt4hOfHistory)->Unit(benchmark::kMicrosecond);

void BM_TwoRowsObserved(benchmark::State& state) {
  navd::CalibrationHistory history(1.0);
  double t_s = 1.0;
  for (int i = 0; i < kFourHoursOfRows; ++i, t_s += 1.0) history.observe(calibrating(t_s));
  for (auto _ : state) {
    history.observe(calibrating(t_s));
    t_s += 1.0;
    history.observe(calibrating(t_s));
    t_s += 1.0;
  }
}
BENCHMARK(BM_TwoRowsObserved)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
