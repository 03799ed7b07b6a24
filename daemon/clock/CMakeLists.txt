# SPDX-License-Identifier: Apache-2.0
# navd's time model: IMU sample clock (counter + rate fitted to receive stamps) and the
# UTC <-> monotonic mapping (PPS edges labelled by GNSS time). Pure: no clock reads, no I/O.
add_library(navd_clock STATIC
  imu_clock.cpp
  imu_clock_state.cpp
  offset_fit.cpp
  pps_labeler.cpp
  utc_clock.cpp
  utc_clock_state.cpp)
target_include_directories(navd_clock PUBLIC ${PROJECT_SOURCE_DIR})
# nav: nav/time.hpp and, through daemon/config/options.hpp, nav/config.hpp (Eigen).
target_link_libraries(navd_clock PUBLIC nav PRIVATE navd_warnings)
