# The simulation framework (library `sim`) and the `navsim` command.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

set(SIM_CORE_SOURCES
  random.cpp smooth_step.cpp trajectory.cpp builtin_trajectories.cpp waves.cpp truth.cpp
  ideal_imu.cpp imu_model.cpp aiding_models.cpp scenario.cpp sensor_streams.cpp export_csv.cpp
  cli_options.cpp wire_export.cpp)
# run/montecarlo need nav::Navigator (nav/navigator.cpp); added once the core provides it.
if(EXISTS "${PROJECT_SOURCE_DIR}/nav/calibration_manager.hpp" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/commands.cpp")
  list(APPEND SIM_CORE_SOURCES run.cpp montecarlo.cpp commands.cpp paper_reports.cpp)
  set(SIM_HAS_RUN ON)
endif()
list(TRANSFORM SIM_CORE_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(_existing "")
foreach(f ${SIM_CORE_SOURCES})
  if(EXISTS ${f})
    list(APPEND _existing ${f})
  endif()
endforeach()
add_library(sim STATIC ${_existing})
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC nav tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11
                      Threads::Threads PRIVATE navd_warnings)
# `navsim export --wire` (wire_export.cpp) writes with the drivers' encoders.
target_link_libraries(sim PUBLIC drivers_kvh drivers_nmea drivers_dvl drivers_depth)
if(SIM_HAS_RUN)
  target_compile_definitions(sim PUBLIC NAVSIM_HAS_RUN=1 PRIVATE NAVD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/sim")
endif()

add_executable(navsim ${CMAKE_CURRENT_SOURCE_DIR}/navsim_main.cpp)
target_link_libraries(navsim PRIVATE sim CLI11::CLI11 navd_warnings)
