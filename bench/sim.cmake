# Simulator benchmark: one TRAJ03 run (truth + sensors + filter), and its parts.
if(TARGET sim AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cpp")
  add_executable(bench_sim ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE sim benchmark::benchmark benchmark::benchmark_main navd_warnings)
endif()
