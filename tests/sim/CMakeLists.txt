# SPDX-License-Identifier: Apache-2.0
# Each part of this room registers its tests in its own .cmake file here.
include(${CMAKE_CURRENT_SOURCE_DIR}/sim.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/emulate.cmake)
