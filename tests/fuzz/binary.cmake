# SPDX-License-Identifier: Apache-2.0
# Fuzz target for the KVH binary parser. The parser sources are compiled into
# the target so libFuzzer's coverage instrumentation and the sanitizers see them.
set(_kvh_dir ${PROJECT_SOURCE_DIR}/drivers/kvh)
add_executable(fuzz_kvh
  ${CMAKE_CURRENT_LIST_DIR}/fuzz_kvh.cpp
  ${_kvh_dir}/kvh_wire.cpp
  ${_kvh_dir}/kvh_framer.cpp
  ${_kvh_dir}/kvh_convert.cpp
  ${_kvh_dir}/kvh_parser.cpp
  ${_kvh_dir}/kvh_encoder.cpp
  ${PROJECT_SOURCE_DIR}/drivers/common/reject_counters.cpp)
target_include_directories(fuzz_kvh PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_kvh PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_kvh PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_kvh PRIVATE navd_warnings)
