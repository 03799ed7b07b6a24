// SPDX-License-Identifier: Apache-2.0
#include "sim/ideal_imu.hpp"

namespace sim {

namespace {
// Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun table 25.4).
constexpr int kN = 3;
constexpr double kNode[kN] = {-0.7745966692414834, 0.0, 0.7745966692414834};  // +-sqrt(3/5), 0
constexpr double kWeight[kN] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
}  // namespace

IdealImu::IdealImu(const Truth& truth, std::int64_t dt_ns)
    : truth_(truth), dt_ns_(dt_ns), dt_s_(static_cast<double>(dt_ns) * 1e-9) {
  double off[kN];
  for (int i = 0; i < kN; ++i) off[i] = 0.5 * dt_s_ * kNode[i];
  table_ = truth_.waves().offset_table(off, kN);
}

nav::ImuSample IdealImu::sample(std::int64_t t_end_ns) const {
  const double mid = static_cast<double>(t_end_ns) * 1e-9 - 0.5 * dt_s_;
  WaveMotion w[kN];
  truth_.waves().motion_at(mid, table_, w);
  const EarthTerms e = truth_.earth_terms(mid, w[1].heave);  // node 1 is the midpoint
  nav::ImuSample s;
  s.t = nav::Time{t_end_ns};
  s.dt_s = dt_s_;
  for (int i = 0; i < kN; ++i) {
    const TruthState x = truth_.at(mid + 0.5 * dt_s_ * kNode[i], w[i], e);
    s.dtheta_b_rad += 0.5 * dt_s_ * kWeight[i] * x.w_ib_b_radps;
    s.dvel_b_mps += 0.5 * dt_s_ * kWeight[i] * x.f_b_mps2;
  }
  return s;
}

nav::ImuSample ideal_imu_sample(const Truth& truth, std::int64_t t_end_ns, std::int64_t dt_ns) {
  return IdealImu(truth, dt_ns).sample(t_end_ns);
}

}  // namespace sim
