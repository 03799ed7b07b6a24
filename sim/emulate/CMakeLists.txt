# SPDX-License-Identifier: Apache-2.0
# sim_emulate: `navsim emulate`, the simulated vehicle on real transports (ptys, TCP, UDP).
add_library(sim_emulate STATIC
  emulate_options.cpp
  moored_truth.cpp
  playlist.cpp
  pty_port.cpp
  dvl_tcp_server.cpp
  pps_sender.cpp
  navd_config_writer.cpp
  truth_files.cpp
  control_command.cpp
  control_fifo.cpp
  emulator.cpp
  emulate_command.cpp
)
target_include_directories(sim_emulate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_emulate PUBLIC sim CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json util navd_warnings)
