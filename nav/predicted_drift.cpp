// SPDX-License-Identifier: Apache-2.0
#include "nav/predicted_drift.hpp"

#include <algorithm>
#include <cmath>

namespace nav {

double predicted_drift_percent_dt(const StateMat& P, bool sound_speed_modelled, double scale_factor) {
  using namespace sx;
  constexpr int kHeading = kAtt + 2, kGamma = kDvlMis + 2;
  const double a = 1.0 / (1.0 + scale_factor);  // d(v)/dk per unit speed; d(v)/de is -1
  double along = a * a * P(kDvlScale, kDvlScale);
  if (sound_speed_modelled)
    along += P(kDvlSoundSpeed, kDvlSoundSpeed) - 2.0 * a * P(kDvlScale, kDvlSoundSpeed);
  const double across = P(kHeading, kHeading) + P(kGamma, kGamma) + 2.0 * P(kHeading, kGamma);
  const double var = std::max(0.0, along) + std::max(0.0, across);
  return std::isfinite(var) ? 100.0 * std::sqrt(var) : -1.0;
}

}  // namespace nav
