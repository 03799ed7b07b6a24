#include "sim/montecarlo.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

namespace sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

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

struct Stats {
  double mean = 0, std = 0, rms = 0, min = 0, max = 0;
  int n = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  s.min = s.max = x[0];
  for (double v : x) {
    s.mean += v;
    s.rms += v * v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  s.mean /= s.n;
  s.rms = std::sqrt(s.rms / s.n);
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(s.std / (s.n - 1)) : 0.0;
  return s;
}
nlohmann::json to_json(const Stats& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"rms", s.rms}, {"min", s.min}, {"max", s.max}, {"n", s.n}};
}

// The paper's tables 3-6 (mean, std) for set 1 and set 2.
struct PaperRow {
  double norm_mean, norm_std, sf_mean, sf_std;
};
PaperRow paper(int set, const std::string& traj) {
  if (set == 1) {
    if (traj == "traj01") return {0.50, 0.28, 0.0066, 0.0044};
    if (traj == "traj02") return {0.39, 0.18, 0.0052, 0.0031};
    return {0.36, 0.22, 0.0046, 0.0032};
  }
  if (traj == "traj01") return {0.38, 0.14, 0.0064, 0.0046};
  if (traj == "traj02") return {0.37, 0.14, 0.0059, 0.0045};
  return {0.35, 0.15, 0.0058, 0.0042};
}

}  // namespace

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
    const double a = m.misalignment_uniform_deg * kDeg;
    sc.dvl.misalignment_rad = Vec3(rng.uniform(-a, a), rng.uniform(-a, a), rng.uniform(-a, a));
    sc.dvl.scale_factor = m.scale_factor_sigma * rng.normal();
  } else {
    sc.dvl.misalignment_rad = m.set2_misalignment_deg * kDeg;
    sc.dvl.scale_factor = m.set2_scale_factor;
    sc.trajectory.speed_mps = rng.uniform(m.set2_speed_min_mps, m.set2_speed_max_mps);
    sc.trajectory.perturb_fraction = m.set2_perturb_fraction;
  }
  scale_sensor_noise(sc, rng);
  return sc;
}

std::vector<RunResult> run_montecarlo(const Scenario& base, const MonteCarloConfig& cfg) {
  const std::size_t per = static_cast<std::size_t>(std::max(cfg.runs, 0));
  const std::size_t total = per * cfg.trajectories.size();
  std::vector<RunResult> out(total);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  const nav::NavigatorConfig nominal = navigator_config(base);
  auto worker = [&] {
    for (std::size_t i = next++; i < total; i = next++) {
      const std::string& traj = cfg.trajectories[i / per];
      const int run = static_cast<int>(i % per);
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

void write_montecarlo_report(const Scenario& base, const MonteCarloConfig& cfg, const std::vector<RunResult>& runs) {
  namespace fs = std::filesystem;
  fs::create_directories(cfg.out_dir);
  const std::string dir = cfg.out_dir;
  nlohmann::json summary = nlohmann::json::object();
  std::ofstream csv(dir + "/runs.csv");
  csv << "trajectory,run,seed,alpha_true_deg,beta_true_deg,gamma_true_deg,alpha_est_deg,beta_est_deg,gamma_est_deg,"
         "alpha_sigma_deg,beta_sigma_deg,gamma_sigma_deg,misalignment_error_norm_deg,scale_factor_true,scale_factor_est,"
         "scale_factor_sigma,scale_factor_error,converged,convergence_time_s,distance_m,duration_s,"
         "final_horizontal_error_m,wall_s\n";
  std::ofstream md(dir + "/summary.md");
  md << "# navsim Monte Carlo, test set " << cfg.set << "\n\n"
     << cfg.runs << " runs per trajectory, master seed " << cfg.seed << ", GNSS velocity "
     << (base.gnss.velocity ? "on" : "off") << ", GNSS " << (base.gnss.markov_sigma_horizontal_m > 0 ? "Gauss-Markov" : "white")
     << ". Paper: tables " << (cfg.set == 1 ? "3-4" : "5-6") << ".\n\n";
  std::string norm_table, sf_table, angle_table, consistency_table, conv_table;
  const std::size_t per = static_cast<std::size_t>(cfg.runs);
  for (std::size_t ti = 0; ti < cfg.trajectories.size(); ++ti) {
    const std::string& traj = cfg.trajectories[ti];
    std::vector<double> norm, sf_abs, sigma_norm, sf_sigma, conv, angle_err[3], angle_sigma[3], sf_err;
    int converged = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const RunResult& r = runs[ti * per + k];
      norm.push_back(r.misalignment_error_norm_deg);
      sf_abs.push_back(std::abs(r.scale_factor_error));
      sf_err.push_back(r.scale_factor_error);
      sigma_norm.push_back(r.misalignment_sigma_rad.norm() * kRadToDeg);
      sf_sigma.push_back(r.scale_factor_sigma);
      for (int a = 0; a < 3; ++a) {
        angle_err[a].push_back((r.misalignment_est_rad[a] - r.misalignment_true_rad[a]) * kRadToDeg);
        angle_sigma[a].push_back(r.misalignment_sigma_rad[a] * kRadToDeg);
      }
      if (r.convergence_time_s) {
        ++converged;
        conv.push_back(*r.convergence_time_s);
      }
      const Vec3 t = r.misalignment_true_rad * kRadToDeg, e = r.misalignment_est_rad * kRadToDeg,
                 s = r.misalignment_sigma_rad * kRadToDeg;
      char line[1024];
      std::snprintf(line, sizeof line,
                    "%s,%zu,%llu,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f,%d,%s,%.1f,%.1f,%.3f,%.3f\n",
                    traj.c_str(), k, static_cast<unsigned long long>(r.seed), t.x(), t.y(), t.z(), e.x(), e.y(), e.z(), s.x(),
                    s.y(), s.z(), r.misalignment_error_norm_deg, r.scale_factor_true, r.scale_factor_est,
                    r.scale_factor_sigma, r.scale_factor_error, r.converged ? 1 : 0,
                    r.convergence_time_s ? std::to_string(*r.convergence_time_s).c_str() : "", r.distance_m, r.duration_s,
                    r.final_horizontal_error_m, r.wall_s);
      csv << line;
    }
    nlohmann::json j;
    const Stats sn = stats(norm), ss = stats(sf_abs), se = stats(sf_err);
    j["runs"] = cfg.runs;
    j["misalignment_error_norm_deg"] = to_json(sn);
    j["scale_factor_error"] = to_json(ss);
    j["scale_factor_error_signed"] = to_json(se);
    j["misalignment_sigma_norm_deg"] = {{"mean", stats(sigma_norm).mean}};
    j["scale_factor_sigma"] = {{"mean", stats(sf_sigma).mean}};
    const char* names[3] = {"alpha", "beta", "gamma"};
    for (int a = 0; a < 3; ++a) {
      nlohmann::json aj = to_json(stats(angle_err[a]));
      aj["sigma_mean"] = stats(angle_sigma[a]).mean;
      j[std::string(names[a]) + "_error_deg"] = aj;
    }
    nlohmann::json cj = to_json(stats(conv));
    cj["converged_runs"] = converged;
    j["convergence_time_s"] = cj;
    summary[traj] = j;

    const PaperRow p = paper(cfg.set, traj);
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %.2f | %.2f | %.3f |\n", traj.c_str(), sn.mean, sn.std, p.norm_mean,
                  p.norm_std, stats(sigma_norm).mean);
    norm_table += row;
    std::snprintf(row, sizeof row, "| %s | %.5f | %.5f | %.4f | %.4f | %.5f |\n", traj.c_str(), ss.mean, ss.std, p.sf_mean,
                  p.sf_std, stats(sf_sigma).mean);
    sf_table += row;
    for (int a = 0; a < 3; ++a) {
      const Stats s = stats(angle_err[a]);
      std::snprintf(row, sizeof row, "| %s | %s | %.4f | %.4f | %.4f | %.4f | %.2f |\n", traj.c_str(), names[a], s.mean, s.std,
                    s.rms, stats(angle_sigma[a]).mean, s.rms / std::max(stats(angle_sigma[a]).mean, 1e-12));
      angle_table += row;
    }
    std::snprintf(row, sizeof row, "| %s | scale factor | %.5f | %.5f | %.5f | %.5f | %.2f |\n", traj.c_str(), se.mean, se.std,
                  se.rms, stats(sf_sigma).mean, se.rms / std::max(stats(sf_sigma).mean, 1e-12));
    angle_table += row;
    const Stats c = stats(conv);
    std::snprintf(row, sizeof row, "| %s | %d / %d | %.0f | %.0f | %.0f | %.0f |\n", traj.c_str(), converged, cfg.runs, c.mean,
                  c.std, c.min, c.max);
    conv_table += row;
  }
  csv.close();  // flushed before gnuplot reads it
  std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
  md << "## Norm of the misalignment-angle error [deg] (paper table " << (cfg.set == 1 ? 3 : 5) << ")\n\n"
     << "| trajectory | mean | std | paper mean | paper std | mean filter sigma (norm) |\n|---|---|---|---|---|---|\n"
     << norm_table << "\n## Scale-factor error, absolute (paper table " << (cfg.set == 1 ? 4 : 6) << ")\n\n"
     << "| trajectory | mean | std | paper mean | paper std | mean filter sigma |\n|---|---|---|---|---|---|\n" << sf_table
     << "\n## Per-parameter error and consistency (rms error / mean sigma should be ~1)\n\n"
     << "| trajectory | parameter | mean | std | rms | mean sigma | rms / sigma |\n|---|---|---|---|---|---|---|\n"
     << angle_table << "\n## Convergence (calibration manager)\n\n"
     << "| trajectory | converged | mean [s] | std [s] | min [s] | max [s] |\n|---|---|---|---|---|---|\n" << conv_table;
  md.close();
  // Plots like the paper's figures 8-15: per-run angle and scale-factor errors.
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    std::ofstream gp(dir + "/plots.gp");
    gp << "set datafile separator ','\nset terminal pngcairo size 900,500\nset grid\nset key outside\n";
    const char* names[4] = {"alpha", "beta", "gamma", "scale_factor"};
    const int est_col[4] = {7, 8, 9, 15}, true_col[4] = {4, 5, 6, 14};
    for (int a = 0; a < 4; ++a) {
      gp << "set output '" << dir << "/" << names[a] << "_error.png'\n"
         << "set title '" << names[a] << " estimation error per run (set " << cfg.set << ")'\nset xlabel 'run'\n"
         << "set ylabel '" << (a < 3 ? "error [deg]" : "error [-]") << "'\nplot ";
      for (std::size_t ti = 0; ti < cfg.trajectories.size(); ++ti)
        gp << (ti ? ", " : "") << "'" << dir << "/runs.csv' using 2:(strcol(1) eq '" << cfg.trajectories[ti] << "' ? $"
           << est_col[a] << "-$" << true_col[a] << " : 1/0) with points pt 7 ps 0.6 title '" << cfg.trajectories[ti] << "'";
      gp << "\n";
    }
    gp << "set output '" << dir << "/misalignment_error_norm.png'\nset title 'misalignment error norm per run'\n"
       << "set ylabel 'deg'\nplot ";
    for (std::size_t ti = 0; ti < cfg.trajectories.size(); ++ti)
      gp << (ti ? ", " : "") << "'" << dir << "/runs.csv' using 2:(strcol(1) eq '" << cfg.trajectories[ti]
         << "' ? $13 : 1/0) with points pt 7 ps 0.6 title '" << cfg.trajectories[ti] << "'";
    gp << "\n";
    gp.close();
    if (std::system(("gnuplot '" + dir + "/plots.gp' 2> '" + dir + "/plots.log'").c_str()) != 0)
      std::fprintf(stderr, "navsim montecarlo: gnuplot failed, see %s/plots.log\n", dir.c_str());
  }
}

}  // namespace sim
