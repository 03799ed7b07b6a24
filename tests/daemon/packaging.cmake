# SPDX-License-Identifier: Apache-2.0
# systemd notify, logging, and the system integration files.

add_executable(daemon_notify_test ${CMAKE_CURRENT_LIST_DIR}/notify_test.cpp ${CMAKE_CURRENT_LIST_DIR}/notify_watchdog_test.cpp)
target_link_libraries(daemon_notify_test PRIVATE navd_notify GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_notify_test PROPERTIES LABELS daemon)

add_executable(daemon_log_test
  ${CMAKE_CURRENT_LIST_DIR}/log_format_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_limiter_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log_logger_test.cpp
)
target_link_libraries(daemon_log_test PRIVATE navd_log GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_log_test PROPERTIES LABELS daemon)

# The unit verified and scored, the sysusers/tmpfiles snippets applied to a scratch root (the
# packages themselves: tests/package).
add_test(NAME daemon_packaging_unit_verify
         COMMAND ${CMAKE_COMMAND} -DUNIT=${PROJECT_SOURCE_DIR}/systemd/navd.service -DNAVD_BINARY=$<TARGET_FILE:navd>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging-unit-verify
                 -P ${CMAKE_CURRENT_LIST_DIR}/packaging_verify_unit.cmake)
set_tests_properties(daemon_packaging_unit_verify PROPERTIES LABELS daemon SKIP_REGULAR_EXPRESSION "SKIPPED:")

add_test(NAME daemon_packaging_sysusers_tmpfiles
         COMMAND ${CMAKE_COMMAND} -DSYSTEMD_DIR=${PROJECT_SOURCE_DIR}/systemd
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging-sysusers-root
                 -P ${CMAKE_CURRENT_LIST_DIR}/packaging_sysusers_tmpfiles.cmake)
set_tests_properties(daemon_packaging_sysusers_tmpfiles PROPERTIES LABELS daemon SKIP_REGULAR_EXPRESSION "SKIPPED:")
