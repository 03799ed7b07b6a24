// SPDX-License-Identifier: Apache-2.0
// kind = "ship_pose" in navd.toml: the topside ship's GNSS/heading source that places the
// USBL's ship-relative fixes; its keys, its round trip and its refusals.
#include <gtest/gtest.h>

#include <string>

#include "config_test_util.hpp"

namespace navd {
namespace {

using test::errors_of;
using test::expect_refused;
using test::replaced;

const std::string kShip = test::config_with_sensors(R"([[sensor]]
kind = "usbl"
protocol = "psimssb"
[sensor.transport]
kind = "udp"
port = 10120

[[sensor]]
name = "ship"
kind = "ship_pose"
protocol = "nmea"
latency_s = 0.3
[sensor.transport]
kind = "udp"
port = 10122
[sensor.ship_pose]
max_age_s = 2.5
reference_forward_m = 12.0
reference_starboard_m = -1.5
)");

TEST(ConfigShipPose, LoadsAndRoundTrips) {
  const ConfigResult r = parse_config(kShip, "ship.toml");
  ASSERT_TRUE(r.errors.empty()) << errors_of(r);
  const DaemonConfig& c = *r.config;
  ASSERT_EQ(c.sensors.size(), 3u);
  const SensorOptions& s = c.sensors[2];
  EXPECT_EQ(s.kind, SensorKind::ship_pose);
  EXPECT_STREQ(to_string(s.kind), "ship_pose");
  EXPECT_EQ(s.protocol, Protocol::nmea);
  EXPECT_DOUBLE_EQ(s.latency_s, 0.3);
  EXPECT_DOUBLE_EQ(s.ship_pose.max_age_s, 2.5);
  EXPECT_DOUBLE_EQ(s.ship_pose.reference_from_antenna_m[0], 12.0);
  EXPECT_DOUBLE_EQ(s.ship_pose.reference_from_antenna_m[1], -1.5);

  test::expect_round_trip(c, "ship.toml");
  EXPECT_NE(resolved_toml(c).find("[sensor.ship_pose]"), std::string::npos);
}

TEST(ConfigShipPose, Defaults) {
  std::string t = kShip;
  t.erase(t.find("[sensor.ship_pose]"));
  const ConfigResult r = parse_config(t, "ship.toml");
  ASSERT_TRUE(r.errors.empty()) << errors_of(r);
  EXPECT_DOUBLE_EQ(r.config->sensors[2].ship_pose.max_age_s, 1.0);
  EXPECT_DOUBLE_EQ(r.config->sensors[2].ship_pose.reference_from_antenna_m[0], 0.0);
}

TEST(ConfigShipPose, Refusals) {
  expect_refused(replaced(kShip, "protocol = \"nmea\"", "protocol = \"psimssb\""),
                 "protocol psimssb is not valid for kind ship_pose (valid: nmea)");
  // Two sources for one ship-relative fix: a moving ship and a fixed topside.
  const std::string kFixedTopside = "port = 10120\n[sensor.usbl]\ntopside_lat_deg = 43.5\ntopside_lon_deg = 10.2\n";
  expect_refused(replaced(kShip, "port = 10120\n", kFixedTopside), "both place ship-relative fixes");
  expect_refused(replaced(kShip, "max_age_s = 2.5", "max_age_s = 0.0"), "max_age_s");
  expect_refused(kShip + "[sensor.noise]\nsigma_m = 1.0\n", "a ship_pose sensor has no noise table");
  expect_refused(kShip + "unknown_key = 1\n", "unknown_key");
  // Its table belongs to its kind only.
  expect_refused(replaced(kShip, "port = 10120\n", "port = 10120\n[sensor.ship_pose]\nmax_age_s = 1.0\n"),
                 "applies only to kind ship_pose");
  // A disabled ship_pose sensor leaves the fixed topside free.
  const std::string t =
      replaced(replaced(kShip, "name = \"ship\"", "name = \"ship\"\nenabled = false"), "port = 10120\n", kFixedTopside);
  const ConfigResult ok = parse_config(t, "ok.toml");
  EXPECT_TRUE(ok.errors.empty()) << errors_of(ok);
}

}  // namespace
}  // namespace navd
