#pragma once
// Hot kernels built twice, for baseline x86-64 (SSE2, 2 doubles a vector) and for AVX2 (4 a vector), the
// one to run picked once per process from the CPU. Why: the default build must stay portable (no -march
// in it), yet the kernels' vectorised loops (the interference sum's bins and places, the repulsion's square
// roots and divisions) do twice the work per instruction with AVX2 (docs/performance.md has the figures).
//
// Both builds give the same bits: a kernel's source is the same, integer operations are exact, square root,
// division, multiplication, addition and subtraction are correctly rounded IEEE 754 operations at every
// vector width, the order of every sum is the source's, and neither build may contract a·b + c into a fused
// multiply-add (AVX2 does not imply FMA, and the kernels' files are compiled with -ffp-contract=off).
// tests/uav/cpu_dispatch_test.cpp compares the two builds' outputs bit for bit.

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define UAV_AVX2_BUILD 1
// On a function: compile it, and everything inlined into it (flatten), for AVX2.
#define UAV_TARGET_AVX2 __attribute__((target("avx2"), flatten))
// On a function: the baseline build of a kernel, with its body inlined as in the AVX2 build.
#define UAV_TARGET_BASELINE __attribute__((flatten))
#else
#define UAV_AVX2_BUILD 0
#define UAV_TARGET_AVX2
#define UAV_TARGET_BASELINE
#endif

namespace uav::detail {

/// The instruction sets the kernels are built for.
enum class Isa { baseline, avx2 };

/// Whether this CPU (and this build) can run `isa`'s kernels.
[[nodiscard]] inline bool isa_available(Isa isa) {
  if (isa == Isa::baseline) return true;
#if UAV_AVX2_BUILD
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
#else
  return false;
#endif
}

/// The fastest instruction set this CPU runs, decided once per process.
[[nodiscard]] inline Isa best_isa() {
  static const Isa best = isa_available(Isa::avx2) ? Isa::avx2 : Isa::baseline;
  return best;
}

}  // namespace uav::detail
