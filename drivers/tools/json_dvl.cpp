// SPDX-License-Identifier: Apache-2.0
#include "drivers/tools/json_dvl.hpp"

namespace drivers::tools {
namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

const char* tracking(dvl::TrackingMode t) {
  switch (t) {
    case dvl::TrackingMode::bottom: return "bottom";
    case dvl::TrackingMode::water: return "water";
    default: return "unknown";
  }
}

json transducer(const dvl::WlTransducer& t) {
  return {{"id", t.id}, {"velocity_mps", t.velocity_mps}, {"distance_m", t.distance_m},
          {"rssi_dbm", t.rssi_dbm}, {"nsd_dbm", t.nsd_dbm}, {"beam_valid", t.beam_valid}};
}

struct WlVisitor {
  json operator()(const std::monostate&) const { return {{"type", "none"}}; }
  json operator()(const dvl::WlVelocity& v) const {
    json j{{"type", "dvl"},
           {"source", "waterlinked"},
           {"frame", "body_frd"},
           {"velocity_mps", v.velocity_mps},
           {"valid", v.velocity_valid},
           {"fom_mps", v.fom_mps},
           {"altitude_m", opt(v.altitude_m)},
           {"status", v.status},
           {"time_since_last_ms", v.time_since_last_ms},
           {"tracking_mode", tracking(v.tracking_mode)}};
    if (v.has_covariance) j["covariance_m2ps2"] = v.covariance_m2ps2;
    if (v.time_of_validity_us) j["time_of_validity_us"] = *v.time_of_validity_us;
    if (v.time_of_transmission_us) j["time_of_transmission_us"] = *v.time_of_transmission_us;
    json tr = json::array();
    for (std::size_t i = 0; i < v.transducer_count; ++i) tr.push_back(transducer(v.transducers[i]));
    j["transducers"] = tr;
    return j;
  }
  json operator()(const dvl::WlPositionLocal&) const {
    return {{"type", "position_local"}, {"ignored", true}};
  }
  json operator()(const dvl::WlResponse& r) const {
    return {{"type", "response"}, {"response_to", std::string(r.response_to_view())},
            {"success", r.success}, {"error_message", std::string(r.error_message_view())}};
  }
  json operator()(const dvl::WlTransducerDistances& d) const {
    json dist = json::array();
    for (const auto& m : d.distance_m) dist.push_back(opt(m));
    return {{"type", "dvl_distances"}, {"source", "waterlinked"}, {"distance_m", dist}};
  }
  json operator()(const dvl::WlTransducerReport& t) const {
    json j = transducer(t.transducer);
    j["type"] = "dvl_transducer";
    return j;
  }
};

const char* frame_name(dvl::Pd6Frame f) {
  switch (f) {
    case dvl::Pd6Frame::instrument: return "instrument";
    case dvl::Pd6Frame::ship: return "ship";
    default: return "earth";
  }
}

struct Pd6Visitor {
  std::string_view line;
  json operator()(const std::monostate&) const { return {{"type", "none"}}; }
  json operator()(const dvl::Pd6Velocity& v) const {
    json vel = json::array();
    for (const auto& c : v.velocity_mps) vel.push_back(opt(c));
    json j{{"type", "dvl"},
           {"source", "pd6"},
           {"sentence", std::string(line)},
           {"track", v.track == dvl::Pd6Track::bottom ? "bottom" : "water"},
           {"frame", frame_name(v.frame)},
           {"velocity_mps", vel},
           {"valid", v.valid}};
    if (v.frame == dvl::Pd6Frame::instrument) j["error_velocity_mps"] = opt(v.error_velocity_mps);
    if (const auto b = dvl::ship_to_body_frd(v)) j["velocity_body_frd_mps"] = *b;
    if (const auto n = dvl::earth_to_ned(v)) j["velocity_ned_mps"] = *n;
    return j;
  }
  json operator()(const dvl::Pd6Distance& d) const {
    return {{"type", "dvl_distance"}, {"sentence", std::string(line)},
            {"track", d.track == dvl::Pd6Track::bottom ? "bottom" : "water"},
            {"enu_m", d.enu_m}, {"range_to_bottom_m", d.range_to_bottom_m},
            {"time_since_last_good_s", d.time_since_last_good_s}};
  }
  json operator()(const dvl::Pd6Attitude& a) const {
    return {{"type", "attitude"}, {"sentence", std::string(line)}, {"pitch_deg", a.pitch_deg},
            {"roll_deg", a.roll_deg}, {"heading_deg", a.heading_deg}};
  }
  json operator()(const dvl::Pd6Timing& t) const {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%02dZ", t.year, t.month, t.day,
                  t.hour, t.minute, t.centiseconds / 100, t.centiseconds % 100);
    return {{"type", "dvl_time"}, {"sentence", std::string(line)}, {"time", buf},
            {"salinity_ppt", t.salinity_ppt}, {"temperature_c", t.temperature_c},
            {"depth_m", t.depth_m}, {"sound_speed_mps", t.sound_speed_mps}, {"bit", t.bit}};
  }
};

}  // namespace

json wl_to_json(const dvl::WlMessage& m) { return std::visit(WlVisitor{}, m); }
json pd6_to_json(const dvl::Pd6Message& m, std::string_view line) { return std::visit(Pd6Visitor{line}, m); }

}  // namespace drivers::tools
