# SPDX-License-Identifier: Apache-2.0
# navd: the daemon's main, its live wiring and the replay.
add_library(navd_app STATIC
  command_mapping.cpp
  daemon.cpp
  daemon_signals.cpp
  live_sensors.cpp
  nmea_outputs.cpp
  output_latency_log.cpp
  recording_prologue.cpp
  recording_control.cpp
  calibration_persistence.cpp
  command_router.cpp
  repeating_timer.cpp
  nav_event_wait.cpp
  status_line.cpp
  position_wait_warning.cpp
  replay.cpp
  start_marker.cpp
  state_marker.cpp
  stored_calibration.cpp
  calibration_resume.cpp
  calibration_resume_window.cpp)
target_include_directories(navd_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_app PUBLIC navd_core navd_config navd_control navd_protocol navd_output navd_record
                      navd_log navd_notify drivers_transport drivers_pps Boost::boost navd_version PRIVATE navd_warnings)

add_executable(navd navd_main.cpp)
target_link_libraries(navd PRIVATE navd_app CLI11::CLI11 navd_warnings)
