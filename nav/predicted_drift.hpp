// SPDX-License-Identifier: Apache-2.0
// The dead-reckoning drift a DVL calibration implies, as a fraction of the distance travelled.
//
// Navigating on the DVL alone, the INS velocity follows v_n = C_n_b C_b_d v_d (1 - e) / (1 + k)
// (nav/measurement_models.cpp), so a calibration error turns into a velocity error proportional
// to the speed, and the position error grows with the distance travelled:
//  - along the track, by the scale: (dk / (1 + k) - de) |v| (de: the sound-speed state's error);
//  - across it, by the track angle: (phi_D + dgamma) |v|. C_b_d = Rz(g) Ry(b) Rx(a), so
//    Rz(g + dg) = Rz(dg) Rz(g) turns the body velocity by +dg about body z (down for a level
//    vehicle), and C_n_b_true = exp([phi x]) C_n_b turns it by +phi_D about down: they add.
// Alpha and beta tilt the velocity out of the horizontal plane (a vertical error, bounded by
// the depth sensor) and the lever-arm error only enters through rotation (no mean drift).
// 1 sigma horizontal: sqrt(var(dk / (1 + k) - de) + var(phi_D + dgamma)), from the filter's covariance
// with its cross terms (the heading and gamma are strongly correlated after a calibration
// against GNSS, which observes their sum).
#pragma once
#include "nav/state_index.hpp"

namespace nav {

/// Horizontal dead-reckoning drift at 1 sigma, in % of distance travelled, from the error-state
/// covariance P and the scale factor k in use. `sound_speed_modelled`: the sound-speed state is
/// part of the filter.
double predicted_drift_percent_dt(const StateMat& P, bool sound_speed_modelled, double scale_factor);

}  // namespace nav
