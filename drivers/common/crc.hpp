// Table-driven CRCs, parameterised like the Rocksoft/Williams model used by
// the "Catalogue of parametrised CRC algorithms" (reveng.sourceforge.io):
// width, poly, init, reflected (refin == refout), xorout. The 256-entry table
// is built at compile time. Presets below carry the catalogue check value of
// the ASCII string "123456789" (tested in tests/drivers/common_test.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace drivers {

template <class T, unsigned Width, T Poly, T Init, bool Reflected, T XorOut>
class Crc {
  static_assert(Width >= 8 && Width <= sizeof(T) * 8, "unsupported CRC width");

 public:
  using value_type = T;
  static constexpr T kMask =
      Width == sizeof(T) * 8 ? static_cast<T>(~T{0}) : static_cast<T>((T{1} << Width) - 1);

  static constexpr T init() noexcept { return Init; }

  static constexpr T update(T crc, std::span<const std::uint8_t> data) noexcept {
    for (std::uint8_t b : data) crc = step(crc, b);
    return crc;
  }
  static constexpr T finish(T crc) noexcept { return static_cast<T>((crc ^ XorOut) & kMask); }

  static constexpr T compute(std::span<const std::uint8_t> data) noexcept {
    return finish(update(init(), data));
  }
  static constexpr T compute(std::string_view text) noexcept {
    T crc = init();
    for (char c : text) crc = step(crc, static_cast<std::uint8_t>(c));
    return finish(crc);
  }

 private:
  static constexpr T reflect(T v, unsigned bits) noexcept {
    T r = 0;
    for (unsigned i = 0; i < bits; ++i) { r = static_cast<T>((r << 1) | (v & 1)); v >>= 1; }
    return r;
  }

  static constexpr std::array<T, 256> make_table() noexcept {
    std::array<T, 256> t{};
    for (unsigned i = 0; i < 256; ++i) {
      T c;
      if constexpr (Reflected) {
        constexpr T rpoly = reflect(Poly, Width);
        c = static_cast<T>(i);
        for (int k = 0; k < 8; ++k) c = (c & 1) ? static_cast<T>((c >> 1) ^ rpoly) : static_cast<T>(c >> 1);
      } else {
        constexpr T top = static_cast<T>(T{1} << (Width - 1));
        c = static_cast<T>(static_cast<T>(i) << (Width - 8));
        for (int k = 0; k < 8; ++k)
          c = (c & top) ? static_cast<T>(((c << 1) ^ Poly) & kMask) : static_cast<T>((c << 1) & kMask);
      }
      t[i] = c;
    }
    return t;
  }

  static constexpr std::array<T, 256> kTable = make_table();

  static constexpr T step(T crc, std::uint8_t b) noexcept {
    if constexpr (Reflected) {
      return static_cast<T>((crc >> 8) ^ kTable[(crc ^ b) & 0xFFu]);
    } else if constexpr (Width == 8) {
      return kTable[(crc ^ b) & 0xFFu];
    } else {
      return static_cast<T>(((crc << 8) ^ kTable[((crc >> (Width - 8)) ^ b) & 0xFFu]) & kMask);
    }
  }
};

/// CRC-8 poly 0x07, init 0, not reflected, no xorout (catalogue CRC-8/SMBUS,
/// check 0xF4). Water Linked serial protocol (`wrz ... *xx`).
using Crc8_07 = Crc<std::uint8_t, 8, 0x07, 0x00, false, 0x00>;
/// CRC-16/MODBUS: poly 0x8005 reflected, init 0xFFFF (check 0x4B37). Keller bus.
using Crc16Modbus = Crc<std::uint16_t, 16, 0x8005, 0xFFFF, true, 0x0000>;
/// CRC-32/MPEG-2: poly 0x04C11DB7, init 0xFFFFFFFF, not reflected, no xorout
/// (check 0x0376E6E7). KVH 1750/1775.
using Crc32Mpeg2 = Crc<std::uint32_t, 32, 0x04C11DB7u, 0xFFFFFFFFu, false, 0x00000000u>;

}  // namespace drivers
