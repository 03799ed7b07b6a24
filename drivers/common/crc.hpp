// SPDX-License-Identifier: Apache-2.0
// The CRCs of navd's binary and serial protocols, as Boost.CRC presets
// (boost::crc_optimal: width, poly, init, xorout, refin, refout, the
// parameters of the "Catalogue of parametrised CRC algorithms",
// reveng.sourceforge.io). Each preset's catalogue check value of the ASCII
// string "123456789" is tested in tests/drivers/common_test.cpp.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include <boost/crc.hpp>

namespace drivers {

/// One-shot computation over bytes or text; `Engine` is the Boost preset,
/// usable directly for incremental computation (process_bytes, checksum).
template <class Engine>
struct Crc {
  using engine = Engine;
  using value_type = typename Engine::value_type;

  static value_type compute(std::span<const std::uint8_t> data) noexcept {
    Engine e;
    e.process_bytes(data.data(), data.size());
    return e.checksum();
  }
  static value_type compute(std::string_view text) noexcept {
    Engine e;
    e.process_bytes(text.data(), text.size());
    return e.checksum();
  }
};

/// CRC-8/SMBUS: poly 0x07, init 0, not reflected, no xorout (check 0xF4).
/// Water Linked serial protocol (`wrz ... *xx`).
using Crc8_07 = Crc<boost::crc_optimal<8, 0x07, 0x00, 0x00, false, false>>;
/// CRC-16/MODBUS: poly 0x8005 reflected, init 0xFFFF (check 0x4B37). Keller bus.
using Crc16Modbus = Crc<boost::crc_optimal<16, 0x8005, 0xFFFF, 0x0000, true, true>>;
/// CRC-32/MPEG-2: poly 0x04C11DB7, init 0xFFFFFFFF, not reflected, no xorout
/// (check 0x0376E6E7). KVH 1750/1775.
using Crc32Mpeg2 = Crc<boost::crc_optimal<32, 0x04C11DB7u, 0xFFFFFFFFu, 0x00000000u, false, false>>;

}  // namespace drivers
