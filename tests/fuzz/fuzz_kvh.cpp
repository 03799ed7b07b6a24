// SPDX-License-Identifier: Apache-2.0
// libFuzzer target for the KVH 1750/1775 framer and parser.
// First byte picks the format and config; the rest is fed in chunks whose
// sizes come from the data itself, so chunk boundaries are fuzzed too.
// With bit 0x40 of the first byte set, the input is instead a recipe
// (structure-aware mode): records that either encode a valid frame from fuzzed
// field values (optionally with one bit flipped) or insert raw bytes, so the
// good-frame paths are reached without a seed corpus.
// Invariants checked: framer and parser steps consume 1..size bytes; every
// delivered sample re-encodes to a frame the framer accepts (round trip);
// every byte is counted as framed or skipped.
#include <cstddef>
#include <cstdint>
#include <array>
#include <cstdlib>
#include <cstring>
#include <span>
#include <variant>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_framer.hpp"
#include "drivers/kvh/kvh_parser.hpp"

namespace {

namespace kvh = drivers::kvh;

// Bytes of every CRC/checksum-valid message of one parser step, and the round
// trip check of every delivered sample.
std::size_t framed_bytes(const drivers::FrameResult& r, const kvh::KvhParser& p) {
  const kvh::KvhConfig& cfg = p.config();
  if (r.status == drivers::FrameStatus::bad)
    return r.reason == drivers::RejectReason::implausible_value || r.reason == drivers::RejectReason::malformed
               ? kvh::kvh_frame_len(cfg.format)  // valid frame, rejected content
               : 0;
  if (r.status != drivers::FrameStatus::good) return 0;
  if (const auto* b = std::get_if<kvh::KvhBitMessage>(&p.message())) return b->length;
  const auto* s = std::get_if<kvh::KvhSample>(&p.message());
  if (!s) std::abort();  // a good step always holds a message
  std::uint8_t buf[kvh::kKvhMaxFrameLen];
  const std::size_t n = kvh::kvh_encode(s->raw, buf);
  const auto c = kvh::kvh_frame_at(std::span(buf, n), cfg);
  if (n == 0 || c.result.status != drivers::FrameStatus::good || c.result.consumed != n) std::abort();
  return kvh::kvh_frame_len(cfg.format);
}

// Builds a byte stream from recipe records; returns its length.
std::size_t build_stream(std::span<const std::uint8_t> in, const kvh::KvhConfig& cfg,
                         std::span<std::uint8_t> out) {
  std::size_t n = 0;
  while (!in.empty() && n + kvh::kKvhMaxFrameLen + 16 <= out.size()) {
    const std::uint8_t op = in[0];
    in = in.subspan(1);
    if ((op & 1) && in.size() >= 33) {  // a frame from 33 bytes of fields
      kvh::KvhRawFrame r;
      r.format = cfg.format;
      std::uint8_t fields[24];
      std::memcpy(fields, in.data(), 24);
      for (int i = 0; i < 3; ++i) {
        std::memcpy(&r.gyro[i], fields + 4 * i, 4);
        std::memcpy(&r.accel[i], fields + 12 + 4 * i, 4);
      }
      r.status = in[24];
      r.seq = (op & 4) ? in[25] : static_cast<std::uint8_t>(in[25] & 0x7F);
      r.temperature = static_cast<std::int16_t>(in[26] << 8 | in[27]);
      std::memcpy(&r.timestamp_us, in.data() + 28, 4);
      std::memcpy(&r.aux, in.data() + 28, 4);
      const std::size_t len = kvh::kvh_encode(r, out.subspan(n));
      if (op & 2) out[n + in[32] % len] ^= static_cast<std::uint8_t>(1u << (op >> 5));  // corrupt one bit
      n += len;
      in = in.subspan(33);
    } else if (op & 8) {  // a BIT message
      const auto kind = (op & 16) ? kvh::KvhBitKind::ab : kvh::KvhBitKind::aa;
      n += kvh::kvh_encode_bit(kind, in.first(std::min<std::size_t>(in.size(), 8)), out.subspan(n));
    } else {  // raw bytes
      const std::size_t k = std::min<std::size_t>(in.size(), (op >> 4) + 1);
      std::memcpy(out.data() + n, in.data(), k);
      n += k;
      in = in.subspan(k);
    }
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  kvh::KvhConfig cfg;
  cfg.format = static_cast<kvh::KvhFormat>(data[0] % 3);
  cfg.gyro_mode = (data[0] & 0x04) ? kvh::KvhGyroMode::rate : kvh::KvhGyroMode::delta;
  cfg.angle_unit = (data[0] & 0x08) ? kvh::KvhAngleUnit::deg : kvh::KvhAngleUnit::rad;
  cfg.accel_mode = (data[0] & 0x10) ? kvh::KvhAccelMode::delta_velocity_mps : kvh::KvhAccelMode::g;
  cfg.verify_bit_ab_checksum = data[0] & 0x20;
  const std::size_t chunk = 1 + data[1] % 64;
  std::span<const std::uint8_t> in(data + 2, size - 2);
  static std::array<std::uint8_t, 1 << 16> recipe_out;
  if (data[0] & 0x40) in = std::span<const std::uint8_t>(recipe_out.data(), build_stream(in, cfg, recipe_out));

  // Stateful framer contract over the whole input.
  kvh::KvhFramer framer(cfg);
  for (auto rest = in; !rest.empty();) {
    const auto r = framer.step(rest);
    if (r.consumed == 0 || r.consumed > rest.size()) std::abort();
    if (r.status == drivers::FrameStatus::good && framer.frame().empty()) std::abort();
    rest = rest.subspan(r.consumed);
  }

  // Parser over fuzzed chunk boundaries, step by step.
  kvh::KvhParser parser(cfg);
  std::size_t framed = 0;
  for (std::size_t i = 0; i < in.size(); i += chunk) {
    for (auto rest = in.subspan(i, std::min(chunk, in.size() - i)); !rest.empty();) {
      const auto r = parser.step(rest, static_cast<drivers::MonoTimeNs>(i));
      if (r.consumed == 0 || r.consumed > rest.size()) std::abort();
      framed += framed_bytes(r, parser);
      rest = rest.subspan(r.consumed);
    }
  }
  parser.finish();
  const auto& st = parser.stats();
  // Every input byte is either part of a framed message or counted as skipped.
  if (st.bytes_in != in.size() || st.bytes_skipped + framed != st.bytes_in) std::abort();
  if (st.rejects.good() != st.samples) std::abort();
  return 0;
}
