# SPDX-License-Identifier: Apache-2.0
# drivers_depth: pressure -> depth, Valeport $PRVAT (+ NMEA DBT/DPT on the same port).
find_package(fmt REQUIRED)
add_library(drivers_depth STATIC pressure_depth.cpp prvat.cpp keller.cpp)
target_include_directories(drivers_depth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_depth PUBLIC drivers_nmea drivers_common PRIVATE fmt::fmt navd_warnings)
