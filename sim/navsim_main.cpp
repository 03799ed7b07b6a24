// navsim: the simulation command (issue 3). Subcommands:
//   export      truth + sensor streams as CSV
//   run         one simulation through nav::Navigator (JSON with --json)
//   montecarlo  the paper's test sets 1 and 2 on the three trajectories
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "sim/cli_options.hpp"
#include "sim/export_csv.hpp"
#include "sim/sensor_streams.hpp"
#ifdef NAVSIM_HAS_RUN
#include "sim/commands.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{"navsim: simulator for the navd INS/DVL/GNSS navigation core"};
  app.require_subcommand(1);

  sim::CliOverrides ex_opt;
  std::string out_dir;
  double truth_rate_hz = 0.0;
  CLI::App* ex = app.add_subcommand("export", "write truth and sensor streams as CSV");
  sim::add_scenario_options(*ex, ex_opt);
  ex->add_option("--out", out_dir, "output directory")->required();
  ex->add_option("--truth-rate-hz", truth_rate_hz, "truth.csv rate (default: every IMU sample)");
  ex->callback([&] {
    const sim::Scenario sc = sim::build_scenario(ex_opt);
    const sim::Truth truth = sim::make_truth(sc);
    const sim::SensorStreams st = sim::generate_streams(sc, truth);
    sim::export_csv(sc, truth, st, out_dir, truth_rate_hz);
    std::fprintf(stderr, "navsim export: %s, %.0f m, %.0f s: %zu IMU, %zu GNSS, %zu DVL, %zu depth samples -> %s\n",
                 truth.trajectory().name().c_str(), truth.trajectory().length_m(), sim::run_duration_s(sc, truth),
                 st.imu.size(), st.gnss.size(), st.dvl.size(), st.depth.size(), out_dir.c_str());
  });

#ifdef NAVSIM_HAS_RUN
  sim::register_run_commands(app);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "navsim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
