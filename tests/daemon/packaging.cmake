# SPDX-License-Identifier: Apache-2.0
# systemd notify, logging, and the installed package.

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

# The installed package: the .deb built by CPack (after the build; never alongside another
# packaging run), its contents, the unit verified and scored, the sysusers/tmpfiles snippets.
add_test(NAME daemon_packaging_build_deb
         COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DCPACK_CONFIG=${CMAKE_BINARY_DIR}/CPackConfig.cmake
                 -DPACKAGE_DIR=${CMAKE_BINARY_DIR}/package -P ${CMAKE_CURRENT_LIST_DIR}/packaging_build_deb.cmake)
set_tests_properties(daemon_packaging_build_deb PROPERTIES
  LABELS daemon FIXTURES_SETUP navd_deb RESOURCE_LOCK packaging TIMEOUT 900)

add_test(NAME daemon_packaging_deb_contents
         COMMAND ${CMAKE_COMMAND} -DPACKAGE_DIR=${CMAKE_BINARY_DIR}/package
                 -P ${CMAKE_CURRENT_LIST_DIR}/packaging_check_deb.cmake)
set_tests_properties(daemon_packaging_deb_contents PROPERTIES
  LABELS daemon FIXTURES_REQUIRED navd_deb RESOURCE_LOCK packaging)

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
