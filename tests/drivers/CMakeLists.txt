# SPDX-License-Identifier: Apache-2.0
# The tests of drivers/, in two parts.
include(${CMAKE_CURRENT_SOURCE_DIR}/text_protocols.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/binary_and_transport.cmake)
