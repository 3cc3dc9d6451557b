# libFuzzer targets of the three file parsers (UAVCOSIM_FUZZ=ON, the "fuzz" preset: clang++-14 with
# -fsanitize=fuzzer,address,undefined): the scenario file (load_scenario), the sweep file (load_sweep,
# plan_sweep) and the users file (read_static_users). Only the parsers' sources are compiled, not libsumo's
# coupling: they are what reads untrusted text, and a small build keeps the fuzz build in CI short.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(SUMO CONFIG PATHS /usr/share/sumo/cmake)

set(cosim_dir ${PROJECT_SOURCE_DIR}/cosim)
add_library(cosim_parsers STATIC
  ${cosim_dir}/src/edit_distance.cpp
  ${cosim_dir}/src/scenario/crowd_keys.cpp
  ${cosim_dir}/src/scenario/initial_placement.cpp
  ${cosim_dir}/src/scenario/overrides.cpp
  ${cosim_dir}/src/scenario/route_overrides.cpp
  ${cosim_dir}/src/scenario/scenario.cpp
  ${cosim_dir}/src/scenario/scenario_keys.cpp
  ${cosim_dir}/src/scenario/sumo_schema.cpp
  ${cosim_dir}/src/sweep/sweep_plan.cpp
  ${cosim_dir}/src/users/static_source.cpp)
target_include_directories(cosim_parsers PUBLIC ${cosim_dir}/include PRIVATE ${cosim_dir}/src)
target_link_libraries(cosim_parsers
  PUBLIC uav nlohmann_json::nlohmann_json
  PRIVATE uavcosim_warnings tomlplusplus::tomlplusplus fmt::fmt pugixml::pugixml ZLIB::ZLIB)
if(SUMO_DIR)
  get_filename_component(uavcosim_sumo_data_dir "${SUMO_DIR}/../data" ABSOLUTE)
  target_compile_definitions(cosim_parsers PRIVATE UAVCOSIM_SUMO_DATA_DIR="${uavcosim_sumo_data_dir}")
endif()

# Seeds: the shipped files of each kind (copied into the build tree: libFuzzer adds what it finds to the
# first corpus folder, and the source tree must stay as it is).
file(GLOB scenario_seeds ${PROJECT_SOURCE_DIR}/routes/*/*.toml ${PROJECT_SOURCE_DIR}/tests/fixtures/*/*.toml)
list(FILTER scenario_seeds EXCLUDE REGEX "\\.sweep\\.toml$")
file(GLOB sweep_seeds ${PROJECT_SOURCE_DIR}/routes/*/*.sweep.toml ${PROJECT_SOURCE_DIR}/tests/fixtures/*/*.sweep.toml)
file(GLOB users_seeds ${PROJECT_SOURCE_DIR}/routes/*/*.users.csv ${PROJECT_SOURCE_DIR}/tests/fixtures/*/*.users.csv)

foreach(target scenario sweep users)
  add_executable(${target}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE cosim_parsers uavcosim_warnings)
  target_compile_definitions(${target}_fuzz PRIVATE UAVCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/${target})
  file(MAKE_DIRECTORY ${seed_dir})
  file(COPY ${${target}_seeds} DESTINATION ${seed_dir})
  # The short run of the test suite: UAVCOSIM_FUZZ_SECONDS (20) per target, a fresh corpus each time
  # (seeds plus what that run finds), the longer one is scripts/fuzz.sh TARGET SECONDS.
  add_test(NAME Fuzz.${target}
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --binary $<TARGET_FILE:${target}_fuzz> ${target} ${UAVCOSIM_FUZZ_SECONDS})
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
