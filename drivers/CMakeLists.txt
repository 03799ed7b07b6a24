# One folder per protocol family, each a small library; added once it exists.
foreach(part common nmea dvl depth kvh transport pps tools)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
