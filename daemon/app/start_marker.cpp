// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/start_marker.hpp"

#include <nlohmann/json.hpp>

namespace navd {

namespace {
constexpr std::string_view kPrefix = "start ";
}

std::string start_marker(const nav::DvlCalibration& c) {
  // Radians and full precision: the replay must start from the very same numbers.
  nlohmann::json j;
  j["misalignment_rad"] = {c.misalignment_rad.x(), c.misalignment_rad.y(), c.misalignment_rad.z()};
  j["scale_factor"] = c.scale_factor;
  j["sigma_misalignment_rad"] = {c.sigma_misalignment_rad.x(), c.sigma_misalignment_rad.y(), c.sigma_misalignment_rad.z()};
  j["sigma_scale_factor"] = c.sigma_scale_factor;
  return std::string(kPrefix) + j.dump();
}

std::optional<nav::DvlCalibration> parse_start_marker(std::string_view text) {
  if (text.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(text.substr(kPrefix.size()), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    nav::DvlCalibration c;
    for (int i = 0; i < 3; ++i) {
      c.misalignment_rad[i] = j.at("misalignment_rad").at(static_cast<std::size_t>(i)).get<double>();
      c.sigma_misalignment_rad[i] = j.at("sigma_misalignment_rad").at(static_cast<std::size_t>(i)).get<double>();
    }
    c.scale_factor = j.at("scale_factor").get<double>();
    c.sigma_scale_factor = j.at("sigma_scale_factor").get<double>();
    return c;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace navd
