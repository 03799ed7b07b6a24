// SPDX-License-Identifier: Apache-2.0
// C-infinity smooth step used to blend speeds and turn rates (all derivatives continuous).
//   S(x) = f(x) / (f(x) + f(1 - x)),  f(x) = exp(-1/x) for x > 0, else 0.
// S = 0 for x <= 0, 1 for x >= 1, every derivative vanishes at both ends, and
// S(x) + S(1 - x) = 1, so its integral over [0, 1] is exactly 1/2.
#pragma once

namespace sim {

struct SmoothStep {
  double value;  ///< S(x)
  double d1;     ///< dS/dx
  double d2;     ///< d2S/dx2
};

SmoothStep smooth_step(double x);

}  // namespace sim
