// SPDX-License-Identifier: Apache-2.0
// Command-line options shared by navsim's subcommands: a scenario file plus flags that override
// single values of it (flags win over the file, the file over the built-in defaults).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/scenario.hpp"

namespace sim {

struct CliOverrides {
  std::string scenario_file;
  std::optional<std::string> trajectory;
  std::optional<std::uint64_t> seed;
  std::vector<double> misalignment_deg;
  std::optional<double> scale_factor, lat_deg, lon_deg, heading_deg, speed_mps, length_m, duration_s;
  bool no_gnss = false, no_dvl = false, no_waves = false, no_calibration = false, perfect = false;
  std::vector<std::string> gnss_outages;  ///< "START_S,DURATION_S"
  std::optional<std::string> gnss_velocity;  ///< on|off
  std::optional<std::string> calibration;    ///< estimate|known|none
  // Realistic sensor errors ([dvl] / [imu] keys of the same names).
  std::optional<double> dvl_latency_s, dvl_latency_jitter_s, dvl_ping_duration_s, dvl_bias_sigma_mps, dvl_bias_tau_s,
      dvl_scale_drift_sigma, dvl_scale_drift_tau_s, dvl_tilt_loss_threshold_deg, dvl_tilt_loss_probability,
      gyro_scale_factor_ppm, accel_scale_factor_ppm, axis_misalignment_urad;
  std::vector<double> dvl_lever_arm_error_m;
  // Filter ([filter] keys).
  std::optional<double> dvl_time_offset_s, dvl_time_offset_sigma_s;
  std::optional<std::string> estimate_dvl_time_offset;  ///< on|off
};

/// Registers the shared flags on a (sub)command.
void add_scenario_options(CLI::App& app, CliOverrides& o);
/// Loads the scenario file (if any; else `base_toml` when given, else the built-in defaults) and
/// applies the overrides; throws ScenarioError / invalid_argument.
Scenario build_scenario(const CliOverrides& o, const std::string* base_toml = nullptr,
                        const std::string& base_name = "");

}  // namespace sim
