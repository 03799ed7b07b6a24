# SPDX-License-Identifier: Apache-2.0
# sim_emulate: `navsim emulate`, the simulated vehicle on real transports (ptys, TCP, UDP).
add_library(sim_emulate STATIC
  emulate_options.cpp
  moored_truth.cpp
  playlist.cpp
  pty_port.cpp
  dvl_tcp_server.cpp
  pps_sender.cpp
  dive_wire.cpp
  udp_sender.cpp
  navd_config_writer.cpp
  truth_files.cpp
  control_command.cpp
  control_fifo.cpp
  sim_clock.cpp
  fault_injector.cpp
  emulator.cpp
  emulate_command.cpp
)
target_include_directories(sim_emulate PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The default vehicle, compiled in from the shipped scenario (re-configured when it changes).
set(NAVSIM_REALISTIC_SCENARIO ${PROJECT_SOURCE_DIR}/config/sim/realistic.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${NAVSIM_REALISTIC_SCENARIO})
file(READ ${NAVSIM_REALISTIC_SCENARIO} NAVSIM_REALISTIC_TOML)
configure_file(realistic_vehicle.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/emulate/realistic_vehicle.hpp @ONLY)
target_link_libraries(sim_emulate PUBLIC sim CLI11::CLI11 PRIVATE drivers_usbl drivers_sound_velocity nlohmann_json::nlohmann_json util navd_warnings)
