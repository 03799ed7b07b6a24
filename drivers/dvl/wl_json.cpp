// SPDX-License-Identifier: Apache-2.0
#include "drivers/dvl/wl_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace drivers::dvl {
namespace {

using json = nlohmann::json;

enum class Key : std::uint8_t {
  other, type, time, vx, vy, vz, fom, altitude, covariance, transducers, velocity_valid, status,
  time_of_validity, time_of_transmission, tracking_mode, response_to, success, error_message,
};

Key key_of(std::string_view k) noexcept {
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

TKey tkey_of(std::string_view k) noexcept {
  if (k == "id") return TKey::id;
  if (k == "velocity") return TKey::velocity;
  if (k == "distance") return TKey::distance;
  if (k == "rssi") return TKey::rssi;
  if (k == "nsd") return TKey::nsd;
  if (k == "beam_valid") return TKey::beam_valid;
  return TKey::other;
}

template <std::size_t N>
void copy_str(std::array<char, N>& dst, std::string_view s) noexcept {
  const std::size_t n = std::min(s.size(), N - 1);
  std::memcpy(dst.data(), s.data(), n);
  dst[n] = '\0';
}

/// SAX handler collecting the fields of one report; no DOM.
class Collector final : public nlohmann::json_sax<json> {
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

  bool null() override { return scalar(std::nullopt); }
  bool boolean(bool b) override {
    if (depth_ == 1 && key_ == Key::velocity_valid) { v.velocity_valid = b; seen |= kValid; return true; }
    if (depth_ == 1 && key_ == Key::success) { success = b; return true; }
    if (in_transducer() && tkey_ == TKey::beam_valid) { cur_t().beam_valid = b; return true; }
    if (depth_ == 1 && key_ != Key::other) bad = true;
    return true;
  }
  bool number_integer(json::number_integer_t x) override { return number(static_cast<double>(x), x >= 0 ? static_cast<std::uint64_t>(x) : 0); }
  bool number_unsigned(json::number_unsigned_t x) override { return number(static_cast<double>(x), x); }
  bool number_float(json::number_float_t x, const json::string_t&) override { return number(x, 0); }
  bool string(json::string_t& s) override {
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
  bool binary(json::binary_t&) override { bad = true; return true; }
  bool start_object(std::size_t) override {
    ++depth_;
    if (depth_ == 3 && key_ == Key::transducers && arr_depth_ == 1) {
      if (v.transducer_count < v.transducers.size()) ++v.transducer_count;
      else bad = true;
    }
    return depth_ < 16;
  }
  bool key(json::string_t& k) override {
    if (depth_ == 1) { key_ = key_of(k); arr_depth_ = 0; cov_row_ = cov_col_ = 0; }
    else if (in_transducer_object()) tkey_ = tkey_of(k);
    return true;
  }
  bool end_object() override { --depth_; return true; }
  bool start_array(std::size_t) override {
    ++depth_;
    if (key_ == Key::covariance || key_ == Key::transducers) {
      ++arr_depth_;
      if (key_ == Key::covariance && arr_depth_ == 2) cov_col_ = 0;
    }
    return depth_ < 16;
  }
  bool end_array() override {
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
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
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

bool finite_all(const WlVelocity& v) {
  for (double x : v.velocity_mps) if (!std::isfinite(x)) return false;
  for (double x : v.covariance_m2ps2) if (!std::isfinite(x)) return false;
  return std::isfinite(v.fom_mps) && (!v.altitude_m || std::isfinite(*v.altitude_m));
}

}  // namespace

RejectReason check_wl_velocity(const WlVelocity& v) noexcept {
  if (!finite_all(v)) return RejectReason::implausible_value;
  for (double x : v.velocity_mps)  // even on an invalid report: such numbers mean corruption
    if (std::fabs(x) > kMaxDvlSpeedMps) return RejectReason::implausible_value;
  if (v.velocity_valid) {
    if (v.fom_mps < 0) return RejectReason::implausible_value;
    for (int i = 0; i < 3; ++i)
      if (v.covariance_m2ps2[static_cast<std::size_t>(i * 4)] < 0) return RejectReason::implausible_value;
    if (v.altitude_m && *v.altitude_m > kMaxAltitudeM) return RejectReason::implausible_value;
  }
  return RejectReason::none;
}

RejectReason decode_wl_json(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept {
  Collector c;
  bool ok = false;
  try {
    ok = json::sax_parse(line.data(), line.data() + line.size(), &c, nlohmann::detail::input_format_t::json, true);
  } catch (...) {  // allocation failure or a library exception: never crosses the loop
    ok = false;
  }
  if (!ok || c.bad) return RejectReason::malformed;
  const std::string_view type = c.type.data();
  if (type == "velocity" || type == "velocity_water") {
    constexpr std::uint32_t kNeed = Collector::kVx | Collector::kVy | Collector::kVz |
                                    Collector::kFom | Collector::kValid;
    if ((c.seen & kNeed) != kNeed) return RejectReason::malformed;
    if (type == "velocity_water" && c.v.tracking_mode == TrackingMode::unknown)
      c.v.tracking_mode = TrackingMode::water;
    c.v.t_rx_ns = t_rx_ns;
    const RejectReason r = check_wl_velocity(c.v);
    if (r != RejectReason::none) return r;
    out = c.v;
    return RejectReason::none;
  }
  if (type == "position_local") {
    out = WlPositionLocal{t_rx_ns};
    return RejectReason::none;
  }
  if (type == "response") {
    WlResponse resp;
    resp.t_rx_ns = t_rx_ns;
    resp.response_to = c.response_to;
    resp.success = c.success;
    resp.error_message = c.error_message;
    out = resp;
    return RejectReason::none;
  }
  return RejectReason::unknown_sentence;
}

// ---- encoders -------------------------------------------------------------

namespace {
std::string line(const json& j) { return j.dump() + "\n"; }
}  // namespace

std::string encode_wl_get_config() { return line({{"command", "get_config"}}); }
std::string encode_wl_trigger_ping() { return line({{"command", "trigger_ping"}}); }
std::string encode_wl_reset_dead_reckoning() { return line({{"command", "reset_dead_reckoning"}}); }
std::string encode_wl_calibrate_gyro() { return line({{"command", "calibrate_gyro"}}); }

std::string encode_wl_set_config(const WlConfig& c) {
  json p = json::object();
  if (c.speed_of_sound_mps) p["speed_of_sound"] = *c.speed_of_sound_mps;
  if (c.mounting_rotation_offset_deg) p["mounting_rotation_offset"] = *c.mounting_rotation_offset_deg;
  if (c.acoustic_enabled) p["acoustic_enabled"] = *c.acoustic_enabled;
  if (c.dark_mode_enabled) p["dark_mode_enabled"] = *c.dark_mode_enabled;
  if (c.range_mode) p["range_mode"] = *c.range_mode;
  if (c.periodic_cycling_enabled) p["periodic_cycling_enabled"] = *c.periodic_cycling_enabled;
  return line({{"command", "set_config"}, {"parameters", p}});
}

std::string encode_wl_velocity(const WlVelocity& v) {
  json j;
  j["time"] = v.time_since_last_ms;
  j["vx"] = v.velocity_mps[0];
  j["vy"] = v.velocity_mps[1];
  j["vz"] = v.velocity_mps[2];
  j["fom"] = v.fom_mps;
  json cov = json::array();
  for (int r = 0; r < 3; ++r) {
    json row = json::array();
    for (int c = 0; c < 3; ++c) row.push_back(v.covariance_m2ps2[static_cast<std::size_t>(r * 3 + c)]);
    cov.push_back(row);
  }
  j["covariance"] = cov;
  j["altitude"] = v.altitude_m.value_or(-1.0);
  json tr = json::array();
  for (std::size_t i = 0; i < v.transducer_count; ++i) {
    const auto& t = v.transducers[i];
    tr.push_back({{"id", t.id}, {"velocity", t.velocity_mps}, {"distance", t.distance_m},
                  {"rssi", t.rssi_dbm}, {"nsd", t.nsd_dbm}, {"beam_valid", t.beam_valid}});
  }
  j["transducers"] = tr;
  j["velocity_valid"] = v.velocity_valid;
  j["status"] = v.status;
  if (v.tracking_mode != TrackingMode::unknown)
    j["tracking_mode"] = v.tracking_mode == TrackingMode::bottom ? "bottom" : "water";
  j["format"] = "json_v3.2";
  j["type"] = "velocity";
  if (v.time_of_validity_us) j["time_of_validity"] = *v.time_of_validity_us;
  if (v.time_of_transmission_us) j["time_of_transmission"] = *v.time_of_transmission_us;
  return line(j);
}

}  // namespace drivers::dvl

template class drivers::LineParser<drivers::dvl::kWlMaxLine, drivers::dvl::WlMessage, drivers::dvl::decode_wl_json>;  // WlJsonParser (see line_parser.hpp)
