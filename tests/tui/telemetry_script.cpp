// SPDX-License-Identifier: Apache-2.0
#include "telemetry_script.hpp"

#include <cmath>
#include <fstream>

#include "nav/calibration_manager.hpp"
#include "protocol/reply.hpp"

namespace navd::tui::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLat0_deg = 43.5, kLon0_deg = 10.25;
constexpr double kLoopRadius_m = 190.0;
// The "true" calibration the script converges to.
constexpr double kTrue[4] = {0.0, 0.8, 1.6, 0.004};
constexpr double kPrior[4] = {5.0, 5.0, 5.0, 0.1};
constexpr double kThreshold[4] = {0.5, 0.2, 0.15, 0.001};

// What navd sends for an instruction: the calibration manager's own code and text.
protocol::Instruction instruction(nav::PilotInstruction i) { return {nav::code_name(i), nav::to_string(i)}; }

protocol::Status base(double t_s) {
  protocol::Status s;
  s.phase = "navigating";
  s.mode = "navigating";
  s.t_s = t_s;
  s.uptime_s = t_s + 30.0;
  s.utc = "2025-06-01T10:00:00Z";
  s.position = {kLat0_deg, kLon0_deg, 0.1};
  s.sigma_position_ned_m = {0.8, 0.8, 0.3};
  s.velocity_ned_mps = {0, 0, 0};
  s.sigma_velocity_ned_mps = {0.02, 0.02, 0.01};
  s.speed_mps = 0.0;
  s.course_deg = 0.0;
  s.attitude = {0.2, -0.4, 90.0};
  s.sigma_attitude_deg = {0.01, 0.01, 0.08};
  protocol::SensorStatus imu{"imu", "imu", "kvh1750", "open", 1000.0, 0.001, false, 100000, 3600000, 0, {}, 0};
  protocol::SensorStatus gnss{"gnss", "gnss", "nmea", "open", 1.0, 0.4, false, 300, 20000, 0, {{"bad_checksum", 2}}, 0};
  gnss.not_used = {{"course_undefined", 40}, {"unknown_sentence", 12}};  // moored, then GSV
  protocol::SensorStatus dvl{"dvl", "dvl", "wl-dvl", "open", 8.0, 0.1, false, 2400, 200000, 0, {}, 0, 23.4, true};
  protocol::SensorStatus depth{"depth", "depth", "prvat", "open", 4.0, 0.2, false, 1200, 40000, 0, {}, 0};
  s.sensors = {imu, gnss, dvl, depth};
  protocol::AidingStatus gp;
  gp.kind = "gnss_position";
  gp.seen = true;
  gp.status = "accepted";
  gp.ever_accepted = true;
  protocol::AidingStatus dv;
  dv.kind = "dvl";
  dv.seen = true;
  dv.status = "accepted";
  dv.ever_accepted = true;
  s.aiding = {gp, dv};
  s.time_sync.state = "pps+gnss";
  s.outputs = {{"nmea", "udp", "192.168.1.20:10110", 1, 1200, 80000, 0, 0}};
  protocol::CalibrationInfo& c = s.calibration;
  c.mode = "calibrate";
  c.store.loaded = true;
  c.store.message = "/var/lib/navd/dvl_calibration.json";
  c.store.accepted_unix_s = 1748000000;
  c.store.history = 2;
  // Both accepts of the history: the first took everything, the second kept the stored alpha.
  protocol::StoreEntry first;
  first.accepted_utc = "2025-05-13T09:06:40.000Z";
  first.accepted_unix_s = 1747127200;
  first.source = "accept";
  first.calibration = {{0.0, 0.4, 0.9}, 0.0018};
  first.sigma = {{1.0, 0.3, 0.3}, 0.0012};
  first.has_window = true;
  first.window_start_utc = "2025-05-13T08:50:00.000Z";
  first.window_end_utc = "2025-05-13T09:05:30.000Z";
  first.has_manoeuvre = true;
  first.distance_m = 1810.0;
  first.duration_s = 930.0;
  first.loops = 2.1;
  protocol::StoreEntry second = first;
  second.accepted_utc = "2025-05-23T11:33:20.000Z";
  second.accepted_unix_s = 1748000000;
  second.parameters = {false, true, true, true};
  second.calibration = {{0.0, 0.5, 1.0}, 0.002};
  second.sigma = {{1.0, 0.3, 0.3}, 0.001};
  second.window_start_utc = "2025-05-23T11:20:00.000Z";
  second.window_end_utc = "2025-05-23T11:32:10.000Z";
  second.distance_m = 1520.0;
  second.duration_s = 730.0;
  c.store.entries = {first, second};
  c.stored = {{0.0, 0.5, 1.0}, 0.002};
  c.stored_sigma = {{1.0, 0.3, 0.3}, 0.001};
  c.generation = 3;
  return s;
}

void set_parameters(protocol::Status& s, double collecting_s, bool converged) {
  protocol::CalibrationInfo& c = s.calibration;
  c.parameters.clear();
  static const char* names[4] = {"alpha", "beta", "gamma", "k"};
  static const char* units[4] = {"deg", "deg", "deg", "fraction"};
  double info_min = 1e9;
  for (int i = 0; i < 4; ++i) {
    protocol::CalibrationParameter p;
    p.name = names[i];
    p.unit = units[i];
    p.prior_sigma = kPrior[i];
    p.threshold = kThreshold[i];
    const double decay = std::exp(-collecting_s / (i == 0 ? 20000.0 : 250.0));
    const double floor_sigma = kThreshold[i] * (i == 0 ? 6.0 : 0.6);
    p.sigma = std::max(floor_sigma, kPrior[i] * decay);
    // The estimate approaches the truth with a wobble of the size of its sigma.
    p.estimate = kTrue[i] * (1.0 - decay) + 0.3 * p.sigma * std::sin(collecting_s / 37.0 + i);
    if (converged) p.estimate = kTrue[i] + (i == 3 ? 0.0001 : 0.01);
    p.information_ratio = p.prior_sigma / p.sigma;
    p.spread = p.sigma * 0.5;
    p.required = i != 0;
    p.excluded = i == 0 && collecting_s > 60.0;
    if (p.excluded) p.verdict = "insufficient_excitation";
    else if (p.sigma <= p.threshold) p.verdict = "good";
    else if (p.sigma <= 5.0 * p.threshold) p.verdict = "improving";
    else p.verdict = "poor";
    info_min = std::min(info_min, i == 0 ? 1e9 : p.information_ratio / (p.prior_sigma / p.threshold));
    c.parameters.push_back(p);
  }
  c.weakest = "gamma";
  c.progress = converged ? 1.0 : std::min(0.99, info_min);
  for (std::size_t i = 0; i < 3; ++i) {
    c.estimate.misalignment_deg[i] = c.parameters[i].estimate;
    c.sigma.misalignment_deg[i] = c.parameters[i].sigma;
  }
  c.estimate.scale_factor = c.parameters[3].estimate;
  c.sigma.scale_factor = c.parameters[3].sigma;
  // The drift it implies, as navd's predicted_drift_percent_dt looks (along track the scale
  // factor's sigma, across it the heading misalignment's): unknown before collecting.
  c.predicted_drift_percent_dt =
      collecting_s > 0.0 ? 100.0 * std::hypot(c.parameters[3].sigma, c.parameters[2].sigma * kPi / 180.0) : protocol::kUnknown;
}

void place(protocol::Status& s, double north_m, double east_m, double heading_deg, double speed_mps) {
  const double r_earth = 6378137.0;
  s.position.lat_deg = kLat0_deg + north_m / r_earth * 180.0 / kPi;
  s.position.lon_deg = kLon0_deg + east_m / (r_earth * std::cos(kLat0_deg * kPi / 180.0)) * 180.0 / kPi;
  s.attitude.heading_deg = std::fmod(heading_deg + 360.0, 360.0);
  s.course_deg = s.attitude.heading_deg;
  s.speed_mps = speed_mps;
  const double psi = heading_deg * kPi / 180.0;
  s.velocity_ned_mps = {speed_mps * std::cos(psi), speed_mps * std::sin(psi), 0.0};
}

}  // namespace

ScriptedRun scripted_calibration() {
  ScriptedRun run;
  double t = 100.0;
  // Pre-checks: coarse alignment, then no GNSS, then no bottom lock, then under way.
  struct Pre { const char* phase; const char* reason; nav::PilotInstruction instruction; double speed; };
  const Pre pre[] = {{"coarse", "ins_not_fine_aligned", nav::PilotInstruction::WaitAlignment, 0.0},
                     {"navigating", "no_gnss", nav::PilotInstruction::WaitGnssFix, 0.0},
                     {"navigating", "no_bottom_lock", nav::PilotInstruction::WaitBottomLock, 0.8}};
  for (const Pre& p : pre)
    for (int k = 0; k < 3; ++k, t += kScriptStep_s) {
      protocol::Status s = base(t);
      s.phase = p.phase;
      s.mode = std::string(p.phase) == "coarse" ? "aligning" : "navigating";
      s.calibration.state = "waiting_for_preconditions";
      s.calibration.reason = p.reason;
      s.calibration.instruction = instruction(p.instruction);
      s.calibration.started_t_s = 100.0;
      place(s, 0, 0, 90.0, p.speed);
      if (std::string(p.reason) == "no_gnss") {
        s.sensors[1].stale = true;
        s.sensors[1].age_s = 12.0;
        s.warnings.push_back("GNSS lost: dead reckoning on the DVL (horizontal sigma 2.2 m)");
      }
      if (std::string(p.reason) == "no_bottom_lock") {
        s.aiding[1].status = "rejected_no_lock";
        s.sensors[2].altitude_m = 0.2;  // below the DVL's minimum: it says no lock
        s.sensors[2].bottom_lock = false;
      }
      set_parameters(s, 0.0, false);
      s.calibration.progress = 0.0;
      run.lines.push_back(s);
    }
  // Collecting: a starboard loop, a port loop (GNSS out for a while), a straight leg, a speed change.
  run.first_collecting = run.lines.size();
  const double start = t;
  const double v = 1.5;
  const double loop_s = 2.0 * kPi * kLoopRadius_m / v;
  double north = 0, east = 0, heading = 90.0, distance = 0, port = 0, stbd = 0, loops = 0, vmin = v, vmax = v;
  std::int64_t legs = 0, gaps = 0;
  struct Leg { nav::PilotInstruction instruction; double duration_s; double turn_rate_dps; double speed; };
  const Leg legs_plan[] = {{nav::PilotInstruction::StarboardLoop, loop_s, 360.0 / loop_s, v},
                           {nav::PilotInstruction::PortLoop, loop_s, -360.0 / loop_s, v},
                           {nav::PilotInstruction::StraightLeg, 200.0, 0.0, v},
                           {nav::PilotInstruction::ChangeSpeed, 160.0, 0.0, 0.8}};
  bool was_paused = false;
  for (const Leg& leg : legs_plan) {
    const std::string code = nav::code_name(leg.instruction);
    if (code == "port_loop") run.first_port_loop = run.lines.size();
    for (double e = 0; e < leg.duration_s; e += kScriptStep_s, t += kScriptStep_s) {
      heading += leg.turn_rate_dps * kScriptStep_s;
      if (leg.turn_rate_dps > 0) stbd += leg.turn_rate_dps * kScriptStep_s;
      if (leg.turn_rate_dps < 0) port += -leg.turn_rate_dps * kScriptStep_s;
      loops = std::floor((port + stbd) / 360.0 + 1e-9);
      const double psi = heading * kPi / 180.0;
      north += leg.speed * kScriptStep_s * std::cos(psi);
      east += leg.speed * kScriptStep_s * std::sin(psi);
      distance += leg.speed * kScriptStep_s;
      vmin = std::min(vmin, leg.speed);
      vmax = std::max(vmax, leg.speed);
      protocol::Status s = base(t);
      place(s, north, east, heading, leg.speed);
      s.calibration.state = "collecting";
      s.calibration.reason = "sigma_above_threshold";
      s.calibration.started_t_s = start;
      s.calibration.instruction = instruction(leg.instruction);
      const bool paused = code == "port_loop" && e > 100.0 && e < 160.0;
      if (paused) {
        if (!was_paused) run.first_paused = run.first_paused ? run.first_paused : run.lines.size();
        s.calibration.paused = true;
        s.calibration.reason = "no_gnss";
        s.calibration.instruction = instruction(nav::PilotInstruction::WaitGnssFix);
        s.sensors[1].stale = true;
        s.warnings.push_back("GNSS lost: dead reckoning on the DVL (horizontal sigma 2.2 m)");
      }
      if (was_paused && !paused) ++gaps;
      was_paused = paused;
      if (code == "straight_leg" && e == 0) ++legs;
      protocol::Manoeuvre& m = s.calibration.manoeuvre;
      m.elapsed_s = t - start;
      m.collecting_s = t - start;
      m.distance_m = distance;
      m.speed_mps = leg.speed;
      m.heading_turned_deg = stbd - port;
      m.port_turned_deg = port;
      m.starboard_turned_deg = stbd;
      m.loops = loops;
      m.straight_legs = legs;
      m.min_speed_mps = vmin;
      m.max_speed_mps = vmax;
      m.gaps = gaps;
      set_parameters(s, t - start, false);
      if (t - start > 1500) s.calibration.reason = "stability_window_not_filled";
      run.lines.push_back(s);
    }
  }
  // Converged.
  run.first_converged = run.lines.size();
  for (int k = 0; k < 6; ++k, t += kScriptStep_s) {
    protocol::Status s = run.lines.back();
    s.t_s = t;
    s.uptime_s = t + 30.0;
    s.calibration.state = "converged";
    s.calibration.reason = "none";
    s.calibration.instruction = instruction(nav::PilotInstruction::ReviewAndAccept);
    s.calibration.convergence_time_s = t - start;
    set_parameters(s, t - start, true);
    run.lines.push_back(s);
  }
  return run;
}

protocol::Status converged_status() { return scripted_calibration().lines.back(); }

void write_telemetry(const std::vector<protocol::Status>& lines, const std::string& path) {
  std::ofstream out(path);
  for (const protocol::Status& s : lines) out << protocol::telemetry_line(s);
}

}  // namespace navd::tui::test
