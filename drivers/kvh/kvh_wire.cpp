// SPDX-License-Identifier: Apache-2.0
#include "drivers/kvh/kvh_wire.hpp"

#include "drivers/kvh/big_endian.hpp"

namespace drivers::kvh {

KvhRawFrame kvh_decode_fields(std::span<const std::uint8_t> frame, KvhFormat f) noexcept {
  const std::uint8_t* p = frame.data() + 4;  // after the header
  KvhRawFrame r;
  r.format = f;
  for (auto& g : r.gyro) { g = be::load_f32(p); p += 4; }
  for (auto& a : r.accel) { a = be::load_f32(p); p += 4; }
  if (f == KvhFormat::B) { r.timestamp_us = be::load_u32(p); p += 4; }
  if (f == KvhFormat::C) { r.aux = be::load_f32(p); p += 4; }
  r.status = p[0];
  r.seq = p[1];
  p += 2;
  if (f != KvhFormat::C) r.temperature = static_cast<std::int16_t>(be::load_u16(p));
  return r;
}

std::uint8_t kvh_bit_checksum(std::span<const std::uint8_t> msg) noexcept {
  unsigned sum = 0;
  for (std::size_t i = 0; i + 1 < msg.size(); ++i) sum += msg[i];
  return static_cast<std::uint8_t>(sum & 0xFFu);
}

}  // namespace drivers::kvh
