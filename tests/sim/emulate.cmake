# SPDX-License-Identifier: Apache-2.0
# `navsim emulate` (sim/emulate/): the emulated vehicle on ptys, TCP and UDP.
add_executable(sim_emulate_test ${CMAKE_CURRENT_LIST_DIR}/emulate_test.cpp)
target_link_libraries(sim_emulate_test PRIVATE sim_emulate navd_config GTest::gtest_main navd_warnings)
target_compile_definitions(sim_emulate_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>")
add_dependencies(sim_emulate_test navsim)
gtest_discover_tests(sim_emulate_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS sim)

# The emulator's fault injection (DIR/control): the grammar, the parts in process, and a running emulator.
add_executable(sim_emulate_faults_test ${CMAKE_CURRENT_LIST_DIR}/emulate_faults_test.cpp)
target_link_libraries(sim_emulate_faults_test PRIVATE sim_emulate navd_config GTest::gtest_main navd_warnings)
target_compile_definitions(sim_emulate_faults_test PRIVATE NAVSIM_EXE="$<TARGET_FILE:navsim>")
add_dependencies(sim_emulate_faults_test navsim)
gtest_discover_tests(sim_emulate_faults_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS sim)
