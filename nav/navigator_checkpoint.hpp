// SPDX-License-Identifier: Apache-2.0
// Navigator::Checkpoint: what a roll-back restores, the filter and everything of the Navigator's
// that an input changes. Shared by navigator.cpp (save, restore) and navigator_state.cpp (the
// same members as plain values); internal to nav/.
#pragma once
#include <array>
#include <memory>

#include "nav/calibration_manager.hpp"
#include "nav/eskf.hpp"
#include "nav/navigator.hpp"

namespace nav {

struct Navigator::Checkpoint {
  std::uint64_t seq = 0;  ///< the first input logged after it
  std::unique_ptr<EskfCore> eskf;
  std::unique_ptr<CalibrationManager> calibration;
  Solution solution;
  std::array<RejectionWatch, 5> watches;
  SurfaceWatch surface;
  SoundSpeed sound_speed;
  bool have_sound_speed = false, sound_speed_applied = false;
  double sound_speed_assumed_mps = 0.0;
  NoiseScaleEstimator dvl_noise_bottom, dvl_noise_water;
  explicit Checkpoint(const NavigatorConfig& cfg)
      : eskf(std::make_unique<EskfCore>(cfg)),
        calibration(std::make_unique<CalibrationManager>(cfg.calibration, *eskf, DvlCalibration{})),
        surface(cfg) {}
};

}  // namespace nav
