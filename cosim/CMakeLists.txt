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
add_library(cosim STATIC ${cosim_sources})
target_include_directories(cosim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Internal headers are named by their folder under src/ ("sumo/sumo_common.h"); they are not installed or public.
target_include_directories(cosim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cosim
  PUBLIC uav nlohmann_json::nlohmann_json
  PRIVATE uavcosim_warnings SUMO::libsumocpp SUMO::libtracicpp tomlplusplus::tomlplusplus fmt::fmt pugixml::pugixml ZLIB::ZLIB)
# `uavcosim plot` runs the figures' Python script from the source tree (UAVCOSIM_PLOT_SCRIPT overrides it).
target_compile_definitions(cosim PRIVATE
  UAVCOSIM_PLOT_SCRIPT_DEFAULT="${PROJECT_SOURCE_DIR}/cosim/plot/uavcosim_plot.py")

add_executable(uavcosim ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
target_link_libraries(uavcosim PRIVATE cosim CLI11::CLI11 fmt::fmt uavcosim_warnings)
