// SPDX-License-Identifier: Apache-2.0
#include "nav/chi_square.hpp"

#include <cmath>
#include <limits>

#include <boost/math/distributions/chi_squared.hpp>

namespace nav {
namespace {

namespace bm = boost::math;
// The navigation core never throws: domain and overflow errors come back as NaN / infinity.
using NoThrow = bm::policies::policy<bm::policies::domain_error<bm::policies::errno_on_error>,
                                     bm::policies::overflow_error<bm::policies::errno_on_error>,
                                     bm::policies::evaluation_error<bm::policies::errno_on_error>>;
using ChiSquared = bm::chi_squared_distribution<double, NoThrow>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double chi_square_quantile(int dof, double probability) {
  if (dof < 1 || std::isnan(probability)) return kNaN;
  if (probability <= 0.0) return 0.0;
  if (probability >= 1.0) return std::numeric_limits<double>::infinity();
  return bm::quantile(ChiSquared(dof), probability);
}

double chi_square_cdf(int dof, double x) {
  if (dof < 1 || std::isnan(x)) return kNaN;
  if (x <= 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return bm::cdf(ChiSquared(dof), x);
}

}  // namespace nav
