# SPDX-License-Identifier: Apache-2.0
# Raw-data recorder and log reader (.navlog), and the calibration store (calibration.toml).
add_library(navd_record STATIC
  log_format.cpp
  log_naming.cpp
  log_reader.cpp
  recorder.cpp
  async_recorder.cpp
  calibration_saver.cpp
  calibration_toml.cpp
  calibration_store.cpp
  calibration_checkpoint.cpp
  durable_file.cpp
  checkpoint_writer.cpp
  history_update.cpp)
target_include_directories(navd_record PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navd_record
  PUBLIC nav navd_protocol Boost::boost Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus navd_warnings)
