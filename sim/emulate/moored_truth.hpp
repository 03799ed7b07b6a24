// SPDX-License-Identifier: Apache-2.0
// The emulated vehicle's truth: the scenario's trajectory with a moored part before it and a
// rest after it. Trajectory segments of kind "hold" (speed 0, no turn) are prepended and
// appended, so the truth model (sim/truth.hpp) adds the same seeded wave roll, pitch and heave
// to the vehicle at rest as in motion: moored on the surface, heaving and rolling.
// Scenario times (GNSS outages, bottom-lock losses, duration) count from the start of the
// emulation, i.e. from the start of the moored part.
#pragma once
#include "sim/scenario.hpp"
#include "sim/truth.hpp"

namespace sim::emulate {

/// make_truth(sc) with hold(moored_s) before and hold(hold_after_s) after the trajectory
/// (a zero duration adds nothing).
Truth make_emulated_truth(const Scenario& sc, double moored_s, double hold_after_s);

}  // namespace sim::emulate
