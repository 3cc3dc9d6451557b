# The swarm library: Eigen only, no SUMO.
file(GLOB_RECURSE uav_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(uav STATIC ${uav_sources})
add_library(uavcosim::uav ALIAS uav)
target_include_directories(uav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uav PUBLIC Eigen3::Eigen Threads::Threads PRIVATE uavcosim_warnings)
# The interference sum's and the qos repulsion's inner loops are built for baseline x86-64 and for AVX2
# (src/cpu_dispatch.h): -ffp-contract=off keeps any a·b + c of theirs from becoming a fused multiply-add
# in a build whose target has FMA, so that every build gives the same bits.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/received_power_sum.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")
# Without errno semantics GCC vectorises the repulsion's square roots (repulsion_kernel.cpp says why this
# changes no result).
# The repulsion's loop also selects each term by the set's comparisons: without -fno-trapping-math GCC
# will not compute a division whose result it may discard (it could raise a floating-point exception,
# which nothing here traps), and leaves the loop scalar. Neither option changes a value: no contraction
# or reassociation, and the baseline x86-64 has no FMA to contract into.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/controllers/repulsion_kernel.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno;-fno-trapping-math;-ffp-contract=off>")
