# SPDX-License-Identifier: Apache-2.0
# drivers_dvl: Water Linked DVL-A50/A125 (TCP JSON + serial wrz) and RDI PD6.
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
add_library(drivers_dvl STATIC wl_json.cpp wl_json_scan.cpp wl_serial.cpp pd6.cpp)
target_include_directories(drivers_dvl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_dvl PUBLIC drivers_common PRIVATE nlohmann_json::nlohmann_json fmt::fmt navd_warnings)
