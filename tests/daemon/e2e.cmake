# SPDX-License-Identifier: Apache-2.0
# navd end to end: the replay of a recording built from the simulator's wire bytes (label daemon),
# and the whole system on real transports (label e2e).
add_executable(daemon_replay_test "${CMAKE_CURRENT_LIST_DIR}/replay_test.cpp")
target_link_libraries(daemon_replay_test PRIVATE navd_app navd_record nlohmann_json::nlohmann_json GTest::gtest_main navd_warnings)
target_compile_definitions(daemon_replay_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>" NAVD_EXE="$<TARGET_FILE:navd>")
add_dependencies(daemon_replay_test navsim navd)
gtest_discover_tests(daemon_replay_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS daemon TIMEOUT 600)

# The e2e tests: emulator + navd + navctl (and gpsd's clients) as separate processes.
set(NAVD_E2E_TESTS alignment nmea signals gnss_outage garbage faults load mission)
set(NAVD_E2E_TIMEOUT_load 600)  # speed 1: ~60 s to align, 60 s of load
set(NAVD_E2E_TIMEOUT_mission 1200)  # ~7000 s simulated at 25x
# COST: wall seconds of one test of the executable measured on the 2-core machine, so that
# `ctest -j2` starts the longest first even without a CTestCostData.txt of earlier runs.
set(NAVD_E2E_COST_alignment 40)
set(NAVD_E2E_COST_nmea 10)
set(NAVD_E2E_COST_signals 5)
set(NAVD_E2E_COST_gnss_outage 33)
set(NAVD_E2E_COST_garbage 8)
set(NAVD_E2E_COST_faults 30)
set(NAVD_E2E_COST_load 120)
set(NAVD_E2E_COST_mission 320)
foreach(t IN LISTS NAVD_E2E_TESTS)
  add_executable(daemon_e2e_${t}_test "${CMAKE_CURRENT_LIST_DIR}/e2e_${t}_test.cpp")
  target_link_libraries(daemon_e2e_${t}_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main navd_warnings)
  target_compile_definitions(daemon_e2e_${t}_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>"
                             NAVD_EXE="$<TARGET_FILE:navd>" NAVCTL_EXE="$<TARGET_FILE:navctl>"
                             NAVD_MISSION_SCENARIO="${PROJECT_SOURCE_DIR}/config/sim/mission.toml")
  add_dependencies(daemon_e2e_${t}_test navsim navd navctl)
  if(NOT DEFINED NAVD_E2E_TIMEOUT_${t})
    set(NAVD_E2E_TIMEOUT_${t} 240)
  endif()
  gtest_discover_tests(daemon_e2e_${t}_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT ${NAVD_E2E_TIMEOUT_${t}}
                       COST ${NAVD_E2E_COST_${t}})
endforeach()

# The emulator's serial port, in process (no emulator run needed).
add_executable(daemon_e2e_pty_port_test "${CMAKE_CURRENT_LIST_DIR}/e2e_pty_port_test.cpp")
target_link_libraries(daemon_e2e_pty_port_test PRIVATE sim_emulate GTest::gtest_main navd_warnings)
gtest_discover_tests(daemon_e2e_pty_port_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 60)

add_executable(daemon_replay_checkpoint_test "${CMAKE_CURRENT_LIST_DIR}/replay_checkpoint_test.cpp")
target_link_libraries(daemon_replay_checkpoint_test PRIVATE navd_app navd_record nlohmann_json::nlohmann_json GTest::gtest_main navd_warnings)
target_compile_definitions(daemon_replay_checkpoint_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>" NAVD_EXE="$<TARGET_FILE:navd>")
add_dependencies(daemon_replay_checkpoint_test navsim navd)
gtest_discover_tests(daemon_replay_checkpoint_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS daemon TIMEOUT 600)
add_executable(daemon_replay_exact_checkpoint_test "${CMAKE_CURRENT_LIST_DIR}/replay_exact_checkpoint_test.cpp")
target_link_libraries(daemon_replay_exact_checkpoint_test PRIVATE navd_app navd_record nlohmann_json::nlohmann_json GTest::gtest_main navd_warnings)
target_compile_definitions(daemon_replay_exact_checkpoint_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>" NAVD_EXE="$<TARGET_FILE:navd>"
                           NAVPOST_EXE="$<TARGET_FILE:navpost>")
add_dependencies(daemon_replay_exact_checkpoint_test navsim navd navpost)
gtest_discover_tests(daemon_replay_exact_checkpoint_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS daemon TIMEOUT 600)
