// The qos controller's per-bin repulsion candidates (uav/src/controllers/repulsion_candidates.h): each
// pushing user's list holds every alive UAV within range of it, and the kernel sums the per-pair term's
// bits. Together they give the binned repulsion the per-user query's sets and terms (the sums then run
// per list: qos.cpp; the Incentive tests check the controller's terms against closed forms).

#include "controllers/repulsion_candidates.h"

#include "uav/spatial_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <random>
#include <set>

namespace uav {
namespace {

TEST(RepulsionCandidates, EveryPushingUsersListHoldsEveryAliveUavWithinRangeOnItsChannelAndNoOtherOne) {
  // Without channels (the paper's set: every channel), and with a pushed channel per user (the robust
  // reading's co-channel set: -1 for some users, every channel), on UAVs spread over three channels.
  for (const bool by_channel : {false, true}) {
  SCOPED_TRACE(by_channel ? "a pushed channel per user" : "every channel");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-600.0, 600.0), y(-200.0, 200.0);
  const int m = 120, n = 3000;
  const double range_m = 150.0;
  Eigen::Matrix2Xd uavs(2, m);
  for (int i = 0; i < m; ++i) uavs.col(i) = Eigen::Vector2d(x(rng), y(rng));
  SwarmState state = SwarmState::at_rest(uavs);
  for (int i = 0; i < m; i += 7) state.alive[static_cast<std::size_t>(i)] = 0;
  for (int i = 0; i < m; ++i) state.channels[static_cast<std::size_t>(i)] = i % 3;
  // User 1 at the pushing users' lower-left corner, where the bins start, and every tenth user on a
  // bin's lower-left corner (bins are range / 8 wide here); UAVs 1, 2, 4 and 5 exactly at range outside
  // such users' bins, to the left or below: the lists' margin must keep them.
  Eigen::Matrix2Xd users(2, n);
  std::vector<std::uint8_t> pushes(static_cast<std::size_t>(n));
  const double side_m = range_m / 8.0;
  for (int k = 0; k < n; ++k) {
    users.col(k) = k % 10 == 0 ? Eigen::Vector2d(-700.0 + (k / 10) * side_m, -300.0 + (k / 10 % 5) * side_m)
                               : Eigen::Vector2d(x(rng), y(rng));
    pushes[static_cast<std::size_t>(k)] = k % 3 != 0;
  }
  users.col(1) = Eigen::Vector2d(-700.0, -300.0);
  for (int j : {1, 2, 4, 5})
    state.positions_m.col(j) = users.col(10 * j) - (j % 2 ? Eigen::Vector2d(range_m, 0.0) : Eigen::Vector2d(0.0, range_m));
  SpatialGrid grid;
  build_uav_grid(grid, state, range_m, [](int) { return true; });
  detail::RepulsionCandidates candidates;
  std::vector<int> pushed_channel;
  if (by_channel)
    for (int k = 0; k < n; ++k) pushed_channel.push_back(k % 4 - 1);
  candidates.build(users, pushes, pushed_channel, grid, state, range_m);
  const double range_sq = range_m * range_m;
  int checked = 0;
  for (int k = 0; k < n; ++k) {
    if (!pushes[static_cast<std::size_t>(k)]) continue;
    const detail::CandidateList& list = candidates.for_user(k);
    const std::set<int> listed(list.id.begin(), list.id.end());
    EXPECT_EQ(listed.size(), list.id.size()) << "user " << k << ": a UAV listed twice";
    for (int i = 0; i < m; ++i) {
      const bool alive = state.alive[static_cast<std::size_t>(i)] != 0;
      if (!alive) {
        EXPECT_EQ(listed.count(i), 0U) << "user " << k << ": failed UAV " << i << " listed";
        continue;
      }
      const int channel = by_channel ? pushed_channel[static_cast<std::size_t>(k)] : -1;
      if (channel >= 0 && state.channels[static_cast<std::size_t>(i)] != channel) {
        EXPECT_EQ(listed.count(i), 0U) << "user " << k << ": UAV " << i << " off channel " << channel << " listed";
        continue;
      }
      if ((users.col(k) - state.positions_m.col(i)).squaredNorm() <= range_sq) {
        EXPECT_EQ(listed.count(i), 1U) << "user " << k << ": UAV " << i << " in range but not listed";
        ++checked;
      }
    }
    EXPECT_LE(list.id.size(), candidates.longest());
  }
  EXPECT_GT(checked, 3000);  // the crowd is dense enough that most lists are long
  }
}

TEST(RepulsionCandidates, TheSumsLoseThePerPairTermsBitsInsideTheSetAndStayAsTheyWereOutside) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-500.0, 500.0);
  const std::size_t count = 257;  // not a multiple of any vector width
  detail::CandidateList list;
  for (std::size_t c = 0; c < count; ++c) {
    list.x_m.push_back(coordinate(rng));
    list.y_m.push_back(coordinate(rng));
    list.id.push_back(static_cast<int>(3 * c));
    list.channel.push_back(static_cast<int>(c % 3));
    list.id_d.push_back(list.id.back());
    list.channel_d.push_back(list.channel.back());
  }
  // Candidates exactly at range (‖z‖² = r² is in the set) and a hair beyond it.
  const Eigen::Vector2d user(12.5, -40.25);
  const double range_sq = 300.0 * 300.0;
  list.x_m[7] = user.x() + 300.0, list.y_m[7] = user.y();
  list.x_m[8] = user.x() + std::nextafter(300.0, 400.0), list.y_m[8] = user.y();
  const double eps = 1e-4, weight = 3.75;
  const int serving = 3 * 10, attractor = 3 * 11;
  // Every build of the kernel this CPU runs (cpu_dispatch.h: baseline x86-64, AVX2, AVX-512), and the one
  // repulsion_accumulate picks: each gives the scalar expression's bits.
  for (const detail::Isa isa : detail::available_isas())
  for (const bool dispatched : {false, true})
  for (const int pushed_channel : {-1, 1}) {
    SCOPED_TRACE(::testing::Message() << "isa " << static_cast<int>(isa) << (dispatched ? ", dispatched" : "")
                                      << ", pushed channel " << pushed_channel);
    // Accumulators that already hold sums (−0.0 among them, which a +0.0 added would turn into +0.0).
    std::vector<double> sum_x(count), sum_y(count), sum_n(count);
    for (std::size_t c = 0; c < count; ++c) {
      sum_x[c] = c % 5 == 0 ? -0.0 : coordinate(rng);
      sum_y[c] = c % 7 == 0 ? -0.0 : coordinate(rng);
      sum_n[c] = static_cast<double>(c % 4);
    }
    const std::vector<double> before_x = sum_x, before_y = sum_y, before_n = sum_n;
    if (dispatched)
      detail::repulsion_accumulate(list, user.x(), user.y(), eps, weight, serving, attractor, pushed_channel, range_sq,
                                   sum_x.data(), sum_y.data(), sum_n.data());
    else
      detail::repulsion_accumulate_for(isa, list, user.x(), user.y(), eps, weight, serving, attractor, pushed_channel,
                                       range_sq, sum_x.data(), sum_y.data(), sum_n.data());
    std::vector<double> in(count);
    int inside = 0;
    for (std::size_t c = 0; c < count; ++c) {
      // The expression the per-user query evaluated (qos.cpp before the bins), and its set.
      const Eigen::Vector2d z = user - Eigen::Vector2d(list.x_m[c], list.y_m[c]);
      const double sq = z.squaredNorm();
      const Eigen::Vector2d term = weight * (z / std::sqrt(1.0 + eps * sq));
      const bool want = list.id[c] != serving && list.id[c] != attractor &&
                        (pushed_channel < 0 || list.channel[c] == pushed_channel) && sq <= range_sq;
      in[c] = sum_n[c] - before_n[c];
      EXPECT_EQ(in[c], want ? 1.0 : 0.0) << c;
      const double want_x = want ? before_x[c] - term.x() : before_x[c];
      const double want_y = want ? before_y[c] - term.y() : before_y[c];
      EXPECT_EQ(std::bit_cast<std::uint64_t>(sum_x[c]), std::bit_cast<std::uint64_t>(want_x)) << c;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(sum_y[c]), std::bit_cast<std::uint64_t>(want_y)) << c;
      inside += want;
    }
    EXPECT_EQ(in[7], 1.0);  // at range exactly, on channel 7 % 3 = 1
    EXPECT_EQ(in[8], 0.0);
    EXPECT_EQ(in[10], 0.0);  // serving
    EXPECT_EQ(in[11], 0.0);  // attractor
    EXPECT_GT(inside, 20);
  }
}

}  // namespace
}  // namespace uav
