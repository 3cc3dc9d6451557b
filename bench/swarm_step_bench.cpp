// One swarm step (QoS evaluation + control + integration) at the paper's scale and at city scale.
// Run: ./build/release/bench/uav_bench  (results and machine in docs/performance.md).
// Debian's libbenchmark is built without NDEBUG and says "Library was built as DEBUG"; that concerns
// the harness only, our code is built -O3 -DNDEBUG (Release).

#include "uav/approximate_interference.h"
#include "uav/placement.h"
#include "uav/swarm.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

// A crowd spread along a 2 km × 40 m avenue, 30 % premium, and UAVs on a lattice above it: the
// geometry of the parade, so association, interference and the user sums see realistic mixes.
struct Scene {
  uav::Users users;
  uav::SwarmState state;
};

Scene make_scene(int users, int uavs) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> along(0.0, 2000.0), across(-20.0, 20.0), unit(0.0, 1.0);
  Scene scene;
  scene.users.positions_m.resize(2, users);
  for (int k = 0; k < users; ++k) {
    scene.users.positions_m.col(k) = Eigen::Vector2d(along(rng), across(rng));
    const bool premium = unit(rng) < 0.3;
    scene.users.classes.push_back(premium ? uav::UserClass::premium : uav::UserClass::regular);
    scene.users.target_rate_mbps.push_back(premium ? 60.0 : 10.0);
  }
  Eigen::Matrix2Xd p(2, uavs);
  const int rows = uavs > 20 ? 6 : 1;
  const int per_row = (uavs + rows - 1) / rows;
  for (int i = 0; i < uavs; ++i)
    p.col(i) = Eigen::Vector2d(2000.0 * (i % per_row + 0.5) / per_row, 100.0 * (i / per_row) - 50.0 * (rows - 1));
  scene.state = uav::SwarmState::at_rest(p);
  for (int i = 0; i < uavs; i += 5) scene.state.channels[static_cast<std::size_t>(i)] = 1 + (i / 5) % 3;
  return scene;
}

double count_pairs(const uav::Swarm& swarm, const uav::Users& users, double* repulsion_pairs) {
  const uav::SwarmState& s = swarm.state();
  const uav::Association& a = swarm.association();
  const uav::SwarmParams& p = swarm.params();
  std::vector<int> on_channel(static_cast<std::size_t>(p.radio.channels), 0);
  for (int i = 0; i < s.size(); ++i)
    if (s.alive[static_cast<std::size_t>(i)]) ++on_channel[static_cast<std::size_t>(s.channels[static_cast<std::size_t>(i)])];
  const double range_sq = p.fleet.comm_range_m * p.fleet.comm_range_m - p.fleet.altitude_m * p.fleet.altitude_m;
  const bool co_channel = p.qos.repulsion_set == uav::RepulsionSet::co_channel;
  double pairs = 0.0;
  for (int k = 0; k < users.size(); ++k) {
    const int serving = a.serving_uav[static_cast<std::size_t>(k)];
    if (serving >= 0) pairs += on_channel[static_cast<std::size_t>(s.channels[static_cast<std::size_t>(serving)])];
    if (swarm.qos().satisfied[static_cast<std::size_t>(k)] || (co_channel && serving < 0)) continue;
    for (int i = 0; i < s.size(); ++i) {
      if (!s.alive[static_cast<std::size_t>(i)] || i == serving) continue;
      if (co_channel && s.channels[static_cast<std::size_t>(i)] != s.channels[static_cast<std::size_t>(serving)]) continue;
      if ((users.positions_m.col(k) - s.positions_m.col(i)).squaredNorm() <= range_sq) *repulsion_pairs += 1.0;
    }
  }
  return pairs;
}

// One swarm step per iteration; `tolerance` is radio.interference_tolerance (0: the exact sum).
void run_swarm_steps(benchmark::State& bench, double tolerance) {
  const int users = static_cast<int>(bench.range(0));
  const int uavs = static_cast<int>(bench.range(1));
  Scene scene = make_scene(users, uavs);
  uav::SwarmParams params;
  uav::apply_reading(bench.range(3) == 0 ? uav::Reading::paper : uav::Reading::robust, params);
  params.fleet.capacity = std::max(80, 2 * users / uavs);
  params.threads = static_cast<int>(bench.range(2));  // 0: one per core
  params.radio.interference_tolerance = tolerance;
  uav::Swarm swarm(params, scene.state);
  double t = 0.0;
  uav::StageTimes stages;
  for (auto _ : bench) {
    swarm.evaluate(scene.users, t);
    swarm.advance(0.1);
    stages += swarm.last_times();
    t += 0.1;
  }
  const auto n = static_cast<double>(bench.iterations());
  bench.counters["associate_ms"] = 1e3 * stages.associate_s / n;
  bench.counters["rates_ms"] = 1e3 * stages.rates_s / n;
  bench.counters["switching_ms"] = 1e3 * stages.channel_switching_s / n;
  bench.counters["control_ms"] = 1e3 * stages.control_s / n;
  bench.counters["integrate_ms"] = 1e3 * stages.integrate_s / n;
  bench.counters["pairs"] = static_cast<double>(users) * uavs;
  // The pair terms the step cannot avoid (docs/performance.md, the pair floor), counted once after the
  // timed loop, at the swarm's last state: every served user × every alive UAV on its serving channel
  // (the interference sum), and every user below target × the UAVs within range it pushes (the
  // repulsion set of the reading).
  double repulsion_pairs = 0.0;
  swarm.evaluate(scene.users, t);
  bench.counters["interference_pairs"] = count_pairs(swarm, scene.users, &repulsion_pairs);
  bench.counters["repulsion_pairs"] = repulsion_pairs;
  if (params.radio.interference_tolerance > 0.0) {
    // Of the interference pairs, the share still summed exactly (approximate_interference.h).
    const uav::InterferenceStats& st = swarm.interference_stats();
    const double pairs = static_cast<double>(st.exact_pairs + st.estimated_pairs);
    bench.counters["exact_share"] = pairs > 0.0 ? static_cast<double>(st.exact_pairs) / pairs : 1.0;
  }
}
void BM_SwarmStep(benchmark::State& bench) { run_swarm_steps(bench, 0.0); }
// The fifth argument: radio.interference_tolerance in ‰.
void BM_SwarmStepApproximate(benchmark::State& bench) {
  run_swarm_steps(bench, static_cast<double>(bench.range(4)) / 1000.0);
}

// The interference sum's tight loop alone (ReceivedPowerTable::sum_at): one receiver against `uavs`
// co-channel transmitters spread over 2 km × 500 m; the time per pair is the rates stage's cost per pair.
void BM_InterferenceSumPerPair(benchmark::State& bench) {
  const auto uavs = static_cast<std::size_t>(bench.range(0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(0.0, 2000.0), y(-250.0, 250.0);
  std::vector<double> xs(uavs), ys(uavs);
  for (std::size_t j = 0; j < uavs; ++j) {
    xs[j] = x(rng);
    ys[j] = y(rng);
  }
  const uav::ReceivedPowerTable power(uav::RadioParams{}, 100.0);
  double receiver = 0.0, sink = 0.0;
  for (auto _ : bench) {
    sink += power.sum_at(xs.data(), ys.data(), uavs, receiver, 0.0);
    receiver = receiver < 2000.0 ? receiver + 0.7 : 0.0;
  }
  benchmark::DoNotOptimize(sink);
  // items_per_second: pairs per second (1e9 / it = ns per pair).
  bench.SetItemsProcessed(static_cast<std::int64_t>(uavs) * bench.iterations());
}
BENCHMARK(BM_InterferenceSumPerPair)->Arg(240)->Arg(800);

// The same loop for 64 receivers along the street at once (ReceivedPowerTable::sum_at_each, the rates
// stage's call: four receivers' sums side by side), the same bits as 64 calls of sum_at.
void BM_InterferenceSumPerPairEach(benchmark::State& bench) {
  const auto uavs = static_cast<std::size_t>(bench.range(0));
  constexpr std::size_t receivers = 64;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(0.0, 2000.0), y(-250.0, 250.0);
  std::vector<double> xs(uavs), ys(uavs), rx(receivers), ry(receivers, 0.0), totals(receivers);
  for (std::size_t j = 0; j < uavs; ++j) {
    xs[j] = x(rng);
    ys[j] = y(rng);
  }
  for (std::size_t r = 0; r < receivers; ++r) rx[r] = 0.7 * static_cast<double>(r);
  const uav::ReceivedPowerTable power(uav::RadioParams{}, 100.0);
  double sink = 0.0;
  for (auto _ : bench) {
    power.sum_at_each(xs.data(), ys.data(), uavs, rx.data(), ry.data(), receivers, totals.data());
    sink += totals[receivers - 1];
    for (double& v : rx) v = v < 2000.0 ? v + 0.7 * receivers : 0.0;
  }
  benchmark::DoNotOptimize(sink);
  bench.SetItemsProcessed(static_cast<std::int64_t>(uavs * receivers) * bench.iterations());
}
BENCHMARK(BM_InterferenceSumPerPairEach)->Arg(240)->Arg(800);

// Building the received-power table (once per run, in the Swarm's constructor): its start-up cost.
void BM_ReceivedPowerTableBuild(benchmark::State& bench) {
  const uav::RadioParams radio;
  for (auto _ : bench) {
    const uav::ReceivedPowerTable power(radio, 100.0);
    benchmark::DoNotOptimize(power.at_sq(1.0));
  }
}
BENCHMARK(BM_ReceivedPowerTableBuild)->Unit(benchmark::kMillisecond);

// The rates stage alone (compute_rates) on the scene as made, exact (tolerance 0) or approximate
// (radio.interference_tolerance = tolerance‰, approximate_interference.h, default tuning), one thread:
// the stage without the controller's moves, so that the exact and approximate sums see the same users.
void BM_RatesStage(benchmark::State& bench) {
  const int users = static_cast<int>(bench.range(0));
  const int uavs = static_cast<int>(bench.range(1));
  Scene scene = make_scene(users, uavs);
  uav::FleetParams fleet;
  fleet.capacity = std::max(80, 2 * users / uavs);
  uav::Association association;
  uav::associate(scene.users, scene.state, fleet, association);
  uav::RadioParams radio;
  radio.interference_tolerance = static_cast<double>(bench.range(2)) / 1000.0;
  const uav::ReceivedPowerTable power(radio, fleet.altitude_m);
  uav::ApproximateInterference approximate;
  uav::UserQos qos;
  for (auto _ : bench) uav::compute_rates(scene.users, scene.state, association, radio, power, qos, 1, &approximate);
  const uav::InterferenceStats& st = approximate.stats();
  const double pairs = static_cast<double>(st.exact_pairs + st.estimated_pairs);
  // The share of pairs still summed exactly, and the cell bounds evaluated (millions).
  bench.counters["exact_share"] = pairs > 0.0 ? static_cast<double>(st.exact_pairs) / pairs : 1.0;
  bench.counters["bound_tests_M"] = static_cast<double>(st.bound_tests) / 1e6;
  if (radio.interference_tolerance > 0.0) {
    // The error against the exact sum, after the timed loop: the largest relative rate error (the bound
    // is ε/(1 − ε)) and the satisfaction flags that differ.
    uav::RadioParams exact_radio = radio;
    exact_radio.interference_tolerance = 0.0;
    const uav::ReceivedPowerTable exact_power(exact_radio, fleet.altitude_m);
    uav::UserQos exact;
    uav::compute_rates(scene.users, scene.state, association, exact_radio, exact_power, exact, 1);
    double worst = 0.0, flipped = 0.0;
    for (std::size_t k = 0; k < exact.rate_mbps.size(); ++k) {
      if (exact.rate_mbps[k] > 0.0) worst = std::max(worst, std::abs(qos.rate_mbps[k] / exact.rate_mbps[k] - 1.0));
      if (qos.satisfied[k] != exact.satisfied[k]) flipped += 1.0;
    }
    bench.counters["max_rate_error"] = worst;
    bench.counters["flipped"] = flipped;
  }
}
BENCHMARK(BM_RatesStage)
    ->ArgNames({"users", "uavs", "tolerance_permille"})
    ->ArgsProduct({{20000}, {300}, {0, 10, 50, 200}})
    ->ArgsProduct({{100000}, {1000}, {0, 10, 50, 200}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

// {users, UAVs, threads, reading (0 paper, 1 robust)}: the paper's scale, a 20,000-walker parade on
// one core and on all cores, and 100,000 users / 1,000 UAVs (issue 16's largest case) on all cores,
// under both readings (their user terms differ: the paper's repulsion visits every UAV in range of a
// user below target, the robust one only those on its serving channel).
BENCHMARK(BM_SwarmStep)
    ->ArgNames({"users", "uavs", "threads", "reading"})
    ->Args({600, 15, 0, 0})
    ->Args({600, 15, 0, 1})
    ->Args({20000, 300, 1, 0})
    ->Args({20000, 300, 0, 0})
    ->Args({20000, 300, 1, 1})
    ->Args({20000, 300, 0, 1})
    ->Args({100000, 1000, 0, 0})
    ->Args({100000, 1000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same cases with the approximate interference sum (radio.interference_tolerance = ε, issue 16's
// option, off by default): ε = 0.01 and 0.05, to compare the rates stage with the exact one above.
BENCHMARK(BM_SwarmStepApproximate)
    ->ArgNames({"users", "uavs", "threads", "reading", "tolerance_permille"})
    ->ArgsProduct({{20000}, {300}, {1, 0}, {0, 1}, {10, 50}})
    ->ArgsProduct({{100000}, {1000}, {0}, {0, 1}, {10, 50}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

namespace {

// One re-plan of the centralised kmeans reference (placement.h: the capacity-constrained clustering, the
// minimum-travel assignment, the channels) on the scene as made, at city scale, on one thread and on
// every core (threads 0): the controller's cost every control.replan_interval_s.
void BM_KmeansPlan(benchmark::State& bench) {
  const int users = static_cast<int>(bench.range(0));
  const int uavs = static_cast<int>(bench.range(1));
  Scene scene = make_scene(users, uavs);
  uav::FleetParams fleet;
  fleet.capacity = std::max(80, 2 * users / uavs);
  for (auto _ : bench) {
    const uav::Placement plan = uav::plan_kmeans(scene.users, scene.state, fleet, 8, static_cast<int>(bench.range(2)));
    benchmark::DoNotOptimize(plan.targets_m.data());
  }
}
BENCHMARK(BM_KmeansPlan)
    ->ArgNames({"users", "uavs", "threads"})
    ->Args({20000, 300, 1})
    ->Args({20000, 300, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
