// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 parser throughput (Google Benchmark): MB/s and ns per message
// over a pre-encoded stream fed in transport-sized chunks. Target >= 100 MB/s
// (a 921600-baud KVH stream is about 0.09 MB/s).
#include <benchmark/benchmark.h>

#include <random>
#include <variant>
#include <vector>

#include "drivers/kvh/kvh_encoder.hpp"
#include "drivers/kvh/kvh_parser.hpp"

namespace {

namespace kvh = drivers::kvh;

struct Counting {
  std::uint64_t n = 0;
  double sum = 0;
  void operator()(const kvh::KvhMessage& m) {
    if (const auto* s = std::get_if<kvh::KvhSample>(&m)) {
      ++n;
      sum += s->dtheta_rad[0];
    }
  }
};

std::vector<std::uint8_t> make_stream(kvh::KvhFormat f, int frames, bool garbage) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.005f, 0.005f);
  std::vector<std::uint8_t> s;
  std::uint8_t buf[kvh::kKvhMaxFrameLen];
  for (int i = 0; i < frames; ++i) {
    kvh::KvhRawFrame r;
    r.format = f;
    for (auto& g : r.gyro) g = u(rng);
    for (auto& a : r.accel) a = u(rng);
    r.seq = static_cast<std::uint8_t>(i & 0x7F);
    const std::size_t n = kvh::kvh_encode(r, buf);
    s.insert(s.end(), buf, buf + n);
    if (garbage && i % 10 == 0) s.insert(s.end(), {0xFE, 0x81, 0xFF, 0x00, 0x42});
  }
  return s;
}

void run(benchmark::State& state, kvh::KvhFormat f, bool garbage) {
  const auto stream = make_stream(f, 20000, garbage);
  const std::size_t chunk = static_cast<std::size_t>(state.range(0));
  kvh::KvhConfig cfg;
  cfg.format = f;
  kvh::KvhParser parser(cfg);
  Counting sink;
  for (auto _ : state) {
    for (std::size_t i = 0; i < stream.size(); i += chunk)
      parser.feed({std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), 0}, sink);
    benchmark::DoNotOptimize(sink.sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["ns_per_msg"] = benchmark::Counter(static_cast<double>(sink.n),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["msgs"] = static_cast<double>(sink.n);
}

void BM_KvhFormatA(benchmark::State& s) { run(s, kvh::KvhFormat::A, false); }
void BM_KvhFormatB(benchmark::State& s) { run(s, kvh::KvhFormat::B, false); }
void BM_KvhFormatC(benchmark::State& s) { run(s, kvh::KvhFormat::C, false); }
void BM_KvhFormatAWithGarbage(benchmark::State& s) { run(s, kvh::KvhFormat::A, true); }

}  // namespace

BENCHMARK(BM_KvhFormatA)->Arg(64)->Arg(4096);
BENCHMARK(BM_KvhFormatB)->Arg(4096);
BENCHMARK(BM_KvhFormatC)->Arg(4096);
BENCHMARK(BM_KvhFormatAWithGarbage)->Arg(4096);
BENCHMARK_MAIN();
