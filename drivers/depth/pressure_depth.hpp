// SPDX-License-Identifier: Apache-2.0
// Pressure -> depth from configured water density and atmospheric pressure.
//
// Hydrostatic equation with constant density (e.g. Fofonoff & Millard,
// "Algorithms for computation of fundamental properties of seawater",
// UNESCO Tech. Pap. Mar. Sci. 44, 1983, which gives the full
// compressible-seawater form; the constant-density form below is its
// first-order approximation, good to ~0.1 % over the top 1000 m when rho is
// the column's mean density):
//
//     depth_m = (p_abs_pa - p_atm_pa) / (rho_kgpm3 * g_mps2)
//
// with p_abs = p_gauge + p_atm for sensors that report gauge pressure.
// 1 dbar = 1e4 Pa. Defaults: rho = 1025 kg/m^3 (mean surface sea water),
// p_atm = 101325 Pa (standard atmosphere), g = 9.80665 m/s^2 (standard
// gravity); all three come from configuration in the daemon.
#pragma once

#include <optional>
#include <string_view>

namespace drivers::depth {

inline constexpr double kPaPerDbar = 1e4;
inline constexpr double kPaPerBar = 1e5;

struct DepthConfig {
  double water_density_kgpm3 = 1025.0;
  double atmospheric_pressure_pa = 101325.0;
  double gravity_mps2 = 9.80665;
  /// Whether the sensor reports absolute pressure (else gauge, relative to
  /// the atmosphere at its calibration). *Unconfirmed* for Valeport $PRVAT:
  /// configure per instrument.
  bool pressure_is_absolute = true;
};

/// Empty string if the configuration is usable, else why not
/// (density 900..1100 kg/m^3, atmosphere 50..110 kPa, g 9.7..9.9 m/s^2).
std::string_view validate(const DepthConfig& c) noexcept;

/// Depth below the surface (m, positive down); nullopt for a non-finite
/// pressure or a configuration validate() refuses. Slightly negative values
/// (sensor at the surface, atmosphere changes) are returned as they are.
std::optional<double> depth_from_pressure_m(double pressure_pa, const DepthConfig& c) noexcept;

/// Inverse (simulator, tests): the pressure the sensor would report.
double pressure_from_depth_pa(double depth_m, const DepthConfig& c) noexcept;

}  // namespace drivers::depth
