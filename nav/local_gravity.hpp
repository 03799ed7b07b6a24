// SPDX-License-Identifier: Apache-2.0
// Normal gravity for the 100 Hz mechanization without evaluating GeographicLib's model (a
// closed-form ellipsoidal series, ~0.3 us) at every sample: the model is evaluated exactly at a
// reference point and extrapolated to first order from there (docs/navigation.md, "Gravity").
//
// Why the extrapolation is exact enough: normal gravity depends on latitude and height only
// (it is zonal), and its second derivatives are tiny. Vertically d2g/dh2 = 6 g / r^2 =
// 1.45e-12 s^-2 m^-2 (point-mass term; the ellipsoidal terms change it by < 1 %); horizontally
// d2g/dx2 ~ 2 (g_pole - g_equator) / R^2 = 2.6e-15 s^-2 m^-2. A reference refreshed when the
// height moved more than kMaxHeightStep_m or the latitude more than kMaxNorthStep_m leaves at most
//   1/2 (1.45e-12 * 10^2 + 2.6e-15 * 200^2) = 1.3e-10 m/s^2 = 1.3e-5 ug,
// a millionth of a navigation-grade accelerometer's bias instability (10 ug, ImuNoise::fog100).
// `LocalGravity.LinearisationErrorInsideTheRefreshBoxIsBelowBound` checks the bound.
#pragma once
#include "nav/earth.hpp"

namespace nav {

class LocalGravity {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  static constexpr double kMaxHeightStep_m = 10.0;
  static constexpr double kMaxNorthStep_m = 200.0;

  /// Normal gravity in NED at (lat, h), m/s^2 (exact at the reference, first order around it).
  Vec3 at(double lat_rad, double h_m);
  /// d g_n / d(dr), dr the NED position error in metres, at the current reference (the error
  /// model's gravity term; the same derivative the extrapolation uses).
  const Mat3& jacobian_ned() const { return jacobian_ned_; }
  /// Forgets the reference: the next call evaluates the model exactly (so a result depends only
  /// on the states since the last reset, not on earlier history).
  void reset() { valid_ = false; }

 private:
  void refresh(double lat_rad, double h_m);
  bool valid_ = false;
  double lat0_rad_ = 0.0, h0_m_ = 0.0;
  double max_dlat_rad_ = 0.0;
  Vec3 g0_n_ = Vec3::Zero();
  Vec3 dg_dlat_ = Vec3::Zero();  ///< per radian of latitude
  Vec3 dg_dh_ = Vec3::Zero();    ///< per metre of height (up)
  Mat3 jacobian_ned_ = Mat3::Zero();
};

}  // namespace nav
