// SPDX-License-Identifier: Apache-2.0
// The dive's sensors in navd.toml: kind usbl (gga-usbl, ptsag, psimssb) and sound_velocity
// (minisvs), their keys, their round trip and their refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config_test_util.hpp"

namespace navd {
namespace {

using test::errors_of;
using test::expect_refused;
using test::replaced;

constexpr double kDeg = M_PI / 180.0;

const std::string kDive = test::config_with_sensors(R"([[sensor]]
kind = "usbl"
protocol = "psimssb"
lever_arm_m = [-0.5, 0.0, -0.3]
latency_s = 3.0
[sensor.transport]
kind = "udp"
port = 10120
[sensor.noise]
sigma_floor_m = 0.5
sigma_fraction_of_slant_range = 0.01
[sensor.usbl]
use_depth = true
transponder = "B01"
topside_lat_deg = 43.55
topside_lon_deg = 10.3
topside_heading_deg = 270.0
max_delay_s = 12.0

[[sensor]]
kind = "sound_velocity"
protocol = "minisvs"
[sensor.transport]
kind = "serial"
device = "/dev/ttyUSB4"
baud = 19200
[sensor.noise]
sigma_mps = 0.4
[sensor.sound_velocity]
untagged_pressure_unit = "m"

[filter]
max_delay_s = 20.0
replay_covariance_interval_s = 0.5

[[sensor]]
kind = "dvl"
protocol = "pd6"
[sensor.transport]
kind = "udp"
port = 10121
[sensor.dvl]
current_sigma_mps = 0.5
current_tau_s = 0.0
)");

TEST(ConfigDive, UsblAndSoundVelocityLoadIntoTheNavigatorAndRoundTrip) {
  const ConfigResult r = parse_config(kDive, "dive.toml");
  ASSERT_TRUE(r.errors.empty()) << errors_of(r);
  const DaemonConfig& c = *r.config;
  ASSERT_EQ(c.sensors.size(), 4u);
  const SensorOptions& u = c.sensors[1];
  EXPECT_EQ(u.kind, SensorKind::usbl);
  EXPECT_EQ(u.protocol, Protocol::psimssb);
  EXPECT_TRUE(u.usbl.use_depth);
  EXPECT_EQ(u.usbl.transponder, "B01");
  EXPECT_NEAR(*u.usbl.topside_lat_rad, 43.55 * kDeg, 1e-15);
  EXPECT_NEAR(u.usbl.topside_heading_rad, 270.0 * kDeg, 1e-15);
  // The navigator gets the USBL's lever arm, sigma model and delay bound.
  EXPECT_EQ(c.nav.usbl.lever_b_m, nav::Vec3(-0.5, 0.0, -0.3));
  EXPECT_DOUBLE_EQ(c.nav.usbl.sigma_floor_m, 0.5);
  EXPECT_DOUBLE_EQ(c.nav.usbl.sigma_fraction_of_slant_range, 0.01);
  EXPECT_DOUBLE_EQ(c.nav.usbl.max_delay_s, 12.0);
  EXPECT_DOUBLE_EQ(c.nav.max_delay_s, 20.0);
  EXPECT_DOUBLE_EQ(c.nav.replay_covariance_interval_s, 0.5);
  EXPECT_DOUBLE_EQ(c.nav.dvl.current_sigma_mps, 0.5);  // the water current water track sees
  EXPECT_DOUBLE_EQ(c.nav.dvl.current_tau_s, 0.0);
  const SensorOptions& sv = c.sensors[2];
  EXPECT_EQ(sv.kind, SensorKind::sound_velocity);
  EXPECT_DOUBLE_EQ(sv.sound_velocity.sigma_mps, 0.4);
  EXPECT_EQ(sv.sound_velocity.untagged_pressure_unit, drivers::sound_velocity::PressureUnit::metres);

  test::expect_round_trip(c, "dive.toml");
}

TEST(ConfigDive, Refusals) {
  expect_refused(replaced(kDive, "protocol = \"psimssb\"", "protocol = \"minisvs\""),
                 "protocol minisvs is not valid for kind usbl (valid: gga-usbl, ptsag, psimssb)");
  expect_refused(replaced(kDive, "topside_lon_deg = 10.3\n", ""), "needs both topside_lat_deg and topside_lon_deg");
  expect_refused(replaced(kDive, "transponder = \"B01\"", "transponder = \"TOOLONGNAME\""), "at most 7 characters");
  expect_refused(replaced(kDive, "use_depth = true", "hold_for_gst = true"), "applies only to protocol gga-usbl");
  expect_refused(replaced(kDive, "untagged_pressure_unit = \"m\"", "untagged_pressure_unit = \"psi\""), "dbar, m, ft");
  expect_refused(replaced(kDive, "sigma_mps = 0.4", "sigma_mps = -1.0"), "sigma_mps");
  // A USBL's tables do not belong to another kind.
  expect_refused(test::kImuSensor + "[sensor.usbl]\nuse_depth = true\n", "applies only to kind usbl");
}

}  // namespace
}  // namespace navd
