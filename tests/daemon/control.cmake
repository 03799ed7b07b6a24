# SPDX-License-Identifier: Apache-2.0
# The control socket: protocol messages, the server, the status builders, navctl end to end.
add_executable(daemon_protocol_test ${CMAKE_CURRENT_LIST_DIR}/protocol_test.cpp)
target_link_libraries(daemon_protocol_test PRIVATE navd_control GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_protocol_test PROPERTIES LABELS daemon)

add_executable(daemon_control_server_test ${CMAKE_CURRENT_LIST_DIR}/control_server_test.cpp)
target_link_libraries(daemon_control_server_test PRIVATE navd_control GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_control_server_test PROPERTIES LABELS daemon)

# The command permission against forked peers of another uid and groups (runs as root; skips
# with a message otherwise).
add_executable(daemon_control_peer_test ${CMAKE_CURRENT_LIST_DIR}/control_peer_test.cpp)
target_link_libraries(daemon_control_peer_test PRIVATE navd_control GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_control_peer_test PROPERTIES LABELS daemon)

add_executable(daemon_control_status_test ${CMAKE_CURRENT_LIST_DIR}/control_status_test.cpp)
target_link_libraries(daemon_control_status_test PRIVATE navd_control GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_control_status_test PROPERTIES LABELS daemon)

add_executable(daemon_navctl_test ${CMAKE_CURRENT_LIST_DIR}/navctl_test.cpp)
target_link_libraries(daemon_navctl_test PRIVATE navd_control GTest::gtest_main navd_warnings)
target_compile_definitions(daemon_navctl_test PRIVATE NAVCTL_PATH="$<TARGET_FILE:navctl>")
add_dependencies(daemon_navctl_test navctl)
gtest_discover_tests(daemon_navctl_test PROPERTIES LABELS daemon)

# A resumed calibration's history and stability window (daemon/app/calibration_resume*).
add_executable(daemon_calibration_resume_test ${CMAKE_CURRENT_LIST_DIR}/calibration_resume_test.cpp)
target_link_libraries(daemon_calibration_resume_test PRIVATE navd_app GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_calibration_resume_test PROPERTIES LABELS daemon)

# The checkpoint's history handed to its writer as the rows since the checkpoint before.
add_executable(daemon_checkpoint_history_test ${CMAKE_CURRENT_LIST_DIR}/checkpoint_history_test.cpp)
target_link_libraries(daemon_checkpoint_history_test PRIVATE navd_app GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_checkpoint_history_test PROPERTIES LABELS daemon)
