#pragma once
// Hot kernels built three times, for baseline x86-64 (SSE2, 2 doubles a vector), for AVX2 (4 a vector) and
// for AVX-512 (F, VL and DQ: 8 a vector, and twice the vector registers), the one to run picked once per
// process from the CPU. Why: the default build must stay portable (no -march in it), yet the kernels'
// vectorised loops (the interference sum's bins and places, the repulsion's square roots and divisions) do
// twice the work per instruction with AVX2, and AVX-512 takes another 10–20 % off them where the CPU has it
// (docs/performance.md has the figures).
//
// Every build gives the same bits: a kernel's source is the same, integer operations are exact, square root,
// division, multiplication, addition and subtraction are correctly rounded IEEE 754 operations at every
// vector width, the order of every sum is the source's, and no build may contract a·b + c into a fused
// multiply-add (AVX-512 implies FMA, AVX2 does not; the kernels' files are compiled with -ffp-contract=off,
// and none calls std::fma), nor replace a division or a square root by an approximation (GCC does so only
// under -ffast-math or -mrecip, which the project never sets).
// tests/uav/cpu_dispatch_test.cpp compares the builds' outputs bit for bit.

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define UAV_AVX2_BUILD 1
// On a function: compile it, and everything inlined into it (flatten), for AVX2.
#define UAV_TARGET_AVX2 __attribute__((target("avx2"), flatten))
// On a function: compile it, and everything inlined into it, for AVX-512 F, VL and DQ.
#define UAV_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq"), flatten))
// On a function: the baseline build of a kernel, with its body inlined as in the other builds.
#define UAV_TARGET_BASELINE __attribute__((flatten))
#else
#define UAV_AVX2_BUILD 0
#define UAV_TARGET_AVX2
#define UAV_TARGET_AVX512
#define UAV_TARGET_BASELINE
#endif

#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace uav::detail {

/// The instruction sets the kernels are built for.
enum class Isa { baseline, avx2, avx512 };

/// Every build, narrowest first: the one list the functions below walk.
inline constexpr Isa kIsas[] = {Isa::baseline, Isa::avx2, Isa::avx512};

/// Whether this CPU (and this build) can run `isa`'s kernels.
[[nodiscard]] inline bool isa_available(Isa isa) {
  if (isa == Isa::baseline) return true;
#if UAV_AVX2_BUILD
  __builtin_cpu_init();
  if (isa == Isa::avx2) return __builtin_cpu_supports("avx2") != 0;
  return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0 &&
         __builtin_cpu_supports("avx512dq") != 0;
#else
  return false;
#endif
}

/// `isa` as UAVCOSIM_ISA spells it.
[[nodiscard]] inline const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::avx512: return "avx512";
    case Isa::avx2: return "avx2";
    case Isa::baseline: break;
  }
  return "baseline";
}

/// The highest build UAVCOSIM_ISA = `value` lets the kernels use: "baseline", "avx2" or "avx512"; null or
/// empty, no cap (avx512). Throws std::invalid_argument naming UAVCOSIM_ISA for anything else.
[[nodiscard]] inline Isa parse_isa_cap(const char* value) {
  if (value == nullptr || *value == '\0') return Isa::avx512;
  const std::string_view text(value);
  for (const Isa isa : kIsas)
    if (text == isa_name(isa)) return isa;
  throw std::invalid_argument("UAVCOSIM_ISA = \"" + std::string(text) +
                              "\": must be baseline, avx2 or avx512 (the highest build of the hot kernels to use), "
                              "or unset for the fastest this CPU runs");
}

/// The fastest instruction set this CPU runs at or below `cap`.
[[nodiscard]] inline Isa best_isa_under(Isa cap) {
  for (auto isa = std::rbegin(kIsas); isa != std::rend(kIsas); ++isa)
    if (*isa <= cap && isa_available(*isa)) return *isa;
  return Isa::baseline;
}

/// The instruction set the kernels run, decided once per process: the fastest this CPU runs, unless the
/// environment variable UAVCOSIM_ISA caps it. Why a cap: every build gives the same bits, but some CPUs
/// lower their clock under AVX-512 (Intel's Skylake-SP and Cascade Lake), where the AVX2 build may be the
/// faster one, and timing the builds against each other needs a way to pick one. Throws as
/// parse_isa_cap (on every call while the variable is wrong).
[[nodiscard]] inline Isa best_isa() {
  static const Isa best = best_isa_under(parse_isa_cap(std::getenv("UAVCOSIM_ISA")));
  return best;
}

/// Every instruction set this CPU runs, baseline first (tests compare the builds' bits).
[[nodiscard]] inline std::vector<Isa> available_isas() {
  std::vector<Isa> isas;
  for (const Isa isa : kIsas)
    if (isa_available(isa)) isas.push_back(isa);
  return isas;
}

}  // namespace uav::detail
