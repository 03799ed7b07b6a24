# SPDX-License-Identifier: Apache-2.0
# navd_compose: the NMEA 0183 composer (reference point, honest quality, per-sentence rates),
# pure, run after every navigation step by the navigation thread and by the replay.
add_library(navd_compose STATIC
  reference_point.cpp
  prdid_encoder.cpp
  nmea_composer.cpp
  step_outputs.cpp)
target_include_directories(navd_compose PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_compose PUBLIC nav drivers_nmea PRIVATE fmt::fmt navd_warnings)

# navd_output: the sinks the composed sentences go to (UDP, TCP server, serial), on the I/O thread.
add_library(navd_output STATIC
  nmea_sink.cpp
  udp_sink.cpp
  tcp_server_sink.cpp
  serial_sink.cpp
  nmea_output.cpp)
target_include_directories(navd_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_output PUBLIC navd_compose drivers_transport Boost::boost PRIVATE fmt::fmt navd_warnings)
