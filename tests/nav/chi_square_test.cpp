#include <gtest/gtest.h>

#include <cmath>

#include "nav/chi_square.hpp"

using namespace nav;

TEST(ChiSquare, QuantilesMatchTables) {
  // Standard table values (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.4).
  EXPECT_NEAR(chi_square_quantile(1, 0.95), 3.841459, 1e-5);
  EXPECT_NEAR(chi_square_quantile(2, 0.99), 9.210340, 1e-5);
  EXPECT_NEAR(chi_square_quantile(3, 0.9999), 21.107562, 1e-4);
  EXPECT_NEAR(chi_square_quantile(100, 0.005), 67.327563, 1e-4);
  EXPECT_NEAR(chi_square_quantile(100, 0.995), 140.169489, 1e-4);
  // dof 2 has the closed form -2 ln(1 - p).
  EXPECT_NEAR(chi_square_quantile(2, 0.9), -2.0 * std::log(0.1), 1e-9);
}
