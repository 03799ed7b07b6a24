# The navigation core: Eigen, GeographicLib and the standard library only.
file(GLOB NAV_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(nav STATIC ${NAV_SOURCES})
target_include_directories(nav PUBLIC ${PROJECT_SOURCE_DIR} ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(nav PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES} PRIVATE navd_warnings)
