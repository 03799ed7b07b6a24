// SPDX-License-Identifier: Apache-2.0
#include "sim/cli_options.hpp"

#include <cmath>
#include <sstream>

#include "nav/config.hpp"

namespace sim {

void add_scenario_options(CLI::App& app, CliOverrides& o) {
  app.add_option("--scenario", o.scenario_file, "scenario TOML file (config/sim/*.toml)");
  app.add_option("--trajectory", o.trajectory, "traj01 | traj02 | traj03 | traj03-transit | traj03x2 | straight | stationary | mission");
  app.add_option("--seed", o.seed, "master random seed");
  app.add_option("--misalignment-deg", o.misalignment_deg, "true DVL misalignment alpha,beta,gamma (deg)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--scale-factor", o.scale_factor, "true DVL scale factor k");
  app.add_option("--lat-deg", o.lat_deg, "start latitude (deg)");
  app.add_option("--lon-deg", o.lon_deg, "start longitude (deg)");
  app.add_option("--heading-deg", o.heading_deg, "start heading (deg)");
  app.add_option("--speed-mps", o.speed_mps, "cruise speed (m/s)");
  app.add_option("--length-m", o.length_m, "trajectory length (m)");
  app.add_option("--duration-s", o.duration_s, "simulated duration (s; default: the whole trajectory)");
  app.add_flag("--no-gnss", o.no_gnss, "no GNSS aiding");
  app.add_flag("--no-dvl", o.no_dvl, "no DVL (GNSS/INS only)");
  app.add_flag("--no-waves", o.no_waves, "calm water");
  app.add_flag("--perfect", o.perfect, "error-free sensors");
  app.add_option("--gnss-outage", o.gnss_outages, "GNSS outage START_S,DURATION_S (repeatable)")->take_all();
  app.add_option("--gnss-velocity", o.gnss_velocity, "GNSS Doppler velocity aiding on|off (default off)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--calibration", o.calibration, "estimate | known | none")->check(CLI::IsMember({"estimate", "known", "none"}));
  app.add_flag("--no-calibration", o.no_calibration, "same as --calibration none");
  app.add_option("--dvl-latency-s", o.dvl_latency_s, "DVL report stamped this long after the ping (s)");
  app.add_option("--dvl-latency-jitter-s", o.dvl_latency_jitter_s, "1-sigma variation of the DVL latency (s)");
  app.add_option("--dvl-ping-duration-s", o.dvl_ping_duration_s, "DVL velocity averaged over the ping (s)");
  app.add_option("--dvl-bias-sigma-mps", o.dvl_bias_sigma_mps, "DVL Gauss-Markov bias per axis, 1 sigma (m/s)");
  app.add_option("--dvl-bias-tau-s", o.dvl_bias_tau_s, "its correlation time (s)");
  app.add_option("--dvl-scale-drift-sigma", o.dvl_scale_drift_sigma, "DVL Gauss-Markov scale error, 1 sigma (-)");
  app.add_option("--dvl-scale-drift-tau-s", o.dvl_scale_drift_tau_s, "its correlation time (s)");
  app.add_option("--dvl-lever-arm-error-m", o.dvl_lever_arm_error_m, "true DVL lever arm minus the configured one x,y,z (m)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--dvl-tilt-loss-threshold-deg", o.dvl_tilt_loss_threshold_deg, "bottom lock may be lost above this tilt (deg)");
  app.add_option("--dvl-tilt-loss-probability", o.dvl_tilt_loss_probability, "per ping, while above the tilt threshold");
  app.add_option("--gyro-scale-factor-ppm", o.gyro_scale_factor_ppm, "gyro scale factor error, 1 sigma per axis (ppm)");
  app.add_option("--accel-scale-factor-ppm", o.accel_scale_factor_ppm, "accelerometer scale factor error, 1 sigma (ppm)");
  app.add_option("--axis-misalignment-urad", o.axis_misalignment_urad, "IMU axis misalignment, 1 sigma per element (urad)");
  app.add_option("--dvl-time-offset-s", o.dvl_time_offset_s, "filter: the DVL latency it is told (s)");
  app.add_option("--dvl-time-offset-sigma-s", o.dvl_time_offset_sigma_s, "filter: prior sigma of the unknown part (s)");
  app.add_option("--estimate-dvl-time-offset", o.estimate_dvl_time_offset, "filter: estimate the unknown part on|off (default on)")
      ->check(CLI::IsMember({"on", "off"}));
}

Scenario build_scenario(const CliOverrides& o, const std::string* base_toml, const std::string& base_name) {
  Scenario sc = !o.scenario_file.empty() ? load_scenario(o.scenario_file)
                : base_toml               ? parse_scenario(*base_toml, base_name)
                                          : Scenario{};
  if (o.trajectory) sc.trajectory.name = *o.trajectory;
  if (o.seed) sc.seed = *o.seed;
  if (o.misalignment_deg.size() == 3)
    sc.dvl.misalignment_rad = Vec3(o.misalignment_deg[0], o.misalignment_deg[1], o.misalignment_deg[2]) * nav::kDegToRad;
  if (o.scale_factor) sc.dvl.scale_factor = *o.scale_factor;
  if (o.lat_deg) sc.start.lat_deg = *o.lat_deg;
  if (o.lon_deg) sc.start.lon_deg = *o.lon_deg;
  if (o.heading_deg) sc.start.heading_deg = *o.heading_deg;
  if (o.speed_mps) sc.trajectory.speed_mps = *o.speed_mps;
  if (o.length_m) sc.trajectory.length_m = *o.length_m;
  if (o.duration_s) sc.duration_s = *o.duration_s;
  if (o.no_gnss) sc.gnss.enabled = false;
  if (o.no_dvl) sc.dvl.enabled = false;
  if (o.no_waves) sc.waves.enabled = false;
  if (o.perfect) {
    sc.imu.noise = sc.dvl.noise = sc.gnss.noise = sc.depth.noise = false;
    sc.initial.apply = false;
  }
  for (const std::string& s : o.gnss_outages) {
    std::istringstream is(s);
    double start = 0, dur = 0;
    char comma = 0;
    if (!(is >> start >> comma >> dur) || comma != ',' || dur < 0)
      throw std::invalid_argument("--gnss-outage expects START_S,DURATION_S (got '" + s + "')");
    sc.gnss.outages.emplace_back(start, dur);
  }
  if (o.gnss_velocity) sc.gnss.velocity = *o.gnss_velocity == "on";
  if (o.calibration) sc.calibration = calibration_mode_from_string(*o.calibration);
  if (o.no_calibration) sc.calibration = CalibrationMode::None;
  auto set = [](const std::optional<double>& v, double& out, double scale = 1.0) {
    if (v) out = *v * scale;
  };
  set(o.dvl_latency_s, sc.dvl.latency_s);
  set(o.dvl_latency_jitter_s, sc.dvl.latency_jitter_s);
  set(o.dvl_ping_duration_s, sc.dvl.ping_duration_s);
  set(o.dvl_bias_sigma_mps, sc.dvl.bias_sigma_mps);
  set(o.dvl_bias_tau_s, sc.dvl.bias_tau_s);
  set(o.dvl_scale_drift_sigma, sc.dvl.scale_drift_sigma);
  set(o.dvl_scale_drift_tau_s, sc.dvl.scale_drift_tau_s);
  set(o.dvl_tilt_loss_threshold_deg, sc.dvl.tilt_loss_threshold_rad, nav::kDegToRad);
  set(o.dvl_tilt_loss_probability, sc.dvl.tilt_loss_probability);
  if (o.dvl_lever_arm_error_m.size() == 3)
    sc.dvl.lever_arm_error_m = Vec3(o.dvl_lever_arm_error_m[0], o.dvl_lever_arm_error_m[1], o.dvl_lever_arm_error_m[2]);
  set(o.gyro_scale_factor_ppm, sc.imu.gyro_scale_factor_ppm);
  set(o.accel_scale_factor_ppm, sc.imu.accel_scale_factor_ppm);
  set(o.axis_misalignment_urad, sc.imu.axis_misalignment_urad);
  set(o.dvl_time_offset_s, sc.filter.dvl_time_offset_s);
  set(o.dvl_time_offset_sigma_s, sc.filter.dvl_time_offset_sigma_s);
  if (o.estimate_dvl_time_offset) sc.filter.estimate_dvl_time_offset = *o.estimate_dvl_time_offset == "on";
  sc.source = !o.scenario_file.empty() ? o.scenario_file + " + command line"
              : base_toml               ? base_name + " + command line"
                                        : "<defaults + command line>";
  validate(sc);
  return sc;
}

}  // namespace sim
