// SPDX-License-Identifier: Apache-2.0
// The config tests' shared shape: a navd.toml made of the IMU every configuration needs and the
// sensors under test, edited one key at a time, each edit expected to be refused with a given
// message or to load and read back from its resolved file unchanged.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "daemon/config/config_loader.hpp"
#include "daemon/config/resolved_toml.hpp"

namespace navd::test {

/// The IMU on a serial port, as the first [[sensor]] of a test's configuration.
inline const std::string kImuSensor = R"([[sensor]]
kind = "imu"
protocol = "kvh1750"
[sensor.transport]
kind = "serial"
device = "/dev/ttyUSB0"
)";

/// A configuration with the IMU and then `sensors` (further [[sensor]] blocks and tables).
inline std::string config_with_sensors(std::string_view sensors) { return kImuSensor + "\n" + std::string(sensors); }

inline std::string errors_of(const ConfigResult& r) {
  std::string s;
  for (const ConfigError& e : r.errors) s += e.to_string() + "\n";
  return s;
}

/// `text` with its first `from` replaced by `to`; a test failure (and `text` as it was) when
/// `from` is not in it, so an edit that no longer matches cannot pass unnoticed.
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the configuration has no \"" << from << "\" to replace";
    return text;
  }
  return text.replace(at, from.size(), to);
}

/// `text` is refused with an error that mentions `what`.
inline void expect_refused(const std::string& text, const std::string& what) {
  const ConfigResult r = parse_config(text, "bad.toml");
  EXPECT_NE(errors_of(r).find(what), std::string::npos) << "wanted: " << what << "\ngot:\n" << errors_of(r);
}

/// The resolved file of `c` reads back to the same configuration.
inline void expect_round_trip(const DaemonConfig& c, const std::string& file) {
  const ConfigResult again = parse_config(resolved_toml(c), file);
  ASSERT_TRUE(again.errors.empty()) << errors_of(again);
  EXPECT_EQ(resolved_toml(*again.config), resolved_toml(c));
}

}  // namespace navd::test
