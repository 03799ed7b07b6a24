# SPDX-License-Identifier: Apache-2.0
# navd, the on-board daemon: one library per job, the navd and navctl programs.
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_subdirectory(config)   # TOML -> DaemonConfig (options.hpp), --check-config
add_subdirectory(clock)    # IMU sample clock, UTC <-> monotonic (PPS + GNSS time)
add_subdirectory(bridge)   # drivers:: message -> nav:: measurement, one per protocol
add_subdirectory(record)   # raw-data recorder, log reader, calibration store
add_subdirectory(output)   # NMEA composer and sinks (UDP, TCP server, serial)
add_subdirectory(control)  # control socket server, telemetry builder
add_subdirectory(log)      # journald-friendly logging, rate-limited repeats
add_subdirectory(notify)   # sd_notify: READY, STATUS, WATCHDOG
add_subdirectory(core)     # queues, snapshot, nav engine + thread, sensor channels
add_subdirectory(app)      # navd main and replay
add_subdirectory(navctl)   # navctl, the command-line client
