// SPDX-License-Identifier: Apache-2.0
// Wave-induced roll, pitch and heave of a vessel at the surface, as a sum of sinusoids whose
// amplitudes follow a JONSWAP spectrum (gamma = 1 gives Pierson-Moskowitz), with seeded random
// phases and directions. Each component of frequency w, amplitude a (heave, m) and relative
// direction chi (wave travel direction minus vessel heading) moves the vessel as
//   heave = a sin(w t + p),  pitch = g_p k a cos(chi) cos(w t + p),  roll = g_r k a sin(chi) cos(w t + p)
// with the deep-water wave number k = w^2 / g (wave slope k a) and response gains g_p, g_r.
// The same analytic function and its first and second time derivatives feed the attitude,
// the angular rate, the vertical velocity and the specific force (truth.hpp), so the IMU and
// the DVL see one motion. (DNV-RP-C205 sec. 3.5.5 for the spectrum.)
#pragma once
#include <vector>

#include "sim/random.hpp"

namespace sim {

struct WaveOptions {
  bool enabled = true;
  double significant_height_m = 0.5;  ///< Hs: "medium-calm" sea, WMO sea state 2-3 boundary
  double peak_period_s = 5.0;         ///< Tp
  double jonswap_gamma = 3.3;         ///< peak enhancement (1 = Pierson-Moskowitz)
  int components = 24;
  double min_frequency_ratio = 0.6;   ///< band [ratio_min, ratio_max] * peak frequency
  double max_frequency_ratio = 3.0;
  double mean_direction_deg = 45.0;   ///< wave travel direction relative to the vessel's bow
  double direction_spread_deg = 30.0; ///< uniform spread around the mean
  double roll_gain = 1.0;             ///< roll response to the transverse wave slope
  double pitch_gain = 0.5;            ///< pitch response (a 10 m hull pitches less than the slope)
};

/// Roll, pitch (rad) and heave (m, positive up) with first and second time derivatives.
struct WaveMotion {
  double roll = 0.0, roll_rate = 0.0, roll_accel = 0.0;
  double pitch = 0.0, pitch_rate = 0.0, pitch_accel = 0.0;
  double heave = 0.0, heave_rate = 0.0, heave_accel = 0.0;
};

class Waves {
 public:
  Waves() = default;
  Waves(const WaveOptions& opt, Rng& rng);
  WaveMotion motion(double t_s) const;
  /// cos and sin of w_i * offset_k for every component i and offset k (row-major by component).
  struct OffsetTable {
    int n = 0;
    std::vector<double> cos, sin;
  };
  OffsetTable offset_table(const double* offsets_s, int n) const;
  /// Motion at t_mid + offsets[k], k < table.n, with one sin/cos per component (the offsets'
  /// phase rotations are applied to the phasor at t_mid by the angle-addition formulas).
  void motion_at(double t_mid_s, const OffsetTable& table, WaveMotion* out) const;
  /// JONSWAP spectral density S(w) in m^2 s / rad for Hs and Tp (DNV-RP-C205 eq. 3.5.5.1).
  static double jonswap(double w_radps, double hs_m, double tp_s, double gamma);
  /// Significant height of the synthesised components, 4 sqrt(sum a^2 / 2).
  double synthesised_hs_m() const;

 private:
  struct Component {
    double w, phase, heave_amp, pitch_amp, roll_amp;
  };
  /// Adds one component's heave/pitch/roll and their rates and accelerations, given its
  /// sin and cos at the time of interest.
  static void add_component(WaveMotion& m, const Component& c, double s, double co);
  std::vector<Component> comps_;
};

}  // namespace sim
