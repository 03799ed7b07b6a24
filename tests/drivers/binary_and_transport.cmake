# Tests of the binary protocols (KVH), the Asio transports and the PPS sources.
if(TARGET drivers_kvh)
  add_executable(test_drivers_kvh
    ${CMAKE_CURRENT_LIST_DIR}/kvh_framer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/kvh_roundtrip_test.cpp)
  target_link_libraries(test_drivers_kvh PRIVATE drivers_kvh GTest::gtest_main navd_warnings)
  gtest_discover_tests(test_drivers_kvh TEST_PREFIX "kvh." DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 60)
endif()
