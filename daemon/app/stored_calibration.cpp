// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/stored_calibration.hpp"

namespace navd {

StartCalibration load_start_calibration(const DaemonConfig& cfg) {
  StartCalibration s;
  const record::CalibrationStore store;
  s.path = record::CalibrationStore::path_in(cfg.state_directory);
  const record::LoadResult r = store.load(s.path);
  s.message = r.message;
  if (r.stored) {
    s.stored = *r.stored;
    s.loaded = true;
  } else {
    s.stored.current.calibration = cfg.uncalibrated_prior;
    s.stored.current.source = "uncalibrated";
  }
  return s;
}

}  // namespace navd
