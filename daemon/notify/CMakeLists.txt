# SPDX-License-Identifier: Apache-2.0
# sd_notify wrapper (READY, STATUS, WATCHDOG, STOPPING, RELOADING) and the watchdog policy:
# WATCHDOG=1 only while the navigation thread's heartbeat advances.
add_library(navd_notify STATIC
  nav_watchdog.cpp
  notifier.cpp
  watchdog_pinger.cpp
)
target_include_directories(navd_notify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_notify PUBLIC Boost::boost PRIVATE PkgConfig::SYSTEMD navd_warnings)
