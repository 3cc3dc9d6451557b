# The SUMO co-simulation: libsumo coupling (and libtraci to a sumo-gui for --gui), scenario loading, recorders, the CLI.
# src/ has a folder per part: sumo/ (the SUMO sources and the sumo-gui live view), users/ (fixed users, persons to
# users), scenario/ (loading a scenario file), run/ (the loop, its outputs and statistics), sweep/, cli/.
# src/sumo/sumo_coupling.inc is the SUMO side, compiled by libsumo_source.cpp and libtraci_source.cpp (not by itself).
find_package(SUMO REQUIRED CONFIG PATHS /usr/share/sumo/cmake)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
# Crowd keys edit SUMO's route files: pugixml keeps the rest of a document as it is; zlib reads .gz files.
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)

file(GLOB_RECURSE cosim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER cosim_sources EXCLUDE REGEX ".*/main\\.cpp$")
# Controllers in src/controllers/ register themselves: they are OBJECT libraries of their own (below).
list(FILTER cosim_sources EXCLUDE REGEX ".*/src/controllers/.*")
# Which build a binary is (summary.json's build_id, docs/outputs.md): the version and git state, written at
# every build into a generated .cpp that changes, and so recompiles and relinks, only when they do.
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(cosim_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_info_cpp} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_cpp}
  VERBATIM)
add_library(cosim STATIC ${cosim_sources} ${build_info_cpp})
# The build id hashes the running executable at every start. Instrumented by the sanitizers, that SHA-256
# of the sanitizer build's binary took 4 s of every process start (93 % of a `--version`), and the tests
# start the binary hundreds of times; the hash is plain arithmetic on a buffer, tested in the release build.
if(UAVCOSIM_SANITIZE)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/build_id.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all")
endif()
# (build_id.cpp's own options would not match the precompiled header's, and it needs none of them.)
uavcosim_precompile(cosim <toml++/toml.h> <nlohmann/json.hpp> <fmt/format.h> <Eigen/Core> <string> <vector>)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/build_id.cpp ${build_info_cpp} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
add_dependencies(cosim cosim_build_info)
target_include_directories(cosim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Internal headers are named by their folder under src/ ("sumo/sumo_common.h"); they are not installed or public.
target_include_directories(cosim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cosim
  PUBLIC uav nlohmann_json::nlohmann_json
  PRIVATE uavcosim_warnings SUMO::libsumocpp SUMO::libtracicpp tomlplusplus::tomlplusplus fmt::fmt pugixml::pugixml ZLIB::ZLIB)
# `uavcosim plot` runs the figures' Python script from the source tree (UAVCOSIM_PLOT_SCRIPT overrides it).
# Crowd keys are checked against SUMO's XML schemas, found next to the SUMO CMake config this build used
# (SUMO_HOME is not always set: Debian's package does not set it).
get_filename_component(uavcosim_sumo_data_dir "${SUMO_DIR}/../data" ABSOLUTE)
target_compile_definitions(cosim PRIVATE
  UAVCOSIM_PLOT_SCRIPT_DEFAULT="${PROJECT_SOURCE_DIR}/cosim/plot/uavcosim_plot.py"
  UAVCOSIM_SUMO_DATA_DIR="${uavcosim_sumo_data_dir}")

# Controllers that register themselves when the program starts (UAVCOSIM_REGISTER_CONTROLLER) are OBJECT
# libraries linked straight into each program: a static library's member that nothing refers to would be
# dropped by the linker, and its registration with it. The list is a global property, so that the test
# binary (tests/CMakeLists.txt) links the same ones.
set(controller_libraries)

# The "python" controller (src/controllers/python_controller.cpp): a class in a Python module flies the swarm.
if(UAVCOSIM_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
  find_package(pybind11 CONFIG REQUIRED)
  add_library(cosim_python_controller OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/src/controllers/python_controller.cpp)
  target_link_libraries(cosim_python_controller PUBLIC uav pybind11::embed PRIVATE uavcosim_warnings)
  list(APPEND controller_libraries cosim_python_controller)
endif()

# A user's controllers: every .cpp of every folder of UAVCOSIM_CONTROLLERS (relative folders: to the source
# tree). No project file is edited to add one; re-run cmake after adding a file to a folder already listed
# (CONFIGURE_DEPENDS notices it at the next build).
set(user_controller_sources)
foreach(folder IN LISTS UAVCOSIM_CONTROLLERS)
  get_filename_component(folder_abs "${folder}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${folder_abs}")
    message(FATAL_ERROR "UAVCOSIM_CONTROLLERS: ${folder} is not a folder")
  endif()
  file(GLOB folder_sources CONFIGURE_DEPENDS "${folder_abs}/*.cpp")
  if(NOT folder_sources)
    message(WARNING "UAVCOSIM_CONTROLLERS: ${folder} holds no .cpp file")
  endif()
  list(APPEND user_controller_sources ${folder_sources})
endforeach()
if(user_controller_sources)
  message(STATUS "uavcosim: user controllers: ${user_controller_sources}")
  add_library(uavcosim_user_controllers OBJECT ${user_controller_sources})
  # The same warnings-as-errors as the project's own code: CI compiles the shipped example with them.
  target_link_libraries(uavcosim_user_controllers PUBLIC uav PRIVATE uavcosim_warnings)
  list(APPEND controller_libraries uavcosim_user_controllers)
endif()
set_property(GLOBAL PROPERTY UAVCOSIM_CONTROLLER_LIBRARIES ${controller_libraries})

add_executable(uavcosim ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
target_link_libraries(uavcosim PRIVATE cosim ${controller_libraries} CLI11::CLI11 fmt::fmt uavcosim_warnings)

