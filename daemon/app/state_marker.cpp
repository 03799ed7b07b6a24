// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/state_marker.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace navd {

namespace {

constexpr std::string_view kPrefix = "state ";
constexpr std::string_view kCutPrefix = "state-cut ";
constexpr int kVersion = 2;

nlohmann::json vec(const nav::Vec3& v) { return {v.x(), v.y(), v.z()}; }

nav::Vec3 vec(const nlohmann::json& j, const char* key) {
  const nlohmann::json& a = j.at(key);
  if (!a.is_array() || a.size() != 3) throw std::invalid_argument(std::string(key) + ": not 3 numbers");
  return nav::Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
}

/// C99 hex float: every bit of the double, and NaN and infinities, which JSON numbers lack.
std::string hex(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

double unhex(const nlohmann::json& j, const std::string& name) {
  if (!j.is_string()) throw std::invalid_argument(name + ": not a hex float");
  const std::string& s = j.get_ref<const std::string&>();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw std::invalid_argument(name + ": '" + s + "' is not a hex float");
  return v;
}

nlohmann::json values_json(const nav::NavigatorState& st) {
  nlohmann::json j;
  j["format"] = st.format;
  nlohmann::json& reals = j["reals"] = nlohmann::json::object();
  for (const auto& [name, v] : st.reals) {
    nlohmann::json& a = reals[name] = nlohmann::json::array();
    for (double x : v) a.push_back(hex(x));
  }
  j["integers"] = st.integers;
  return j;
}

nav::NavigatorState values_from(const nlohmann::json& j, const char* what) {
  nav::NavigatorState st;
  st.format = j.at("format").get<int>();
  for (const auto& [name, a] : j.at("reals").items()) {
    if (!a.is_array()) throw std::invalid_argument(std::string(what) + " " + name + ": not an array");
    std::vector<double>& v = st.reals[name];
    for (const nlohmann::json& x : a) v.push_back(unhex(x, std::string(what) + " " + name));
  }
  for (const auto& [name, a] : j.at("integers").items()) st.integers[name] = a.get<std::vector<std::int64_t>>();
  return st;
}

nlohmann::json version1(const nav::Solution& s) {
  // Radians, SI and full precision (nlohmann dumps doubles round-trip exact).
  nlohmann::json j;
  j["t_ns"] = s.t.ns;
  j["lat_rad"] = s.position.lat_rad;
  j["lon_rad"] = s.position.lon_rad;
  j["h_m"] = s.position.h_m;
  j["velocity_n_mps"] = vec(s.velocity_n_mps);
  j["rpy_rad"] = vec(s.rpy_rad);
  j["sigma_position_ned_m"] = vec(s.sigma_position_ned_m);
  j["sigma_velocity_ned_mps"] = vec(s.sigma_velocity_ned_mps);
  j["sigma_attitude_rad"] = vec(s.sigma_attitude_rad);
  j["gyro_bias_radps"] = vec(s.gyro_bias_radps);
  j["accel_bias_mps2"] = vec(s.accel_bias_mps2);
  return j;
}

nav::InitialState initial_from(const nlohmann::json& j) {
  nav::InitialState s;
  s.t = nav::Time{j.at("t_ns").get<std::int64_t>()};
  s.position = nav::Geodetic{j.at("lat_rad").get<double>(), j.at("lon_rad").get<double>(), j.at("h_m").get<double>()};
  s.velocity_n_mps = vec(j, "velocity_n_mps");
  s.rpy_rad = vec(j, "rpy_rad");
  s.sigma_position_ned_m = vec(j, "sigma_position_ned_m");
  s.sigma_velocity_ned_mps = vec(j, "sigma_velocity_ned_mps");
  s.sigma_attitude_rad = vec(j, "sigma_attitude_rad");
  s.gyro_bias_radps = vec(j, "gyro_bias_radps");
  s.accel_bias_mps2 = vec(j, "accel_bias_mps2");
  const bool finite = std::isfinite(s.position.lat_rad) && std::isfinite(s.position.lon_rad) &&
                      std::isfinite(s.position.h_m) && s.velocity_n_mps.allFinite() && s.rpy_rad.allFinite() &&
                      s.gyro_bias_radps.allFinite() && s.accel_bias_mps2.allFinite();
  const bool sigmas = (s.sigma_position_ned_m.array() > 0).all() && (s.sigma_velocity_ned_mps.array() > 0).all() &&
                      (s.sigma_attitude_rad.array() > 0).all() && s.sigma_position_ned_m.allFinite() &&
                      s.sigma_velocity_ned_mps.allFinite() && s.sigma_attitude_rad.allFinite();
  if (!finite) throw std::invalid_argument("a state value is not finite");
  if (!sigmas) throw std::invalid_argument("a sigma is not positive and finite");
  return s;
}

}  // namespace

std::optional<std::string> state_marker(const nav::Solution& s) {
  if (s.phase != nav::AlignPhase::Navigating) return std::nullopt;
  return std::string(kPrefix) + version1(s).dump();
}

std::optional<std::string> state_marker(const nav::Solution& s, const EngineState& exact) {
  if (s.phase != nav::AlignPhase::Navigating) return std::nullopt;
  nlohmann::json j = version1(s);
  j["version"] = kVersion;
  j["exact"] = {{"navigator", values_json(exact.navigator)}, {"engine", values_json(exact.engine)}};
  if (!exact.channels.reals.empty() || !exact.channels.integers.empty())
    j["exact"]["channels"] = values_json(exact.channels);
  return std::string(kPrefix) + j.dump();
}

std::optional<std::string> state_marker(const nav::Solution& s, const EngineState& exact, std::uint64_t cut_id) {
  std::optional<std::string> m = state_marker(s, exact);
  if (!m) return m;
  nlohmann::json j = nlohmann::json::parse(m->substr(kPrefix.size()));
  j["cut_id"] = cut_id;
  return std::string(kPrefix) + j.dump();
}

std::string cut_marker(std::uint64_t id, const nav::NavigatorState& channels) {
  nlohmann::json j;
  j["id"] = id;
  j["channels"] = values_json(channels);
  return std::string(kCutPrefix) + j.dump();
}

std::optional<ParsedCutMarker> parse_cut_marker(std::string_view text, std::string* error) {
  if (text.substr(0, kCutPrefix.size()) != kCutPrefix) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(text.substr(kCutPrefix.size()), nullptr, false);
  try {
    if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("not a JSON object");
    ParsedCutMarker c;
    c.id = j.at("id").get<std::uint64_t>();
    c.channels = values_from(j.at("channels"), "channels");
    return c;
  } catch (const std::exception& e) {
    if (error) *error = std::string("the cut marker: ") + e.what();
    return std::nullopt;
  }
}

std::optional<ParsedStateMarker> parse_state_marker_full(std::string_view text, std::string* error) {
  if (text.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const auto fail = [&](const std::string& why) -> std::optional<ParsedStateMarker> {
    if (error) *error = why;
    return std::nullopt;
  };
  const nlohmann::json j = nlohmann::json::parse(text.substr(kPrefix.size()), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("the state marker is not a JSON object");
  ParsedStateMarker out;
  try {
    out.version = j.contains("version") ? j.at("version").get<int>() : 1;
    out.initial = initial_from(j);
  } catch (const std::exception& e) {  // a missing key, a wrong type, a value out of range
    return fail(std::string("the state marker's version-1 fields: ") + e.what());
  }
  if (out.version < 2) return out;
  if (j.contains("cut_id") && j.at("cut_id").is_number_unsigned()) out.cut_id = j.at("cut_id").get<std::uint64_t>();
  if (out.version > kVersion) {
    out.exact_error = "state marker version " + std::to_string(out.version) + ", this navd reads up to " +
                      std::to_string(kVersion);
    return out;
  }
  try {
    const nlohmann::json& x = j.at("exact");
    EngineState st;
    st.navigator = values_from(x.at("navigator"), "navigator");
    st.engine = values_from(x.at("engine"), "engine");
    if (x.contains("channels")) st.channels = values_from(x.at("channels"), "channels");
    out.exact = std::move(st);
  } catch (const std::exception& e) {
    out.exact_error = std::string("the exact state: ") + e.what();
  }
  return out;
}

std::optional<nav::InitialState> parse_state_marker(std::string_view text) {
  if (auto p = parse_state_marker_full(text)) return p->initial;
  return std::nullopt;
}

}  // namespace navd
