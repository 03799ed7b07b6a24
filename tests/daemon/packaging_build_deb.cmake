# SPDX-License-Identifier: Apache-2.0
# CTest script: build the .deb with CPack from a built tree (cmake -P).
#   -DCPACK=<cpack> -DCPACK_CONFIG=<build>/CPackConfig.cmake -DPACKAGE_DIR=<build>/package
foreach(v CPACK CPACK_CONFIG PACKAGE_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "packaging_build_deb: -D${v}= is required")
  endif()
endforeach()

# A stale package from an earlier run must not pass for this one.
file(GLOB old_debs ${PACKAGE_DIR}/navd_*.deb)
if(old_debs)
  file(REMOVE ${old_debs})
endif()

execute_process(COMMAND ${CPACK} --config ${CPACK_CONFIG} -G DEB
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed (${rc}):\n${out}\n${err}")
endif()

file(GLOB debs ${PACKAGE_DIR}/navd_*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one navd_*.deb in ${PACKAGE_DIR}, found ${n}: ${debs}\n${out}")
endif()
message(STATUS "built ${debs}")
