# Benchmarks of the text-protocol parsers (bench/bench_text_protocols.cpp).
if(TARGET drivers_nmea AND TARGET drivers_dvl AND TARGET drivers_depth)
  add_executable(bench_text_protocols ${CMAKE_CURRENT_LIST_DIR}/bench_text_protocols.cpp)
  target_link_libraries(bench_text_protocols PRIVATE drivers_nmea drivers_dvl drivers_depth
    benchmark::benchmark navd_warnings)
endif()
