# SPDX-License-Identifier: Apache-2.0
# Logging to stderr for journald: <N> priority prefixes (sd-daemon(3)) or a terminal format,
# levels, rate-limited repeats, and an adapter for the drivers' LogFn.
add_library(navd_log STATIC
  level.cpp
  line_format.cpp
  journal_stream.cpp
  repeat_limiter.cpp
  logger.cpp
  log.cpp
)
target_include_directories(navd_log PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_log PUBLIC fmt::fmt PRIVATE navd_warnings)
