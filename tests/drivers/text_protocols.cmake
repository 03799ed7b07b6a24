# Tests of the text-protocol drivers (drivers/common, nmea, dvl, depth, tools).
# Included by tests/drivers/CMakeLists.txt.
set(_tp_dir "${CMAKE_CURRENT_LIST_DIR}")

add_executable(test_drivers_common "${_tp_dir}/common_test.cpp")
target_link_libraries(test_drivers_common PRIVATE drivers_common GTest::gtest_main navd_warnings)
gtest_discover_tests(test_drivers_common TEST_PREFIX "drivers_common.")
