// SPDX-License-Identifier: Apache-2.0
// IMU sample times from the sensor's own clock: its 7-bit sequence counter and nominal rate
// give the sample index k, and t_k = t_a + (k - k_a) * period is fitted to the receive stamps.
//
// Why a minimum-delay fit: a receive stamp is never earlier than the sample it carries and is
// late by a one-sided, bursty delay (USB latency timer, serial FIFO, several frames in one
// read sharing one stamp). The earliest arrivals are the ones with the least delay, so a line
// under the stamps follows the sensor's clock; a least-squares line would sit at the mean
// delay, move with the batching pattern and be dragged by every late burst. The fit keeps the
// earliest arrival of each 0.5 s block over a 64 s window; the period is the slope between the
// earliest arrival of the oldest quarter of the window and that of the newest quarter (each
// the least delayed of hundreds of reads, on a long baseline: ~1 ppm at 100 Hz), and the line
// goes through the earliest arrival of the whole window under that slope. (A convex-hull
// support line at the window's mean, Moon et al. INFOCOM 1999, minimises the summed delay but
// takes its slope from one hull edge near the middle, which may be short: tens of ppm.)
// Between refits a stamp below the line lowers it at once. Accuracy (tests/daemon/
// clock_imu_test.cpp): ~40 us after 20 s with 0..3 ms delays in batches of 1..4 frames,
// against a raw jitter of ~10 ms. Per sample: a few comparisons; per refit (every 0.5 s): a
// few passes over 128 points; no allocation.
//
// The counter resolves which sample a frame is; it wraps every 128 samples, so the stamps
// resolve the wraps (a silence of 2 s at 100 Hz is 200 samples, not 200 mod 128). A counter
// step that the stamps contradict (the frame would be earlier than its stamp allows, or later
// than imu_max_stamp_delay_s) is a counter reset / broken time base: the line is re-anchored
// on the new stamps, keeping the period, and the sample is flagged `reset`.
//
// In an unbroken stream (no byte skipped, no break, the next counter) a frame is the next sample
// whatever its stamp: a late stamp is a stalled reader (timed by the line), an early one means the
// line ran late (fitted while the reader was stalled) and lowers it. Neither is a counter reset.
//
// A whole block arriving late re-anchors the line (a phase step) only when the stream broke in
// that block; in an unbroken stream with consecutive counters the sensor's clock cannot have
// moved, so late blocks are a stalled reader and the line stays.
//
// dt (the interval the sample's increments span) is one fitted period of the sensor's clock,
// independent of how the stamps arrived; after lost samples t advances further than dt and the
// core accounts for the time it did not see. Guarantee: t is strictly increasing and advances at least half the nominal
// period per sample. When a re-anchor puts the line before the previous output (stamps went
// backwards, or the first frames of a batch came in late), the times advance by half a period
// per sample (`clamped`) until they meet the line again.
//
// Pure: no clock reads, no I/O; every time is passed in (CLOCK_MONOTONIC ns, nav::Time).
#pragma once
#include <array>
#include <cstdint>

#include "daemon/config/options.hpp"
#include "daemon/state/health.hpp"
#include "nav/navigator_state.hpp"
#include "nav/time.hpp"

namespace navd {

struct ImuTime {
  nav::Time t;                    ///< sample time of validity, CLOCK_MONOTONIC
  double dt_s = 0.0;              ///< interval the sample's increments span: one period of the sensor's clock
  std::uint32_t lost_before = 0;  ///< samples missing before this one (from counter + stamps)
  bool gap = false;               ///< samples were lost, or dt > imu_gap_factor * period
  bool reset = false;             ///< the time base was re-anchored at this sample
  bool clamped = false;           ///< t pushed forward to stay after the previous time
};

struct ImuClockStatus {
  double nominal_rate_hz = 0.0;
  double drift_ppm = 0.0;       ///< sample clock vs monotonic; > 0: more samples per second than nominal
  double mean_delay_s = 0.0;    ///< mean of stamp - fitted time (the transport's latency above its minimum)
  double jitter_s = 0.0;        ///< rms of stamp - fitted time about that mean
  bool anchored = false;        ///< at least one sample seen
  bool settled = false;         ///< the period has been fitted since the last re-anchor
  bool rate_fault = false;      ///< the latest fit was off nominal by > imu_rate_tolerance_ppm (not used)
  std::uint64_t samples = 0;
  std::uint64_t gaps = 0;
  std::uint64_t lost_samples = 0;
  std::uint64_t counter_resets = 0;    ///< counter steps contradicted by the stamps
  std::uint64_t backwards_stamps = 0;  ///< of which: the stamp was before the previous stamp
  std::uint64_t silences = 0;          ///< more than 128 samples missing (counter aliased)
  std::uint64_t phase_steps = 0;       ///< re-anchored because a whole block arrived late
  std::uint64_t clamped = 0;           ///< samples whose time was pushed forward
  std::uint64_t late_deliveries = 0;   ///< frames of an unbroken stream that arrived late (timed by the line)
  std::uint64_t line_lowered = 0;      ///< frames of an unbroken stream earlier than the line (the line was late)
  std::uint64_t rate_faults = 0;       ///< fits refused for an implausible rate
  std::uint64_t bad_stamps = 0;        ///< stamps outside +-2^62 ns (not a monotonic time)
  std::uint64_t parser_count_mismatches = 0;  ///< parser's lost_before != counter step (parser reset)
};

class ImuClock {
 public:
  /// nullptr when usable, else why not (rate not finite or outside 0.1 Hz .. 100 kHz,
  /// non-positive tolerances).
  static const char* check(double nominal_rate_hz, const ClockOptions& options);

  /// Arguments that check() refuses are clamped into range, so the clock stays defined.
  ImuClock(double nominal_rate_hz, const ClockOptions& options);

  /// One sample: the CLOCK_MONOTONIC stamp of the read that completed its frame, the KVH
  /// sequence counter (0..127; higher bits ignored) and the parser's lost-sample count. The
  /// counter itself is used (it stays right across a parser reset, when lost_before restarts
  /// at 0); a disagreement is only counted.
  /// `contiguous`: the parser took this frame straight after the previous one, with no byte
  /// skipped and no stream break between them. Then a consecutive counter means nothing was
  /// lost, however late the bytes arrived (a stalled reader gets a burst of late frames): no
  /// missed wraps are inferred from the stamps and a late stamp does not re-anchor the line.
  ImuTime update(std::int64_t t_rx_ns, std::uint8_t seq, std::uint32_t lost_before, bool contiguous = false);

  const ImuClockStatus& status() const { return status_; }
  /// The IMU part of the time-sync health (imu_* fields).
  void fill(TimeSyncHealth& health) const;
  /// Every field the stamps change, both ways (a recording's checkpoint, imu_clock_state.cpp);
  /// names begin with `prefix`. A reader throws std::invalid_argument on what does not fit.
  void visit_state(nav::StateArchive& a, const std::string& prefix);

 private:
  static constexpr std::size_t kWindowBlocks = 128;  // x 0.5 s blocks = 64 s window
  static constexpr std::size_t kMinBlocksForSlope = 3;  // fit the period over >= 1 s only
  struct Stamp {
    std::int64_t k = 0;
    std::int64_t s_ns = 0;
  };

  std::int64_t line_at(std::int64_t k) const;
  void anchor(std::int64_t k, std::int64_t s_ns);
  void add_to_block(std::int64_t k, std::int64_t s_ns, double residual_ns);
  bool close_block();  // true when the phase stepped (re-anchored)
  void refit();
  bool emitted_ = false;
  ImuTime emit(std::int64_t k, std::int64_t n, bool reset);
  /// The first sample (or one before any usable stamp): anchors the line.
  ImuTime first_sample(std::int64_t s_ns, std::uint8_t seq, bool bad_stamp);
  /// The counter step contradicts the stamps: a new line from this stamp, index by elapsed time.
  ImuTime reanchor(std::int64_t s_ns);
  /// A sample on the line: into the current block (closed and refitted when full).
  ImuTime on_line(std::int64_t k, std::int64_t n, std::int64_t s_ns, double residual_ns, bool unbroken);
  /// How far before the line a stamp may come and still be this sample.
  double early_tolerance_ns() const;

  ClockOptions options_;
  double nominal_period_ns_;
  double period_ns_;
  std::int64_t block_len_;       // samples per block
  double max_delay_ns_;
  double phase_step_ns_;

  bool anchored_ = false;
  std::int64_t k_prev_ = 0;
  std::uint8_t seq_prev_ = 0;
  std::int64_t s_prev_ = 0;
  std::int64_t t_prev_ = 0;

  // The line t(k) = t_a_ + (k - k_a_) * period_ns_.
  std::int64_t k_a_ = 0;
  std::int64_t t_a_ = 0;

  // Current block: its start index, its earliest point (least residual) and delay stats.
  std::int64_t block_start_k_ = 0;
  bool block_has_ = false;
  bool block_broken_ = false;  // a frame of the open block was not contiguous-and-consecutive
  Stamp block_best_;
  double block_best_r_ = 0.0;
  double block_sum_r_ = 0.0, block_sum_r2_ = 0.0;
  std::int64_t block_n_ = 0;
  bool have_delay_stats_ = false;
  double mean_delay_ns_ = 0.0, var_delay_ns2_ = 0.0;

  std::array<Stamp, kWindowBlocks> window_{};
  std::size_t window_head_ = 0;   // next slot to write
  std::size_t window_count_ = 0;

  ImuClockStatus status_;
};

}  // namespace navd
