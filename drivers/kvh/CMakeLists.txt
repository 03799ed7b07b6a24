# SPDX-License-Identifier: Apache-2.0
# KVH 1750/1775 binary IMU protocol: framer, parser, encoder (pure; no I/O).
add_library(drivers_kvh STATIC
  kvh_wire.cpp
  kvh_framer.cpp
  kvh_convert.cpp
  kvh_parser.cpp
  kvh_encoder.cpp)
target_include_directories(drivers_kvh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_kvh PUBLIC drivers_common PRIVATE navd_warnings)
