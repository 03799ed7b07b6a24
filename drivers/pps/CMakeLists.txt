# SPDX-License-Identifier: Apache-2.0
# PPS edge sources: libgpiod 1.6 GPIO line, kernel PPS (/dev/ppsN), test double;
# Asio glue (PulseReader). The libgpiod path is always built and linked.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)
find_package(Boost 1.74 REQUIRED)
add_library(drivers_pps STATIC
  gpiod_pulse_source.cpp
  kernel_pps_source.cpp
  test_pulse_source.cpp
  pulse_reader.cpp)
target_include_directories(drivers_pps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_pps PUBLIC drivers_transport Boost::boost PRIVATE PkgConfig::GPIOD navd_warnings)
