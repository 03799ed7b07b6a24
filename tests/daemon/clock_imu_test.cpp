// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "daemon/clock/imu_clock.hpp"
#include "drivers/kvh/kvh_sequence.hpp"

namespace navd {
namespace {

// A KVH at `rate_hz * (1 + ppm)` whose frames reach us in reads of 1..max_chunk frames; each
// read is stamped when its last frame has arrived plus a one-sided delay in [0, max_delay].
struct Frame {
  std::int64_t truth_ns = 0;
  std::int64_t stamp_ns = 0;
  std::uint8_t seq = 0;
};

struct SensorSim {
  double period_ns;
  std::int64_t t0_ns = 1'000'000'000'000;  // monotonic 1000 s after boot
  std::mt19937_64 rng;
  double max_delay_ns = 3e6;
  int max_chunk = 4;
  int seq_offset = 0;
  std::int64_t stamp_offset_ns = 0;  // added to every stamp (a broken time base)

  SensorSim(double rate_hz, double ppm, std::uint64_t seed)
      : period_ns(1e9 / (rate_hz * (1.0 + ppm * 1e-6))), rng(seed) {}

  std::int64_t truth(std::int64_t k) const { return t0_ns + std::llround(static_cast<double>(k) * period_ns); }

  /// Frames k_begin .. k_end-1 as they arrive.
  std::vector<Frame> frames(std::int64_t k_begin, std::int64_t k_end) {
    std::vector<Frame> out;
    std::uniform_int_distribution<int> chunk(1, max_chunk);
    std::uniform_real_distribution<double> delay(0.0, max_delay_ns);
    for (std::int64_t k = k_begin; k < k_end;) {
      const std::int64_t last = std::min<std::int64_t>(k_end, k + chunk(rng)) - 1;
      const std::int64_t stamp = truth(last) + std::llround(delay(rng)) + stamp_offset_ns;
      for (; k <= last; ++k)
        out.push_back({truth(k), stamp, static_cast<std::uint8_t>((k + seq_offset) & 0x7F)});
    }
    return out;
  }
};

// Feeds frames through a parser-like sequence tracker (lost_before as KvhParser computes it).
struct Feeder {
  ImuClock clock;
  drivers::KvhSequence parser_seq;
  std::vector<ImuTime> out;
  std::vector<Frame> in;
  explicit Feeder(double rate_hz, ClockOptions o = {}) : clock(rate_hz, o) {}
  void feed(const std::vector<Frame>& frames) {
    for (const Frame& f : frames) {
      const std::uint32_t lost = parser_seq.update(f.seq);
      const ImuTime t = clock.update(f.stamp_ns, f.seq, lost);
      if (!out.empty()) {
        EXPECT_GT(t.t.ns, out.back().t.ns) << "time went backwards at sample " << out.size();
        EXPECT_GT(t.dt_s, 0.0);
      }
      out.push_back(t);
      in.push_back(f);
    }
  }
  double max_error_s(std::size_t from, std::size_t to, std::int64_t truth_shift_ns = 0) const {
    double worst = 0.0;
    for (std::size_t i = from; i < to; ++i)
      worst = std::max(worst, std::abs(static_cast<double>(out[i].t.ns - in[i].truth_ns - truth_shift_ns)) * 1e-9);
    return worst;
  }
};

// Why 50 us: the period is the slope between the earliest arrivals of the oldest and newest
// quarters of the 64 s window, and the line runs through the earliest arrival of the whole
// window. At 100 Hz in reads of 1..4 frames (~40 reads/s) whose last frame is late by
// U(0, 3 ms), a quarter of 20 s of data holds ~200 reads: its earliest arrival is late by
// ~3 ms / 200 = 15 us (with an exponential tail), the slope errs by ~1-2 ppm over a ~15 s
// baseline, and extrapolating it over up to ~20 s adds 20-40 us. Measured over many seeds:
// 30-40 us at worst, so 50 us holds once 20 s of data are in (kSettled); before, fewer reads
// and a shorter baseline give up to a few hundred us (kWarmupBound_s, still three times below
// the raw jitter, checked from 5 s on).
constexpr std::size_t kSettled = 2000;  // samples (20 s at 100 Hz) after a (re-)anchor
constexpr double kWarmupBound_s = 1e-3;
constexpr double kFitBound_s = 50e-6;

TEST(ClockImu, RemovesStampJitterAndBatching) {
  SensorSim sim(100.0, 0.0, 1);
  Feeder f(100.0);
  f.feed(sim.frames(0, 6000));  // 60 s
  EXPECT_LT(f.max_error_s(500, kSettled), kWarmupBound_s);
  EXPECT_LT(f.max_error_s(kSettled, 6000), kFitBound_s);
  const auto& s = f.clock.status();
  EXPECT_EQ(s.gaps, 0u);
  EXPECT_EQ(s.counter_resets, 0u);
  EXPECT_EQ(s.lost_samples, 0u);
  EXPECT_TRUE(s.settled);
  EXPECT_NEAR(s.drift_ppm, 0.0, 2.0);
  // Batches of 1..4 frames: the mean stamp delay is ~1.5 periods + 1.5 ms.
  EXPECT_GT(s.mean_delay_s, 5e-3);
  EXPECT_LT(s.mean_delay_s, 30e-3);
  EXPECT_GT(s.jitter_s, 1e-3);
  for (std::size_t i = 1; i < f.out.size(); ++i) EXPECT_FALSE(f.out[i].gap);
  for (std::size_t i = kSettled; i < f.out.size(); ++i) {
    // A refit or a lowering moves the line by the change of its estimate: tens of us at most.
    EXPECT_NEAR(f.out[i].dt_s, 0.01, 25e-6);
  }
}

TEST(ClockImu, TracksSampleClockDrift) {
  SensorSim sim(100.0, 80.0, 2);
  Feeder f(100.0);
  f.feed(sim.frames(0, 6000));
  EXPECT_NEAR(f.clock.status().drift_ppm, 80.0, 5.0);
  EXPECT_LT(f.max_error_s(kSettled, 6000), kFitBound_s);
  TimeSyncHealth h;
  f.clock.fill(h);
  EXPECT_EQ(h.imu_drift_ppm, f.clock.status().drift_ppm);
}

TEST(ClockImu, LostSamplesGiveTheGapAndItsDt) {
  SensorSim sim(100.0, 0.0, 3);
  Feeder f(100.0);
  f.feed(sim.frames(0, 3000));
  f.feed(sim.frames(3007, 4000));  // 7 samples lost (a corrupt read the parser dropped)
  const ImuTime& after = f.out[3000];
  EXPECT_EQ(after.lost_before, 7u);
  EXPECT_TRUE(after.gap);
  EXPECT_FALSE(after.reset);
  EXPECT_NEAR((after.t.ns - f.out[2999].t.ns) * 1e-9, 0.08, 2 * kFitBound_s);
  EXPECT_NEAR(after.dt_s, 0.01, 1e-6);  // its increments span one period
  EXPECT_EQ(f.clock.status().gaps, 1u);
  EXPECT_EQ(f.clock.status().lost_samples, 7u);
  EXPECT_LT(f.max_error_s(kSettled, f.out.size()), kFitBound_s);
}

TEST(ClockImu, TwoSecondSilenceResolvedFromTheStamps) {
  // 200 samples missing: the counter alone says 200 mod 128 = 72.
  SensorSim sim(100.0, 0.0, 4);
  Feeder f(100.0);
  f.feed(sim.frames(0, 3000));
  f.feed(sim.frames(3200, 5000));
  const ImuTime& after = f.out[3000];
  EXPECT_EQ(after.lost_before, 200u);
  EXPECT_TRUE(after.gap);
  EXPECT_NEAR((after.t.ns - f.out[2999].t.ns) * 1e-9, 2.01, 2 * kFitBound_s);
  EXPECT_NEAR(after.dt_s, 0.01, 1e-6);
  EXPECT_EQ(f.clock.status().silences, 1u);
  EXPECT_EQ(f.clock.status().counter_resets, 0u);
  EXPECT_LT(f.max_error_s(kSettled, f.out.size()), kFitBound_s);
}

TEST(ClockImu, PowerCycledSensorIsReanchored) {
  // Unplugged for ~2 s: on return the counter restarts at 0 and the sample phase is new.
  SensorSim sim(100.0, 0.0, 5);
  Feeder f(100.0);
  f.feed(sim.frames(0, 3000));
  const std::int64_t last_truth = f.in.back().truth_ns;
  SensorSim back(100.0, 0.0, 6);
  back.t0_ns = last_truth + 2'003'700'000;
  back.seq_offset = 0;
  f.feed(back.frames(0, 3000));
  const ImuTime& after = f.out[3000];
  EXPECT_TRUE(after.gap);
  // The first stamp after the return is late by its read's batching (<= 3 periods + 3 ms).
  const double elapsed_s = (after.t.ns - f.out[2999].t.ns) * 1e-9;
  EXPECT_GT(elapsed_s, 2.0037 - 1e-3);
  EXPECT_LT(elapsed_s, 2.0037 + 0.035);
  EXPECT_GE(f.clock.status().counter_resets + f.clock.status().phase_steps, 1u);
  EXPECT_LT(f.max_error_s(3500, 3000 + kSettled), kWarmupBound_s);
  EXPECT_LT(f.max_error_s(3000 + kSettled, f.out.size()), kFitBound_s);
}

TEST(ClockImu, CounterResetIsDetectedAndReanchored) {
  SensorSim sim(100.0, 0.0, 7);
  Feeder f(100.0);
  f.feed(sim.frames(0, 3000));
  std::mt19937 rng(11);
  sim.seq_offset = std::uniform_int_distribution<int>(2, 126)(rng);  // the counter jumps
  f.feed(sim.frames(3000, 6000));
  const ImuTime& jump = f.out[3000];
  EXPECT_TRUE(jump.reset);
  EXPECT_EQ(f.clock.status().counter_resets, 1u);
  const double jump_s = (jump.t.ns - f.out[2999].t.ns) * 1e-9;
  EXPECT_GT(jump_s, 0.004);  // at least half a period, at most the batching delay
  EXPECT_LT(jump_s, 0.05);
  EXPECT_LT(f.max_error_s(3500, 3000 + kSettled), kWarmupBound_s);
  EXPECT_LT(f.max_error_s(3000 + kSettled, f.out.size()), kFitBound_s);
}

TEST(ClockImu, StampsGoingBackwardsNeverMoveTimeBackwards) {
  SensorSim sim(100.0, 0.0, 8);
  Feeder f(100.0);
  f.feed(sim.frames(0, 3000));
  sim.stamp_offset_ns = -500'000'000;  // the stamp base steps back 0.5 s
  f.feed(sim.frames(3000, 6000));      // Feeder asserts t increasing and dt > 0 on every sample
  const auto& s = f.clock.status();
  EXPECT_GE(s.counter_resets, 1u);
  EXPECT_GE(s.backwards_stamps, 1u);
  EXPECT_TRUE(f.out[3000].reset);
  EXPECT_GT(s.clamped, 0u);  // held forward until the line caught up
  for (std::size_t i = 3001; i < f.out.size(); ++i) EXPECT_GE(f.out[i].t.ns - f.out[i - 1].t.ns, 5'000'000 - 1);
  // Once caught up it follows the new stamp base again.
  EXPECT_LT(f.max_error_s(3000 + 100 + kSettled, f.out.size(), -500'000'000), kFitBound_s);
}

TEST(ClockImu, CounterWrapIsNotAGap) {
  SensorSim sim(100.0, 0.0, 9);
  sim.max_delay_ns = 0.0;
  sim.max_chunk = 1;
  Feeder f(100.0);
  f.feed(sim.frames(0, 400));  // 127 -> 0 three times
  int wraps = 0;
  for (std::size_t i = 1; i < f.out.size(); ++i) {
    if (f.in[i].seq == 0) ++wraps;
    EXPECT_EQ(f.out[i].lost_before, 0u);
    EXPECT_FALSE(f.out[i].gap);
    EXPECT_FALSE(f.out[i].reset);
    EXPECT_NEAR(f.out[i].dt_s, 0.01, 1e-6);
  }
  EXPECT_EQ(wraps, 3);
  EXPECT_LT(f.max_error_s(0, f.out.size()), 1e-6);
  EXPECT_EQ(f.clock.status().parser_count_mismatches, 0u);
}

TEST(ClockImu, AbsurdInputsAreClampedAndCounted) {
  ClockOptions o;
  EXPECT_EQ(ImuClock::check(100.0, o), nullptr);
  EXPECT_NE(ImuClock::check(std::numeric_limits<double>::quiet_NaN(), o), nullptr);
  EXPECT_NE(ImuClock::check(0.0, o), nullptr);
  o.imu_gap_factor = -1.0;
  EXPECT_NE(ImuClock::check(100.0, o), nullptr);

  ImuClock clock(std::numeric_limits<double>::infinity(), ClockOptions{});
  const ImuTime a = clock.update(std::numeric_limits<std::int64_t>::max(), 0, 0);
  const ImuTime b = clock.update(1'000'000'000, 1, 0);
  const ImuTime c = clock.update(std::numeric_limits<std::int64_t>::min(), 200, 0);
  EXPECT_GT(b.t.ns, a.t.ns);
  EXPECT_GT(c.t.ns, b.t.ns);
  EXPECT_EQ(clock.status().bad_stamps, 2u);
}

}  // namespace

// A stalled reader (the I/O thread held up for 2 s: 200 samples) gets the sensor's bytes late, in
// one burst. The stream is unbroken and the counter consecutive, so nothing was lost: no gap, no
// reset, and the sample times keep the sensor's period (the stamps of the burst are not used).
TEST(ImuClock, LateBurstOfAnUnbrokenStreamIsNotALoss) {
  SensorSim sim(100.0, 0.0, 11);
  ImuClock clock(100.0, ClockOptions{});
  std::int64_t prev_t = 0;
  for (const Frame& f : sim.frames(0, 3000)) prev_t = clock.update(f.stamp_ns, f.seq, 0, true).t.ns;
  const std::int64_t stall_end = sim.truth(3200) + 1'000'000;
  for (std::int64_t k = 3000; k < 3200; ++k) {
    const ImuTime t = clock.update(stall_end, static_cast<std::uint8_t>(k % 128), 0, true);
    EXPECT_FALSE(t.gap) << k;
    EXPECT_FALSE(t.reset) << k;
    EXPECT_EQ(t.lost_before, 0u) << k;
    // Within 0.1 ms of the sensor's own period (the fitted line's accuracy, not the stamps').
    EXPECT_NEAR(static_cast<double>(t.t.ns - prev_t), 1e7, 1e5) << k;
    prev_t = t.t.ns;
  }
  for (const Frame& f : sim.frames(3200, 4000)) {
    const ImuTime t = clock.update(f.stamp_ns, f.seq, 0, true);
    EXPECT_FALSE(t.gap);
  }
  EXPECT_EQ(clock.status().counter_resets, 0u);
  EXPECT_EQ(clock.status().lost_samples, 0u);
  EXPECT_GE(clock.status().late_deliveries, 100u);
}

}  // namespace navd

namespace navd {

TEST(ImuClock, DelayedBlocksOfAnUnbrokenStreamKeepTheSensorsClock) {
  // A reader descheduled for a while: 2 s of frames (four fit blocks) each arrive 30 ms late,
  // later than a phase step (2 ms) but within the stamp-delay bound (50 ms), every byte there.
  // The sensor's clock did not move, so nothing is re-anchored, no sample is a gap, and every
  // interval is the sensor's period: integrating over the stamps' intervals instead would put
  // g * (error) into the vertical velocity.
  SensorSim sim(100.0, 0.0, 12);
  ImuClock clock(100.0, ClockOptions{});
  for (const Frame& f : sim.frames(0, 3000)) static_cast<void>(clock.update(f.stamp_ns, f.seq, 0, true));
  const double period_s = 1.0 / 100.0;
  std::int64_t max_error_ns = 0;
  std::int64_t k = 3000;
  for (Frame f : sim.frames(3000, 4000)) {
    if (k < 3200) f.stamp_ns += 30'000'000;
    const ImuTime t = clock.update(f.stamp_ns, f.seq, 0, true);
    EXPECT_FALSE(t.gap) << k;
    EXPECT_FALSE(t.reset) << k;
    EXPECT_NEAR(t.dt_s, period_s, 1e-7) << k;  // the fitted period: ~1 ppm
    max_error_ns = std::max(max_error_ns, std::abs(t.t.ns - f.truth_ns));
    ++k;
  }
  EXPECT_EQ(clock.status().phase_steps, 0u);
  EXPECT_EQ(clock.status().counter_resets, 0u);
  EXPECT_EQ(clock.status().gaps, 0u);
  // The times stay on the line fitted before the stall (the minimum-delay fit's accuracy).
  EXPECT_LT(max_error_ns, 1'000'000);
}

}  // namespace navd

namespace navd {

TEST(ImuClock, SustainedLateDeliveryThenPromptFramesIsNoCounterReset) {
  // A loaded machine: for 30 s the reads of an unbroken stream arrive later and later (0 to
  // 16 ms, within the stamp-delay bound: the reader falls behind), so the newest quarter of the
  // fit window is late and the fitted period comes out long (~150 ppm, within the rate
  // tolerance). When the load ends the frames arrive on time again, several ms earlier than the
  // line. Every byte was there and every counter is the next one: nothing was lost, nothing
  // reset; the line is lowered to the prompt arrivals.
  SensorSim sim(100.0, 0.0, 21);
  ImuClock clock(100.0, ClockOptions{});
  for (const Frame& f : sim.frames(0, 3000)) static_cast<void>(clock.update(f.stamp_ns, f.seq, 0, true));
  std::int64_t k = 3000;
  std::int64_t max_error_ns = 0;
  for (Frame f : sim.frames(3000, 9000)) {
    if (k < 6000) f.stamp_ns += (k - 3000) * 16'000'000 / 3000;  // 0 growing to 16 ms
    const ImuTime t = clock.update(f.stamp_ns, f.seq, 0, true);
    EXPECT_FALSE(t.reset) << k;
    EXPECT_EQ(t.lost_before, 0u) << k;
    if (k >= 7000) max_error_ns = std::max(max_error_ns, std::abs(t.t.ns - f.truth_ns));
    ++k;
  }
  EXPECT_EQ(clock.status().counter_resets, 0u);
  EXPECT_EQ(clock.status().lost_samples, 0u);
  EXPECT_EQ(clock.status().gaps, 0u);
  // 10 s after the load, back on the sensor's clock within the stamps' own delay (3 ms).
  EXPECT_LT(max_error_ns, 3'000'000);
}

TEST(ImuClock, BrokenStreamWithLateStampsInfersNoWrapsItCannotSee) {
  // Bytes skipped (a broken stream) while the reader is stalled: 20 samples lost, the next
  // frame's stamp 0.9 s late (more than half a wrap of 1.28 s at 100 Hz). The counter says 20
  // were lost; a stamp is never early, so the delay explains the rest: no extra 128.
  SensorSim sim(100.0, 0.0, 22);
  ClockOptions o;
  o.imu_max_stamp_delay_s = 1.0;
  ImuClock clock(100.0, o);
  for (const Frame& f : sim.frames(0, 3000)) static_cast<void>(clock.update(f.stamp_ns, f.seq, 0, true));
  const std::vector<Frame> after = sim.frames(3020, 3100);
  Frame first = after.front();
  first.stamp_ns = first.truth_ns + 900'000'000;
  const ImuTime t = clock.update(first.stamp_ns, first.seq, 20, false);
  EXPECT_EQ(t.lost_before, 20u);
  EXPECT_NEAR(static_cast<double>(t.t.ns - first.truth_ns), 0.0, 1e6);
  EXPECT_EQ(clock.status().counter_resets, 0u);
}

}  // namespace navd
