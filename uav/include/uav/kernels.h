#pragma once
// Which build of the hot kernels a process runs. The interference sums (radio.h) and the qos repulsion
// terms are built for baseline x86-64, AVX2 and AVX-512 and give the same bits in every build
// (docs/performance.md); the fastest the CPU runs is used, unless the environment variable UAVCOSIM_ISA
// caps it.

#include <string>
#include <vector>

namespace uav {

/// The build of the hot kernels this process runs: "baseline" (x86-64, SSE2), "avx2" or "avx512". It is
/// the fastest this CPU runs, at or below UAVCOSIM_ISA when that is set ("baseline", "avx2" or "avx512":
/// a cap, for timing the builds against each other, or for a CPU that slows its clock under AVX-512).
/// Decided on the first call (or the first kernel run) and kept for the process. Throws
/// std::invalid_argument naming UAVCOSIM_ISA when it holds anything else.
[[nodiscard]] const char* kernel_isa();

/// Every build this CPU can run, baseline first (whatever UAVCOSIM_ISA says).
[[nodiscard]] std::vector<std::string> kernel_isas_available();

}  // namespace uav
