// Chi-square quantiles for innovation gating (computed once at configuration, not per sample).
#pragma once

namespace nav {

/// Regularized lower incomplete gamma P(a, x) (Abramowitz & Stegun 6.5.29 series and the
/// Legendre continued fraction 6.5.31, evaluated by the modified Lentz method).
double regularized_gamma_p(double a, double x);
/// x such that P(chi2_dof <= x) = probability, for 0 < probability < 1.
double chi_square_quantile(int dof, double probability);

}  // namespace nav
