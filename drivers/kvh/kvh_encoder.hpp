// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 encoder (typed message -> wire bytes), for tests and the simulator.
// Produces exactly the layout kvh_types.hpp documents, CRC-32/MPEG-2 appended.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/kvh/kvh_types.hpp"

namespace drivers::kvh {

/// Writes one data frame in raw.format; returns its length, or 0 if `out` is too small.
std::size_t kvh_encode(const KvhRawFrame& raw, std::span<std::uint8_t> out) noexcept;

/// Writes a BIT message (AA: 11 B, AB: 13 B) with `payload` bytes after the header
/// (6 resp. 8 are used; missing ones are 0) and the sum-mod-256 checksum last.
std::size_t kvh_encode_bit(KvhBitKind kind, std::span<const std::uint8_t> payload,
                           std::span<std::uint8_t> out) noexcept;

}  // namespace drivers::kvh

// The simulator's name for the encoder (see kvh_types.hpp).
namespace drivers {
using kvh::kvh_encode;
}  // namespace drivers
