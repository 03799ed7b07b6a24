// SPDX-License-Identifier: Apache-2.0
// The daemon's per-sample path on the I/O and navigation threads, without the threads: bytes of
// every sensor -> SensorChannel (parser, clock model, bridge) -> NavEngine (core) -> NMEA
// composer, fed with the simulator's wire bytes at their receive stamps (tests/daemon/
// wire_timeline.hpp). Reported per IMU sample (100 Hz): CPU time, the resulting real-time factor,
// and heap allocations per sample in steady state (a counting operator new; aim 0).
//   build/bench/bench_daemon
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "daemon/clock/utc_clock.hpp"
#include "daemon/config/config_loader.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/core/sensor_channel.hpp"
#include "daemon/output/nmea_composer.hpp"
#include "sim/export_csv.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/wire_export.hpp"
#include "tests/common/counting_new.hpp"
#include "wire_timeline.hpp"


namespace {

class EngineSink final : public navd::NavInputSink {
 public:
  EngineSink(navd::NavEngine& e, navd::UtcClock& utc, const navd::NmeaOutputOptions& out)
      : engine_(e), utc_(utc), composer_(out) {}
  bool push_imu(const navd::ImuInput& in) override {
    engine_.on_imu(in);
    engine_.fill(snap_);
    batch_.clear();
    composer_.compose(snap_, utc_.utc_from_mono(snap_.solution.t.ns), in.t_rx.ns, batch_);
    bytes_ += batch_.text.size();
    ++imu_;
    return true;
  }
  bool push_aiding(const navd::AidingInput& in) override {
    engine_.on_aiding(in);
    return true;
  }
  std::uint64_t imu() const { return imu_; }
  std::uint64_t nmea_bytes() const { return bytes_; }

 private:
  navd::NavEngine& engine_;
  navd::UtcClock& utc_;
  navd::NmeaComposer composer_;
  navd::NavSnapshot snap_;
  navd::NmeaBatch batch_;
  std::uint64_t imu_ = 0, bytes_ = 0;
};

struct Timeline {
  std::vector<navd_test::WireChunk> chunks;
  navd::DaemonConfig cfg;
};

const Timeline& timeline() {
  static const Timeline t = [] {
    Timeline tl;
    sim::Scenario sc;
    sc.duration_s = 900.0;
    sc.gnss.velocity = true;
    const sim::Truth truth = sim::make_truth(sc);
    const sim::SensorStreams st = sim::generate_streams(sc, truth);
    const std::string dir = (std::filesystem::temp_directory_path() / "navd-bench-daemon").string();
    sim::export_csv(sc, truth, st, dir);
    sim::export_wire(sc, st, dir);
    tl.chunks = navd_test::wire_timeline(dir);
    std::filesystem::remove_all(dir);
    tl.cfg = *navd::parse_config(navd_test::kWireNavdConfig, "bench").config;
    return tl;
  }();
  return t;
}

/// The full path; the first `warmup_s` (alignment) run outside the timed region.
void BM_DaemonPathPerImuSample(benchmark::State& state) {
  const Timeline& tl = timeline();
  const double warmup_s = 400.0;
  navd::UtcClock utc(tl.cfg.clock);
  navd::NavEngine engine(tl.cfg, tl.cfg.uncalibrated_prior);
  EngineSink sink(engine, utc, tl.cfg.outputs.front());
  std::vector<std::unique_ptr<navd::SensorChannel>> ch;
  for (std::size_t i = 0; i < tl.cfg.sensors.size(); ++i)
    ch.push_back(std::make_unique<navd::SensorChannel>(static_cast<navd::SensorIndex>(i), tl.cfg.sensors[i], tl.cfg, utc, sink));
  auto feed = [&](const navd_test::WireChunk& c) {
    ch[c.source]->on_chunk(drivers::RxChunk{
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()), c.t_ns});
  };
  std::size_t i = 0;
  const std::int64_t warm_end = navd_test::kWireMonoOrigin + static_cast<std::int64_t>(warmup_s * 1e9);
  while (i < tl.chunks.size() && tl.chunks[i].t_ns < warm_end) feed(tl.chunks[i++]);
  const std::uint64_t imu0 = sink.imu();
  const std::uint64_t alloc0 = test_support::heap_allocations();
  for (auto _ : state) {
    // One IMU sample and whatever aiding arrived with it.
    const std::uint64_t target = sink.imu() + 1;
    while (i < tl.chunks.size() && sink.imu() < target) feed(tl.chunks[i++]);
    if (i >= tl.chunks.size()) {
      state.SkipWithError("timeline exhausted: lower the iteration count");
      break;
    }
  }
  const double samples = static_cast<double>(sink.imu() - imu0);
  state.counters["allocs_per_sample"] = static_cast<double>(test_support::heap_allocations() - alloc0) / std::max(samples, 1.0);
  state.counters["realtime_factor"] =
      benchmark::Counter(samples * 0.01, benchmark::Counter::kIsRate);  // simulated seconds per CPU second
  navd::NavSnapshot snap;
  engine.fill(snap);
  if (snap.mode != navd::NavMode::navigating) state.SkipWithError("the engine is not navigating: the measurement is meaningless");
}

BENCHMARK(BM_DaemonPathPerImuSample)->Iterations(40000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
