# SPDX-License-Identifier: Apache-2.0
# navd_control: the control/telemetry socket server (Boost.Asio, Unix stream socket, JSON lines
# of navd_protocol), the peer permission check, and the builders that turn the navigation
# snapshot and the daemon's health into protocol messages (status, warnings, history).
add_library(navd_control STATIC
  line_buffer.cpp
  peer_credentials.cpp
  control_session.cpp
  control_server.cpp
  utc_text.cpp
  warnings.cpp
  status_builder.cpp
  calibration_history.cpp
  store_entries.cpp)
target_include_directories(navd_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_control
  PUBLIC navd_protocol navd_core navd_config navd_record nav Boost::headers
  PRIVATE fmt::fmt navd_warnings)
