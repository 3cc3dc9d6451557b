cmake_minimum_required(VERSION 3.25)
project(uavcosim VERSION 0.1.0 LANGUAGES CXX)

# C++20, no compiler extensions, warnings on and treated as errors in our own code.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVCOSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAVCOSIM_BUILD_TESTS "Build the test suite" ON)
option(UAVCOSIM_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(UAVCOSIM_BUILD_COSIM "Build the SUMO co-simulation (needs Debian's sumo package)" ON)
option(UAVCOSIM_PYTHON "Build the \"python\" controller (pybind11 embedding: pybind11-dev, python3-dev, python3-numpy)" ON)
set(UAVCOSIM_CONTROLLERS "" CACHE STRING
  "Folders of user controllers (a ;-list): every .cpp in each is compiled into uavcosim (docs/controllers-user.md)")
# Debian's own interpreter, even when another python3 (pyenv, a venv) comes first on PATH: the embedded
# Python must be the one whose headers, libpython and numpy Debian installed together.
set(UAVCOSIM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter to embed and to run test scripts with")
set(Python3_EXECUTABLE ${UAVCOSIM_PYTHON_EXECUTABLE})
set(Python_EXECUTABLE ${UAVCOSIM_PYTHON_EXECUTABLE})
set(PYTHON_EXECUTABLE ${UAVCOSIM_PYTHON_EXECUTABLE})

# Precompiled headers of the heavy third-party header libraries (gtest, toml++, nlohmann/json, fmt, Eigen)
# for the targets with many translation units: each parsed once per target instead of once per file
# (docs/testing.md gives the build times). Off: every file includes them as written.
option(UAVCOSIM_PCH "Precompile the heavy third-party headers" ON)
# uavcosim_precompile(TARGET HEADER...): TARGET's files start from the precompiled HEADERs.
function(uavcosim_precompile target)
  if(UAVCOSIM_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

add_library(uavcosim_warnings INTERFACE)
target_compile_options(uavcosim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Werror)

if(UAVCOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's -Wmaybe-uninitialized gives false positives inside libstdc++ (std::function in std::regex)
  # once the sanitizers instrument it; the release build keeps the warning.
  target_compile_options(uavcosim_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

# The fuzz build (the "fuzz" preset, fuzz/): every library instrumented for libFuzzer's coverage and the
# sanitizers; only the uav library and the file parsers are built.
option(UAVCOSIM_FUZZ "Build the libFuzzer targets of the file parsers (clang++ only; see docs/testing.md)" OFF)
set(UAVCOSIM_FUZZ_SECONDS 20 CACHE STRING "Seconds per fuzz target in the test suite's short fuzz run")
if(UAVCOSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UAVCOSIM_FUZZ needs clang++ (libFuzzer): use the fuzz preset (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(uav)
if(UAVCOSIM_BUILD_COSIM)
  add_subdirectory(cosim)
endif()

if(UAVCOSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(UAVCOSIM_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
if(UAVCOSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
