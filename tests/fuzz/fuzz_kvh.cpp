// libFuzzer target for the KVH 1750/1775 framer and parser.
// First byte picks the format and config; the rest is fed in chunks whose
// sizes come from the data itself, so chunk boundaries are fuzzed too.
// With bit 0x40 of the first byte set, the input is instead a recipe
// (structure-aware mode): records that either encode a valid frame from fuzzed
// field values (optionally with one bit flipped) or insert raw bytes, so the
// good-frame paths are reached without a seed corpus.
// Invariants checked: framer steps consume 1..size bytes; every delivered
// sample re-encodes to a frame the framer accepts (round trip).
#include <cstddef>
#include <cstdint>
#include <array>
#include <cstdlib>
#include <cstring>
#include <span>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_framer.hpp"
#include "drivers/kvh/kvh_parser.hpp"

namespace {

struct CheckingSink : drivers::KvhSink {
  drivers::KvhConfig cfg;
  std::size_t framed_bytes = 0;  // bytes of every CRC/checksum-valid message
  void on_bit(const drivers::KvhBitMessage& m) override { framed_bytes += m.length; }
  void on_reject(drivers::RejectReason r) override {
    if (r == drivers::RejectReason::implausible_value || r == drivers::RejectReason::malformed)
      framed_bytes += drivers::kvh_frame_len(cfg.format);  // valid frame, rejected content
  }
  void on_sample(const drivers::KvhSample& s) override {
    framed_bytes += drivers::kvh_frame_len(cfg.format);
    std::uint8_t buf[drivers::kKvhMaxFrameLen];
    const std::size_t n = drivers::kvh_encode(s.raw, buf);
    const auto c = drivers::kvh_frame_at(std::span(buf, n), cfg);
    if (n == 0 || c.result.status != drivers::FrameStatus::good || c.result.consumed != n) std::abort();
  }
};

// Builds a byte stream from recipe records; returns its length.
std::size_t build_stream(std::span<const std::uint8_t> in, const drivers::KvhConfig& cfg,
                         std::span<std::uint8_t> out) {
  std::size_t n = 0;
  while (!in.empty() && n + drivers::kKvhMaxFrameLen + 16 <= out.size()) {
    const std::uint8_t op = in[0];
    in = in.subspan(1);
    if ((op & 1) && in.size() >= 33) {  // a frame from 33 bytes of fields
      drivers::KvhRawFrame r;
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
      const std::size_t len = drivers::kvh_encode(r, out.subspan(n));
      if (op & 2) out[n + in[32] % len] ^= static_cast<std::uint8_t>(1u << (op >> 5));  // corrupt one bit
      n += len;
      in = in.subspan(33);
    } else if (op & 8) {  // a BIT message
      const auto kind = (op & 16) ? drivers::KvhBitKind::ab : drivers::KvhBitKind::aa;
      n += drivers::kvh_encode_bit(kind, in.first(std::min<std::size_t>(in.size(), 8)), out.subspan(n));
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
  drivers::KvhConfig cfg;
  cfg.format = static_cast<drivers::KvhFormat>(data[0] % 3);
  cfg.gyro_mode = (data[0] & 0x04) ? drivers::KvhGyroMode::rate : drivers::KvhGyroMode::delta;
  cfg.angle_unit = (data[0] & 0x08) ? drivers::KvhAngleUnit::deg : drivers::KvhAngleUnit::rad;
  cfg.accel_mode = (data[0] & 0x10) ? drivers::KvhAccelMode::delta_velocity_mps : drivers::KvhAccelMode::g;
  cfg.verify_bit_ab_checksum = data[0] & 0x20;
  const std::size_t chunk = 1 + data[1] % 64;
  std::span<const std::uint8_t> in(data + 2, size - 2);
  static std::array<std::uint8_t, 1 << 16> recipe_out;
  if (data[0] & 0x40) in = std::span<const std::uint8_t>(recipe_out.data(), build_stream(in, cfg, recipe_out));

  // Stateful framer contract over the whole input.
  drivers::KvhFramer framer(cfg);
  for (auto rest = in; !rest.empty();) {
    const auto r = framer.step(rest);
    if (r.consumed == 0 || r.consumed > rest.size()) std::abort();
    if (r.status == drivers::FrameStatus::good && framer.frame().empty()) std::abort();
    rest = rest.subspan(r.consumed);
  }

  // Parser over fuzzed chunk boundaries.
  drivers::KvhParser parser(cfg);
  CheckingSink sink;
  sink.cfg = cfg;
  for (std::size_t i = 0; i < in.size(); i += chunk)
    parser.feed(in.subspan(i, std::min(chunk, in.size() - i)), static_cast<std::int64_t>(i), sink);
  parser.finish(sink);
  const auto& st = parser.stats();
  // Every input byte is either part of a framed message or counted as skipped.
  if (st.bytes_in != in.size() || st.bytes_skipped + sink.framed_bytes != st.bytes_in) std::abort();
  return 0;
}
