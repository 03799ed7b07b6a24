#include "sim/commands.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "sim/cli_options.hpp"
#include "sim/montecarlo.hpp"
#include "sim/paper_reports.hpp"

namespace sim {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
nlohmann::json deg3(const Vec3& v) { return {v.x() * kRadToDeg, v.y() * kRadToDeg, v.z() * kRadToDeg}; }
}  // namespace

nlohmann::json run_result_json(const RunResult& r) {
  nlohmann::json j;
  j["trajectory"] = r.trajectory;
  j["seed"] = r.seed;
  j["calibration"] = to_string(r.mode);
  j["misalignment_true_deg"] = deg3(r.misalignment_true_rad);
  j["misalignment_est_deg"] = deg3(r.misalignment_est_rad);
  j["misalignment_sigma_deg"] = deg3(r.misalignment_sigma_rad);
  j["misalignment_error_norm_deg"] = r.misalignment_error_norm_deg;
  j["scale_factor_true"] = r.scale_factor_true;
  j["scale_factor_est"] = r.scale_factor_est;
  j["scale_factor_sigma"] = r.scale_factor_sigma;
  j["scale_factor_error"] = r.scale_factor_error;
  j["converged"] = r.converged;
  j["convergence_time_s"] = r.convergence_time_s ? nlohmann::json(*r.convergence_time_s) : nlohmann::json(nullptr);
  j["calibration_state"] = r.calibration_state;
  j["distance_m"] = r.distance_m;
  j["duration_s"] = r.duration_s;
  j["final_horizontal_error_m"] = r.final_horizontal_error_m;
  j["max_horizontal_error_m"] = r.max_horizontal_error_m;
  j["final_horizontal_error_percent_of_distance"] = r.distance_m > 0 ? 100.0 * r.final_horizontal_error_m / r.distance_m : 0.0;
  j["final_velocity_error_mps"] = r.final_speed_error_mps;
  nlohmann::json counts;
  for (std::size_t k = 0; k < nav::kMeasurementKinds; ++k) {
    nlohmann::json c;
    for (std::size_t s = 0; s < nav::kUpdateStatuses; ++s) {
      const auto n = r.counters.updates[k][s];
      if (n) c[nav::to_string(static_cast<nav::UpdateStatus>(s))] = n;
    }
    if (!c.empty()) counts[nav::to_string(static_cast<nav::MeasurementKind>(k))] = c;
  }
  j["updates"] = counts;
  j["wall_s"] = r.wall_s;
  j["sim_wall_s"] = r.sim_wall_s;
  return j;
}

void write_run_plots(const RunResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir + "/history.csv");
    f << "t_s,err_n_m,err_e_m,err_d_m,sigma_n_m,sigma_e_m,verr_n_mps,verr_e_mps,verr_d_mps,alpha_deg,beta_deg,gamma_deg,"
         "alpha_sigma_deg,beta_sigma_deg,gamma_sigma_deg,scale_factor,scale_factor_sigma,heading_error_deg,truth_n_m,truth_e_m\n";
    char line[512];
    for (const RunSample& s : r.history) {
      std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.6f,%.6f,%.5f,%.3f,%.3f\n",
                    s.t_s, s.position_error_ned_m.x(), s.position_error_ned_m.y(), s.position_error_ned_m.z(),
                    s.sigma_position_ned_m.x(), s.sigma_position_ned_m.y(), s.velocity_error_ned_mps.x(),
                    s.velocity_error_ned_mps.y(), s.velocity_error_ned_mps.z(), s.misalignment_est_rad.x() * kRadToDeg,
                    s.misalignment_est_rad.y() * kRadToDeg, s.misalignment_est_rad.z() * kRadToDeg,
                    s.misalignment_sigma_rad.x() * kRadToDeg, s.misalignment_sigma_rad.y() * kRadToDeg,
                    s.misalignment_sigma_rad.z() * kRadToDeg, s.scale_factor_est, s.scale_factor_sigma,
                    s.heading_error_rad * kRadToDeg, s.truth_ned_m.x(), s.truth_ned_m.y());
      f << line;
    }
  }
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return;
  const Vec3 t = r.misalignment_true_rad * kRadToDeg;
  std::ofstream gp(dir + "/plots.gp");
  const std::string h = "'" + dir + "/history.csv'";
  gp << "set datafile separator ','\nset terminal pngcairo size 900,500\nset grid\nset xlabel 'time [s]'\n"
     << "set key autotitle columnhead\n"
     << "set output '" << dir << "/position_error.png'\nset title 'position error (" << r.trajectory << ", "
     << to_string(r.mode) << ")'\nset ylabel 'm'\n"
     << "plot " << h << " using 1:2 with lines title 'north', '' using 1:3 with lines title 'east', "
     << "'' using 1:5 with lines dt 2 title '+sigma N', '' using 1:(-$5) with lines dt 2 notitle\n"
     << "set output '" << dir << "/velocity_error.png'\nset title 'velocity error'\nset ylabel 'm/s'\n"
     << "plot " << h << " using 1:7 with lines title 'north', '' using 1:8 with lines title 'east', '' using 1:9 with lines title 'down'\n"
     << "set output '" << dir << "/misalignment.png'\nset title 'DVL misalignment estimates (dashed: truth)'\nset ylabel 'deg'\n"
     << "plot " << h << " using 1:10 with lines lc 1 title 'alpha', '' using 1:11 with lines lc 2 title 'beta', "
     << "'' using 1:12 with lines lc 3 title 'gamma', " << t.x() << " dt 2 lc 1 notitle, " << t.y() << " dt 2 lc 2 notitle, "
     << t.z() << " dt 2 lc 3 notitle\n"
     << "set output '" << dir << "/track.png'\nset title 'true track (" << r.trajectory << ")'\nset xlabel 'east [m]'\n"
     << "set ylabel 'north [m]'\nset size ratio -1\nplot " << h << " using 20:19 with lines notitle\nset size noratio\n"
     << "set xlabel 'time [s]'\n"
     << "set output '" << dir << "/scale_factor.png'\nset title 'DVL scale factor estimate (dashed: truth)'\nset ylabel '-'\n"
     << "plot " << h << " using 1:16 with lines title 'k', " << r.scale_factor_true << " dt 2 notitle, "
     << "'' using 1:($16+$17) with lines dt 3 lc 1 title '+-sigma', '' using 1:($16-$17) with lines dt 3 lc 1 notitle\n";
  gp.close();
  if (std::system(("gnuplot '" + dir + "/plots.gp' 2> '" + dir + "/plots.log'").c_str()) != 0)
    std::fprintf(stderr, "navsim: gnuplot failed, see %s/plots.log\n", dir.c_str());
}

namespace {

void print_human(const RunResult& r) {
  const Vec3 t = r.misalignment_true_rad * kRadToDeg, e = r.misalignment_est_rad * kRadToDeg,
             s = r.misalignment_sigma_rad * kRadToDeg;
  std::printf("navsim run: %s, seed %llu, calibration %s, %.0f m in %.0f s\n", r.trajectory.c_str(),
              static_cast<unsigned long long>(r.seed), to_string(r.mode), r.distance_m, r.duration_s);
  std::printf("  misalignment true  (%7.3f, %7.3f, %7.3f) deg\n", t.x(), t.y(), t.z());
  std::printf("  misalignment est   (%7.3f, %7.3f, %7.3f) deg  sigma (%.3f, %.3f, %.3f)  |error| %.3f deg\n", e.x(), e.y(),
              e.z(), s.x(), s.y(), s.z(), r.misalignment_error_norm_deg);
  std::printf("  scale factor true %.5f est %.5f sigma %.5f error %+.5f\n", r.scale_factor_true, r.scale_factor_est,
              r.scale_factor_sigma, r.scale_factor_error);
  if (r.convergence_time_s)
    std::printf("  converged after %.0f s (%s)\n", *r.convergence_time_s, r.calibration_state.c_str());
  else
    std::printf("  not converged (%s)\n", r.calibration_state.c_str());
  std::printf("  updates accepted/gated:");
  for (std::size_t k = 0; k < nav::kMeasurementKinds; ++k) {
    const auto kind = static_cast<nav::MeasurementKind>(k);
    const auto ok = r.counters.count(kind, nav::UpdateStatus::Accepted);
    const auto gated = r.counters.count(kind, nav::UpdateStatus::RejectedGate);
    if (ok + gated > 0)
      std::printf(" %s %llu/%llu", nav::to_string(kind), static_cast<unsigned long long>(ok), static_cast<unsigned long long>(gated));
  }
  std::printf("\n");
  std::printf("  horizontal error final %.2f m (%.3f %% of distance), max %.2f m; wall %.2f s (sim %.2f s)\n",
              r.final_horizontal_error_m, r.distance_m > 0 ? 100 * r.final_horizontal_error_m / r.distance_m : 0.0,
              r.max_horizontal_error_m, r.wall_s, r.sim_wall_s);
}

}  // namespace

void register_run_commands(CLI::App& app) {
  struct RunArgs {
    CliOverrides o;
    bool json = false;
    std::string plot_dir;
  };
  auto ra = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "one simulation through the navigation core");
  add_scenario_options(*run, ra->o);
  run->add_flag("--json", ra->json, "one JSON object on stdout");
  run->add_option("--plot", ra->plot_dir, "write history.csv and PNG plots into this directory");
  run->callback([ra] {
    const Scenario sc = build_scenario(ra->o);
    RunOptions opt;
    if (!ra->plot_dir.empty()) opt.history_interval_s = 1.0;
    const RunResult r = run_simulation(sc, opt);
    if (!ra->plot_dir.empty()) write_run_plots(r, ra->plot_dir);
    if (ra->json)
      std::cout << run_result_json(r).dump() << std::endl;
    else
      print_human(r);
  });

  struct McArgs {
    CliOverrides o;
    MonteCarloConfig cfg;
    std::vector<std::string> trajectories;
  };
  auto ma = std::make_shared<McArgs>();
  CLI::App* mc = app.add_subcommand("montecarlo", "the paper's Monte Carlo test sets 1 and 2");
  mc->add_option("--set", ma->cfg.set, "test set (paper section 3.6)")->required()->check(CLI::IsMember({1, 2}));
  mc->add_option("--runs", ma->cfg.runs, "runs per trajectory")->check(CLI::PositiveNumber);
  mc->add_option("--threads", ma->cfg.threads, "worker threads")->check(CLI::PositiveNumber);
  mc->add_option("--out", ma->cfg.out_dir, "output directory")->required();
  mc->add_option("--trajectories", ma->trajectories, "subset (default traj01,traj02,traj03)")->delimiter(',');
  mc->add_flag("--quiet", [ma](std::int64_t) { ma->cfg.progress = false; }, "no per-run progress lines");
  mc->add_option("--scenario", ma->o.scenario_file, "base scenario TOML (e.g. config/sim/realistic-gnss.toml)");
  mc->add_option("--seed", ma->o.seed, "master seed");
  mc->add_option("--gnss-velocity", ma->o.gnss_velocity, "GNSS Doppler velocity aiding on|off")->check(CLI::IsMember({"on", "off"}));
  mc->add_option("--duration-s", ma->o.duration_s, "simulated duration per run");
  mc->callback([ma] {
    const Scenario base = build_scenario(ma->o);
    ma->cfg.seed = base.seed;
    if (!ma->trajectories.empty()) ma->cfg.trajectories = ma->trajectories;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<RunResult> runs = run_montecarlo(base, ma->cfg);
    write_montecarlo_report(base, ma->cfg, runs);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "navsim montecarlo: %zu runs in %.1f s -> %s/summary.{json,md}, runs.csv\n", runs.size(), wall,
                 ma->cfg.out_dir.c_str());
  });

  struct ReportArgs {
    CliOverrides o;
    std::string out_dir;
  };
  auto ce = std::make_shared<ReportArgs>();
  CLI::App* cec = app.add_subcommand("calibration-effect", "paper figures 3-4: navigation with and without calibration, no GNSS");
  add_scenario_options(*cec, ce->o);
  cec->add_option("--out", ce->out_dir, "directory for JSON and plots");
  cec->callback([ce] {
    if (ce->o.scenario_file.empty()) ce->o.scenario_file = std::string(NAVD_CONFIG_DIR) + "/calibration-effect.toml";
    std::cout << calibration_effect(build_scenario(ce->o), ce->out_dir).dump(2) << std::endl;
  });
  auto ou = std::make_shared<ReportArgs>();
  CLI::App* ouc = app.add_subcommand("outage", "paper tables 9-11: two GNSS outages with and without calibration");
  add_scenario_options(*ouc, ou->o);
  ouc->add_option("--out", ou->out_dir, "directory for outage.json, outage.md and plots");
  ouc->callback([ou] {
    if (ou->o.scenario_file.empty()) ou->o.scenario_file = std::string(NAVD_CONFIG_DIR) + "/outage.toml";
    std::cout << outage_report(build_scenario(ou->o), ou->out_dir).dump(2) << std::endl;
  });
}

}  // namespace sim
