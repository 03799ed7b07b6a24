#include "sim/ideal_imu.hpp"

namespace sim {

namespace {
// Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun table 25.4).
constexpr double kNode[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kWeight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
}  // namespace

nav::ImuSample ideal_imu_sample(const Truth& truth, std::int64_t t_end_ns, std::int64_t dt_ns) {
  const double dt = static_cast<double>(dt_ns) * 1e-9;
  const double mid = static_cast<double>(t_end_ns) * 1e-9 - 0.5 * dt;
  nav::ImuSample s;
  s.t = nav::Time{t_end_ns};
  s.dt_s = dt;
  for (int i = 0; i < 4; ++i) {
    Vec3 w, f;
    truth.rate_and_force(mid + 0.5 * dt * kNode[i], w, f);
    s.dtheta_b_rad += 0.5 * dt * kWeight[i] * w;
    s.dvel_b_mps += 0.5 * dt * kWeight[i] * f;
  }
  return s;
}

}  // namespace sim
