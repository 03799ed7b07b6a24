// SPDX-License-Identifier: Apache-2.0
#include "sim/truth.hpp"

#include <algorithm>
#include <cmath>

#include "nav/angle_units.hpp"

namespace sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}
}  // namespace

Mat3 sim_dcm_from_euler(double roll, double pitch, double yaw) {
  const double sf = std::sin(roll), cf = std::cos(roll);
  const double st = std::sin(pitch), ct = std::cos(pitch);
  const double sp = std::sin(yaw), cp = std::cos(yaw);
  Mat3 c;
  c << ct * cp, -cf * sp + sf * st * cp, sf * sp + cf * st * cp,  //
      ct * sp, cf * cp + sf * st * sp, -sf * cp + cf * st * sp,   //
      -st, sf * ct, cf * ct;
  return c;
}

Truth::Truth(Trajectory trajectory, Waves waves, const StartPoint& start)
    : trajectory_(std::move(trajectory)), waves_(std::move(waves)), start_(start) {
  const double h = kGridStep_s;
  const std::size_t n = static_cast<std::size_t>(std::ceil(trajectory_.duration_s() / h)) + 2;
  y_.resize(n);
  dy_.resize(n);
  y_[0] = Node{start_.lat_deg * nav::kDegToRad, start_.lon_deg * nav::kDegToRad, start_.heading_deg * nav::kDegToRad, 0.0};
  auto axpy = [](const Node& a, double s, const Node& d) {
    return Node{a.lat + s * d.lat, a.lon + s * d.lon, a.psi + s * d.psi, a.depth + s * d.depth};
  };
  for (std::size_t k = 0; k + 1 < n; ++k) {  // classical RK4
    const double t = static_cast<double>(k) * h;
    const Node k1 = derivative(t, y_[k]);
    const Node k2 = derivative(t + 0.5 * h, axpy(y_[k], 0.5 * h, k1));
    const Node k3 = derivative(t + 0.5 * h, axpy(y_[k], 0.5 * h, k2));
    const Node k4 = derivative(t + h, axpy(y_[k], h, k3));
    dy_[k] = k1;
    y_[k + 1] = Node{y_[k].lat + h / 6.0 * (k1.lat + 2 * k2.lat + 2 * k3.lat + k4.lat),
                     y_[k].lon + h / 6.0 * (k1.lon + 2 * k2.lon + 2 * k3.lon + k4.lon),
                     y_[k].psi + h / 6.0 * (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi),
                     y_[k].depth + h / 6.0 * (k1.depth + 2 * k2.depth + 2 * k3.depth + k4.depth)};
  }
  dy_[n - 1] = derivative(static_cast<double>(n - 1) * h, y_[n - 1]);
}

Truth::Node Truth::derivative(double t, const Node& y) const {
  const HorizontalKinematics k = trajectory_.kinematics(t);
  const double height = start_.h_m - y.depth + k.wave * waves_.motion(t).heave;
  const nav::Radii r = nav::Earth::wgs84().radii(y.lat);
  const double vn = k.speed_mps * std::cos(y.psi), ve = k.speed_mps * std::sin(y.psi);
  return Node{vn / (r.meridian_m + height), ve / ((r.prime_vertical_m + height) * std::cos(y.lat)), k.yaw_rate_radps,
              k.depth_rate_mps};
}

Truth::Node Truth::interpolate(double t) const {
  const double h = kGridStep_s;
  const double tc = std::clamp(t, 0.0, static_cast<double>(y_.size() - 1) * h);
  std::size_t k = static_cast<std::size_t>(tc / h);
  if (k + 1 >= y_.size()) k = y_.size() - 2;
  const double s = (tc - static_cast<double>(k) * h) / h;
  // Cubic Hermite basis.
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  auto mix = [&](double a, double da, double b, double db) { return h00 * a + h10 * h * da + h01 * b + h11 * h * db; };
  const Node &a = y_[k], &b = y_[k + 1], &da = dy_[k], &db = dy_[k + 1];
  Node out{mix(a.lat, da.lat, b.lat, db.lat), mix(a.lon, da.lon, b.lon, db.lon), mix(a.psi, da.psi, b.psi, db.psi),
           mix(a.depth, da.depth, b.depth, db.depth)};
  if (t > tc) {  // after the end: continue straight at the final speed (trajectory's convention)
    const Node d = derivative(t, out);
    out = Node{out.lat + (t - tc) * d.lat, out.lon + (t - tc) * d.lon, out.psi, out.depth + (t - tc) * d.depth};
  }
  return out;
}

EarthTerms Truth::earth_terms(double t, double heave_m) const {
  const nav::Earth& earth = nav::Earth::wgs84();
  const Node y = interpolate(t);
  const double h = start_.h_m - y.depth + trajectory_.kinematics(t).wave * heave_m;
  return EarthTerms{earth.omega_ie_n(y.lat), earth.gravity_n(y.lat, h)};
}

TruthState Truth::at(double t) const {
  const nav::Earth& earth = nav::Earth::wgs84();
  const WaveMotion w = waves_.motion(t);
  const Node y = interpolate(t);
  const double h = start_.h_m - y.depth + trajectory_.kinematics(t).wave * w.heave;
  return at(t, w, EarthTerms{earth.omega_ie_n(y.lat), earth.gravity_n(y.lat, h)});
}

TruthState Truth::at(double t, const WaveMotion& w, const EarthTerms& et) const {
  const nav::Earth& earth = nav::Earth::wgs84();
  const HorizontalKinematics k = trajectory_.kinematics(t);
  const Node y = interpolate(t);
  TruthState s;
  s.t_s = t;
  // The waves scaled by the wave factor f (product rule for the derivatives).
  const double f = k.wave, df = k.wave_rate_ps, ddf = k.wave_accel_ps2;
  const double heave = f * w.heave, heave_rate = df * w.heave + f * w.heave_rate;
  const double heave_accel = ddf * w.heave + 2.0 * df * w.heave_rate + f * w.heave_accel;
  const double roll = f * w.roll, roll_rate = df * w.roll + f * w.roll_rate;
  const double pitch = k.pitch_rad + f * w.pitch, pitch_rate = k.pitch_rate_radps + df * w.pitch + f * w.pitch_rate;
  s.position = nav::Geodetic{y.lat, wrap(y.lon), start_.h_m - y.depth + heave};
  s.sea_surface_h_m = start_.h_m + w.heave;
  const double cp = std::cos(y.psi), sp = std::sin(y.psi);
  const double u = k.speed_mps;
  s.v_n_mps = Vec3(u * cp, u * sp, k.depth_rate_mps - heave_rate);
  s.a_n_mps2 = Vec3(k.accel_mps2 * cp - u * k.yaw_rate_radps * sp, k.accel_mps2 * sp + u * k.yaw_rate_radps * cp,
                    k.depth_accel_mps2 - heave_accel);
  s.C_n_b = sim_dcm_from_euler(roll, pitch, y.psi);
  s.rpy_rad = Vec3(roll, pitch, wrap(y.psi));
  // Body rates from ZYX Euler rates.
  const double sf = std::sin(roll), cf = std::cos(roll), st = std::sin(pitch), ct = std::cos(pitch);
  const double dphi = roll_rate, dth = pitch_rate, dpsi = k.yaw_rate_radps;
  s.w_nb_b_radps = Vec3(dphi - dpsi * st, dth * cf + dpsi * sf * ct, -dth * sf + dpsi * cf * ct);
  const Vec3& w_ie_n = et.w_ie_n;
  const Vec3 w_en_n = earth.omega_en_n(s.position.lat_rad, s.position.h_m, s.v_n_mps);
  const Mat3 C_b_n = s.C_n_b.transpose();
  s.w_ib_b_radps = s.w_nb_b_radps + C_b_n * (w_ie_n + w_en_n);
  const Vec3 f_n = s.a_n_mps2 + (2.0 * w_ie_n + w_en_n).cross(s.v_n_mps) - et.g_n;
  s.f_b_mps2 = C_b_n * f_n;
  return s;
}

void Truth::rate_and_force(double t, Vec3& w_ib_b, Vec3& f_b) const {
  const TruthState s = at(t);
  w_ib_b = s.w_ib_b_radps;
  f_b = s.f_b_mps2;
}

}  // namespace sim
