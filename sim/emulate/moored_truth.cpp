// SPDX-License-Identifier: Apache-2.0
#include "sim/emulate/moored_truth.hpp"

#include <vector>

#include "sim/sensor_streams.hpp"

namespace sim::emulate {

Truth make_emulated_truth(const Scenario& sc, double moored_s, double hold_after_s) {
  const Truth base = make_truth(sc);
  std::vector<Segment> segs;
  if (moored_s > 0.0) segs.push_back(hold(moored_s));
  for (const Segment& s : base.trajectory().segments()) segs.push_back(s);
  if (hold_after_s > 0.0) segs.push_back(hold(hold_after_s));
  return Truth(Trajectory(base.trajectory().name(), std::move(segs)), base.waves(), base.start());
}

}  // namespace sim::emulate
