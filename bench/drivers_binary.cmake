# Throughput of the binary protocol parsers (KVH 1750/1775).
if(TARGET drivers_kvh)
  add_executable(bench_kvh ${CMAKE_CURRENT_LIST_DIR}/bench_kvh.cpp)
  target_link_libraries(bench_kvh PRIVATE drivers_kvh benchmark::benchmark navd_warnings)
endif()
