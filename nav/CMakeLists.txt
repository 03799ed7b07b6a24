# SPDX-License-Identifier: Apache-2.0
# The navigation core: Eigen, GeographicLib and the standard library only. Sources listed: a
# deleted or misspelt file breaks the build instead of shrinking the core.
add_library(nav STATIC
  alignment.cpp
  calibration_manager.cpp
  chi_square.cpp
  covariance.cpp
  earth.cpp
  error_model.cpp
  eskf.cpp
  imu_sample_check.cpp
  increment_corrections.cpp
  inertial_alignment.cpp
  local_gravity.cpp
  measurement_models.cpp
  motion_alignment.cpp
  navigator.cpp
  navigator_state.cpp
  noise_scale.cpp
  predicted_drift.cpp
  seawater.cpp
  strapdown.cpp)
target_include_directories(nav PUBLIC ${PROJECT_SOURCE_DIR} ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(nav PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES} PRIVATE navd_warnings)
