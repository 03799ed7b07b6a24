// SPDX-License-Identifier: Apache-2.0
// A test's NMEA sentence from its body: "$" + body + "*" + the checksum in two uppercase hex
// digits + CR LF (NMEA 0183: the XOR of every byte between '$' and '*').
#pragma once
#include <cstdio>
#include <string>
#include <string_view>

#include "drivers/nmea/sentence.hpp"

namespace test_support {

inline std::string with_cs(std::string_view body) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "*%02X\r\n", drivers::nmea::checksum(body));
  return "$" + std::string(body) + buf;
}

}  // namespace test_support
