# SPDX-License-Identifier: Apache-2.0
# The control socket's message types and their JSON, plus a blocking client. nlohmann_json
# only: the TUI links it without nav/ or Eigen.
find_package(nlohmann_json 3 REQUIRED)
add_library(navd_protocol STATIC
  json_reader.cpp
  status_json.cpp
  request_json.cpp
  reply_json.cpp
  history_json.cpp
  client.cpp)
target_include_directories(navd_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_protocol PUBLIC nlohmann_json::nlohmann_json PRIVATE navd_warnings)
