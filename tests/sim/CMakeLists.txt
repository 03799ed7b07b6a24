# Each part of this room registers its tests in its own *.cmake file here.
file(GLOB _parts "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
list(SORT _parts)
foreach(f ${_parts})
  include(${f})
endforeach()
