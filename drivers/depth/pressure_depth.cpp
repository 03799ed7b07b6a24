// SPDX-License-Identifier: Apache-2.0
#include "drivers/depth/pressure_depth.hpp"

#include <cmath>

namespace drivers::depth {

std::string_view validate(const DepthConfig& c) noexcept {
  if (!(c.water_density_kgpm3 >= 900.0 && c.water_density_kgpm3 <= 1100.0))
    return "water_density_kgpm3 must be within 900..1100";
  if (!(c.atmospheric_pressure_pa >= 50e3 && c.atmospheric_pressure_pa <= 110e3))
    return "atmospheric_pressure_pa must be within 50000..110000";
  if (!(c.gravity_mps2 >= 9.7 && c.gravity_mps2 <= 9.9)) return "gravity_mps2 must be within 9.7..9.9";
  return {};
}

std::optional<double> depth_from_pressure_m(double pressure_pa, const DepthConfig& c) noexcept {
  if (!std::isfinite(pressure_pa) || !validate(c).empty()) return std::nullopt;
  const double gauge_pa = c.pressure_is_absolute ? pressure_pa - c.atmospheric_pressure_pa : pressure_pa;
  return gauge_pa / (c.water_density_kgpm3 * c.gravity_mps2);
}

double pressure_from_depth_pa(double depth_m, const DepthConfig& c) noexcept {
  const double gauge_pa = depth_m * c.water_density_kgpm3 * c.gravity_mps2;
  return c.pressure_is_absolute ? gauge_pa + c.atmospheric_pressure_pa : gauge_pa;
}

}  // namespace drivers::depth
