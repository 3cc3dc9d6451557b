#pragma once
// Iterating passes of a deterministic map, skipping what a cycle would repeat. Why: the constraint
// filter's Gauss–Seidel projection (constraints.cpp) runs up to 64 passes, and on a packed group that it
// cannot open its velocities fall into a cycle (period 2 on the city benchmark, after about 7 passes):
// the remaining passes only repeat it, at 0.27 ms each. When a pass is a function of the state alone, a
// state equal bit for bit to the state after an earlier pass starts the same passes again, so the state
// the last pass would end on is known, and taking it gives exactly the result of running every pass.

#include <Eigen/Core>

#include <cstddef>
#include <cstring>
#include <vector>

namespace uav::detail {

/// What run_repeating_passes did: `run` passes executed (the last one the loop stopped after), `period`
/// the cycle it recognised (0: none; it ran until a pass changed nothing or `passes` were run).
struct RepeatingPassesResult {
  int run = 0;
  int period = 0;
};

/// The same bits (not ==: −0.0 and +0.0, or NaNs, are told apart as a pass would tell them).
[[nodiscard]] inline bool same_bits(const Eigen::Matrix2Xd& x, const Eigen::Matrix2Xd& y) {
  return x.cols() == y.cols() &&
         std::memcmp(x.data(), y.data(), static_cast<std::size_t>(x.size()) * sizeof(double)) == 0;
}

/// Runs `pass()` up to `passes` times on `state`, stopping after a pass that returns false (it changed
/// nothing), and ends with `state` as that loop would leave it. Requires: `pass()` reads nothing that
/// changes between passes except `state` (and what `restored()` recomputes from it), and returns the same
/// for the same `state` bits. After each pass `state` is compared with the states after the previous
/// max_period passes (the start counts as one): equal to the one T passes back, every later pass
/// repeats the one T before it, so the last of `passes` would end on the state after pass
/// current − T + ((passes − 1 − current) mod T); `state` is set to it and `restored()` called, for the
/// caller to recompute what it keeps as functions of the state. A pass's side effects beyond `state` (a
/// flag it sets, a count it keeps) must be the same when a pass is repeated (the repeats are not run).
/// `memory`: max_period + 1 buffers, resized here (a caller that keeps it reuses their storage).
template <class Pass, class Restored>
RepeatingPassesResult run_repeating_passes(int passes, int max_period, Eigen::Matrix2Xd& state,
                                           std::vector<Eigen::Matrix2Xd>& memory, Pass&& pass, Restored&& restored) {
  RepeatingPassesResult result;
  if (passes < 1) return result;
  const int slots = max_period + 1;
  memory.resize(static_cast<std::size_t>(slots));
  // The state after pass k (k = −1: the start) in slot (k + 1) mod slots: the last max_period + 1 states.
  const auto after = [&](int k) -> Eigen::Matrix2Xd& { return memory[static_cast<std::size_t>((k + 1) % slots)]; };
  if (max_period > 0) after(-1) = state;
  for (int k = 0; k < passes; ++k) {
    result.run = k + 1;
    if (!pass()) return result;
    for (int period = 1; period <= max_period && k - period >= -1; ++period) {
      if (!same_bits(state, after(k - period))) continue;
      const int offset = (passes - 1 - k) % period;  // 0: the last pass ends where this one did
      if (offset != 0) {
        state = after(k - period + offset);
        restored();
      }
      result.period = period;
      return result;
    }
    if (max_period > 0 && k + 1 < passes) after(k) = state;
  }
  return result;
}

}  // namespace uav::detail
