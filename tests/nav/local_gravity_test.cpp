// SPDX-License-Identifier: Apache-2.0
// The mechanization's linearized normal gravity (nav/local_gravity.hpp) against GeographicLib's
// model it stands for, over the whole box in which a reference is kept.
#include <gtest/gtest.h>

#include <cmath>

#include "nav/config.hpp"
#include "nav/local_gravity.hpp"

using namespace nav;

namespace {
// The bound derived in nav/local_gravity.hpp (1.3e-10 m/s^2), with 50 % for the ellipsoidal
// terms the point-mass estimate leaves out; 1e-6 of a 10 ug accelerometer bias instability.
constexpr double kBound_mps2 = 2e-10;
}  // namespace

TEST(LocalGravity, LinearisationErrorInsideTheRefreshBoxIsBelowBound) {
  const Earth& e = Earth::wgs84();
  for (const double lat_deg : {0.0, 30.0, 45.0, 60.0, -78.0, 89.0}) {
    for (const double h0_m : {-6000.0, 0.0, 3000.0}) {
      const double lat0 = lat_deg * kDegToRad;
      const double rho_m = e.radii(lat0).meridian_m + h0_m;
      double worst = 0.0;
      // Each point's own fresh reference at the box's centre, then a move to a corner or edge.
      for (const double dn_m : {-LocalGravity::kMaxNorthStep_m, -50.0, 0.0, 120.0, LocalGravity::kMaxNorthStep_m}) {
        for (const double dh_m : {-LocalGravity::kMaxHeightStep_m, -3.0, 0.0, 7.0, LocalGravity::kMaxHeightStep_m}) {
          LocalGravity g;
          g.at(lat0, h0_m);
          // 0.999: stay inside the box, so that the reference is not refreshed.
          const double lat = lat0 + 0.999 * dn_m / rho_m, h = h0_m + 0.999 * dh_m;
          worst = std::max(worst, (g.at(lat, h) - e.gravity_n(lat, h)).cwiseAbs().maxCoeff());
        }
      }
      EXPECT_LT(worst, kBound_mps2) << "lat " << lat_deg << " h " << h0_m;
    }
  }
}

TEST(LocalGravity, LeavingTheBoxRefreshesTheReferenceExactly) {
  const Earth& e = Earth::wgs84();
  LocalGravity g;
  const double lat0 = 52.0 * kDegToRad;
  g.at(lat0, 0.0);
  // 2 km down and 50 km north: far outside the box, where the first-order model would be off by
  // ~1/2 * 1.45e-12 * 2000^2 = 3e-6 m/s^2; a refresh makes it exact again.
  const double lat = lat0 + 50e3 / e.radii(lat0).meridian_m;
  EXPECT_EQ(g.at(lat, -2000.0), e.gravity_n(lat, -2000.0));
  EXPECT_EQ(g.jacobian_ned(), e.gravity_jacobian_ned(lat, -2000.0));
}

TEST(LocalGravity, NanPositionDoesNotPoisonLaterSamples) {
  const Earth& e = Earth::wgs84();
  LocalGravity g;
  EXPECT_FALSE(g.at(std::nan(""), 0.0).allFinite());
  const double lat = 10.0 * kDegToRad;
  EXPECT_EQ(g.at(lat, -5.0), e.gravity_n(lat, -5.0));
  g.reset();
  EXPECT_EQ(g.at(lat, -5.0), e.gravity_n(lat, -5.0));
}
