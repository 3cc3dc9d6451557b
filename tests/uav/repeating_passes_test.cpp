// Cutting a cycle of passes short (uav/src/repeating_passes.h, the constraint filter's projection): the
// state it ends on is the one running every pass gives, for every number of passes, tail before the
// cycle and period, including periods longer than it looks for and passes that change nothing.

#include "repeating_passes.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace uav::detail {
namespace {

// States 0, 1, …, tail + period − 1, each a distinct random 2 × 3 matrix; a pass moves state t to
// t + 1, and the last back to `tail`: a tail of `tail` passes into a cycle of `period`. With period 1
// the last state is a fixed point, whose pass changes nothing (and says so, as the filter's does).
struct Orbit {
  std::vector<Eigen::Matrix2Xd> states;
  int tail = 0, period = 1;
  Orbit(int tail_passes, int cycle_period, std::mt19937_64& rng) : tail(tail_passes), period(cycle_period) {
    std::uniform_real_distribution<double> value(-10.0, 10.0);
    for (int t = 0; t < tail + period; ++t) {
      Eigen::Matrix2Xd s(2, 3);
      for (int k = 0; k < s.size(); ++k) s.data()[k] = value(rng);
      states.push_back(s);
    }
  }
  [[nodiscard]] int index_of(const Eigen::Matrix2Xd& s) const {
    for (std::size_t t = 0; t < states.size(); ++t)
      if (same_bits(s, states[t])) return static_cast<int>(t);
    return -1;
  }
  // One pass on `s`; false when it changed nothing.
  bool pass(Eigen::Matrix2Xd& s) const {
    const int t = index_of(s);
    const int next = t + 1 < tail + period ? t + 1 : tail;
    if (next == t) return false;
    s = states[static_cast<std::size_t>(next)];
    return true;
  }
};

TEST(RepeatingPasses, EndsOnTheStateThatRunningEveryPassGivesForEveryPassCountTailAndPeriod) {
  std::mt19937_64 rng(11);
  constexpr int kMaxPeriod = 8;
  for (int tail = 0; tail <= 6; ++tail) {
    for (int period = 1; period <= 11; ++period) {  // 9–11: longer than it looks for
      const Orbit orbit(tail, period, rng);
      for (int passes = 1; passes <= 40; ++passes) {
        SCOPED_TRACE("tail " + std::to_string(tail) + ", period " + std::to_string(period) + ", passes " +
                     std::to_string(passes));
        Eigen::Matrix2Xd want = orbit.states[0];
        int want_run = 0;
        for (int k = 0; k < passes; ++k) {
          ++want_run;
          if (!orbit.pass(want)) break;
        }

        Eigen::Matrix2Xd got = orbit.states[0];
        std::vector<Eigen::Matrix2Xd> memory;
        int restored = 0;
        int passes_run = 0;
        // What a caller keeps as a function of the state (the filter: braking values) must follow it.
        int kept_index = 0;
        const RepeatingPassesResult result = run_repeating_passes(
            passes, kMaxPeriod, got, memory,
            [&] {
              ++passes_run;
              const bool changed = orbit.pass(got);
              kept_index = orbit.index_of(got);
              return changed;
            },
            [&] {
              ++restored;
              kept_index = orbit.index_of(got);
            });
        EXPECT_TRUE(same_bits(got, want)) << "ended on state " << orbit.index_of(got) << ", every pass on "
                                          << orbit.index_of(want);
        EXPECT_EQ(kept_index, orbit.index_of(want));
        EXPECT_EQ(passes_run, result.run);
        EXPECT_LE(result.run, want_run);
        EXPECT_LE(restored, 1);
        // A period it looks for is recognised once the cycle has been run through once (its start is
        // the state after `tail` passes, or the start itself), and the passes after it are not run.
        if (period > 1 && period <= kMaxPeriod && passes > tail + period) {
          EXPECT_EQ(result.period, period);
          EXPECT_EQ(result.run, tail + period);
        }
        if (period > kMaxPeriod) {
          EXPECT_EQ(result.period, 0);
          EXPECT_EQ(result.run, passes);
        }
      }
    }
  }
}

TEST(RepeatingPasses, WithoutMemoryRunsEveryPassAndStopsAtAPassThatChangesNothing) {
  std::mt19937_64 rng(3);
  const Orbit cycle(2, 3, rng);
  Eigen::Matrix2Xd state = cycle.states[0];
  std::vector<Eigen::Matrix2Xd> memory;
  int passes_run = 0;
  const RepeatingPassesResult run = run_repeating_passes(
      20, 0, state, memory, [&] { ++passes_run; return cycle.pass(state); }, [] {});
  EXPECT_EQ(passes_run, 20);
  EXPECT_EQ(run.period, 0);
  EXPECT_TRUE(same_bits(state, cycle.states[static_cast<std::size_t>(2 + (20 - 2) % 3)]));

  const Orbit fixed_point(4, 1, rng);
  state = fixed_point.states[0];
  passes_run = 0;
  const RepeatingPassesResult stopped = run_repeating_passes(
      20, 8, state, memory, [&] { ++passes_run; return fixed_point.pass(state); }, [] {});
  EXPECT_EQ(passes_run, 5);  // four that move, one that changes nothing
  EXPECT_EQ(stopped.run, 5);
  EXPECT_EQ(stopped.period, 0);
  EXPECT_TRUE(same_bits(state, fixed_point.states[4]));
}

TEST(RepeatingPasses, TellsApartStatesThatCompareEqualButDifferInBits) {
  Eigen::Matrix2Xd plus_zero = Eigen::Matrix2Xd::Zero(2, 2), minus_zero = plus_zero;
  minus_zero(1, 1) = -0.0;
  EXPECT_TRUE(plus_zero == minus_zero);
  EXPECT_FALSE(same_bits(plus_zero, minus_zero));
  EXPECT_TRUE(same_bits(minus_zero, Eigen::Matrix2Xd(minus_zero)));
}

}  // namespace
}  // namespace uav::detail
