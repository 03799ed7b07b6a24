// SPDX-License-Identifier: Apache-2.0
// ImuClock's state as named values: the fitted line, the open block, the window of block minima,
// the counters. Configuration-derived members (nominal period, block length, tolerances) are
// not state: the reader's clock is built from the same configuration.
#include <stdexcept>

#include "daemon/clock/imu_clock.hpp"

namespace navd {

using nav::archive_integer;
using nav::archive_real;

void ImuClock::visit_state(nav::StateArchive& a, const std::string& p) {
  archive_real(a, p + "period_ns", period_ns_);
  archive_integer(a, p + "anchored", anchored_);
  archive_integer(a, p + "k_prev", k_prev_);
  archive_integer(a, p + "seq_prev", seq_prev_);
  archive_integer(a, p + "s_prev", s_prev_);
  archive_integer(a, p + "t_prev", t_prev_);
  archive_integer(a, p + "k_a", k_a_);
  archive_integer(a, p + "t_a", t_a_);
  archive_integer(a, p + "block_start_k", block_start_k_);
  archive_integer(a, p + "block_has", block_has_);
  archive_integer(a, p + "block_broken", block_broken_);
  archive_integer(a, p + "block_best.k", block_best_.k);
  archive_integer(a, p + "block_best.s_ns", block_best_.s_ns);
  archive_real(a, p + "block_best_r", block_best_r_);
  archive_real(a, p + "block_sum_r", block_sum_r_);
  archive_real(a, p + "block_sum_r2", block_sum_r2_);
  archive_integer(a, p + "block_n", block_n_);
  archive_integer(a, p + "have_delay_stats", have_delay_stats_);
  archive_real(a, p + "mean_delay_ns", mean_delay_ns_);
  archive_real(a, p + "var_delay_ns2", var_delay_ns2_);
  std::array<std::int64_t, 2 * kWindowBlocks> w{};
  for (std::size_t i = 0; i < kWindowBlocks; ++i) w[2 * i] = window_[i].k, w[2 * i + 1] = window_[i].s_ns;
  a.integers(p + "window", w.data(), w.size());
  for (std::size_t i = 0; i < kWindowBlocks; ++i) window_[i] = Stamp{w[2 * i], w[2 * i + 1]};
  archive_integer(a, p + "window_head", window_head_);
  archive_integer(a, p + "window_count", window_count_);
  if (a.reading() && (window_head_ >= kWindowBlocks || window_count_ > kWindowBlocks))
    throw std::invalid_argument(p + "window: head or count beyond the window");
  archive_integer(a, p + "emitted", emitted_);
  ImuClockStatus& s = status_;
  double r[4] = {s.drift_ppm, s.mean_delay_s, s.jitter_s, s.nominal_rate_hz};
  a.reals(p + "status.values", r, 4);
  s.drift_ppm = r[0], s.mean_delay_s = r[1], s.jitter_s = r[2], s.nominal_rate_hz = r[3];
  archive_integer(a, p + "status.anchored", s.anchored);
  archive_integer(a, p + "status.settled", s.settled);
  archive_integer(a, p + "status.rate_fault", s.rate_fault);
  std::uint64_t* c[] = {&s.samples,        &s.gaps,         &s.lost_samples,    &s.counter_resets,
                        &s.backwards_stamps, &s.silences,   &s.phase_steps,     &s.clamped,
                        &s.late_deliveries, &s.line_lowered, &s.rate_faults,    &s.bad_stamps,
                        &s.parser_count_mismatches};
  for (std::size_t i = 0; i < std::size(c); ++i) archive_integer(a, p + "status.counter." + std::to_string(i), *c[i]);
}

}  // namespace navd
