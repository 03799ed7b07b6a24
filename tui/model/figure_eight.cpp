// SPDX-License-Identifier: Apache-2.0
#include "tui/model/figure_eight.hpp"

#include <cmath>

#include "protocol/status.hpp"

namespace navd::tui {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

EightAnchor figure_eight_anchor(const std::vector<protocol::TrackPoint>& track, double heading_now_deg) {
  EightAnchor a;
  for (std::size_t i = 0; i + 1 < track.size(); ++i) {
    const protocol::TrackPoint &p = track[i], &q = track[i + 1];
    const double dt = q.t_s - p.t_s, dn = q.north_m - p.north_m, de = q.east_m - p.east_m;
    if (!(dt > 0.0) || !(std::hypot(dn, de) / dt >= kUnderWaySpeed_mps)) continue;
    a.north_m = p.north_m;
    a.east_m = p.east_m;
    // Along the heading; the direction of travel when the heading was unknown then.
    a.heading_deg = std::isfinite(p.heading_deg) ? p.heading_deg : std::atan2(de, dn) * 180.0 / kPi;
    a.started = true;
    return a;
  }
  if (!track.empty()) {
    a.north_m = track.back().north_m;
    a.east_m = track.back().east_m;
  }
  const double h = std::isfinite(heading_now_deg) ? heading_now_deg : (track.empty() ? protocol::kUnknown : track.back().heading_deg);
  a.heading_deg = std::isfinite(h) ? h : 0.0;
  return a;
}

std::vector<std::pair<double, double>> figure_eight_points(const EightAnchor& a, double radius_m) {
  std::vector<std::pair<double, double>> pts;
  const double psi = a.heading_deg * kPi / 180.0;
  // The unit vector to starboard of the heading, (north, east): the loop centres lie across it.
  const double right_n = -std::sin(psi), right_e = std::cos(psi);
  for (int side : {1, -1}) {
    const double cn = a.north_m + side * radius_m * right_n, ce = a.east_m + side * radius_m * right_e;
    for (int k = 0; k <= 72; ++k) {
      const double t = 2.0 * kPi * k / 72.0;
      pts.emplace_back(ce + radius_m * std::cos(t), cn + radius_m * std::sin(t));
    }
    pts.emplace_back(protocol::kUnknown, protocol::kUnknown);
  }
  return pts;
}

}  // namespace navd::tui
