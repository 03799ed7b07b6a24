add_executable(bench_nav ${CMAKE_CURRENT_LIST_DIR}/bench_nav.cpp)
target_include_directories(bench_nav PRIVATE ${PROJECT_SOURCE_DIR}/tests/nav)
target_link_libraries(bench_nav PRIVATE nav benchmark::benchmark navd_warnings)
