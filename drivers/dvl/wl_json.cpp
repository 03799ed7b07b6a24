// SPDX-License-Identifier: Apache-2.0
#include "drivers/dvl/wl_json.hpp"

#include <nlohmann/json.hpp>

#include "drivers/dvl/wl_json_collector.hpp"
#include "drivers/dvl/wl_json_scan.hpp"

#include <cmath>
#include <cstring>

namespace drivers::dvl {
namespace {

using json = nlohmann::json;
using detail::Scan;
using detail::WlCollector;

/// nlohmann's SAX interface forwarding to the collector.
class NlohmannSax final : public nlohmann::json_sax<json> {
 public:
  explicit NlohmannSax(WlCollector& c) : c_(c) {}
  bool null() override { return c_.null(); }
  bool boolean(bool b) override { return c_.boolean(b); }
  bool number_integer(json::number_integer_t x) override { return c_.number_integer(x); }
  bool number_unsigned(json::number_unsigned_t x) override { return c_.number_unsigned(x); }
  bool number_float(json::number_float_t x, const json::string_t&) override { return c_.number_float(x); }
  bool string(json::string_t& s) override { return c_.string(s); }
  bool binary(json::binary_t&) override {
    c_.bad = true;
    return true;
  }
  bool start_object(std::size_t) override { return c_.start_object(); }
  bool key(json::string_t& k) override { return c_.key(k); }
  bool end_object() override { return c_.end_object(); }
  bool start_array(std::size_t) override { return c_.start_array(); }
  bool end_array() override { return c_.end_array(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  WlCollector& c_;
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

namespace {

bool is_velocity_type(std::string_view type) { return type == "velocity" || type == "velocity_water"; }

/// The message from the collected fields of a well-formed line.
RejectReason decide(WlCollector& c, MonoTimeNs t_rx_ns, WlMessage& out) noexcept {
  if (c.bad) return RejectReason::malformed;
  const std::string_view type = c.type.data();
  if (is_velocity_type(type)) {
    constexpr std::uint32_t kNeed = WlCollector::kVx | WlCollector::kVy | WlCollector::kVz |
                                    WlCollector::kFom | WlCollector::kValid;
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

}  // namespace

RejectReason decode_wl_json_general(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept {
  WlCollector c;
  NlohmannSax sax(c);
  bool ok = false;
  try {
    ok = json::sax_parse(line.data(), line.data() + line.size(), &sax, nlohmann::detail::input_format_t::json, true);
  } catch (...) {  // allocation failure or a library exception: never crosses the loop
    ok = false;
  }
  if (!ok) return RejectReason::malformed;
  return decide(c, t_rx_ns, out);
}

RejectReason decode_wl_json(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept {
  // The velocity reports (the stream's bulk) through the fixed-key scanner, which does not
  // allocate; every other line, and any the scanner leaves undecided, through nlohmann.
  WlCollector c;
  if (scan_wl_json(line, c) == Scan::decided && is_velocity_type(c.type.data())) return decide(c, t_rx_ns, out);
  return decode_wl_json_general(line, t_rx_ns, out);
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
