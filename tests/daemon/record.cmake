# SPDX-License-Identifier: Apache-2.0
# Recording (.navlog writer and reader) and the calibration store: label daemon.
add_executable(daemon_record_log_test ${CMAKE_CURRENT_LIST_DIR}/record_log_test.cpp)
target_link_libraries(daemon_record_log_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_record_log_test PROPERTIES LABELS daemon)

add_executable(daemon_record_damage_test ${CMAKE_CURRENT_LIST_DIR}/record_damage_test.cpp)
target_link_libraries(daemon_record_damage_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_record_damage_test PROPERTIES LABELS daemon)

add_executable(daemon_store_test ${CMAKE_CURRENT_LIST_DIR}/store_calibration_test.cpp)
target_link_libraries(daemon_store_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_store_test PROPERTIES LABELS daemon)

# kill -9 guarantee: the helper saves versions 1, 2, 3, ... as fast as it can; the test kills it.
add_executable(daemon_store_writer ${CMAKE_CURRENT_LIST_DIR}/store_writer_main.cpp)
target_link_libraries(daemon_store_writer PRIVATE navd_record navd_warnings)
add_executable(daemon_store_kill_test ${CMAKE_CURRENT_LIST_DIR}/store_kill_test.cpp)
target_link_libraries(daemon_store_kill_test PRIVATE navd_record GTest::gtest_main navd_warnings)
target_compile_definitions(daemon_store_kill_test PRIVATE NAVD_STORE_WRITER="$<TARGET_FILE:daemon_store_writer>")
add_dependencies(daemon_store_kill_test daemon_store_writer)
gtest_discover_tests(daemon_store_kill_test PROPERTIES LABELS daemon)

add_executable(daemon_record_async_test ${CMAKE_CURRENT_LIST_DIR}/record_async_test.cpp)
target_link_libraries(daemon_record_async_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_record_async_test PROPERTIES LABELS daemon)

add_executable(daemon_record_checkpoint_test ${CMAKE_CURRENT_LIST_DIR}/record_checkpoint_test.cpp)
target_link_libraries(daemon_record_checkpoint_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_record_checkpoint_test PROPERTIES LABELS daemon)

add_executable(daemon_store_saver_test ${CMAKE_CURRENT_LIST_DIR}/store_saver_test.cpp)
target_link_libraries(daemon_store_saver_test PRIVATE navd_record GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_store_saver_test PROPERTIES LABELS daemon)
