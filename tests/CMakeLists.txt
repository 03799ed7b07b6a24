# Tests mirror the tree: one folder per room.
foreach(room nav drivers sim daemon tui integration fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt" AND NOT room IN_LIST NAVD_SKIP_ROOMS)
    add_subdirectory(${room})
  endif()
endforeach()
