# SPDX-License-Identifier: Apache-2.0
# Simulator tests (sim/): one program per file.
foreach(t strapdown_reproduction_test trajectory_test sensor_noise_test scenario_test export_test run_test
        wire_export_test montecarlo_report_test montecarlo_shard_test
        mission_test mission_sensors_test eight_survey_eight_test)
  add_executable(sim_${t} ${CMAKE_CURRENT_LIST_DIR}/${t}.cpp)
  target_link_libraries(sim_${t} PRIVATE sim GTest::gtest_main navd_warnings)
  target_compile_definitions(sim_${t} PRIVATE NAVD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             NAVSIM_EXE="$<TARGET_FILE:navsim>")
  add_dependencies(sim_${t} navsim)  # export/run/montecarlo tests call the command
  gtest_discover_tests(sim_${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS sim)
endforeach()
# wire_export_test also decodes the --wire files with navdecode.
target_compile_definitions(sim_wire_export_test PRIVATE NAVDECODE_EXE="$<TARGET_FILE:navdecode>")
add_dependencies(sim_wire_export_test navdecode)
