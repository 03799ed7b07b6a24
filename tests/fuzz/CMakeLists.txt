# libFuzzer targets, built only with -DNAVD_BUILD_FUZZ=ON and clang (scripts/fuzz-smoke.sh).
if(NAVD_BUILD_FUZZ)
  file(GLOB _parts "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
  list(SORT _parts)
  foreach(f ${_parts})
    include(${f})
  endforeach()
endif()
