# navdecode: one adapter file per protocol (decode_*.cpp), registered through
# decoders.hpp. New adapters are picked up by the glob; every drivers_*
# library that exists is linked, so adding decode_kvh.cpp needs no edit here.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

file(GLOB NAVDECODE_ADAPTERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/decode_*.cpp")
add_executable(navdecode navdecode_main.cpp decoders.cpp json_nmea.cpp json_dvl.cpp ${NAVDECODE_ADAPTERS})
target_include_directories(navdecode PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(navdecode PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt navd_warnings)
foreach(lib drivers_common drivers_nmea drivers_dvl drivers_depth drivers_kvh)
  if(TARGET ${lib})
    target_link_libraries(navdecode PRIVATE ${lib})
  endif()
endforeach()
