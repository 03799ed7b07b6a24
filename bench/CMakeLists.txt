# One benchmark program per room, each in its own file set.
file(GLOB _bench_cmake "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(f ${_bench_cmake})
  include(${f})
endforeach()
