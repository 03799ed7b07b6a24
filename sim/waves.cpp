// SPDX-License-Identifier: Apache-2.0
#include "sim/waves.hpp"

#include <cmath>

namespace sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
}  // namespace

double Waves::jonswap(double w, double hs, double tp, double gamma) {
  if (w <= 0.0) return 0.0;
  const double wp = 2.0 * kPi / tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double a_gamma = 1.0 - 0.287 * std::log(gamma);  // normalisation, keeps Hs
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4));
  const double r = std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2));
  return a_gamma * pm * std::pow(gamma, r);
}

Waves::Waves(const WaveOptions& o, Rng& rng) {
  if (!o.enabled || o.components <= 0 || o.significant_height_m <= 0.0) return;
  const double wp = 2.0 * kPi / o.peak_period_s;
  const double w0 = o.min_frequency_ratio * wp, w1 = o.max_frequency_ratio * wp;
  const double dw = (w1 - w0) / o.components;
  for (int i = 0; i < o.components; ++i) {
    // Frequency jittered inside its bin so the sum does not repeat with period 2 pi / dw.
    const double w = w0 + (i + rng.uniform()) * dw;
    const double a = std::sqrt(2.0 * jonswap(w, o.significant_height_m, o.peak_period_s, o.jonswap_gamma) * dw);
    const double chi = (o.mean_direction_deg + o.direction_spread_deg * (2.0 * rng.uniform() - 1.0)) * kPi / 180.0;
    const double slope = w * w / kG * a;
    comps_.push_back({w, 2.0 * kPi * rng.uniform(), a, o.pitch_gain * slope * std::cos(chi),
                      o.roll_gain * slope * std::sin(chi)});
  }
}

void Waves::add_component(WaveMotion& m, const Component& c, double s, double co) {
  const double w2 = c.w * c.w;
  m.heave += c.heave_amp * s;
  m.heave_rate += c.heave_amp * c.w * co;
  m.heave_accel -= c.heave_amp * w2 * s;
  m.pitch += c.pitch_amp * co;
  m.pitch_rate -= c.pitch_amp * c.w * s;
  m.pitch_accel -= c.pitch_amp * w2 * co;
  m.roll += c.roll_amp * co;
  m.roll_rate -= c.roll_amp * c.w * s;
  m.roll_accel -= c.roll_amp * w2 * co;
}

WaveMotion Waves::motion(double t) const {
  WaveMotion m;
  for (const Component& c : comps_) {
    const double s = std::sin(c.w * t + c.phase), co = std::cos(c.w * t + c.phase);
    add_component(m, c, s, co);
  }
  return m;
}

Waves::OffsetTable Waves::offset_table(const double* off, int n) const {
  OffsetTable t;
  t.n = n;
  for (const Component& c : comps_) {
    for (int k = 0; k < n; ++k) {
      t.cos.push_back(std::cos(c.w * off[k]));
      t.sin.push_back(std::sin(c.w * off[k]));
    }
  }
  return t;
}

void Waves::motion_at(double t_mid, const OffsetTable& tab, WaveMotion* out) const {
  const int n = tab.n;
  for (int k = 0; k < n; ++k) out[k] = WaveMotion{};
  std::size_t idx = 0;
  for (const Component& c : comps_) {
    const double s0 = std::sin(c.w * t_mid + c.phase), c0 = std::cos(c.w * t_mid + c.phase);
    for (int k = 0; k < n; ++k, ++idx) {
      const double s = s0 * tab.cos[idx] + c0 * tab.sin[idx], co = c0 * tab.cos[idx] - s0 * tab.sin[idx];
      add_component(out[k], c, s, co);
    }
  }
}

double Waves::synthesised_hs_m() const {
  double var = 0.0;
  for (const Component& c : comps_) var += 0.5 * c.heave_amp * c.heave_amp;
  return 4.0 * std::sqrt(var);
}

}  // namespace sim
