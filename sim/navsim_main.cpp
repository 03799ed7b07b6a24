// SPDX-License-Identifier: Apache-2.0
// navsim: the simulation command. Subcommands:
//   export      truth + sensor streams as CSV
//   run         one simulation through nav::Navigator (JSON with --json)
//   calibration-effect, outage  the paper's figures 3-4 and tables 9-11
//   montecarlo  the paper's test sets 1 and 2 on the three trajectories (or one shard of them)
//   montecarlo-merge  the shards into the report of the whole run
//   emulate     the simulated vehicle in real time on ptys, TCP and UDP (sim/emulate/)
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "sim/cli_options.hpp"
#include "sim/commands.hpp"
#include "sim/emulate/emulate_command.hpp"
#include "sim/export_csv.hpp"
#include "sim/montecarlo_command.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/wire_export.hpp"

int main(int argc, char** argv) {
  CLI::App app{"navsim: simulator for the navd INS/DVL/GNSS navigation core"};
  app.set_version_flag("--version", std::string("navsim ") + NAVD_VERSION);
  app.require_subcommand(1);

  sim::CliOverrides ex_opt;
  std::string out_dir;
  double truth_rate_hz = 0.0;
  CLI::App* ex = app.add_subcommand("export", "write truth and sensor streams as CSV");
  sim::add_scenario_options(*ex, ex_opt);
  ex->add_option("--out", out_dir, "output directory")->required();
  ex->add_option("--truth-rate-hz", truth_rate_hz, "truth.csv rate (default: every IMU sample)");
  bool wire = false;
  std::string wire_utc_start = "2026-01-01T00:00:00Z";
  ex->add_flag("--wire", wire,
               "also write the sensors' wire formats: imu.kvh (KVH 1750 format A, delta angle rad, delta velocity "
               "m/s), gnss.nmea (GPGGA/RMC/GST/ZDA; outages: GGA quality 0, RMC V), dvl.jsonl (Water Linked "
               "velocity reports), depth.prvat (Valeport $PRVAT)");
  ex->add_option("--wire-utc-start", wire_utc_start,
                 "UTC of simulated time 0 for --wire: YYYY-MM-DDTHH:MM:SS[.fff]Z or Unix seconds")
      ->capture_default_str();
  ex->callback([&] {
    const sim::Scenario sc = sim::build_scenario(ex_opt);
    const sim::Truth truth = sim::make_truth(sc);
    const sim::SensorStreams st = sim::generate_streams(sc, truth);
    sim::WireOptions wire_opt;
    if (wire) wire_opt.utc_start_unix_ns = sim::parse_wire_utc_start(wire_utc_start);  // before writing anything
    sim::export_csv(sc, truth, st, out_dir, truth_rate_hz);
    if (wire) {
      const sim::WireCounts c = sim::export_wire(sc, st, out_dir, wire_opt);
      std::fprintf(stderr, "navsim export --wire: %zu KVH frames, %zu NMEA sentences (%zu fixes, %zu no-fix epochs), "
                   "%zu DVL reports, %zu $PRVAT\n",
                   c.kvh_frames, c.nmea_sentences, c.gnss_fixes, c.gnss_no_fix, c.dvl_reports, c.depth_sentences);
    }
    std::fprintf(stderr, "navsim export: %s, %.0f m, %.0f s: %zu IMU, %zu GNSS, %zu DVL, %zu depth samples -> %s\n",
                 truth.trajectory().name().c_str(), truth.trajectory().length_m(), sim::run_duration_s(sc, truth),
                 st.imu.size(), st.gnss.size(), st.dvl.size(), st.depth.size(), out_dir.c_str());
  });

  sim::register_run_commands(app);
  sim::register_montecarlo_commands(app);
  sim::emulate::register_emulate_command(app);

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
