# SPDX-License-Identifier: Apache-2.0
# CTest script: `systemd-analyze verify` on navd.service must print nothing, and the offline
# security exposure must stay at or below 2.0 (docs/daemon.md). The unit names
# /usr/bin/navd, which need not be installed on the build machine: verify a copy whose
# ExecStart= points at the navd just built; every other line is checked as shipped.
#   -DUNIT=<src>/systemd/navd.service -DNAVD_BINARY=<built navd> -DWORK_DIR=<scratch dir>
foreach(v UNIT NAVD_BINARY WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "packaging_verify_unit: -D${v}= is required")
  endif()
endforeach()
find_program(SYSTEMD_ANALYZE systemd-analyze)
if(NOT SYSTEMD_ANALYZE)
  message(STATUS "SKIPPED: systemd-analyze not installed; the unit was not verified")
  return()
endif()

file(READ ${UNIT} unit)
string(REPLACE "ExecStart=/usr/bin/navd " "ExecStart=${NAVD_BINARY} " copy "${unit}")
if(copy STREQUAL unit)
  message(FATAL_ERROR "${UNIT}: no 'ExecStart=/usr/bin/navd ' line to check")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(WRITE ${WORK_DIR}/navd.service "${copy}")

execute_process(COMMAND ${SYSTEMD_ANALYZE} verify ${WORK_DIR}/navd.service
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "systemd-analyze verify ${UNIT} (ExecStart=${NAVD_BINARY}) failed (${rc}):\n${out}${err}")
endif()

execute_process(COMMAND ${SYSTEMD_ANALYZE} security --offline=yes --no-pager ${WORK_DIR}/navd.service
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${WORK_DIR})
if(NOT out MATCHES "Overall exposure level for navd.service: ([0-9]+)\\.([0-9])")
  if(err MATCHES "offline")
    message(STATUS "SKIPPED: this systemd-analyze has no --offline security scoring; verify passed")
    return()
  endif()
  message(FATAL_ERROR "systemd-analyze security printed no exposure level (${rc}):\n${out}${err}")
endif()
set(tenths "${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
if(tenths GREATER 20)
  message(FATAL_ERROR "navd.service exposure ${CMAKE_MATCH_1}.${CMAKE_MATCH_2} > 2.0:\n${out}")
endif()
message(STATUS "navd.service verified; exposure ${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
