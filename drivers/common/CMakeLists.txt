# drivers_common: the shared framer vocabulary (see README.hpp).
add_library(drivers_common STATIC reject_counters.cpp)
target_include_directories(drivers_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(drivers_common PUBLIC cxx_std_20)
target_link_libraries(drivers_common PRIVATE navd_warnings)
