// SPDX-License-Identifier: Apache-2.0
// navd aligns itself on the emulated vehicle, as on a real one: moored in waves
// (gyrocompassing, the emulator's default 300 s at the mooring) and in motion from GNSS
// (--moored-s 0). Asserted: it reaches mode navigating, and its heading error against the truth
// at the same UTC time is within kSigmaBound (4) sigma of the heading sigma it reports and within
// kAbsHeadingBoundDeg (0.5 deg), each plus the truth's 0.1 s row spacing times the turn rate
// (which the nearest row costs); its horizontal position within 4 sigma + 2 m (GNSS noise the
// filter may not have averaged yet) and within the absolute GNSS bound, with a sigma that is not
// blown up (e2e_system.hpp).
#include <gtest/gtest.h>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

// Speed 10: a loaded 2-core machine keeps up with it (the emulator and navd together use a
// few % of a core at speed 1) and a 300 s moored alignment takes 30 s of wall time.
constexpr double kSpeed = 10.0;

void expect_consistent_with_truth(const System& sys, const json& st) {
  const auto t = utc_to_truth_s(st.value("utc", ""));
  ASSERT_TRUE(t) << st.dump();
  const auto tr = sys.truth_at(*t);
  ASSERT_TRUE(tr) << "no truth at t = " << *t;
  const double sigma_heading_deg = st["sigma_attitude_deg"][2].get<double>();
  const double heading_err_deg = wrap_deg(st["attitude"]["heading_deg"].get<double>() - tr->yaw_deg);
  // The nearest truth row is up to 0.05 s away; the vehicle turns at most ~10 deg/s.
  constexpr double kRowSpacingDeg = 0.5;
  EXPECT_GT(sigma_heading_deg, 0.0);
  EXPECT_LE(std::abs(heading_err_deg), kSigmaBound * sigma_heading_deg + kRowSpacingDeg)
      << "heading " << st["attitude"]["heading_deg"] << " truth " << tr->yaw_deg << " sigma " << sigma_heading_deg;
  EXPECT_LE(std::abs(heading_err_deg), kAbsHeadingBoundDeg + kRowSpacingDeg)
      << "heading " << st["attitude"]["heading_deg"] << " truth " << tr->yaw_deg;
  EXPECT_EQ(position_outside_absolute(sys, st), "") << st.dump();
  const auto err = horizontal_error_m(sys, st);
  ASSERT_TRUE(err);
  const auto& sp = st["sigma_position_ned_m"];
  // Plus what the vehicle moves in half a truth row (<= 0.05 s at <= 3 m/s).
  EXPECT_LE(std::abs((*err)[0]), kSigmaBound * sp[0].get<double>() + 2.0) << st.dump();
  EXPECT_LE(std::abs((*err)[1]), kSigmaBound * sp[1].get<double>() + 2.0) << st.dump();
}

TEST(E2eAlignment, MooredInWavesGyrocompassesAndNavigates) {
  System sys({kSpeed, 300.0, {}});
  ASSERT_TRUE(sys.start()) << sys.logs();
  // 300 s of coarse gyrocompassing then fine alignment: 900 simulated seconds are ample.
  const auto st = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(900.0 / kSpeed * 1000)));
  ASSERT_TRUE(st && st->value("mode", "") == "navigating") << (st ? st->dump() : "no status") << sys.logs();
  expect_consistent_with_truth(sys, *st);
  // A while later, in motion on the trajectory, still consistent.
  const auto later = status_after(sys, *st, 60.0);
  ASSERT_TRUE(later) << "no status 60 simulated s later" << sys.logs();
  EXPECT_EQ(later->value("mode", ""), "navigating");
  expect_consistent_with_truth(sys, *later);
}

TEST(E2eAlignment, InMotionFromGnssAndNavigates) {
  System sys({kSpeed, 0.0, {}});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto st = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(900.0 / kSpeed * 1000)));
  ASSERT_TRUE(st && st->value("mode", "") == "navigating") << (st ? st->dump() : "no status") << sys.logs();
  expect_consistent_with_truth(sys, *st);
  const auto later = status_after(sys, *st, 60.0);
  ASSERT_TRUE(later) << "no status 60 simulated s later" << sys.logs();
  EXPECT_EQ(later->value("mode", ""), "navigating");
  expect_consistent_with_truth(sys, *later);
}

}  // namespace
