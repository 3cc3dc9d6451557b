// The constrained reading's safety filter (constraints.h) on its own: one ConstraintFilter::apply on a
// swarm laid out on a square grid, the city benchmark's start (routes/city/city-20k.toml: 300 UAVs over a
// 1.2 km × 300 m box, about 35 m apart, inside d = 100 m, so every projection pass corrects pairs) and a
// grid at 120 m (beyond d, though some pairs' braking paths come within it at these speeds). Run:
//   build/release/bench/uav_bench --benchmark_filter=BM_ConstraintFilter
// Results in docs/performance.md.

#include "uav/constraints.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

void BM_ConstraintFilter(benchmark::State& bench) {
  const int uavs = static_cast<int>(bench.range(0));
  const double spacing_m = static_cast<double>(bench.range(1));
  const int threads = static_cast<int>(bench.range(2));  // 0: one per core
  const int columns = static_cast<int>(std::ceil(std::sqrt(4.0 * uavs)));  // a box four times as wide as deep
  Eigen::Matrix2Xd positions(2, uavs);
  for (int i = 0; i < uavs; ++i) positions.col(i) = spacing_m * Eigen::Vector2d(i % columns, i / columns);
  uav::SwarmState state = uav::SwarmState::at_rest(positions);
  // Cruising UAVs under a controller's input: speeds and inputs up to the limits, in random directions.
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const uav::DynamicsParams limits;
  Eigen::Matrix2Xd nominal(2, uavs);
  for (int i = 0; i < uavs; ++i) {
    state.velocities_mps.col(i) = uav::clamp_norm(Eigen::Vector2d(unit(rng), unit(rng)) * limits.max_speed_mps,
                                                  limits.max_speed_mps);
    nominal.col(i) = uav::clamp_norm(Eigen::Vector2d(unit(rng), unit(rng)) * limits.max_accel_mps2, limits.max_accel_mps2);
  }
  uav::ConstraintParams params;  // d = 100 m, r = 300 m, 64 passes
  uav::ConstraintFilter filter(params);
  Eigen::Matrix2Xd corrected;
  for (auto _ : bench) {
    filter.apply(state, nominal, 0.1, limits, corrected, threads);
    benchmark::DoNotOptimize(corrected.data());
  }
  const uav::ConstraintReport& report = filter.last_report();
  bench.counters["pairs"] = report.separation_pairs;
  bench.counters["active"] = report.separation_active;
  bench.counters["violated"] = report.separation_violated;
  bench.counters["braked"] = report.braked_uavs;
  bench.counters["expanded_groups"] = report.expanded_groups;  // groups the second projection restarted
}
BENCHMARK(BM_ConstraintFilter)
    ->ArgNames({"uavs", "spacing_m", "threads"})
    ->Args({300, 35, 1})
    ->Args({300, 35, 0})
    ->Args({300, 120, 1})
    ->Args({300, 120, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
