// SPDX-License-Identifier: Apache-2.0
// WGS84 Earth model from GeographicLib: normal gravity, radii of curvature, Earth rate,
// transport rate, and geodetic <-> local NED helpers. All angles in radians.
#pragma once
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/NormalGravity.hpp>

#include "nav/rotation.hpp"

namespace nav {

/// Geodetic position on WGS84 (ellipsoidal height).
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
};

struct Radii {
  double meridian_m;       ///< R_M (north-south curvature), at the ellipsoid surface
  double prime_vertical_m; ///< R_N (east-west curvature), at the ellipsoid surface
};

/// The functions of latitude the mechanization and the error model need, from one sine and
/// cosine (each 100 Hz step needs several of them at the same latitude).
struct LatitudeTerms {
  double lat_rad, sin, cos, tan;
  Radii radii;
};

class Earth {
 public:
  /// The one shared WGS84 instance (immutable, thread-safe to read).
  static const Earth& wgs84();

  double a_m() const { return a_m_; }
  double f() const { return f_; }
  double e2() const { return e2_; }
  double omega_ie_radps() const { return omega_ie_radps_; }

  Radii radii(double lat_rad) const;
  LatitudeTerms latitude_terms(double lat_rad) const;

  /// Normal gravity (gravitation + centrifugal) in NED at (lat, h), m/s^2.
  Vec3 gravity_n(double lat_rad, double h_m) const;
  /// d|g_down| / dh in 1/s^2 (free-air gradient from the normal-gravity model, negative).
  double gravity_height_gradient(double lat_rad, double h_m) const;

  /// d g_n / d(dr) with dr the NED position error in metres (latitude and height dependence of
  /// normal gravity, central differences of the GeographicLib model over +-1 m).
  Mat3 gravity_jacobian_ned(double lat_rad, double h_m) const;
  /// d R_M / d lat and d R_N / d lat (m/rad), from the closed forms of radii().
  Radii radii_latitude_derivative(double lat_rad) const;
  Radii radii_latitude_derivative(const LatitudeTerms& l) const;

  /// Earth rotation rate expressed in NED at latitude lat.
  Vec3 omega_ie_n(double lat_rad) const;
  Vec3 omega_ie_n(const LatitudeTerms& l) const;
  /// Transport rate (rotation of NED w.r.t. Earth) for velocity v_n at (lat, h).
  Vec3 omega_en_n(double lat_rad, double h_m, const Vec3& v_n_mps) const;
  Vec3 omega_en_n(const LatitudeTerms& l, double h_m, const Vec3& v_n_mps) const;

  /// NED offset (m) of p relative to origin (exact, via ECEF; GeographicLib::LocalCartesian).
  Vec3 ned_from_geodetic(const Geodetic& origin, const Geodetic& p) const;
  Geodetic geodetic_from_ned(const Geodetic& origin, const Vec3& ned_m) const;

  /// Small NED displacement -> geodetic increment, using curvature radii at p (for corrections).
  Geodetic displace(const Geodetic& p, const Vec3& dned_m) const;

 private:
  Earth();
  Radii radii_from_sin(double sin_lat) const;
  double a_m_, f_, e2_, omega_ie_radps_;
  GeographicLib::NormalGravity gravity_;
};

}  // namespace nav
