file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  add_executable(uav_bench ${bench_sources})
  target_link_libraries(uav_bench PRIVATE uav benchmark::benchmark_main uavcosim_warnings)
endif()

# A packed group's recovery under the constraint filter alone (packed_recovery.cpp, docs/model.md): not
# timed, the figures of "A packed group that starts inside d".
add_executable(packed_recovery ${CMAKE_CURRENT_SOURCE_DIR}/packed_recovery.cpp)
target_link_libraries(packed_recovery PRIVATE uav uavcosim_warnings)
# The packed swarm of the constraint filter's tests (tests/fixtures/packed_swarm.h): the same geometry.
target_include_directories(packed_recovery PRIVATE ${PROJECT_SOURCE_DIR}/tests/fixtures)

# The libsumo floor (sumo_floor.cpp): a bare loop that steps a .sumocfg and reads every person, for
# scripts/bench-cosim.py. Only where the co-simulation (and so SUMO) is built.
if(UAVCOSIM_BUILD_COSIM)
  find_package(SUMO REQUIRED CONFIG PATHS /usr/share/sumo/cmake)
  add_executable(sumo_floor ${CMAKE_CURRENT_SOURCE_DIR}/sumo_floor.cpp)
  target_link_libraries(sumo_floor PRIVATE SUMO::libsumocpp)
  # How far the anticipation's predictions land from the truth (prediction_error.cpp,
  # scripts/prediction-error.sh): the co-simulation's own person sources, no swarm.
  add_executable(prediction_error ${CMAKE_CURRENT_SOURCE_DIR}/prediction_error.cpp)
  target_link_libraries(prediction_error PRIVATE cosim uavcosim_warnings)
endif()
