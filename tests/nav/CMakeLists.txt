# SPDX-License-Identifier: Apache-2.0
# Navigation-core tests (label nav): strapdown, error model and Jacobians, filter, calibration
# manager, chi-square gate, allocations, alignment. One program per file.
foreach(t strapdown_test local_gravity_test increment_corrections_test imu_sample_check_test jacobian_test covariance_test filter_test calibration_manager_test chi_square_test allocation_test predicted_drift_test
        seawater_test dive_test noise_scale_test
        navigator_alignment_test alignment_test usbl_test surface_test update_reuse_test navigator_state_test)
  add_executable(nav_${t} ${t}.cpp)
  target_link_libraries(nav_${t} PRIVATE nav GTest::gtest_main navd_warnings)
  gtest_discover_tests(nav_${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS nav)
endforeach()
target_link_libraries(nav_allocation_test PRIVATE navd_counting_new)
