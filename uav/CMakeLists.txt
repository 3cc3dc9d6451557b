# The swarm library: Eigen only, no SUMO.
file(GLOB_RECURSE uav_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(uav STATIC ${uav_sources})
add_library(uavcosim::uav ALIAS uav)
target_include_directories(uav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uav PUBLIC Eigen3::Eigen Threads::Threads PRIVATE uavcosim_warnings)
# The interference sum's and the qos repulsion's inner loops: without errno semantics GCC vectorises
# their square roots (received_power_sum.cpp and repulsion_kernel.cpp say why this changes no result).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/received_power_sum.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/controllers/repulsion_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>")
