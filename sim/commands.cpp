// SPDX-License-Identifier: Apache-2.0
#include "sim/commands.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "sim/cli_options.hpp"
#include "sim/paper_reports.hpp"
#include "sim/report_run.hpp"

namespace sim {

namespace {

using nav::kRadToDeg;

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
  std::string excluded;
  for (const std::string& p : r.excluded_parameters) excluded += (excluded.empty() ? "" : ", ") + p;
  if (r.converged)
    std::printf("  converged at the end (first after %.0f s)%s%s\n", *r.convergence_time_s,
                excluded.empty() ? "" : "; not excited, left out: ", excluded.c_str());
  else if (r.ever_converged)
    std::printf("  NOT converged at the end (%s); was converged after %.0f s\n", r.calibration_state.c_str(),
                *r.convergence_time_s);
  else
    std::printf("  not converged (%s)\n", r.calibration_state.c_str());
  if (r.dvl_time_offset_sigma_s > 0)
    std::printf("  DVL time offset est %.4f s sigma %.4f s (simulated latency %.4f s)\n", r.dvl_time_offset_est_s,
                r.dvl_time_offset_sigma_s, r.dvl_time_offset_true_s);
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
