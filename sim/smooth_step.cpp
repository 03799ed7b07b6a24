// SPDX-License-Identifier: Apache-2.0
#include "sim/smooth_step.hpp"

#include <cmath>

namespace sim {

namespace {
// f(x) = exp(-1/x) and its first two derivatives, f' = f / x^2, f'' = f (1 - 2x) / x^4.
struct F {
  double f, d1, d2;
};
F bump_side(double x) {
  if (x <= 0.0) return {0.0, 0.0, 0.0};
  const double f = std::exp(-1.0 / x);
  const double x2 = x * x;
  return {f, f / x2, f * (1.0 - 2.0 * x) / (x2 * x2)};
}
}  // namespace

SmoothStep smooth_step(double x) {
  if (x <= 0.0) return {0.0, 0.0, 0.0};
  if (x >= 1.0) return {1.0, 0.0, 0.0};
  const F a = bump_side(x);
  const F b0 = bump_side(1.0 - x);
  // g(x) = f(1 - x): g' = -f'(1 - x), g'' = f''(1 - x).
  const double g = b0.f, g1 = -b0.d1, g2 = b0.d2;
  const double den = a.f + g, den1 = a.d1 + g1, den2 = a.d2 + g2;
  // S = a / den (quotient rule twice).
  const double s = a.f / den;
  const double s1 = (a.d1 - s * den1) / den;
  const double s2 = (a.d2 - 2.0 * s1 * den1 - s * den2) / den;
  return {s, s1, s2};
}

}  // namespace sim
