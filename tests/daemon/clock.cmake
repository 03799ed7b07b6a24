# SPDX-License-Identifier: Apache-2.0
# The time model (daemon/clock): IMU sample clock and UTC mapping, on simulated stamps.
add_executable(daemon_clock_test
  "${CMAKE_CURRENT_LIST_DIR}/clock_imu_test.cpp"
  "${CMAKE_CURRENT_LIST_DIR}/clock_utc_test.cpp")
target_link_libraries(daemon_clock_test PRIVATE navd_clock GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_clock_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS daemon)
