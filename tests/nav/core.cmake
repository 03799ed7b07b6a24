# Navigation-core tests (strapdown, error model, measurement models, filter, calibration).
foreach(t strapdown_test jacobian_test filter_test calibration_manager_test chi_square_test allocation_test navigator_alignment_test)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp")
    add_executable(nav_${t} ${t}.cpp)
    target_link_libraries(nav_${t} PRIVATE nav GTest::gtest_main navd_warnings)
    gtest_discover_tests(nav_${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()
