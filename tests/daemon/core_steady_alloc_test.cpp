// SPDX-License-Identifier: Apache-2.0
// Heap allocations per sample in steady state: 0. The daemon's whole per-sample path (sensor
// channels with the KVH, NMEA GNSS, Water Linked JSON DVL and depth decoders, the engine, the
// NMEA composer) runs over the simulator's wire bytes; after alignment, a minute of navigation
// with every aiding sensor must not allocate (tests/common/counting_new counts).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <vector>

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
#include "tests/common/temp_dir.hpp"
#include "tests/daemon/wire_timeline.hpp"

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
    nmea_bytes += batch_.text.size();
    // A recording's checkpoint every 10 s, as the navigation thread takes it on request.
    if (++imu % 1000 == 0 && engine_.hold_state()) ++holds;
    return true;
  }
  bool push_aiding(const navd::AidingInput& in) override {
    engine_.on_aiding(in);
    ++aiding;
    return true;
  }
  std::uint64_t imu = 0, aiding = 0, nmea_bytes = 0, holds = 0;

 private:
  navd::NavEngine& engine_;
  navd::UtcClock& utc_;
  navd::NmeaComposer composer_;
  navd::NavSnapshot snap_;
  navd::NmeaBatch batch_;
};

TEST(SteadyState, NoHeapAllocationPerSampleOnTheDaemonPath) {
  constexpr double kWarmup_s = 400.0, kMeasured_s = 60.0;
  sim::Scenario sc;
  sc.duration_s = kWarmup_s + kMeasured_s + 5.0;
  sc.gnss.velocity = true;
  const sim::Truth truth = sim::make_truth(sc);
  const sim::SensorStreams st = sim::generate_streams(sc, truth);
  const test_support::TempDir dir("navd-steady-alloc");
  sim::export_csv(sc, truth, st, dir.path());
  sim::export_wire(sc, st, dir.path());
  const std::vector<navd_test::WireChunk> chunks = navd_test::wire_timeline(dir.path());
  const auto parsed = navd::parse_config(navd_test::kWireNavdConfig, "steady-alloc");
  ASSERT_TRUE(parsed.config);
  const navd::DaemonConfig& cfg = *parsed.config;

  navd::UtcClock utc(cfg.clock);
  navd::NavEngine engine(cfg, cfg.uncalibrated_prior);
  EngineSink sink(engine, utc, cfg.outputs.front());
  std::vector<std::unique_ptr<navd::SensorChannel>> ch;
  for (std::size_t i = 0; i < cfg.sensors.size(); ++i)
    ch.push_back(std::make_unique<navd::SensorChannel>(static_cast<navd::SensorIndex>(i), cfg.sensors[i], cfg, utc, sink));
  auto feed = [&](const navd_test::WireChunk& c) {
    ch[c.source]->on_chunk(drivers::RxChunk{
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()), c.t_ns});
  };
  const std::int64_t warm_end = navd_test::kWireMonoOrigin + static_cast<std::int64_t>(kWarmup_s * 1e9);
  const std::int64_t end = warm_end + static_cast<std::int64_t>(kMeasured_s * 1e9);
  std::size_t i = 0;
  while (i < chunks.size() && chunks[i].t_ns < warm_end) feed(chunks[i++]);
  const std::uint64_t imu0 = sink.imu, aiding0 = sink.aiding, nmea0 = sink.nmea_bytes, holds0 = sink.holds;
  const std::uint64_t before = test_support::heap_allocations();
  while (i < chunks.size() && chunks[i].t_ns < end) feed(chunks[i++]);
  const std::uint64_t allocations = test_support::heap_allocations() - before;
  // The minute really ran: IMU samples at 100 Hz, aiding, sentences out.
  EXPECT_GT(sink.imu - imu0, static_cast<std::uint64_t>(kMeasured_s * 90));
  EXPECT_GT(sink.aiding - aiding0, static_cast<std::uint64_t>(kMeasured_s * 2));
  EXPECT_GT(sink.nmea_bytes - nmea0, 0u);
  EXPECT_GE(sink.holds - holds0, 3u) << "too few checkpoints taken to say they do not allocate";
  EXPECT_EQ(allocations, 0u) << static_cast<double>(allocations) / static_cast<double>(sink.imu - imu0)
                             << " heap allocations per IMU sample";
}

}  // namespace
