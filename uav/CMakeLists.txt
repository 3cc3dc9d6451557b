# The swarm library: Eigen only, no SUMO.
file(GLOB_RECURSE uav_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(uav STATIC ${uav_sources})
add_library(uavcosim::uav ALIAS uav)
target_include_directories(uav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uav PUBLIC Eigen3::Eigen Threads::Threads PRIVATE uavcosim_warnings)
