// SPDX-License-Identifier: Apache-2.0
#include "drivers/depth/keller.hpp"

#include <bit>
#include <cmath>

#include "drivers/common/crc.hpp"

namespace drivers::depth {
namespace {

bool crc_ok(std::span<const std::uint8_t> frame) noexcept {
  const std::size_t n = frame.size();
  const std::uint16_t crc = Crc16Modbus::compute(frame.first(n - 2));
  return frame[n - 2] == (crc >> 8) && frame[n - 1] == (crc & 0xFF);
}

bool is_pressure(KellerChannel c) noexcept { return c == KellerChannel::p1 || c == KellerChannel::p2; }

}  // namespace

KellerParser::KellerParser(KellerOptions opt) noexcept : opt_(opt) {}

bool KellerParser::scan(MonoTimeNs t, FrameResult& r, std::size_t consumed) noexcept {
  const auto v = buf_.view();
  if (v.size() < 2) return false;
  const std::uint8_t addr = v[0], fn = v[1];
  const bool addr_ok = opt_.address ? addr == *opt_.address : addr <= 250;
  std::size_t need = 0;
  if (addr_ok && fn == kKellerReadChannel) need = 9;
  else if (addr_ok && fn == (kKellerReadChannel | 0x80)) need = 5;
  if (need != 0) {
    if (v.size() < need) return false;  // wait for the rest
    if (crc_ok(v.first(need))) {
      if (need == 5) {
        message_ = KellerException{t, addr, v[2]};
      } else {
        KellerReading k;
        k.t_rx_ns = t;
        k.address = addr;
        k.channel = opt_.channel;
        const std::uint32_t u = (std::uint32_t{v[2]} << 24) | (std::uint32_t{v[3]} << 16) |
                                (std::uint32_t{v[4]} << 8) | v[5];
        k.value = std::bit_cast<float>(u);
        k.status = v[6];
        buf_.discard(need);
        const bool was_garbage = in_garbage_;
        in_garbage_ = false;
        if (was_garbage) counters_.add(RejectReason::garbage);
        const double x = k.value;
        const bool plausible = std::isfinite(x) && (is_pressure(k.channel) ? (x >= -1.0 && x <= 1000.0)
                                                                             : (x >= -60.0 && x <= 200.0));
        if (!plausible) {
          counters_.add(RejectReason::implausible_value);
          r = FrameResult::bad(RejectReason::implausible_value, consumed);
          return true;
        }
        if (is_pressure(k.channel)) {
          k.pressure_pa = x * kPaPerBar;
          k.depth_m = depth_from_pressure_m(*k.pressure_pa, opt_.depth);
        }
        message_ = k;
        counters_.add_good();
        r = FrameResult::good(consumed);
        return true;
      }
      buf_.discard(need);
      if (in_garbage_) counters_.add(RejectReason::garbage);
      in_garbage_ = false;
      counters_.add_good();
      r = FrameResult::good(consumed);
      return true;
    }
    // A frame-shaped candidate with a wrong CRC: count it, then resync.
    if (!in_garbage_) counters_.add(RejectReason::bad_checksum);
    in_garbage_ = true;
    buf_.discard(1);
    return false;
  }
  in_garbage_ = true;
  buf_.discard(1);
  return false;
}

FrameResult KellerParser::step(std::span<const std::uint8_t> in, MonoTimeNs t_rx_ns) noexcept {
  // Append byte by byte-run so a frame is reported as soon as it completes
  // and `consumed` never covers bytes of the next frame.
  std::size_t used = 0;
  FrameResult r;
  while (used < in.size()) {
    const std::size_t room = buf_.free_space();
    if (room == 0) buf_.discard(1);  // cannot happen with 64 > 9, defensive
    used += buf_.append(in.subspan(used, 1));
    while (buf_.size() >= 2) {
      const std::size_t before = buf_.size();
      if (scan(t_rx_ns, r, used)) return r;
      if (buf_.size() == before) break;  // waiting for more bytes
    }
  }
  return FrameResult::need_more(used);
}

void KellerParser::finish() noexcept {
  if (!buf_.empty()) counters_.add(in_garbage_ ? RejectReason::garbage : RejectReason::bad_length);
  else if (in_garbage_) counters_.add(RejectReason::garbage);
  buf_.clear();
  in_garbage_ = false;
}

std::array<std::uint8_t, 5> encode_keller_f73_request(std::uint8_t address, KellerChannel ch) noexcept {
  std::array<std::uint8_t, 5> f{address, kKellerReadChannel, static_cast<std::uint8_t>(ch), 0, 0};
  const std::uint16_t crc = Crc16Modbus::compute(std::span<const std::uint8_t>(f.data(), 3));
  f[3] = static_cast<std::uint8_t>(crc >> 8);
  f[4] = static_cast<std::uint8_t>(crc & 0xFF);
  return f;
}

std::array<std::uint8_t, 9> encode_keller_f73_reply(std::uint8_t address, float value, std::uint8_t status) noexcept {
  const std::uint32_t u = std::bit_cast<std::uint32_t>(value);
  std::array<std::uint8_t, 9> f{address, kKellerReadChannel, static_cast<std::uint8_t>(u >> 24),
                                static_cast<std::uint8_t>(u >> 16), static_cast<std::uint8_t>(u >> 8),
                                static_cast<std::uint8_t>(u), status, 0, 0};
  const std::uint16_t crc = Crc16Modbus::compute(std::span<const std::uint8_t>(f.data(), 7));
  f[7] = static_cast<std::uint8_t>(crc >> 8);
  f[8] = static_cast<std::uint8_t>(crc & 0xFF);
  return f;
}

}  // namespace drivers::depth
