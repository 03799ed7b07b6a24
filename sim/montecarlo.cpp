// SPDX-License-Identifier: Apache-2.0
#include "sim/montecarlo.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <thread>

namespace sim {

namespace {
using nav::kDegToRad;

/// Scales the simulated noise of every sensor by U(min, max), one draw per sensor.
void scale_sensor_noise(Scenario& sc, Rng& rng) {
  const MonteCarloOptions& m = sc.montecarlo;
  const double si = rng.uniform(m.noise_scale_min, m.noise_scale_max);
  const double sd = rng.uniform(m.noise_scale_min, m.noise_scale_max);
  const double sg = rng.uniform(m.noise_scale_min, m.noise_scale_max);
  nav::ImuNoise& n = sc.imu.spec;
  n.gyro_arw_rad_per_sqrt_s *= si;
  n.gyro_bias_instability_radps *= si;
  n.gyro_rrw_radps_per_sqrt_s *= si;
  n.gyro_bias_initial_sigma_radps *= si;
  n.accel_vrw_mps_per_sqrt_s *= si;
  n.accel_bias_instability_mps2 *= si;
  n.accel_rrw_mps2_per_sqrt_s *= si;
  n.accel_bias_initial_sigma_mps2 *= si;
  sc.dvl.sigma_fraction_of_speed *= sd;
  sc.dvl.sigma_floor_mps *= sd;
  sc.gnss.sigma_horizontal_m *= sg;
  sc.gnss.sigma_vertical_m *= sg;
  sc.gnss.markov_sigma_horizontal_m *= sg;
  sc.gnss.markov_sigma_vertical_m *= sg;
  sc.gnss.velocity_sigma_mps *= sg;
}

bool parse_positive(std::string_view text, int& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && out > 0;
}

}  // namespace

MonteCarloShard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  MonteCarloShard s;
  if (slash == std::string::npos || !parse_positive(std::string_view(text).substr(0, slash), s.index) ||
      !parse_positive(std::string_view(text).substr(slash + 1), s.count))
    throw std::invalid_argument("shard '" + text + "': expected I/N with whole numbers 1 <= I <= N (e.g. 2/8)");
  if (s.index > s.count)
    throw std::invalid_argument("shard '" + text + "': index " + std::to_string(s.index) + " is beyond the " +
                                std::to_string(s.count) + " shards (1 <= I <= N)");
  return s;
}

std::string to_string(const MonteCarloShard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

bool in_shard(std::size_t global_index, const MonteCarloShard& s) {
  return global_index % static_cast<std::size_t>(s.count) == static_cast<std::size_t>(s.index - 1);
}

std::vector<MonteCarloRunId> shard_runs(const MonteCarloConfig& cfg) {
  std::vector<MonteCarloRunId> out;
  const std::size_t per = static_cast<std::size_t>(std::max(cfg.runs, 0));
  for (std::size_t i = 0; i < per * cfg.trajectories.size(); ++i)
    if (in_shard(i, cfg.shard)) out.push_back({cfg.trajectories[i / per], static_cast<int>(i % per)});
  return out;
}

std::uint64_t montecarlo_run_seed(std::uint64_t master, const std::string& traj, int run) {
  return stream_seed(mix64(master) + static_cast<std::uint64_t>(run), traj);
}

Scenario montecarlo_scenario(const Scenario& base, int set, const std::string& traj, int run, std::uint64_t master) {
  Scenario sc = base;
  sc.seed = montecarlo_run_seed(master, traj, run);
  sc.trajectory.name = traj;
  sc.calibration = CalibrationMode::Estimate;
  Rng rng(stream_seed(sc.seed, "montecarlo"));
  const MonteCarloOptions& m = base.montecarlo;
  if (set == 1) {
    const double a = m.misalignment_uniform_deg * kDegToRad;
    sc.dvl.misalignment_rad = Vec3(rng.uniform(-a, a), rng.uniform(-a, a), rng.uniform(-a, a));
    sc.dvl.scale_factor = m.scale_factor_sigma * rng.normal();
  } else {
    sc.dvl.misalignment_rad = m.set2_misalignment_deg * kDegToRad;
    sc.dvl.scale_factor = m.set2_scale_factor;
    sc.trajectory.speed_mps = rng.uniform(m.set2_speed_min_mps, m.set2_speed_max_mps);
    sc.trajectory.perturb_fraction = m.set2_perturb_fraction;
  }
  scale_sensor_noise(sc, rng);
  return sc;
}

std::vector<RunResult> run_montecarlo(const Scenario& base, const MonteCarloConfig& cfg) {
  const std::vector<MonteCarloRunId> plan = shard_runs(cfg);
  const std::size_t total = plan.size();
  std::vector<RunResult> out(total);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  const nav::NavigatorConfig nominal = navigator_config(base);
  auto worker = [&] {
    for (std::size_t i = next++; i < total; i = next++) {
      const std::string& traj = plan[i].trajectory;
      const int run = plan[i].run;
      RunOptions opt;
      Scenario sc = montecarlo_scenario(base, cfg.set, traj, run, cfg.seed);
      nav::NavigatorConfig fc = nominal;
      fc.gnss = navigator_config(sc).gnss;  // the receiver reports its own sigma; GM model scaled alike
      opt.filter_config = fc;
      out[i] = run_simulation(sc, opt);
      const std::size_t d = ++done;
      if (cfg.progress) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "[%zu/%zu] %s run %d: misalignment error %.3f deg, scale factor error %.5f, %.2f s\n", d,
                     total, traj.c_str(), run, out[i].misalignment_error_norm_deg, out[i].scale_factor_error,
                     out[i].wall_s);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(cfg.threads, 1); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace sim
