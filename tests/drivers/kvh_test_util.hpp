// Helpers shared by the KVH tests: a recording sink and frame builders.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_parser.hpp"

namespace kvh_test {

struct RecordingSink : drivers::KvhSink {
  std::vector<drivers::KvhSample> samples;
  std::vector<drivers::KvhBitMessage> bits;
  std::vector<drivers::RejectReason> rejects;
  void on_sample(const drivers::KvhSample& s) override { samples.push_back(s); }
  void on_bit(const drivers::KvhBitMessage& m) override { bits.push_back(m); }
  void on_reject(drivers::RejectReason r) override { rejects.push_back(r); }
};

inline drivers::KvhRawFrame make_raw(drivers::KvhFormat f, std::uint8_t seq, float base = 0.001f) {
  drivers::KvhRawFrame r;
  r.format = f;
  r.gyro = {base, -2 * base, 3 * base};
  r.accel = {0.01f, -0.02f, 1.0f};
  r.status = drivers::kKvhStatusAllGood;
  r.seq = seq;
  r.temperature = 25;
  r.timestamp_us = 1000u * seq;
  r.aux = 0.5f;
  return r;
}

inline std::vector<std::uint8_t> encode(const drivers::KvhRawFrame& r) {
  std::vector<std::uint8_t> out(drivers::kKvhMaxFrameLen);
  out.resize(drivers::kvh_encode(r, out));
  return out;
}

inline void append(std::vector<std::uint8_t>& dst, std::span<const std::uint8_t> src) {
  dst.insert(dst.end(), src.begin(), src.end());
}

}  // namespace kvh_test
