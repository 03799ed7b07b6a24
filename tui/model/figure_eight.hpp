// SPDX-License-Identifier: Apache-2.0
// The suggested figure-eight on the track plot, anchored where the pilot starts the manoeuvre:
// the first track point from which the vehicle is under way, oriented along its heading there,
// so the two loops start where the vehicle's own path does; before the vehicle gets under way,
// at the vehicle, along its heading. Pure: (north, east) metres of the plots' local frame.
#pragma once
#include <utility>
#include <vector>

#include "protocol/history.hpp"

namespace navd::tui {

/// From this speed over ground between two track points the vehicle is under way (the
/// pre-checks' threshold, ../shared/docs/calibration-ux.md).
inline constexpr double kUnderWaySpeed_mps = 0.5;

struct EightAnchor {
  double north_m = 0.0, east_m = 0.0;
  double heading_deg = 0.0;
  bool started = false;  ///< anchored at the manoeuvre's start (else at the vehicle, for now)
};

/// `heading_now_deg` (NaN: unknown) orients the eight before the track says where it started.
EightAnchor figure_eight_anchor(const std::vector<protocol::TrackPoint>& track, double heading_now_deg);
/// Two loops of `radius_m` either side of the anchor, touching at it along its heading, as
/// (east, north) points; a NaN pair between the loops leaves a gap.
std::vector<std::pair<double, double>> figure_eight_points(const EightAnchor& a, double radius_m);

}  // namespace navd::tui
