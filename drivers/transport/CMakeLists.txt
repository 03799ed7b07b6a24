# SPDX-License-Identifier: Apache-2.0
# Boost.Asio byte transports: serial port, TCP client, UDP receiver.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(drivers_transport STATIC
  rate_limited_log.cpp
  serial_port_opener.cpp
  serial_transport.cpp
  tcp_client_transport.cpp
  udp_receiver_transport.cpp)
target_include_directories(drivers_transport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drivers_transport PUBLIC drivers_common Boost::boost Threads::Threads PRIVATE navd_warnings)
