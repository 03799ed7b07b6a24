# SPDX-License-Identifier: Apache-2.0
# Tests of the binary protocols (KVH), the Asio transports and the PPS sources.
add_executable(test_drivers_kvh
  ${CMAKE_CURRENT_LIST_DIR}/kvh_framer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kvh_parser_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kvh_roundtrip_test.cpp)
target_link_libraries(test_drivers_kvh PRIVATE drivers_kvh navd_counting_new GTest::gtest_main navd_warnings)
gtest_discover_tests(test_drivers_kvh TEST_PREFIX "kvh." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 60 LABELS drivers)

add_executable(test_drivers_transport ${CMAKE_CURRENT_LIST_DIR}/transport_test.cpp)
target_link_libraries(test_drivers_transport PRIVATE drivers_transport drivers_kvh GTest::gtest_main navd_warnings)
# Real ptys (socat) and loopback sockets; every wait inside is bounded.
gtest_discover_tests(test_drivers_transport TEST_PREFIX "transport." DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 60 LABELS drivers)

add_executable(test_drivers_pps ${CMAKE_CURRENT_LIST_DIR}/pps_test.cpp)
target_link_libraries(test_drivers_pps PRIVATE drivers_pps GTest::gtest_main navd_warnings)
gtest_discover_tests(test_drivers_pps TEST_PREFIX "pps." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 30 LABELS drivers)

find_package(nlohmann_json 3 REQUIRED)
add_executable(test_navdecode_kvh ${CMAKE_CURRENT_LIST_DIR}/navdecode_kvh_test.cpp)
target_compile_definitions(test_navdecode_kvh PRIVATE NAVDECODE_BIN="$<TARGET_FILE:navdecode>")
target_link_libraries(test_navdecode_kvh PRIVATE drivers_kvh nlohmann_json::nlohmann_json GTest::gtest_main
                      navd_warnings)
add_dependencies(test_navdecode_kvh navdecode)
gtest_discover_tests(test_navdecode_kvh TEST_PREFIX "navdecode_kvh." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 30 LABELS drivers)
