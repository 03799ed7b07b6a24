# Tests mirror the tree: one folder per room.
foreach(room nav drivers sim daemon tui integration fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
  endif()
endforeach()
