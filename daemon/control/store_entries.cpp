// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/store_entries.hpp"

namespace navd {

std::vector<StoreEntryHealth> store_entries(const record::StoredCalibration& stored, std::size_t newest) {
  const auto& h = stored.history;
  const std::size_t first = h.size() > newest ? h.size() - newest : 0;
  std::vector<StoreEntryHealth> out;
  out.reserve(h.size() - first);
  for (std::size_t i = first; i < h.size(); ++i) {
    const record::CalibrationEntry& e = h[i];
    StoreEntryHealth x;
    x.calibration = e.calibration;
    x.accepted_utc_ns = e.accepted_utc_ns;
    x.accepted_parameters = e.accepted_parameters;
    x.source = e.source;
    if (e.window) {
      x.has_window = true;
      x.window_utc = e.window->utc;
      x.window_start_ns = e.window->start_ns;
      x.window_end_ns = e.window->end_ns;
    }
    if (e.manoeuvre) {
      x.has_manoeuvre = true;
      x.distance_m = e.manoeuvre->distance_m;
      x.duration_s = e.manoeuvre->duration_s;
      x.loops = e.manoeuvre->loops;
    }
    out.push_back(std::move(x));
  }
  return out;
}

}  // namespace navd
