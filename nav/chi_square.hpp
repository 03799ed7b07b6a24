// SPDX-License-Identifier: Apache-2.0
// Chi-square quantiles for innovation gating (computed once at configuration, not per sample),
// from Boost.Math's chi_squared distribution (header-only; errors return NaN, never throw).
#pragma once

namespace nav {

/// x such that P(chi2_dof <= x) = probability. probability <= 0 gives 0, probability >= 1
/// gives +infinity (a gate that accepts everything); dof < 1 or a NaN probability gives NaN.
double chi_square_quantile(int dof, double probability);
/// P(chi2_dof <= x); 0 for x <= 0, NaN for dof < 1 or a NaN x.
double chi_square_cdf(int dof, double x);

}  // namespace nav
