// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "daemon/clock/utc_clock.hpp"

namespace navd {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kDay = 86'400 * kS;
constexpr std::int64_t kUtc0 = 1'718'236'800 * kS;  // 2024-06-13 00:00:00 UTC

// The truth: monotonic = m0 + (utc - u0) * (1 + ppm). A receiver pulses at each UTC second
// (edge jitter sigma) and sends its time message `latency` after the second, plus U(0, spread).
struct ReceiverSim {
  std::int64_t u0 = kUtc0 + 12 * 3600 * kS;
  std::int64_t m0 = 5'000 * kS;
  double ppm = 0.0;
  double edge_jitter_ns = 1000.0;
  double latency_s = 0.1, latency_spread_s = 0.02;
  std::mt19937_64 rng{1};

  std::int64_t mono(std::int64_t utc) const {
    return m0 + std::llround(static_cast<double>(utc - u0) * (1.0 + ppm * 1e-6));
  }
  std::int64_t edge(std::int64_t second_utc) {
    return mono(second_utc) + std::llround(std::normal_distribution<double>(0.0, edge_jitter_ns)(rng));
  }
  std::int64_t rx(std::int64_t second_utc) {
    const double extra = std::uniform_real_distribution<double>(0.0, latency_spread_s)(rng);
    return mono(second_utc) + std::llround((latency_s + extra) * 1e9);
  }
};

// Runs seconds [from, to) of PPS + ZDA into the clock.
void run(UtcClock& c, ReceiverSim& r, int from, int to, bool pps = true, bool gnss = true,
         std::int64_t label_shift_ns = 0) {
  for (int i = from; i < to; ++i) {
    const std::int64_t second = r.u0 + i * kS;
    if (pps) c.on_pps_edge(r.edge(second));
    if (gnss) c.on_gnss_time(second + label_shift_ns, r.rx(second));
  }
}

double worst_mapping_error_s(const UtcClock& c, const ReceiverSim& r, int from, int to) {
  double worst = 0.0;
  for (int i = from; i < to; ++i)
    for (const std::int64_t frac : {std::int64_t{0}, kS / 4, kS / 2, 3 * kS / 4}) {
      const std::int64_t utc = r.u0 + i * kS + frac;
      const auto u = c.utc_from_mono(r.mono(utc));
      const auto m = c.mono_from_utc(utc);
      if (!u || !m) return 1e9;
      worst = std::max(worst, std::abs(static_cast<double>(*u - utc)) * 1e-9);
      worst = std::max(worst, std::abs(static_cast<double>(*m - r.mono(utc))) * 1e-9);
    }
  return worst;
}

TEST(ClockUtc, PpsAndZdaMapToTheEdgeJitter) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 30);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.state, SyncState::pps_gnss);
  EXPECT_EQ(s.pps_labelled, 30u);
  EXPECT_EQ(s.pps_unlabelled, 0u);
  EXPECT_EQ(s.pps_rejected, 0u);
  EXPECT_EQ(s.seconds_without_edge, 0u);
  // 1 us edge jitter averaged over a 16-edge fit: ~0.5 us at the newest edge, ~1 us one
  // second beyond it; 10 us leaves ten times that.
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
  EXPECT_GT(s.jitter_s, 0.3e-6);
  EXPECT_LT(s.jitter_s, 3e-6);
  const auto m = c.map(r.mono(r.u0 + 29 * kS));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->source, SyncState::pps_gnss);
  EXPECT_FALSE(m->stale);
}

TEST(ClockUtc, TracksMonotonicDrift) {
  ReceiverSim r;
  r.ppm = 40.0;  // the monotonic clock runs 40 ppm fast
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 30);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  // 16 edges over 15 s with 1 us jitter: slope sigma ~0.06 ppm.
  EXPECT_NEAR(s.drift_ppm, 40.0, 0.5);
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
  TimeSyncHealth h;
  c.fill(h, r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(h.state, SyncState::pps_gnss);
  EXPECT_NEAR(h.drift_ppm, 40.0, 0.5);
  EXPECT_EQ(h.pps_edges, 30u);
  EXPECT_TRUE(h.utc_valid);
}

TEST(ClockUtc, PpsWithoutGnssIsCountedAndHeldOver) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 10);
  run(c, r, 10, 30, true, false);  // the receiver's messages stop; pulses go on
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_NE(s.state, SyncState::pps_gnss);
  EXPECT_EQ(s.state, SyncState::none);  // no time message for > 10 s
  EXPECT_GE(s.pps_unlabelled, 19u);
  EXPECT_EQ(s.pps_labelled, 10u);
  // Held over from the last fit, and flagged as such.
  const auto m = c.map(r.mono(r.u0 + 29 * kS));
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->stale);
  EXPECT_TRUE(s.valid);
  EXPECT_LT(worst_mapping_error_s(c, r, 28, 29), 50e-6);
}

TEST(ClockUtc, PpsAloneGivesNoTime) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 5, true, false);
  EXPECT_FALSE(c.utc_from_mono(r.mono(r.u0)));
  const auto s = c.status(r.mono(r.u0 + 5 * kS));
  EXPECT_EQ(s.state, SyncState::none);
  EXPECT_FALSE(s.valid);
  EXPECT_GE(s.pps_unlabelled, 4u);
}

TEST(ClockUtc, GnssWithoutPpsWithinTheLatencyError) {
  ReceiverSim r;
  r.latency_spread_s = 0.02;  // true latency 0.10 .. 0.12 s; configured 0.1 s
  ClockOptions o;
  o.gnss_sentence_latency_s = 0.1;
  UtcClock c{o};
  run(c, r, 0, 30, false, true);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.state, SyncState::gnss);
  EXPECT_EQ(s.seconds_without_edge, 0u);  // no PPS configured or seen: not expected
  // The mapping is late by the latency error (0 .. 20 ms, averaged to ~10 ms).
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 0.02);
  EXPECT_GT(s.jitter_s, 1e-3);
  const auto m = c.map(r.mono(r.u0 + 29 * kS));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->source, SyncState::gnss);

  ClockOptions expect_pps = o;
  expect_pps.pps_expected = true;
  UtcClock d{expect_pps};
  run(d, r, 0, 10, false, true);
  EXPECT_EQ(d.status(r.mono(r.u0 + 10 * kS)).seconds_without_edge, 10u);
}

TEST(ClockUtc, SecondWithoutEdgeIsCounted) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 15);
  c.on_gnss_time(r.u0 + 15 * kS, r.rx(r.u0 + 15 * kS));  // the pulse of second 15 is missing
  run(c, r, 16, 30);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.seconds_without_edge, 1u);
  EXPECT_EQ(s.pps_labelled, 29u);
  EXPECT_EQ(s.pps_rejected, 0u);
  EXPECT_EQ(s.state, SyncState::pps_gnss);
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
}

TEST(ClockUtc, OffPeriodEdgesAreRejected) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 10);
  c.on_pps_edge(r.mono(r.u0 + 10 * kS) - 400'000'000);   // a glitch 0.4 s early
  c.on_pps_edge(r.mono(r.u0 + 10 * kS) + 5'000'000);     // 5 ms late (tolerance 1 ms)
  c.on_gnss_time(r.u0 + 10 * kS, r.rx(r.u0 + 10 * kS));
  run(c, r, 11, 30);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.pps_rejected, 2u);
  EXPECT_EQ(s.seconds_without_edge, 1u);  // second 10 had no acceptable edge
  EXPECT_EQ(s.pps_labelled, 29u);
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
}

TEST(ClockUtc, ReceiverTimeJumpReanchors) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 20);
  // From second 20 on the receiver says one second more (a leap second, a reset).
  run(c, r, 20, 40, true, true, kS);
  const auto s = c.status(r.mono(r.u0 + 40 * kS));
  EXPECT_EQ(s.utc_jumps, 1u);
  EXPECT_EQ(s.state, SyncState::pps_gnss);
  EXPECT_GE(s.label_contradictions, 1u);  // refused until the next label confirmed the jump
  const std::int64_t utc = r.u0 + 39 * kS + kS / 2;
  const auto u = c.utc_from_mono(r.mono(utc));
  ASSERT_TRUE(u);
  EXPECT_NEAR(static_cast<double>(*u - (utc + kS)) * 1e-9, 0.0, 10e-6);
}

TEST(ClockUtc, SingleStaleSentenceDoesNotShiftTheClock) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 20);
  c.on_pps_edge(r.edge(r.u0 + 20 * kS));
  c.on_gnss_time(r.u0 + 19 * kS, r.rx(r.u0 + 20 * kS));  // last second's message, late
  run(c, r, 21, 30);
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.utc_jumps, 0u);
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
}

TEST(ClockUtc, TimeOfDayAcrossMidnight) {
  ReceiverSim r;
  r.u0 = kUtc0 + kDay - 20 * kS;  // 23:59:40 on 2024-06-13
  UtcClock c{ClockOptions{}};
  run(c, r, 0, 40);                // to 00:00:20 on 2024-06-14
  const std::int64_t midnight = kUtc0 + kDay;
  const std::int64_t tod_late = kDay - kS / 10;  // 23:59:59.9
  const std::int64_t tod_early = kS / 10;        // 00:00:00.1
  // A GGA of 23:59:59.9 received at 00:00:00.1: yesterday, not today.
  auto m = c.mono_from_time_of_day(tod_late, r.mono(midnight + kS / 10));
  ASSERT_TRUE(m);
  EXPECT_NEAR(static_cast<double>(*m - r.mono(midnight - kS / 10)) * 1e-9, 0.0, 10e-6);
  // And 00:00:00.1 seen near 23:59:59.95: tomorrow.
  m = c.mono_from_time_of_day(tod_early, r.mono(midnight - kS / 20));
  ASSERT_TRUE(m);
  EXPECT_NEAR(static_cast<double>(*m - r.mono(midnight + kS / 10)) * 1e-9, 0.0, 10e-6);

  // GGA-only time after midnight is dated with the rollover and keeps labelling edges.
  const auto before = c.status(r.mono(midnight + 40 * kS)).pps_labelled;
  for (int i = 40; i < 45; ++i) {
    const std::int64_t second = r.u0 + i * kS;
    c.on_pps_edge(r.edge(second));
    c.on_gnss_time_of_day((second - midnight) % kDay, r.rx(second));
  }
  const auto s = c.status(r.mono(r.u0 + 45 * kS));
  EXPECT_EQ(s.pps_labelled, before + 5);
  EXPECT_EQ(s.utc_jumps, 0u);
  EXPECT_EQ(s.label_contradictions, 0u);

  UtcClock fresh{ClockOptions{}};
  fresh.on_gnss_time_of_day(tod_late, r.mono(midnight));
  EXPECT_EQ(fresh.status(r.mono(midnight)).time_of_day_without_date, 1u);
  EXPECT_FALSE(fresh.utc_from_mono(r.mono(midnight)));
}

TEST(ClockUtc, KernelPpsEdgesOnRealtime) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  const std::int64_t realtime_minus_mono = 1'700'000'000 * kS;
  for (int i = 0; i < 20; ++i) {
    const std::int64_t second = r.u0 + i * kS;
    c.on_pps_edge_realtime(r.edge(second) + realtime_minus_mono, realtime_minus_mono);
    c.on_gnss_time(second, r.rx(second));
  }
  EXPECT_EQ(c.status(r.mono(r.u0 + 20 * kS)).state, SyncState::pps_gnss);
  EXPECT_LT(worst_mapping_error_s(c, r, 15, 20), 10e-6);
}

TEST(ClockUtc, MessageBeforeEdgeConvention) {
  ReceiverSim r;
  ClockOptions o;
  o.pps_message_before_edge = true;
  UtcClock c{o};
  for (int i = 0; i < 30; ++i) {
    const std::int64_t second = r.u0 + i * kS;
    c.on_gnss_time(second, r.mono(second) - 400'000'000);  // "time of next pulse", 0.4 s ahead
    c.on_pps_edge(r.edge(second));
  }
  const auto s = c.status(r.mono(r.u0 + 30 * kS));
  EXPECT_EQ(s.state, SyncState::pps_gnss);
  EXPECT_EQ(s.pps_labelled, 30u);
  EXPECT_LT(worst_mapping_error_s(c, r, 25, 30), 10e-6);
}

TEST(ClockUtc, AbsurdValuesAreRefused) {
  ReceiverSim r;
  UtcClock c{ClockOptions{}};
  constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
  constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
  c.on_gnss_time(kMin, 0);
  c.on_gnss_time(0, 0);  // 1970: before any GNSS
  c.on_gnss_time(r.u0, kMax);
  c.on_gnss_time_of_day(-5, 0);
  c.on_pps_edge(kMax);
  c.on_pps_edge_realtime(kMin, kMax);
  const auto s = c.status(0);
  EXPECT_EQ(s.gnss_rejected, 4u);
  EXPECT_EQ(s.bad_edges, 2u);
  EXPECT_FALSE(s.valid);
  run(c, r, 0, 5);
  EXPECT_FALSE(c.mono_from_utc(kMax));
  EXPECT_FALSE(c.utc_from_mono(kMin));
  EXPECT_FALSE(c.mono_from_time_of_day(kDay * 3, r.mono(r.u0)));
}

}  // namespace
}  // namespace navd
