# SPDX-License-Identifier: Apache-2.0
# NMEA output: composer rules, gpsd's gpsdecode on our stream, UDP/TCP/serial sinks.
add_executable(daemon_output_composer_test "${CMAKE_CURRENT_LIST_DIR}/output_composer_test.cpp")
target_link_libraries(daemon_output_composer_test PRIVATE navd_output drivers_nmea GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_output_composer_test PROPERTIES LABELS daemon)

add_executable(daemon_output_gpsdecode_test "${CMAKE_CURRENT_LIST_DIR}/output_gpsdecode_test.cpp")
target_link_libraries(daemon_output_gpsdecode_test PRIVATE navd_output nlohmann_json::nlohmann_json
  GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_output_gpsdecode_test PROPERTIES LABELS daemon)

add_executable(daemon_output_sinks_test "${CMAKE_CURRENT_LIST_DIR}/output_sinks_test.cpp")
target_link_libraries(daemon_output_sinks_test PRIVATE navd_output GTest::gtest_main navd_warnings util)
gtest_discover_tests(daemon_output_sinks_test PROPERTIES LABELS daemon)

add_executable(daemon_output_step_test "${CMAKE_CURRENT_LIST_DIR}/output_step_test.cpp")
target_link_libraries(daemon_output_step_test PRIVATE navd_compose navd_core GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_output_step_test PROPERTIES LABELS daemon)
