# SPDX-License-Identifier: Apache-2.0
# drivers_common: the shared framer vocabulary (see README.md).
find_package(Boost 1.74 REQUIRED)
add_library(drivers_common STATIC reject_counters.cpp mono_clock.cpp)
target_include_directories(drivers_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(drivers_common PUBLIC cxx_std_20)
target_link_libraries(drivers_common PUBLIC Boost::headers PRIVATE navd_warnings)
