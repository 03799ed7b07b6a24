// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 wire layout: header bytes and field decoding of one whole frame
// (KVH ICD 56-0298 Rev B, tables 5-7..5-9). No framing or validation here.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "drivers/kvh/kvh_types.hpp"

namespace drivers::kvh {

inline constexpr std::array<std::uint8_t, 4> kKvhHeaderA{0xFE, 0x81, 0xFF, 0x55};
inline constexpr std::array<std::uint8_t, 4> kKvhHeaderB{0xFE, 0x81, 0xFF, 0x56};
inline constexpr std::array<std::uint8_t, 4> kKvhHeaderC{0xFE, 0x81, 0xFF, 0x57};
inline constexpr std::array<std::uint8_t, 4> kKvhHeaderBitAA{0xFE, 0x81, 0x00, 0xAA};
inline constexpr std::array<std::uint8_t, 4> kKvhHeaderBitAB{0xFE, 0x81, 0x00, 0xAB};

constexpr const std::array<std::uint8_t, 4>& kvh_header(KvhFormat f) {
  return f == KvhFormat::A ? kKvhHeaderA : f == KvhFormat::B ? kKvhHeaderB : kKvhHeaderC;
}

/// Fields of a data frame; `frame` must hold exactly kvh_frame_len(f) bytes
/// whose header and CRC were already checked.
KvhRawFrame kvh_decode_fields(std::span<const std::uint8_t> frame, KvhFormat f) noexcept;

/// Sum mod 256 of all bytes before the last one (BIT message checksum rule).
std::uint8_t kvh_bit_checksum(std::span<const std::uint8_t> msg) noexcept;

}  // namespace drivers::kvh
