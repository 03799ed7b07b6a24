// SPDX-License-Identifier: Apache-2.0
#include "sim/sensor_streams.hpp"

#include <algorithm>
#include <cmath>

#include "sim/ideal_imu.hpp"
#include "sim/imu_model.hpp"

namespace sim {

Truth make_truth(const Scenario& sc) {
  Rng traj_rng(stream_seed(sc.seed, "trajectory"));
  Rng wave_rng(stream_seed(sc.seed, "waves"));
  return Truth(make_trajectory(sc.trajectory, &traj_rng), Waves(sc.waves, wave_rng), sc.start);
}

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

SensorStreams generate_streams(const Scenario& sc, const Truth& truth) {
  SensorStreams st;
  st.imu_period_ns = imu_period_ns(sc);
  const std::int64_t dt = st.imu_period_ns;
  const std::int64_t end_ns = std::llround(run_duration_s(sc, truth) * 1e9 / static_cast<double>(dt)) * dt;
  ImuErrorModel imu(sc.imu, stream_seed(sc.seed, "imu"));
  st.imu.reserve(static_cast<std::size_t>(end_ns / dt));
  const IdealImu ideal(truth, dt);
  for (std::int64_t t = dt; t <= end_ns; t += dt) st.imu.push_back(imu.corrupt(ideal.sample(t)));

  if (sc.gnss.enabled) {
    GnssModel gnss(sc.gnss, stream_seed(sc.seed, "gnss"));
    for (const std::int64_t t : sensor_ticks(sc.gnss.rate_hz, dt, end_ns)) {
      const TruthState s = truth.at(static_cast<double>(t) * 1e-9);
      // The receiver keeps tracking (its error process runs) during an outage; nothing is delivered.
      const nav::GnssPosition p = gnss.position(s, nav::Time{t});
      const nav::GnssVelocity v = gnss.velocity(s, nav::Time{t});
      if (inside(sc.gnss.outages, s.t_s)) continue;
      st.gnss.push_back(p);
      if (sc.gnss.velocity) st.gnss_velocity.push_back(v);
    }
  }
  if (sc.dvl.enabled) {
    DvlModel dvl(sc.dvl, stream_seed(sc.seed, "dvl"));
    for (const std::int64_t t : sensor_ticks(sc.dvl.rate_hz, dt, end_ns)) st.dvl.push_back(dvl.measure(truth, t));
    st.dvl_scale_error_end = dvl.scale_error();
    // Jittered latencies may reorder reports; the receiver sees them in stamp order.
    std::stable_sort(st.dvl.begin(), st.dvl.end(),
                     [](const nav::DvlVelocity& a, const nav::DvlVelocity& b) { return a.t_valid < b.t_valid; });
  }
  if (sc.depth.enabled) {
    DepthModel depth(sc.depth, stream_seed(sc.seed, "depth"));
    for (const std::int64_t t : sensor_ticks(sc.depth.rate_hz, dt, end_ns))
      st.depth.push_back(depth.measure(truth.at(static_cast<double>(t) * 1e-9), nav::Time{t}));
  }
  return st;
}

}  // namespace sim
