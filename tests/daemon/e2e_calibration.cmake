# SPDX-License-Identifier: Apache-2.0
# e2e tests of the calibration through the daemon and of navd's crash safety (label e2e):
# emulator + navd + navctl as separate processes; the stored calibration is read with navd's
# own loader (navd_record).
set(NAVD_E2E_CALIBRATION_TESTS calibration crash validation resume)
# COST: wall seconds measured on the 2-core machine, so that `ctest -j2` starts the longest
# first even without a CTestCostData.txt of earlier runs (as in e2e.cmake).
set(NAVD_E2E_COST_calibration 90)
set(NAVD_E2E_COST_crash 30)
set(NAVD_E2E_COST_validation 240)
set(NAVD_E2E_COST_resume 120)
foreach(t IN LISTS NAVD_E2E_CALIBRATION_TESTS)
  add_executable(daemon_e2e_${t}_test "${CMAKE_CURRENT_LIST_DIR}/e2e_${t}_test.cpp")
  target_link_libraries(daemon_e2e_${t}_test PRIVATE navd_record nlohmann_json::nlohmann_json GTest::gtest_main
                        navd_warnings)
  target_compile_definitions(daemon_e2e_${t}_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>"
                             NAVD_EXE="$<TARGET_FILE:navd>" NAVCTL_EXE="$<TARGET_FILE:navctl>")
  add_dependencies(daemon_e2e_${t}_test navsim navd navctl)
  gtest_discover_tests(daemon_e2e_${t}_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 600
                       COST ${NAVD_E2E_COST_${t}})
endforeach()
