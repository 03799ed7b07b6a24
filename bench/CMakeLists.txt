# SPDX-License-Identifier: Apache-2.0
# One benchmark program per room, each listed.
add_executable(bench_nav bench_nav.cpp)
target_include_directories(bench_nav PRIVATE ${PROJECT_SOURCE_DIR}/tests/nav)
target_link_libraries(bench_nav PRIVATE nav benchmark::benchmark navd_warnings)

# Throughput of the binary protocol parsers (KVH 1750/1775).
add_executable(bench_kvh bench_kvh.cpp)
target_link_libraries(bench_kvh PRIVATE drivers_kvh benchmark::benchmark navd_warnings)

# The text-protocol parsers.
add_executable(bench_text_protocols bench_text_protocols.cpp)
target_link_libraries(bench_text_protocols PRIVATE drivers_nmea drivers_dvl drivers_depth benchmark::benchmark
                      navd_warnings)

# The simulator: one TRAJ03 run (truth + sensors + filter), and its parts.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE sim benchmark::benchmark benchmark::benchmark_main navd_warnings)

# The daemon's per-sample path: bytes -> channel (parser, clock, bridge) -> engine -> NMEA.
# The tests' one counting operator new, compiled in (the bench builds without the tests too).
add_executable(bench_daemon bench_daemon.cpp ${PROJECT_SOURCE_DIR}/tests/common/counting_new.cpp)
target_include_directories(bench_daemon PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
target_link_libraries(bench_daemon PRIVATE navd_app sim benchmark::benchmark navd_warnings)
# It replaces the global operator new/delete to count allocations (malloc/free underneath); GCC 12
# then sees free() on "operator new" memory and warns, although the pair is ours and matched.
target_compile_options(bench_daemon PRIVATE -Wno-mismatched-new-delete)

# The I/O thread's share of a calibration checkpoint with 4 h of the plots' history.
add_executable(bench_checkpoint bench_checkpoint.cpp)
target_link_libraries(bench_checkpoint PRIVATE navd_app benchmark::benchmark navd_warnings)
