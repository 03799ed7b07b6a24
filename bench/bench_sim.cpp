// SPDX-License-Identifier: Apache-2.0
// Cost of one 1630 s TRAJ03 simulation (issue 3 budget: <= 1 s wall on one core for sim + filter),
// split into truth construction, sensor-stream generation and the full run through the filter.
#include <benchmark/benchmark.h>

#include "sim/run.hpp"
#include "sim/sensor_streams.hpp"

namespace {

sim::Scenario traj03() {
  sim::Scenario sc;
  sc.trajectory.name = "traj03";
  sc.seed = 7;
  sc.dvl.misalignment_rad = sim::Vec3(2.5, 2.5, 2.5) * M_PI / 180.0;
  sc.dvl.scale_factor = 0.07;
  return sc;
}

void BM_Truth(benchmark::State& st) {
  const sim::Scenario sc = traj03();
  for (auto _ : st) benchmark::DoNotOptimize(sim::make_truth(sc));
}
BENCHMARK(BM_Truth)->Unit(benchmark::kMillisecond);

void BM_SensorStreams(benchmark::State& st) {
  const sim::Scenario sc = traj03();
  const sim::Truth truth = sim::make_truth(sc);
  for (auto _ : st) benchmark::DoNotOptimize(sim::generate_streams(sc, truth));
}
BENCHMARK(BM_SensorStreams)->Unit(benchmark::kMillisecond);

void BM_Traj03Run(benchmark::State& st) {
  const sim::Scenario sc = traj03();
  for (auto _ : st) benchmark::DoNotOptimize(sim::run_simulation(sc));
}
BENCHMARK(BM_Traj03Run)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
