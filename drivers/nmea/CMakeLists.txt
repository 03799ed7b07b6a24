# SPDX-License-Identifier: Apache-2.0
# drivers_nmea: NMEA 0183 splitter/checksum, GNSS + depth decoders, encoder.
add_library(drivers_nmea STATIC
  sentence.cpp fields.cpp field_counters.cpp field_reader.cpp decode.cpp decode_helpers.cpp decode_gnss.cpp decode_depth.cpp
  parser.cpp encoder.cpp)
find_package(fmt REQUIRED)
target_include_directories(drivers_nmea PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_nmea PUBLIC drivers_common PRIVATE fmt::fmt navd_warnings)
