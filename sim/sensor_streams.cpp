// SPDX-License-Identifier: Apache-2.0
#include "sim/sensor_streams.hpp"

#include <algorithm>
#include <cmath>

#include "sim/ideal_imu.hpp"
#include "sim/imu_model.hpp"

namespace sim {

Seabed make_seabed(const Scenario& sc) { return Seabed(sc.seabed, sc.dvl.water_depth_m, stream_seed(sc.seed, "seabed")); }

Truth make_truth(const Scenario& sc) {
  Rng traj_rng(stream_seed(sc.seed, "trajectory"));
  Rng wave_rng(stream_seed(sc.seed, "waves"));
  if (sc.trajectory.name == "mission") {
    Trajectory t = make_mission_trajectory(sc.trajectory, sc.mission, make_seabed(sc), sc.start.heading_deg * nav::kDegToRad,
                                           &traj_rng);
    return Truth(std::move(t), Waves(sc.waves, wave_rng), sc.start);
  }
  return Truth(make_trajectory(sc.trajectory, &traj_rng), Waves(sc.waves, wave_rng), sc.start);
}

std::int64_t snap_up_ns(std::int64_t t_ns, std::int64_t imu_ns) { return (t_ns + imu_ns - 1) / imu_ns * imu_ns; }

double run_duration_s(const Scenario& sc, const Truth& truth) {
  return sc.duration_s > 0.0 ? sc.duration_s : truth.duration_s();
}

std::int64_t imu_period_ns(const Scenario& sc) { return std::llround(1e9 / sc.imu.rate_hz); }

std::vector<std::int64_t> sensor_ticks(double rate_hz, std::int64_t imu_ns, std::int64_t end_ns) {
  std::vector<std::int64_t> out;
  if (!(rate_hz > 0.0) || imu_ns <= 0) return out;
  for (std::int64_t k = 1;; ++k) {
    const double t = static_cast<double>(k) * 1e9 / rate_hz;
    const std::int64_t snapped = std::llround(t / static_cast<double>(imu_ns)) * imu_ns;
    if (snapped > end_ns) break;
    if (out.empty() || snapped > out.back()) out.push_back(snapped);
  }
  return out;
}

namespace {
/// One sample per IMU tick over (0, end_ns].
void add_imu(const Scenario& sc, const Truth& truth, std::int64_t end_ns, SensorStreams& st) {
  const std::int64_t dt = st.imu_period_ns;
  ImuErrorModel imu(sc.imu, stream_seed(sc.seed, "imu"));
  st.imu.reserve(static_cast<std::size_t>(end_ns / dt));
  const IdealImu ideal(truth, dt);
  for (std::int64_t t = dt; t <= end_ns; t += dt) st.imu.push_back(imu.corrupt(ideal.sample(t)));
}

void add_gnss(const Scenario& sc, const Truth& truth, std::int64_t end_ns, SensorStreams& st) {
  GnssModel gnss(sc.gnss, stream_seed(sc.seed, "gnss"));
  // The surface rules matter only to a vehicle that leaves the surface: a surface vessel's
  // antenna stays where its lever arm puts it (scenarios with the antenna at the IMU keep GNSS).
  const bool dives = truth.trajectory().dives();
  GnssSurface surface(sc.gnss.surface);
  Rng wash_rng(stream_seed(sc.seed, "gnss-washover"));
  for (const std::int64_t t : sensor_ticks(sc.gnss.rate_hz, st.imu_period_ns, end_ns)) {
    const TruthState s = truth.at(static_cast<double>(t) * 1e-9);
    // The receiver keeps tracking (its error process runs) during an outage; nothing is delivered.
    const nav::GnssPosition p = gnss.position(s, nav::Time{t});
    const nav::GnssVelocity v = gnss.velocity(s, nav::Time{t});
    const GnssVisibility vis =
        dives ? surface.classify(s.t_s, antenna_height_above_water_m(s, sc.gnss.lever_b_m)) : GnssVisibility::Good;
    if (inside(sc.gnss.outages, s.t_s)) continue;
    if (vis == GnssVisibility::Submerged || vis == GnssVisibility::Reacquiring) continue;
    if (vis == GnssVisibility::WashOver) {
      st.gnss.push_back(washed_over(p, sc.gnss.surface.washover_error_m, wash_rng));
      ++st.gnss_washover_fixes;
      continue;
    }
    if (surface.last_emergence_s() >= 0.0 && st.gnss_first_good_after_surfacing_s < surface.last_emergence_s())
      st.gnss_first_good_after_surfacing_s = s.t_s;
    st.gnss.push_back(p);
    if (sc.gnss.velocity) st.gnss_velocity.push_back(v);
  }
}

void add_dvl(const Scenario& sc, const Truth& truth, std::int64_t end_ns, const Seabed& seabed,
             const SoundSpeedProfile& profile, SensorStreams& st) {
  DvlModel dvl(sc.dvl, stream_seed(sc.seed, "dvl"));
  WaterCurrent current(sc.water, stream_seed(sc.seed, "current"));
  DvlEnvironment env;
  env.seabed = &seabed;
  env.origin = truth.at(0.0).position;
  env.sound_speed = sc.sound_speed.enabled ? &profile : nullptr;
  env.current = sc.dvl.water_track ? &current : nullptr;
  dvl.set_environment(env);
  for (const std::int64_t t : sensor_ticks(sc.dvl.rate_hz, st.imu_period_ns, end_ns)) st.dvl.push_back(dvl.measure(truth, t));
  st.dvl_scale_error_end = dvl.scale_error();
  // Jittered latencies may reorder reports; the receiver sees them in stamp order.
  std::stable_sort(st.dvl.begin(), st.dvl.end(),
                   [](const nav::DvlVelocity& a, const nav::DvlVelocity& b) { return a.t_valid < b.t_valid; });
}

/// The sound-velocity sensor sits at the DVL's transducers.
void add_sound_speed(const Scenario& sc, const Truth& truth, std::int64_t end_ns, const SoundSpeedProfile& profile,
                     SensorStreams& st) {
  Rng rng(stream_seed(sc.seed, "sound-speed"));
  const Vec3 lever = sc.dvl.lever_b_m + sc.dvl.lever_arm_error_m;
  for (const std::int64_t t : sensor_ticks(sc.sound_speed.sensor_rate_hz, st.imu_period_ns, end_ns)) {
    const TruthState s = truth.at(static_cast<double>(t) * 1e-9);
    const double depth = std::max(0.0, -(s.position.h_m - (s.C_n_b * lever).z()));
    nav::SoundSpeed m;
    m.t_valid = nav::Time{t};
    m.speed_mps = profile.sound_speed_mps(depth) + sc.sound_speed.sensor_sigma_mps * rng.normal();
    m.sigma_mps = std::max(sc.sound_speed.sensor_sigma_mps, 0.01);
    st.sound_speed.push_back(m);
  }
}

/// In delivery order, each delivery snapped up to an IMU tick.
void add_usbl(const Scenario& sc, const Truth& truth, std::int64_t end_ns, SensorStreams& st) {
  const std::int64_t dt = st.imu_period_ns;
  UsblModel usbl(sc.usbl, truth.at(0.0).position, stream_seed(sc.seed, "usbl"));
  for (const std::int64_t t : sensor_ticks(1.0 / sc.usbl.interval_s, dt, end_ns)) {
    std::optional<UsblFix> f = usbl.measure(truth.at(static_cast<double>(t) * 1e-9), t);
    if (!f) continue;
    f->delivered_ns = snap_up_ns(f->delivered_ns, dt);
    st.usbl.push_back(*f);
  }
  std::stable_sort(st.usbl.begin(), st.usbl.end(),
                   [](const UsblFix& a, const UsblFix& b) { return a.delivered_ns < b.delivered_ns; });
}

void add_depth(const Scenario& sc, const Truth& truth, std::int64_t end_ns, SensorStreams& st) {
  DepthModel depth(sc.depth, stream_seed(sc.seed, "depth"));
  for (const std::int64_t t : sensor_ticks(sc.depth.rate_hz, st.imu_period_ns, end_ns))
    st.depth.push_back(depth.measure(truth.at(static_cast<double>(t) * 1e-9), nav::Time{t}));
}
}  // namespace

SensorStreams generate_streams(const Scenario& sc, const Truth& truth) {
  SensorStreams st;
  st.imu_period_ns = imu_period_ns(sc);
  const std::int64_t dt = st.imu_period_ns;
  const std::int64_t end_ns = std::llround(run_duration_s(sc, truth) * 1e9 / static_cast<double>(dt)) * dt;
  add_imu(sc, truth, end_ns, st);
  const Seabed seabed = make_seabed(sc);
  const SoundSpeedProfile profile(sc.sound_speed);
  if (sc.gnss.enabled) add_gnss(sc, truth, end_ns, st);
  if (sc.dvl.enabled) add_dvl(sc, truth, end_ns, seabed, profile, st);
  if (sc.sound_speed.enabled && sc.sound_speed.sensor_enabled) add_sound_speed(sc, truth, end_ns, profile, st);
  if (sc.usbl.enabled) add_usbl(sc, truth, end_ns, st);
  if (sc.depth.enabled) add_depth(sc, truth, end_ns, st);
  return st;
}

}  // namespace sim
