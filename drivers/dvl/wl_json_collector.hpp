// SPDX-License-Identifier: Apache-2.0
// The fields of one Water Linked JSON report, collected from SAX-style events (shared by the
// fixed-key scanner, wl_json_scan.hpp, and nlohmann-json's SAX parser, so both decode a line
// into the same message). Internal to drivers_dvl.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <utility>

#include "drivers/dvl/wl_messages.hpp"

namespace drivers::dvl::detail {

enum class Key : std::uint8_t {
  other, type, time, vx, vy, vz, fom, altitude, covariance, transducers, velocity_valid, status,
  time_of_validity, time_of_transmission, tracking_mode, response_to, success, error_message,
};

inline Key key_of(std::string_view k) noexcept {
  static constexpr std::pair<std::string_view, Key> kKeys[] = {
      {"type", Key::type}, {"time", Key::time}, {"vx", Key::vx}, {"vy", Key::vy}, {"vz", Key::vz},
      {"fom", Key::fom}, {"altitude", Key::altitude}, {"covariance", Key::covariance},
      {"transducers", Key::transducers}, {"velocity_valid", Key::velocity_valid},
      {"status", Key::status}, {"time_of_validity", Key::time_of_validity},
      {"time_of_transmission", Key::time_of_transmission}, {"tracking_mode", Key::tracking_mode},
      {"response_to", Key::response_to}, {"success", Key::success},
      {"error_message", Key::error_message}};
  for (const auto& [name, key] : kKeys)
    if (name == k) return key;
  return Key::other;
}

enum class TKey : std::uint8_t { other, id, velocity, distance, rssi, nsd, beam_valid };

inline TKey tkey_of(std::string_view k) noexcept {
  if (k == "id") return TKey::id;
  if (k == "velocity") return TKey::velocity;
  if (k == "distance") return TKey::distance;
  if (k == "rssi") return TKey::rssi;
  if (k == "nsd") return TKey::nsd;
  if (k == "beam_valid") return TKey::beam_valid;
  return TKey::other;
}

template <std::size_t N>
inline void copy_str(std::array<char, N>& dst, std::string_view s) noexcept {
  const std::size_t n = std::min(s.size(), N - 1);
  std::memcpy(dst.data(), s.data(), n);
  dst[n] = '\0';
}

/// Collects the fields of one report from SAX events; no DOM, no allocation.
class WlCollector {
 public:
  enum : std::uint32_t {
    kVx = 1u << 0, kVy = 1u << 1, kVz = 1u << 2, kFom = 1u << 3, kValid = 1u << 4, kCov = 1u << 5,
  };
  WlVelocity v;
  std::array<char, 24> type{};
  std::array<char, 32> response_to{};
  std::array<char, 128> error_message{};
  bool success = false;
  std::uint32_t seen = 0;
  bool bad = false;  ///< a field of the wrong JSON type or out of shape

  bool null() { return scalar(std::nullopt); }
  bool boolean(bool b) {
    if (depth_ == 1 && key_ == Key::velocity_valid) { v.velocity_valid = b; seen |= kValid; return true; }
    if (depth_ == 1 && key_ == Key::success) { success = b; return true; }
    if (in_transducer() && tkey_ == TKey::beam_valid) { cur_t().beam_valid = b; return true; }
    if (depth_ == 1 && key_ != Key::other) bad = true;
    return true;
  }
  bool number_integer(std::int64_t x) { return number(static_cast<double>(x), x >= 0 ? static_cast<std::uint64_t>(x) : 0); }
  bool number_unsigned(std::uint64_t x) { return number(static_cast<double>(x), x); }
  bool number_float(double x) { return number(x, 0); }
  bool string(std::string_view s) {
    if (depth_ != 1) return true;
    switch (key_) {
      case Key::type: copy_str(type, s); break;
      case Key::tracking_mode:
        v.tracking_mode = s == "bottom" ? TrackingMode::bottom : s == "water" ? TrackingMode::water : TrackingMode::unknown;
        break;
      case Key::response_to: copy_str(response_to, s); break;
      case Key::error_message: copy_str(error_message, s); break;
      case Key::other: break;
      default: bad = true; break;
    }
    return true;
  }
  bool start_object() {
    ++depth_;
    if (depth_ == 3 && key_ == Key::transducers && arr_depth_ == 1) {
      if (v.transducer_count < v.transducers.size()) ++v.transducer_count;
      else bad = true;
    }
    return depth_ < 16;
  }
  bool key(std::string_view k) {
    if (depth_ == 1) { key_ = key_of(k); arr_depth_ = 0; cov_row_ = cov_col_ = 0; }
    else if (in_transducer_object()) tkey_ = tkey_of(k);
    return true;
  }
  bool end_object() { --depth_; return true; }
  bool start_array() {
    ++depth_;
    if (key_ == Key::covariance || key_ == Key::transducers) {
      ++arr_depth_;
      if (key_ == Key::covariance && arr_depth_ == 2) cov_col_ = 0;
    }
    return depth_ < 16;
  }
  bool end_array() {
    --depth_;
    if (key_ == Key::covariance || key_ == Key::transducers) {
      if (key_ == Key::covariance && arr_depth_ == 2) {
        if (cov_col_ != 3) bad = true;
        ++cov_row_;
      }
      if (key_ == Key::covariance && arr_depth_ == 1) {
        if (cov_row_ != 3) bad = true;
        else { v.has_covariance = true; seen |= kCov; }
      }
      --arr_depth_;
    }
    return true;
  }

 private:
  bool in_transducer_object() const { return key_ == Key::transducers && depth_ == 3 && arr_depth_ == 1; }
  bool in_transducer() const { return in_transducer_object() && v.transducer_count > 0; }
  WlTransducer& cur_t() { return v.transducers[v.transducer_count - 1]; }

  bool scalar(std::optional<double>) {
    if (depth_ == 1 && key_ != Key::other && key_ != Key::altitude) bad = true;
    return true;
  }

  bool number(double x, std::uint64_t u) {
    if (depth_ == 1) {
      switch (key_) {
        case Key::time: v.time_since_last_ms = x; break;
        case Key::vx: v.velocity_mps[0] = x; seen |= kVx; break;
        case Key::vy: v.velocity_mps[1] = x; seen |= kVy; break;
        case Key::vz: v.velocity_mps[2] = x; seen |= kVz; break;
        case Key::fom: v.fom_mps = x; seen |= kFom; break;
        case Key::altitude: if (x >= 0) v.altitude_m = x; break;
        case Key::status:
          if (x < 0 || x > 255) bad = true; else v.status = static_cast<std::uint8_t>(x);
          break;
        case Key::time_of_validity: v.time_of_validity_us = u; break;
        case Key::time_of_transmission: v.time_of_transmission_us = u; break;
        case Key::other: break;
        default: bad = true; break;
      }
      return true;
    }
    if (key_ == Key::covariance && arr_depth_ == 2 && depth_ == 3) {
      if (cov_row_ < 3 && cov_col_ < 3) v.covariance_m2ps2[cov_row_ * 3 + cov_col_] = x;
      ++cov_col_;
      return true;
    }
    if (in_transducer()) {
      WlTransducer& t = cur_t();
      switch (tkey_) {
        case TKey::id:  // zero-based 0..3; anything else (or a fraction) is corrupt
          if (!(x >= 0 && x <= 255) || x != std::floor(x)) bad = true;
          else t.id = static_cast<std::int32_t>(x);
          break;
        case TKey::velocity: t.velocity_mps = x; break;
        case TKey::distance: t.distance_m = x; break;
        case TKey::rssi: t.rssi_dbm = x; break;
        case TKey::nsd: t.nsd_dbm = x; break;
        default: break;
      }
    }
    return true;
  }

  int depth_ = 0;
  int arr_depth_ = 0;
  Key key_ = Key::other;
  TKey tkey_ = TKey::other;
  int cov_row_ = 0, cov_col_ = 0;
};

}  // namespace drivers::dvl::detail
