// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav/chi_square.hpp"

using namespace nav;

TEST(ChiSquare, QuantilesMatchTables) {
  // NIST/SEMATECH e-Handbook of Statistical Methods, table 1.3.6.7.4 (critical values of the
  // chi-square distribution), upper-tail 0.01 column, dof 1..6: printed to three decimals, so the
  // tolerance is half the last digit.
  const double table_99[] = {6.635, 9.210, 11.345, 13.277, 15.086, 16.812};
  for (int dof = 1; dof <= 6; ++dof)
    EXPECT_NEAR(chi_square_quantile(dof, 0.99), table_99[dof - 1], 5e-4) << "dof " << dof;
  // More digits of the same table's values (the e-Handbook's lower- and upper-tail columns).
  EXPECT_NEAR(chi_square_quantile(1, 0.95), 3.841459, 1e-5);
  EXPECT_NEAR(chi_square_quantile(2, 0.99), 9.210340, 1e-5);
  EXPECT_NEAR(chi_square_quantile(3, 0.9999), 21.107562, 1e-4);
  EXPECT_NEAR(chi_square_quantile(100, 0.005), 67.327563, 1e-4);
  EXPECT_NEAR(chi_square_quantile(100, 0.995), 140.169489, 1e-4);
}

TEST(ChiSquare, ClosedFormsForOneAndTwoDegreesOfFreedom) {
  // dof 2: P(x) = 1 - exp(-x/2), so the quantile is -2 ln(1 - p).
  EXPECT_NEAR(chi_square_quantile(2, 0.9), -2.0 * std::log(0.1), 1e-9);
  EXPECT_NEAR(chi_square_cdf(2, 5.0), 1.0 - std::exp(-2.5), 1e-12);
  // dof 1: the square of a standard normal, P(x) = erf(sqrt(x/2)); the 99 % quantile is the
  // square of the normal's 99.5 % point 2.5758293035489 (Abramowitz & Stegun table 26.5).
  EXPECT_NEAR(chi_square_cdf(1, 2.0), std::erf(1.0), 1e-12);
  EXPECT_NEAR(chi_square_quantile(1, 0.99), 2.5758293035489 * 2.5758293035489, 1e-9);
}

TEST(ChiSquare, QuantileInvertsTheCdf) {
  for (int dof = 1; dof <= 6; ++dof)
    for (double p : {1e-6, 0.01, 0.5, 0.95, 0.99, 0.9999, 1.0 - 1e-9})
      EXPECT_NEAR(chi_square_cdf(dof, chi_square_quantile(dof, p)), p, 1e-12) << dof << " " << p;
}

TEST(ChiSquare, OutOfDomainArgumentsGiveLimitsOrNaNWithoutThrowing) {
  EXPECT_EQ(chi_square_quantile(3, 0.0), 0.0);
  EXPECT_EQ(chi_square_quantile(3, -1.0), 0.0);
  EXPECT_EQ(chi_square_quantile(3, 1.0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(chi_square_quantile(0, 0.99)));
  EXPECT_TRUE(std::isnan(chi_square_quantile(-2, 0.99)));
  EXPECT_TRUE(std::isnan(chi_square_quantile(3, std::nan(""))));
  EXPECT_EQ(chi_square_cdf(3, -1.0), 0.0);
  EXPECT_EQ(chi_square_cdf(3, std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_TRUE(std::isnan(chi_square_cdf(0, 1.0)));
  EXPECT_TRUE(std::isnan(chi_square_cdf(3, std::nan(""))));
}
