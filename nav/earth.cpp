// SPDX-License-Identifier: Apache-2.0
#include "nav/earth.hpp"

#include <GeographicLib/Constants.hpp>
#include <cmath>

namespace nav {

const Earth& Earth::wgs84() {
  static const Earth e;
  return e;
}

Earth::Earth()
    : a_m_(GeographicLib::Constants::WGS84_a()),
      f_(GeographicLib::Constants::WGS84_f()),
      e2_(f_ * (2.0 - f_)),
      omega_ie_radps_(GeographicLib::Constants::WGS84_omega()),
      gravity_(GeographicLib::NormalGravity::WGS84()) {}

Radii Earth::radii(double lat_rad) const { return radii_from_sin(std::sin(lat_rad)); }

Radii Earth::radii_from_sin(double s) const {
  // Groves (2013) eqs. 2.105-2.106.
  const double w2 = 1.0 - e2_ * s * s;
  const double w = std::sqrt(w2);
  return Radii{a_m_ * (1.0 - e2_) / (w2 * w), a_m_ / w};
}

LatitudeTerms Earth::latitude_terms(double lat_rad) const {
  const double s = std::sin(lat_rad), c = std::cos(lat_rad);
  return LatitudeTerms{lat_rad, s, c, s / c, radii_from_sin(s)};
}

Vec3 Earth::gravity_n(double lat_rad, double h_m) const {
  double gy = 0.0, gz = 0.0;  // northerly and upward components
  gravity_.Gravity(lat_rad * 180.0 / M_PI, h_m, gy, gz);
  return Vec3(gy, 0.0, -gz);
}

double Earth::gravity_height_gradient(double lat_rad, double h_m) const {
  // Central difference of the normal-gravity model over +-1 m: exact to ~1e-12 relative
  // because normal gravity is smooth (and a closed form would hand-write WGS84 constants).
  const double up = gravity_n(lat_rad, h_m + 1.0).z();
  const double dn = gravity_n(lat_rad, h_m - 1.0).z();
  return 0.5 * (up - dn);
}

Mat3 Earth::gravity_jacobian_ned(double lat_rad, double h_m) const {
  const Radii r = radii(lat_rad);
  const double dlat = 1.0 / (r.meridian_m + h_m);  // 1 m north
  Mat3 J = Mat3::Zero();
  J.col(0) = 0.5 * (gravity_n(lat_rad + dlat, h_m) - gravity_n(lat_rad - dlat, h_m));
  J.col(2) = -0.5 * (gravity_n(lat_rad, h_m + 1.0) - gravity_n(lat_rad, h_m - 1.0));  // dr_D = -dh
  return J;
}

Radii Earth::radii_latitude_derivative(double lat_rad) const { return radii_latitude_derivative(latitude_terms(lat_rad)); }

Radii Earth::radii_latitude_derivative(const LatitudeTerms& l) const {
  const double s = l.sin, c = l.cos;
  const double w2 = 1.0 - e2_ * s * s;
  const double w = std::sqrt(w2);
  return Radii{3.0 * a_m_ * (1.0 - e2_) * e2_ * s * c / (w2 * w2 * w), a_m_ * e2_ * s * c / (w2 * w)};
}

Vec3 Earth::omega_ie_n(double lat_rad) const {
  return Vec3(omega_ie_radps_ * std::cos(lat_rad), 0.0, -omega_ie_radps_ * std::sin(lat_rad));
}

Vec3 Earth::omega_ie_n(const LatitudeTerms& l) const {
  return Vec3(omega_ie_radps_ * l.cos, 0.0, -omega_ie_radps_ * l.sin);
}

Vec3 Earth::omega_en_n(double lat_rad, double h_m, const Vec3& v) const {
  const Radii r = radii(lat_rad);
  const double re = r.prime_vertical_m + h_m;
  return Vec3(v.y() / re, -v.x() / (r.meridian_m + h_m), -v.y() * std::tan(lat_rad) / re);
}

Vec3 Earth::omega_en_n(const LatitudeTerms& l, double h_m, const Vec3& v) const {
  const double re = l.radii.prime_vertical_m + h_m;
  return Vec3(v.y() / re, -v.x() / (l.radii.meridian_m + h_m), -v.y() * l.tan / re);
}

Vec3 Earth::ned_from_geodetic(const Geodetic& o, const Geodetic& p) const {
  const GeographicLib::LocalCartesian lc(o.lat_rad * 180.0 / M_PI, o.lon_rad * 180.0 / M_PI, o.h_m,
                                         GeographicLib::Geocentric::WGS84());
  double e = 0, n = 0, u = 0;
  lc.Forward(p.lat_rad * 180.0 / M_PI, p.lon_rad * 180.0 / M_PI, p.h_m, e, n, u);
  return Vec3(n, e, -u);
}

Geodetic Earth::geodetic_from_ned(const Geodetic& o, const Vec3& ned) const {
  const GeographicLib::LocalCartesian lc(o.lat_rad * 180.0 / M_PI, o.lon_rad * 180.0 / M_PI, o.h_m,
                                         GeographicLib::Geocentric::WGS84());
  double lat = 0, lon = 0, h = 0;
  lc.Reverse(ned.y(), ned.x(), -ned.z(), lat, lon, h);
  return Geodetic{lat * M_PI / 180.0, lon * M_PI / 180.0, h};
}

Geodetic Earth::displace(const Geodetic& p, const Vec3& d) const {
  const Radii r = radii(p.lat_rad);
  Geodetic q = p;
  q.lat_rad += d.x() / (r.meridian_m + p.h_m);
  q.lon_rad += d.y() / ((r.prime_vertical_m + p.h_m) * std::cos(p.lat_rad));
  q.lon_rad = wrap_pi(q.lon_rad);
  q.h_m -= d.z();
  return q;
}

}  // namespace nav
