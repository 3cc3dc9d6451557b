#pragma once
// What the build wrote into its generated build_info.cpp (cosim/cmake/build_info.cmake); read through
// cosim/build_id.h.

namespace cosim::detail {
extern const char* const build_version;  // the CMake project version, e.g. "0.1.0"
extern const char* const build_commit;   // git HEAD at build time, or "unknown" outside a git checkout
extern const bool build_modified;        // tracked files differed from HEAD at build time
}  // namespace cosim::detail
