// SPDX-License-Identifier: Apache-2.0
#include "nav/local_gravity.hpp"

#include <cmath>

namespace nav {

void LocalGravity::refresh(double lat_rad, double h_m) {
  const Earth& earth = Earth::wgs84();
  lat0_rad_ = lat_rad;
  h0_m_ = h_m;
  const double rho_m = earth.radii(lat_rad).meridian_m + h_m;
  max_dlat_rad_ = kMaxNorthStep_m / rho_m;
  g0_n_ = earth.gravity_n(lat_rad, h_m);
  jacobian_ned_ = earth.gravity_jacobian_ned(lat_rad, h_m);
  dg_dlat_ = jacobian_ned_.col(0) * rho_m;  // d(north) = rho d(lat)
  dg_dh_ = -jacobian_ned_.col(2);           // d(down) = -d(h)
  valid_ = true;
}

Vec3 LocalGravity::at(double lat_rad, double h_m) {
  // Written as !(inside) so that a NaN reference or position is never kept.
  const bool inside = std::fabs(h_m - h0_m_) <= kMaxHeightStep_m && std::fabs(lat_rad - lat0_rad_) <= max_dlat_rad_;
  if (!valid_ || !inside) {
    refresh(lat_rad, h_m);
  }
  return g0_n_ + dg_dlat_ * (lat_rad - lat0_rad_) + dg_dh_ * (h_m - h0_m_);
}

}  // namespace nav
