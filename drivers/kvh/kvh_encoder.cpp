// SPDX-License-Identifier: Apache-2.0
#include "drivers/kvh/kvh_encoder.hpp"

#include <algorithm>

#include "drivers/kvh/big_endian.hpp"
#include "drivers/common/crc.hpp"
#include "drivers/kvh/kvh_wire.hpp"

namespace drivers::kvh {

std::size_t kvh_encode(const KvhRawFrame& raw, std::span<std::uint8_t> out) noexcept {
  const std::size_t len = kvh_frame_len(raw.format);
  if (out.size() < len) return 0;
  std::uint8_t* p = out.data();
  const auto& h = kvh_header(raw.format);
  std::copy(h.begin(), h.end(), p);
  p += 4;
  for (float g : raw.gyro) { be::store_f32(p, g); p += 4; }
  for (float a : raw.accel) { be::store_f32(p, a); p += 4; }
  if (raw.format == KvhFormat::B) { be::store_u32(p, raw.timestamp_us); p += 4; }
  if (raw.format == KvhFormat::C) { be::store_f32(p, raw.aux); p += 4; }
  *p++ = raw.status;
  *p++ = raw.seq;
  if (raw.format != KvhFormat::C) { be::store_u16(p, static_cast<std::uint16_t>(raw.temperature)); p += 2; }
  be::store_u32(p, Crc32Mpeg2::compute(out.first(len - 4)));
  return len;
}

std::size_t kvh_encode_bit(KvhBitKind kind, std::span<const std::uint8_t> payload,
                           std::span<std::uint8_t> out) noexcept {
  const std::size_t len = kind == KvhBitKind::aa ? kKvhLenBitAA : kKvhLenBitAB;
  if (out.size() < len) return 0;
  const auto& h = kind == KvhBitKind::aa ? kKvhHeaderBitAA : kKvhHeaderBitAB;
  std::copy(h.begin(), h.end(), out.begin());
  for (std::size_t i = 4; i + 1 < len; ++i) out[i] = (i - 4 < payload.size()) ? payload[i - 4] : 0;
  out[len - 1] = kvh_bit_checksum(out.first(len));
  return len;
}

}  // namespace drivers::kvh
