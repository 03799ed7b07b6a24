// SPDX-License-Identifier: Apache-2.0
#include "daemon/clock/utc_clock.hpp"

#include <cmath>
#include <cstdlib>

#include "daemon/clock/checked_time.hpp"

namespace navd {
namespace {

using clock_detail::add_ns;
using clock_detail::sub_ns;

constexpr std::int64_t kSecond_ns = 1'000'000'000;
constexpr std::int64_t kDay_ns = 86'400 * kSecond_ns;
constexpr std::int64_t kMaxMono_ns = std::int64_t{1} << 62;
constexpr std::int64_t kMinUtc_ns = 315'964'800 * kSecond_ns;     // 1980-01-06, GPS epoch
constexpr std::int64_t kMaxUtc_ns = 7'258'118'400 * kSecond_ns;   // 2200-01-01
constexpr std::int64_t kJump_ns = kSecond_ns / 2;                 // labels are whole seconds
constexpr std::int64_t kMinSpanForSlope_ns = 2 * kSecond_ns;

std::int64_t to_ns(double s) { return std::isfinite(s) ? std::llround(s * 1e9) : 0; }
bool mono_ok(std::int64_t t) { return t >= -kMaxMono_ns && t <= kMaxMono_ns; }
bool utc_ok(std::int64_t u) { return u >= kMinUtc_ns && u <= kMaxUtc_ns; }
// Time of day: 0 .. 24 h, plus a leap second (23:59:60).
bool time_of_day_ok(std::int64_t t) { return t >= 0 && t < kDay_ns + kSecond_ns; }
std::int64_t floor_to(std::int64_t v, std::int64_t unit) {
  const std::int64_t q = v / unit;
  return (v % unit < 0 ? q - 1 : q) * unit;
}

}  // namespace

UtcClock::UtcClock(const ClockOptions& options)
    : options_(options),
      latency_ns_(to_ns(options.gnss_sentence_latency_s)),
      stale_ns_(to_ns(options.utc_stale_after_s)),
      fresh_ns_(to_ns(options.pps_fresh_s)),
      labeler_(options) {}

void UtcClock::on_pps_edge_realtime(std::int64_t edge_realtime_ns, std::int64_t realtime_minus_mono_ns) {
  const auto mono = sub_ns(edge_realtime_ns, realtime_minus_mono_ns);
  if (!mono) {
    ++counters_.bad_edges;
    return;
  }
  on_pps_edge(*mono);
}

void UtcClock::on_pps_edge(std::int64_t edge_mono_ns) {
  if (!mono_ok(edge_mono_ns)) {
    ++counters_.bad_edges;
    return;
  }
  // One UTC second lasts 1e9 / (1 + slope) monotonic ns, slope = d(UTC - mono)/d(mono).
  const double slope = pps_fit_.empty() ? 0.0 : pps_fit_.slope();
  if (auto label = labeler_.on_edge(edge_mono_ns, 1e9 / (1.0 + slope))) add_label(*label);
}

void UtcClock::on_gnss_time(std::int64_t utc_ns, std::int64_t t_rx) {
  if (!utc_ok(utc_ns) || !mono_ok(t_rx)) {
    ++counters_.gnss_rejected;
    return;
  }
  // The GNSS-only fit takes the first sentence of each epoch: later ones of the same epoch
  // only add transmission time.
  if (!have_epoch_ || utc_ns != last_epoch_utc_) {
    have_epoch_ = true;
    last_epoch_utc_ = utc_ns;
    ++counters_.gnss_times;
    const std::int64_t valid_mono = t_rx - latency_ns_;
    const std::int64_t y = utc_ns - valid_mono;
    const bool pps_answers = answering() == &pps_fit_;
    bool add = true;
    if (auto predicted = gnss_fit_.offset_at(valid_mono)) {
      const std::int64_t innovation = y - *predicted;
      if (std::llabs(innovation) > kJump_ns) {
        if (gnss_jump_candidate_ && std::llabs(y - *gnss_jump_candidate_) <= kJump_ns) {
          gnss_fit_.clear();
          if (!pps_answers) ++counters_.utc_jumps;
          gnss_jump_candidate_.reset();
        } else {
          gnss_jump_candidate_ = y;
          ++counters_.gnss_contradictions;
          add = false;
        }
      } else {
        gnss_jump_candidate_.reset();
      }
      if (add && !pps_answers) last_innovation_ns_ = static_cast<double>(innovation);
    }
    if (add) gnss_fit_.add(valid_mono, y, false, pps_fit_.empty() ? 0.0 : pps_fit_.slope(), 0);
  }
  if (auto label = labeler_.on_second(floor_to(utc_ns, kSecond_ns), t_rx)) add_label(*label);
}

void UtcClock::on_gnss_time_of_day(std::int64_t ns_of_day, std::int64_t t_rx) {
  if (!time_of_day_ok(ns_of_day) || !mono_ok(t_rx)) {
    ++counters_.gnss_rejected;
    return;
  }
  const auto utc = dated(ns_of_day, t_rx - latency_ns_);
  if (!utc) {
    ++counters_.time_of_day_without_date;
    return;
  }
  on_gnss_time(*utc, t_rx);
}

void UtcClock::add_label(const clock_detail::PpsLabel& label) {
  const std::int64_t edge = label.edge_mono_ns;
  const std::int64_t y = label.second_utc_ns - edge;
  // The sentence time says which second it is to within the latency: a label a second away
  // is a wrong pairing, not a better clock.
  if (!options_.pps_message_before_edge) {
    if (auto g = gnss_fit_.offset_at(edge); g && std::llabs(y - *g) > kJump_ns) {
      ++counters_.label_contradictions;
      return;
    }
  }
  const bool current = !pps_fit_.empty() && edge - pps_fit_.latest_mono_ns() <= stale_ns_;
  double innovation_ns = 0.0;
  if (current) {
    const auto predicted = pps_fit_.offset_at(edge);
    innovation_ns = predicted ? static_cast<double>(y - *predicted) : 0.0;
    if (std::abs(innovation_ns) > static_cast<double>(kJump_ns)) {
      if (pps_jump_candidate_ && std::llabs(y - *pps_jump_candidate_) <= kJump_ns) {
        pps_fit_.clear();
        ++counters_.utc_jumps;
        pps_jump_candidate_.reset();
      } else {
        pps_jump_candidate_ = y;
        ++counters_.label_contradictions;
        return;
      }
    } else {
      pps_jump_candidate_.reset();
    }
  } else {
    // A fresh PPS fit replaces whatever answered before.
    if (const auto* fit = answering())
      if (auto predicted = fit->offset_at(edge)) innovation_ns = static_cast<double>(y - *predicted);
    const double prior_slope = pps_fit_.empty() ? 0.0 : pps_fit_.slope();
    pps_fit_.clear();
    pps_jump_candidate_.reset();
    pps_fit_.add(edge, y, true, prior_slope, kMinSpanForSlope_ns);
    have_label_ = true;
    last_label_mono_ = edge;
    last_innovation_ns_ = innovation_ns;
    return;
  }
  pps_fit_.add(edge, y, true, pps_fit_.slope(), kMinSpanForSlope_ns);
  have_label_ = true;
  last_label_mono_ = edge;
  last_innovation_ns_ = innovation_ns;
}

const clock_detail::OffsetFit* UtcClock::answering() const {
  if (!pps_fit_.empty() &&
      (gnss_fit_.empty() || pps_fit_.latest_mono_ns() >= gnss_fit_.latest_mono_ns() - stale_ns_))
    return &pps_fit_;
  if (!gnss_fit_.empty()) return &gnss_fit_;
  return nullptr;
}

std::optional<UtcMapping> UtcClock::map(std::int64_t mono_ns) const {
  const auto* fit = answering();
  if (!fit) return std::nullopt;
  const auto offset = fit->offset_at(mono_ns);
  if (!offset) return std::nullopt;
  const auto utc = add_ns(mono_ns, *offset);
  if (!utc || !utc_ok(*utc)) return std::nullopt;
  UtcMapping m;
  m.utc_unix_ns = *utc;
  m.mono_ns = mono_ns;
  m.source = fit == &pps_fit_ ? SyncState::pps_gnss : SyncState::gnss;
  const auto age = sub_ns(mono_ns, fit->latest_mono_ns());
  m.stale = !age || std::llabs(*age) > stale_ns_;
  return m;
}

std::optional<std::int64_t> UtcClock::utc_from_mono(std::int64_t mono_ns) const {
  const auto m = map(mono_ns);
  if (!m) return std::nullopt;
  return m->utc_unix_ns;
}

std::optional<std::int64_t> UtcClock::mono_from_utc(std::int64_t utc_unix_ns) const {
  const auto* fit = answering();
  if (!fit || !utc_ok(utc_unix_ns)) return std::nullopt;
  return fit->mono_for_utc(utc_unix_ns);
}

std::optional<std::int64_t> UtcClock::dated(std::int64_t ns_of_day, std::int64_t near_mono_ns) const {
  if (!time_of_day_ok(ns_of_day)) return std::nullopt;
  const auto near_utc = utc_from_mono(near_mono_ns);
  if (!near_utc || !utc_ok(*near_utc)) return std::nullopt;
  const std::int64_t day = floor_to(*near_utc, kDay_ns);
  std::int64_t best = day + ns_of_day;
  for (const std::int64_t d : {day - kDay_ns, day + kDay_ns}) {
    const std::int64_t candidate = d + ns_of_day;
    if (std::llabs(candidate - *near_utc) < std::llabs(best - *near_utc)) best = candidate;
  }
  return best;
}

std::optional<std::int64_t> UtcClock::mono_from_time_of_day(std::int64_t ns_of_day,
                                                            std::int64_t near_mono_ns) const {
  const auto utc = dated(ns_of_day, near_mono_ns);
  if (!utc) return std::nullopt;
  return mono_from_utc(*utc);
}

UtcClockStatus UtcClock::status(std::int64_t now) const {
  UtcClockStatus s = counters_;
  const auto& c = labeler_.counters();
  s.pps_edges = c.edges;
  s.pps_rejected = c.rejected;
  s.pps_unlabelled = c.unlabelled;
  s.pps_labelled = c.labelled;
  s.seconds_without_edge = c.seconds_without_edge;
  const auto age = [now](std::int64_t t) { return sub_ns(now, t); };
  const auto label_age = have_label_ ? age(last_label_mono_) : std::nullopt;
  const auto gnss_age = gnss_fit_.empty() ? std::nullopt : age(gnss_fit_.latest_mono_ns());
  if (label_age && *label_age >= -fresh_ns_ && *label_age <= fresh_ns_)
    s.state = SyncState::pps_gnss;
  else if (gnss_age && *gnss_age >= -stale_ns_ && *gnss_age <= stale_ns_)
    s.state = SyncState::gnss;
  else
    s.state = SyncState::none;
  const auto* fit = answering();
  s.valid = fit != nullptr;
  s.jitter_s = fit ? fit->residual_rms_ns() * 1e-9 : 0.0;
  s.drift_ppm = pps_fit_.slope_fitted() ? -pps_fit_.slope() * 1e6 : 0.0;
  s.offset_s = last_innovation_ns_ * 1e-9;
  return s;
}

void UtcClock::fill(TimeSyncHealth& h, std::int64_t now_mono_ns) const {
  const UtcClockStatus s = status(now_mono_ns);
  h.state = s.state;
  h.utc_valid = s.valid;
  h.offset_s = s.offset_s;
  h.jitter_s = s.jitter_s;
  h.drift_ppm = s.drift_ppm;
  h.pps_edges = s.pps_edges;
  h.pps_unlabelled = s.pps_unlabelled;
  h.seconds_without_edge = s.seconds_without_edge;
  h.pps_rejected = s.pps_rejected + s.label_contradictions;  // edges refused, for any reason
  h.pps_labelled = s.pps_labelled;
  h.utc_jumps = s.utc_jumps;
}

}  // namespace navd
