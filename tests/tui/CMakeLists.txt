# SPDX-License-Identifier: Apache-2.0
# Tests of navtui (label tui): the pure view model, the client pieces, and end to end in tmux.
find_program(NAVD_TMUX tmux)
find_package(nlohmann_json 3 REQUIRED)

add_library(tui_test_script STATIC telemetry_script.cpp)
target_include_directories(tui_test_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The script's instructions are nav's own texts and codes (the tests link nav; navtui never does).
target_link_libraries(tui_test_script PUBLIC navd_protocol PRIVATE nav navd_warnings)

add_executable(tui_view_model_test view_model_test.cpp)
target_link_libraries(tui_view_model_test PRIVATE navtui_model tui_test_script GTest::gtest_main navd_warnings)
gtest_discover_tests(tui_view_model_test PROPERTIES LABELS tui)

# Nothing cut at 80x24; every instruction of navd's calibration manager (nav/, for its codes and
# texts: the test links it, navtui never does) one whole line.
add_executable(tui_layout_test layout_test.cpp)
target_link_libraries(tui_layout_test PRIVATE navtui_model tui_test_script nav GTest::gtest_main navd_warnings)
gtest_discover_tests(tui_layout_test PROPERTIES LABELS tui)

# docs/tui.md's screenshots, compared (or with NAVTUI_UPDATE_DOCS=1 written) by the test.
add_executable(tui_docs_test docs_test.cpp)
target_link_libraries(tui_docs_test PRIVATE navtui_model tui_test_script GTest::gtest_main navd_warnings)
target_compile_definitions(tui_docs_test PRIVATE DOCS_TUI_MD="${PROJECT_SOURCE_DIR}/docs/tui.md")
gtest_discover_tests(tui_docs_test PROPERTIES LABELS tui)

add_executable(tui_client_test client_test.cpp fake_navd.cpp)
target_link_libraries(tui_client_test PRIVATE navtui_client navtui_options tui_test_script GTest::gtest_main navd_warnings)
gtest_discover_tests(tui_client_test PROPERTIES LABELS tui)

# End to end: the real navtui in tmux panes of 80x24 and 160x48, its replay screens compared with
# the view model's text; writes the screens to ${CMAKE_CURRENT_BINARY_DIR}/screens_*.txt.
add_executable(tui_tmux_test tmux_test.cpp fake_navd.cpp)
target_link_libraries(tui_tmux_test PRIVATE navtui_client navtui_model tui_test_script GTest::gtest_main navd_warnings)
target_compile_definitions(tui_tmux_test PRIVATE
  NAVTUI_PATH="$<TARGET_FILE:navtui>"
  TMUX_PATH="${NAVD_TMUX}"
  SCREENS_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(tui_tmux_test navtui)
gtest_discover_tests(tui_tmux_test PROPERTIES LABELS tui DISCOVERY_TIMEOUT 30)

# End to end against the real system (label e2e): navsim emulate + navd (tests/daemon's e2e
# harness) and navtui in tmux, the calibration walked with keys, navtui and navd restarted.
# Writes screens_system_*.txt; with NAVTUI_UPDATE_DOCS=1 also docs/tui.md's system-captures.
add_executable(tui_system_tmux_test tmux_system_test.cpp)
target_include_directories(tui_system_tmux_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(tui_system_tmux_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main navd_warnings)
target_compile_definitions(tui_system_tmux_test PRIVATE
  NAVTUI_PATH="$<TARGET_FILE:navtui>"
  TMUX_PATH="${NAVD_TMUX}"
  SCREENS_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  DOCS_TUI_MD="${PROJECT_SOURCE_DIR}/docs/tui.md"
  NAVSIM_EXE="$<TARGET_FILE:navsim>"
  NAVD_EXE="$<TARGET_FILE:navd>"
  NAVCTL_EXE="$<TARGET_FILE:navctl>")
add_dependencies(tui_system_tmux_test navtui navsim navd navctl)
gtest_discover_tests(tui_system_tmux_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 300 COST 100)  # ~95 s: started first so the e2e label fits its budget
