#include "sim/aiding_models.hpp"

#include <cmath>

namespace sim {

bool inside(const Intervals& iv, double t) {
  for (const auto& [start, duration] : iv)
    if (t >= start && t < start + duration) return true;
  return false;
}

Mat3 dvl_dcm_b_d(const Vec3& m) {
  const double ca = std::cos(m.x()), sa = std::sin(m.x());
  const double cb = std::cos(m.y()), sb = std::sin(m.y());
  const double cg = std::cos(m.z()), sg = std::sin(m.z());
  Mat3 rx, ry, rz;
  rx << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
  ry << cb, 0, sb, 0, 1, 0, -sb, 0, cb;
  rz << cg, -sg, 0, sg, cg, 0, 0, 0, 1;
  return rz * ry * rx;
}

Vec3 DvlModel::true_v_d(const TruthState& s) const {
  const Vec3 v_b = s.C_n_b.transpose() * s.v_n_mps + s.w_nb_b_radps.cross(o_.lever_b_m);
  return dvl_dcm_b_d(o_.misalignment_rad).transpose() * v_b;
}

nav::DvlVelocity DvlModel::measure(const TruthState& s, nav::Time t) {
  nav::DvlVelocity m;
  m.t_valid = t;
  const Vec3 v_d = true_v_d(s);
  const double sigma = o_.sigma_fraction_of_speed * v_d.norm() + o_.sigma_floor_mps;
  // Draw the noise and the dropout every ping so the streams stay aligned whatever happens.
  const Vec3 n(rng_.normal(), rng_.normal(), rng_.normal());
  const bool drop = rng_.uniform() < o_.dropout_probability;
  m.v_d_mps = v_d / (1.0 + o_.scale_factor) + (o_.noise ? sigma : 0.0) * n;
  m.valid = !drop && !inside(o_.bottom_lock_loss, s.t_s);
  if (!m.valid) m.v_d_mps.setZero();
  return m;
}

GnssModel::GnssModel(const GnssOptions& o, std::uint64_t seed)
    : o_(o), rng_(seed), rng_vel_(mix64(seed + 1)) {
  gm_ = Vec3(o_.markov_sigma_horizontal_m * rng_.normal(), o_.markov_sigma_horizontal_m * rng_.normal(),
             o_.markov_sigma_vertical_m * rng_.normal());  // stationary start
}

nav::GnssPosition GnssModel::position(const TruthState& s, nav::Time t) {
  if (started_ && o_.markov_tau_s > 0.0) {
    const double phi = std::exp(-(s.t_s - last_t_s_) / o_.markov_tau_s), q = std::sqrt(1.0 - phi * phi);
    gm_ = phi * gm_ + q * Vec3(o_.markov_sigma_horizontal_m * rng_.normal(), o_.markov_sigma_horizontal_m * rng_.normal(),
                               o_.markov_sigma_vertical_m * rng_.normal());
  }
  started_ = true;
  last_t_s_ = s.t_s;
  const Vec3 white(o_.sigma_horizontal_m * rng_.normal(), o_.sigma_horizontal_m * rng_.normal(),
                   o_.sigma_vertical_m * rng_.normal());
  const Vec3 error = o_.noise ? Vec3(gm_ + white) : Vec3::Zero();
  nav::GnssPosition m;
  m.t_valid = t;
  m.antenna = nav::Earth::wgs84().geodetic_from_ned(s.position, s.C_n_b * o_.lever_b_m + error);
  // The receiver reports its white-noise sigma; the correlated part is the filter's own state.
  m.sigma_ned_m = Vec3(o_.sigma_horizontal_m, o_.sigma_horizontal_m, o_.sigma_vertical_m);
  m.fix_quality = 1;
  m.satellites = o_.satellites;
  m.hdop = o_.hdop;
  return m;
}

nav::GnssVelocity GnssModel::velocity(const TruthState& s, nav::Time t) {
  nav::GnssVelocity m;
  m.t_valid = t;
  const Vec3 n(rng_vel_.normal(), rng_vel_.normal(), rng_vel_.normal());
  m.v_n_mps = s.v_n_mps + s.C_n_b * s.w_nb_b_radps.cross(o_.lever_b_m) + (o_.noise ? o_.velocity_sigma_mps : 0.0) * n;
  m.sigma_ned_mps = Vec3::Constant(o_.velocity_sigma_mps);
  m.has_vertical = true;
  return m;
}

nav::Depth DepthModel::measure(const TruthState& s, nav::Time t) {
  nav::Depth m;
  m.t_valid = t;
  const double h_sensor = s.position.h_m - (s.C_n_b * o_.lever_b_m).z();
  m.depth_m = o_.surface_height_m - h_sensor + (o_.noise ? o_.sigma_m * rng_.normal() : 0.0);
  m.sigma_m = o_.sigma_m;
  return m;
}

}  // namespace sim
