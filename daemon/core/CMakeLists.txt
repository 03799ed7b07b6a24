# SPDX-License-Identifier: Apache-2.0
# The navigation engine and thread, the queues between the threads, the sensor channels.
add_library(navd_core STATIC
  memory_lock.cpp
  names.cpp
  nav_engine.cpp
  engine_state.cpp
  nav_thread.cpp
  sensor_channel.cpp
  latency_trace.cpp
  sensor_decoders.cpp
  dive_decoders.cpp)
target_include_directories(navd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_core PUBLIC nav navd_compose navd_bridge navd_clock drivers_kvh drivers_nmea drivers_dvl drivers_depth drivers_usbl drivers_sound_velocity
                      Threads::Threads PRIVATE navd_warnings)
