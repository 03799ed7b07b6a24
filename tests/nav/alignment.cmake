# Alignment: inertial-frame moored gyrocompassing and in-motion GNSS alignment.
add_executable(nav_alignment_test ${CMAKE_CURRENT_LIST_DIR}/alignment_test.cpp)
target_link_libraries(nav_alignment_test PRIVATE nav GTest::gtest_main navd_warnings)
gtest_discover_tests(nav_alignment_test DISCOVERY_TIMEOUT 60)
