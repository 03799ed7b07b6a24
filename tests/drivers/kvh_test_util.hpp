// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the KVH tests: a recording on_message callback and frame builders.
#pragma once
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_parser.hpp"

namespace kvh_test {

namespace kvh = drivers::kvh;

/// Pass to KvhParser::feed() as the on_message callback: keeps every message.
struct Recorder {
  std::vector<kvh::KvhSample> samples;
  std::vector<kvh::KvhBitMessage> bits;
  void operator()(const kvh::KvhMessage& m) {
    if (const auto* s = std::get_if<kvh::KvhSample>(&m)) samples.push_back(*s);
    if (const auto* b = std::get_if<kvh::KvhBitMessage>(&m)) bits.push_back(*b);
  }
};

inline kvh::KvhRawFrame make_raw(kvh::KvhFormat f, std::uint8_t seq, float base = 0.001f) {
  kvh::KvhRawFrame r;
  r.format = f;
  r.gyro = {base, -2 * base, 3 * base};
  r.accel = {0.01f, -0.02f, 1.0f};
  r.status = kvh::kKvhStatusAllGood;
  r.seq = seq;
  r.temperature = 25;
  r.timestamp_us = 1000u * seq;
  r.aux = 0.5f;
  return r;
}

inline std::vector<std::uint8_t> encode(const kvh::KvhRawFrame& r) {
  std::vector<std::uint8_t> out(kvh::kKvhMaxFrameLen);
  out.resize(kvh::kvh_encode(r, out));
  return out;
}

inline void append(std::vector<std::uint8_t>& dst, std::span<const std::uint8_t> src) {
  dst.insert(dst.end(), src.begin(), src.end());
}

}  // namespace kvh_test
