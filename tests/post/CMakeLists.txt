# SPDX-License-Identifier: Apache-2.0
# navpost: the backward pass and the output formats (label daemon: navpost runs on the daemon's
# replay), the whole chain from an emulated recording (label e2e).
find_package(nlohmann_json 3 REQUIRED)
add_executable(post_backward_pass_test backward_pass_test.cpp)
target_include_directories(post_backward_pass_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(post_backward_pass_test PRIVATE navpost_lib GTest::gtest_main navd_warnings)
gtest_discover_tests(post_backward_pass_test PROPERTIES LABELS daemon)

add_executable(post_late_fix_smoothing_test late_fix_smoothing_test.cpp)
target_include_directories(post_late_fix_smoothing_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/common ${PROJECT_SOURCE_DIR}/tests/nav)
target_link_libraries(post_late_fix_smoothing_test PRIVATE navpost_lib GTest::gtest_main navd_warnings)
gtest_discover_tests(post_late_fix_smoothing_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS daemon)

add_executable(post_navctl_from_test navctl_from_test.cpp)
target_include_directories(post_navctl_from_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(post_navctl_from_test PRIVATE navpost_lib navd_control GTest::gtest_main navd_warnings)
target_compile_definitions(post_navctl_from_test PRIVATE NAVCTL_PATH="$<TARGET_FILE:navctl>")
add_dependencies(post_navctl_from_test navctl)
gtest_discover_tests(post_navctl_from_test PROPERTIES LABELS daemon)

add_executable(post_navpost_e2e_test navpost_e2e_test.cpp)
target_include_directories(post_navpost_e2e_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(post_navpost_e2e_test PRIVATE navd_app navd_record nlohmann_json::nlohmann_json GTest::gtest_main
                      navd_warnings)
target_compile_definitions(post_navpost_e2e_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>" NAVPOST_EXE="$<TARGET_FILE:navpost>")
add_dependencies(post_navpost_e2e_test navsim navpost)
gtest_discover_tests(post_navpost_e2e_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 600)

# Not a test: writes a navd recording from navsim export --wire for scripts/measure-navpost.sh.
add_executable(post_wire_recording wire_recording.cpp)
target_include_directories(post_wire_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(post_wire_recording PRIVATE navd_app navd_record navd_warnings)

# Not a test: the same with a calibration session's commands, for measure-navpost.sh's live set.
add_executable(post_live_calibration_recording live_calibration_recording.cpp)
target_include_directories(post_live_calibration_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(post_live_calibration_recording PRIVATE navd_app navd_record navd_warnings)
