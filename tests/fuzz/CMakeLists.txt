# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets, built only with -DNAVD_BUILD_FUZZ=ON and clang (scripts/fuzz-smoke.sh).
if(NAVD_BUILD_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/text_protocols.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/binary.cmake)
endif()
