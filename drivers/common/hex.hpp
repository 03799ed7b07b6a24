// SPDX-License-Identifier: Apache-2.0
// hex_value(): one hexadecimal digit (either case) -> 0..15, else -1.
// Used by the NMEA and Water Linked serial checksum fields.
#pragma once

namespace drivers {

constexpr int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace drivers
