// navsim subcommands that drive the navigation core: run, montecarlo.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sim/run.hpp"

namespace sim {

void register_run_commands(CLI::App& app);
/// The `navsim run --json` object (keys are a contract, see issue 3).
nlohmann::json run_result_json(const RunResult& r);
/// Writes DIR/history.csv and, with gnuplot, DIR/position_error.png, velocity_error.png,
/// misalignment.png, scale_factor.png.
void write_run_plots(const RunResult& r, const std::string& dir);

}  // namespace sim
