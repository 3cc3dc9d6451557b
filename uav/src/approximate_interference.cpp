#include "uav/approximate_interference.h"

#include "check.h"
#include "parallel.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace uav {

namespace {

// Relative margin on the far test: absorbs the rounding of the two look-ups (at most one ulp where two
// samples meet), of the bounds, of the estimate and of the lower bound L_B (a sum of M terms), each
// ~1e-16 relative, so that every far term's error stays within its share of ε.
constexpr double far_test_margin = 1e-9;

// Code bits a side: the finest cells are the users' bounding square / 2^20 (a leaf with more than
// leaf_users users at one spot stops there).
constexpr int code_bits = 20;

// Spreads the low 20 bits of v to the even bits: a Morton (Z-order) code interleaves two such values, so
// that every cell of the quadtree holds a contiguous run of codes.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0xFFFFFull;
  v = (v | (v << 16)) & 0x0000FFFF0000FFFFull;
  v = (v | (v << 8)) & 0x00FF00FF00FF00FFull;
  v = (v | (v << 4)) & 0x0F0F0F0F0F0F0F0Full;
  v = (v | (v << 2)) & 0x3333333333333333ull;
  v = (v | (v << 1)) & 0x5555555555555555ull;
  return v;
}

}  // namespace

void ApproximateInterference::compute(const Users& users, const SwarmState& state, const Association& association,
                                      const RadioParams& radio, const ReceivedPowerTable& power, UserQos& out,
                                      int threads, std::vector<double>* interference_mw) {
  epsilon_ = radio.interference_tolerance;
  if (!(epsilon_ > 0.0) || epsilon_ > 0.2) detail::fail_param("radio.interference_tolerance", epsilon_, "must be in (0, 0.2] here");
  // The table may have been built for other parameters than `radio`: its own monotonicity is what the
  // bound needs.
  if (!power.non_increasing_in_distance())
    detail::fail_param("radio.interference_tolerance", epsilon_,
                       "needs a received power that does not grow with distance, and this table's does");
  if (!power.has_bounds())
    detail::fail_param("radio.interference_tolerance", epsilon_,
                       "needs a received-power table built with it on (this one was built for the exact sum)");
  if (tuning_.leaf_users < 1 || tuning_.min_test_users < 0 ||
      !(tuning_.budget_share >= 0.0 && tuning_.budget_share < 1.0) || tuning_.min_tasks < 1)
    throw std::invalid_argument("ApproximateInterference: tuning out of range");

  const int n = users.size();
  const int m = state.size();
  const int channels = radio.channels;
  out.sinr_db.assign(static_cast<std::size_t>(n), -std::numeric_limits<double>::infinity());
  out.rate_mbps.assign(static_cast<std::size_t>(n), 0.0);
  out.satisfied.assign(static_cast<std::size_t>(n), 0);
  if (interference_mw) interference_mw->assign(static_cast<std::size_t>(n), 0.0);
  stats_ = {};

  // Alive UAVs by channel, in index order (a counting sort).
  counts_.assign(static_cast<std::size_t>(channels) + 1, 0);
  for (int i = 0; i < m; ++i)
    if (state.alive[static_cast<std::size_t>(i)]) ++counts_[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(i)]) + 1];
  uav_begin_.assign(static_cast<std::size_t>(channels) + 1, 0);
  for (int c = 0; c < channels; ++c) uav_begin_[static_cast<std::size_t>(c) + 1] = uav_begin_[static_cast<std::size_t>(c)] + counts_[static_cast<std::size_t>(c) + 1];
  const auto alive = static_cast<std::size_t>(uav_begin_[static_cast<std::size_t>(channels)]);
  uav_x_.resize(alive);
  uav_y_.resize(alive);
  uav_index_.resize(alive);
  {
    std::vector<int>& fill = counts_;
    std::copy(uav_begin_.begin(), uav_begin_.end() - 1, fill.begin());
    for (int i = 0; i < m; ++i) {
      if (!state.alive[static_cast<std::size_t>(i)]) continue;
      const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(i)])]++);
      uav_x_[slot] = state.positions_m(0, i);
      uav_y_[slot] = state.positions_m(1, i);
      uav_index_[slot] = i;
    }
  }

  // Served users by their server's channel, in user order (a counting sort); build_tree reorders each
  // channel's into quadtree order.
  counts_.assign(static_cast<std::size_t>(channels) + 1, 0);
  for (int k = 0; k < n; ++k) {
    const int serving = association.serving_uav[static_cast<std::size_t>(k)];
    if (serving < 0) continue;
    assert(state.alive[static_cast<std::size_t>(serving)]);
    ++counts_[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(serving)]) + 1];
  }
  user_begin_.assign(static_cast<std::size_t>(channels) + 1, 0);
  for (int c = 0; c < channels; ++c) user_begin_[static_cast<std::size_t>(c) + 1] = user_begin_[static_cast<std::size_t>(c)] + counts_[static_cast<std::size_t>(c) + 1];
  const auto served = static_cast<std::size_t>(user_begin_[static_cast<std::size_t>(channels)]);
  sorted_users_.resize(served);
  {
    std::vector<int>& fill = counts_;
    std::copy(user_begin_.begin(), user_begin_.end() - 1, fill.begin());
    for (int k = 0; k < n; ++k) {
      const int serving = association.serving_uav[static_cast<std::size_t>(k)];
      if (serving < 0) continue;
      sorted_users_[static_cast<std::size_t>(fill[static_cast<std::size_t>(state.channels[static_cast<std::size_t>(serving)])]++)] = k;
    }
  }

  slot_x_.resize(served);
  slot_y_.resize(served);
  slot_serving_.resize(served);
  slot_target_.resize(served);
  slot_sinr_db_.resize(served);
  slot_rate_mbps_.resize(served);
  slot_interference_mw_.resize(served);
  cells_.clear();
  cell_shift_.clear();
  tasks_.clear();
  for (int c = 0; c < channels; ++c)
    if (user_begin_[static_cast<std::size_t>(c) + 1] > user_begin_[static_cast<std::size_t>(c)]) build_tree(users, c);
  for (std::size_t slot = 0; slot < served; ++slot) {
    const auto k = static_cast<std::size_t>(sorted_users_[slot]);
    slot_serving_[slot] = association.serving_uav[k];
    slot_target_[slot] = users.target_rate_mbps[k];
  }

  const int task_count = static_cast<int>(tasks_.size());
  task_stats_.assign(tasks_.size(), InterferenceStats{});
  workers_.resize(static_cast<std::size_t>(detail::task_workers(task_count, threads)));
  detail::for_each_task(task_count, threads, [&](int worker, int t) {
    run_task(tasks_[static_cast<std::size_t>(t)], workers_[static_cast<std::size_t>(worker)],
             task_stats_[static_cast<std::size_t>(t)], state, radio, power);
  });
  // Back to user order.
  for (std::size_t slot = 0; slot < served; ++slot) {
    const auto k = static_cast<std::size_t>(sorted_users_[slot]);
    out.sinr_db[k] = slot_sinr_db_[slot];
    out.rate_mbps[k] = slot_rate_mbps_[slot];
    out.satisfied[k] = slot_rate_mbps_[slot] >= slot_target_[slot] ? 1 : 0;
    if (interference_mw) (*interference_mw)[k] = slot_interference_mw_[slot];
  }
  for (const InterferenceStats& t : task_stats_) {
    stats_.exact_pairs += t.exact_pairs;
    stats_.estimated_pairs += t.estimated_pairs;
    stats_.bound_tests += t.bound_tests;
  }
  stats_.cells = static_cast<std::int64_t>(cells_.size());
  stats_.tasks = task_count;
}

void ApproximateInterference::build_tree(const Users& users, int channel) {
  const int first = user_begin_[static_cast<std::size_t>(channel)];
  const int last = user_begin_[static_cast<std::size_t>(channel) + 1];
  const auto count = static_cast<std::size_t>(last - first);
  int* slots = sorted_users_.data() + first;
  auto ux = [&](int k) { return users.positions_m(0, k); };
  auto uy = [&](int k) { return users.positions_m(1, k); };

  // The bounding square of the channel's users (a served user is within range of its server, so its
  // position is finite), and each user's Morton code on a 2^20 × 2^20 lattice over it.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (std::size_t a = 0; a < count; ++a) {
    x0 = std::min(x0, ux(slots[a]));
    x1 = std::max(x1, ux(slots[a]));
    y0 = std::min(y0, uy(slots[a]));
    y1 = std::max(y1, uy(slots[a]));
  }
  const double extent = std::max({x1 - x0, y1 - y0, 1e-9});
  constexpr auto lattice = static_cast<double>(std::uint64_t{1} << code_bits);
  const double per_m = lattice / extent;
  constexpr std::uint64_t top = (std::uint64_t{1} << code_bits) - 1;
  codes_.resize(count);
  codes_scratch_.resize(count);
  users_scratch_.resize(count);
  for (std::size_t a = 0; a < count; ++a) {
    const int k = slots[a];
    const auto cx = std::min(static_cast<std::uint64_t>(std::max(0.0, (ux(k) - x0) * per_m)), top);
    const auto cy = std::min(static_cast<std::uint64_t>(std::max(0.0, (uy(k) - y0) * per_m)), top);
    codes_[a] = spread_bits(cx) | (spread_bits(cy) << 1);
  }
  // A stable LSD radix sort of the users by code (four 10-bit digits cover the 40 bits): ties keep
  // user order, so the order is a function of the inputs alone.
  constexpr int digit_bits = 10;
  constexpr std::size_t digits = std::size_t{1} << digit_bits;
  bucket_.resize(digits + 1);
  for (int shift = 0; shift < 2 * code_bits; shift += digit_bits) {
    std::fill(bucket_.begin(), bucket_.end(), 0);
    for (std::size_t a = 0; a < count; ++a) ++bucket_[((codes_[a] >> shift) & (digits - 1)) + 1];
    for (std::size_t d = 0; d < digits; ++d) bucket_[d + 1] += bucket_[d];
    for (std::size_t a = 0; a < count; ++a) {
      const auto to = static_cast<std::size_t>(bucket_[(codes_[a] >> shift) & (digits - 1)]++);
      codes_scratch_[to] = codes_[a];
      users_scratch_[to] = slots[a];
    }
    std::swap(codes_, codes_scratch_);
    std::copy(users_scratch_.begin(), users_scratch_.begin() + static_cast<std::ptrdiff_t>(count), slots);
  }
  // The users' positions in quadtree order: the cells and the sums read them sequentially (a user
  // index order is not a spatial one, and scattered reads would miss the cache at every user).
  for (std::size_t a = 0; a < count; ++a) {
    slot_x_[static_cast<std::size_t>(first) + a] = ux(slots[a]);
    slot_y_[static_cast<std::size_t>(first) + a] = uy(slots[a]);
  }

  // Cells breadth first from the root: a cell with more than leaf_users users splits into the runs of
  // its codes' next two bits (skipping levels where they all agree), so children are contiguous, in
  // Morton order, and after their parent.
  const auto root = static_cast<int>(cells_.size());
  cells_.push_back({0.0, 0.0, 0.0, 0.0, first, last, 0, 0, -1});
  cell_shift_.push_back(2 * code_bits);
  for (auto c = static_cast<std::size_t>(root); c < cells_.size(); ++c) {
    const int begin = cells_[c].user_begin, end = cells_[c].user_end;
    int shift = cell_shift_[c];
    cells_[c].child_begin = cells_[c].child_end = static_cast<int>(cells_.size());
    if (end - begin <= tuning_.leaf_users) continue;
    auto code = [&](int slot) { return codes_[static_cast<std::size_t>(slot - first)]; };
    // The next pair of bits on which the cell's (sorted) users differ: its first and last user differ there.
    while (shift > 0 && ((code(begin) ^ code(end - 1)) >> (shift - 2)) == 0) shift -= 2;
    if (shift == 0) continue;  // all at one lattice point: a leaf
    shift -= 2;
    for (int a = begin; a < end;) {
      // The run of codes in a's quarter: up to the last code with the same bits above `shift`.
      const std::uint64_t last_code = ((code(a) >> shift) << shift) | ((std::uint64_t{1} << shift) - 1);
      const std::uint64_t* sorted = codes_.data() - first;  // indexed by slot
      const auto b = static_cast<int>(std::upper_bound(sorted + a + 1, sorted + end, last_code) - sorted);
      cells_.push_back({0.0, 0.0, 0.0, 0.0, a, b, 0, 0, static_cast<int>(c)});
      cell_shift_.push_back(shift);
      a = b;
    }
    cells_[c].child_end = static_cast<int>(cells_.size());
  }
  // Tight boxes, leaves from their users, parents from their children (children follow parents).
  for (auto c = cells_.size(); c-- > static_cast<std::size_t>(root);) {
    Cell& cell = cells_[c];
    if (cell.child_end == cell.child_begin) {
      const auto b = static_cast<std::size_t>(cell.user_begin), e = static_cast<std::size_t>(cell.user_end);
      cell.x0 = *std::min_element(slot_x_.begin() + static_cast<std::ptrdiff_t>(b), slot_x_.begin() + static_cast<std::ptrdiff_t>(e));
      cell.x1 = *std::max_element(slot_x_.begin() + static_cast<std::ptrdiff_t>(b), slot_x_.begin() + static_cast<std::ptrdiff_t>(e));
      cell.y0 = *std::min_element(slot_y_.begin() + static_cast<std::ptrdiff_t>(b), slot_y_.begin() + static_cast<std::ptrdiff_t>(e));
      cell.y1 = *std::max_element(slot_y_.begin() + static_cast<std::ptrdiff_t>(b), slot_y_.begin() + static_cast<std::ptrdiff_t>(e));
      ++stats_.leaves;
    } else {
      const Cell& head = cells_[static_cast<std::size_t>(cell.child_begin)];
      cell.x0 = head.x0;
      cell.x1 = head.x1;
      cell.y0 = head.y0;
      cell.y1 = head.y1;
      for (int child = cell.child_begin + 1; child < cell.child_end; ++child) {
        const Cell& other = cells_[static_cast<std::size_t>(child)];
        cell.x0 = std::min(cell.x0, other.x0);
        cell.x1 = std::max(cell.x1, other.x1);
        cell.y0 = std::min(cell.y0, other.y0);
        cell.y1 = std::max(cell.y1, other.y1);
      }
    }
  }

  // Task cells: from the root, every non-leaf cell replaced by its children, in order, until there are
  // at least min_tasks of them or only leaves.
  frontier_.assign(1, root);
  for (;;) {
    const bool enough = static_cast<int>(frontier_.size()) >= tuning_.min_tasks;
    const bool all_leaves = std::all_of(frontier_.begin(), frontier_.end(), [&](int id) {
      return cells_[static_cast<std::size_t>(id)].child_end == cells_[static_cast<std::size_t>(id)].child_begin;
    });
    if (enough || all_leaves) break;
    next_frontier_.clear();
    for (int id : frontier_) {
      const Cell& cell = cells_[static_cast<std::size_t>(id)];
      if (cell.child_end == cell.child_begin) {
        next_frontier_.push_back(id);
      } else {
        for (int child = cell.child_begin; child < cell.child_end; ++child) next_frontier_.push_back(child);
      }
    }
    std::swap(frontier_, next_frontier_);
  }
  for (int id : frontier_) tasks_.push_back({channel, id});
}

// What every cell of one task needs.
struct ApproximateInterference::Context {
  Worker& w;
  InterferenceStats& stats;
  const SwarmState& state;
  const RadioParams& radio;
  const ReceivedPowerTable& power;
  int top_users = 0;        // users of the task cell
  double tol_rel = 0.0;     // far when hi − lo ≤ max(tol_rel·lo, abs_per_mw·L_c): 2ε(1 − θ)(1 − margin)
  double abs_per_mw = 0.0;  // 2εθ/M·(1 − margin)
  double noise_mw = 0.0;
};

void ApproximateInterference::run_task(const Task& task, Worker& w, InterferenceStats& stats, const SwarmState& state,
                                       const RadioParams& radio, const ReceivedPowerTable& power) {
  const auto c = static_cast<std::size_t>(task.channel);
  const int uav_first = uav_begin_[c];
  const auto uav_count = static_cast<std::size_t>(uav_begin_[c + 1] - uav_first);
  const View all{uav_x_.data() + uav_first, uav_y_.data() + uav_first, uav_index_.data() + uav_first, uav_count};
  const Cell& top = cells_[static_cast<std::size_t>(task.cell)];

  const double theta = tuning_.budget_share;
  Context ctx{w, stats, state, radio, power};
  ctx.top_users = top.user_end - top.user_begin;
  ctx.tol_rel = 2.0 * epsilon_ * (1.0 - theta) * (1.0 - far_test_margin);
  ctx.abs_per_mw = uav_count > 0 ? 2.0 * epsilon_ * theta / static_cast<double>(uav_count) * (1.0 - far_test_margin) : 0.0;
  ctx.noise_mw = dbm_to_mw(radio.noise_dbm);

  // The cells from the root to the task cell: the task filters the UAVs through its ancestors itself.
  w.chain.clear();
  for (int a = task.cell; a >= 0; a = cells_[static_cast<std::size_t>(a)].parent) w.chain.push_back(a);
  std::reverse(w.chain.begin(), w.chain.end());
  if (w.levels.size() < w.chain.size() + 2 * code_bits + 2) w.levels.resize(w.chain.size() + 2 * code_bits + 2);
  visit(ctx, w.chain.front(), 0, all, 0.0, {});
}

void ApproximateInterference::visit(Context& ctx, int id, std::size_t depth, View input, double far_parent,
                                    LowerBound above) {
  Worker& w = ctx.w;
  Level& level = w.levels[depth];
  const Cell& cell = cells_[static_cast<std::size_t>(id)];
  const bool leaf = cell.child_end == cell.child_begin;
  const bool above_task = depth + 1 < w.chain.size();
  const int cell_users = cell.user_end - cell.user_begin;
  level.input = input;
  level.tested = !(leaf && cell_users < tuning_.min_test_users);
  View output = input;
  double added = 0.0;       // A_c: the estimates of the UAVs far for this cell, in UAV order
  LowerBound far_lo = above;  // and their lower bounds, for the cells below
  if (level.tested) {
    // Every candidate's bounds for this cell (vectorised), then, in UAV order, far ones added to A_c
    // and the others passed on.
    level.hi.resize(input.n);
    level.lo.resize(input.n);
    level.estimate.resize(input.n);
    level.x.resize(input.n);
    level.y.resize(input.n);
    level.id.resize(input.n);
    ctx.power.box_bounds(input.x, input.y, input.n, cell.x0, cell.x1, cell.y0, cell.y1, level.hi.data(), level.lo.data());
    // L_c, a lower bound on the interference of each of the cell's users: the lower bounds of every
    // term (the far ones' from the cell where they were far, the candidates' from this one), less the
    // largest (which may be the server's).
    double tol_abs = 0.0;
    if (ctx.abs_per_mw > 0.0) {
      double sum = above.sum_mw, largest = above.largest_mw;
      for (std::size_t i = 0; i < input.n; ++i) {
        sum += level.lo[i];
        largest = std::max(largest, level.lo[i]);
      }
      tol_abs = ctx.abs_per_mw * std::max(0.0, sum - largest);
    }
    // Branch-free (far or not is a coin toss near the boundary of the near region): every candidate is
    // written at `kept`, which advances only past those not far; adding 0.0 leaves the sums' bits as
    // they are.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < input.n; ++i) {
      const double hi = level.hi[i], lo = level.lo[i];
      const bool is_far = hi - lo <= std::max(ctx.tol_rel * lo, tol_abs);
      const double estimate = 0.5 * (hi + lo);
      added += is_far ? estimate : 0.0;
      far_lo.sum_mw += is_far ? lo : 0.0;
      far_lo.largest_mw = std::max(far_lo.largest_mw, is_far ? lo : 0.0);
      level.estimate[i] = is_far ? estimate : -1.0;  // −1: not far
      level.x[kept] = input.x[i];
      level.y[kept] = input.y[i];
      level.id[kept] = input.id[i];
      kept += is_far ? 0 : 1;
    }
    output = {level.x.data(), level.y.data(), level.id.data(), kept};
    ctx.stats.bound_tests += static_cast<std::int64_t>(input.n);
    ctx.stats.estimated_pairs += static_cast<std::int64_t>(input.n - kept) * (above_task ? ctx.top_users : cell_users);
  }
  const double far_mw = far_parent + added;  // far_c = far_parent + A_c
  if (above_task) {
    visit(ctx, w.chain[depth + 1], depth + 1, output, far_mw, far_lo);
    return;
  }
  if (!leaf) {
    for (int child = cell.child_begin; child < cell.child_end; ++child)
      visit(ctx, child, depth + 1, output, far_mw, far_lo);
    return;
  }

  // A leaf: its users, with the near UAVs `output` summed exactly, far_mw for the rest, the server's
  // term out.
  ctx.stats.exact_pairs += static_cast<std::int64_t>(output.n) * cell_users;
  int cached_server = -1;
  double cached_estimate = 0.0;
  for (int slot = cell.user_begin; slot < cell.user_end; ++slot) {
    const auto u = static_cast<std::size_t>(slot);
    const int serving = slot_serving_[u];
    const double x = slot_x_[u];
    const double y = slot_y_[u];
    const double sdx = ctx.state.positions_m(0, serving) - x;
    const double sdy = ctx.state.positions_m(1, serving) - y;
    const double signal_mw = ctx.power.at_sq(sdx * sdx + sdy * sdy);
    const double near_mw = ctx.power.sum_at(output.x, output.y, output.n, x, y);
    double interference = 0.0;  // I'_k [mW]
    if (std::binary_search(output.id, output.id + output.n, serving)) {
      interference = std::max(0.0, near_mw - signal_mw) + far_mw;
    } else {
      if (serving != cached_server) {
        // The estimate the server added on the way down: at the one cell of the path where it was far
        // (each cell's candidates are in UAV order; the server is a candidate down to that cell).
        [[maybe_unused]] bool found = false;
        for (std::size_t d = 0; d <= depth && !found; ++d) {
          const Level& on_path = w.levels[d];
          if (!on_path.tested) continue;
          const int* at = std::lower_bound(on_path.input.id, on_path.input.id + on_path.input.n, serving);
          if (at == on_path.input.id + on_path.input.n || *at != serving) break;  // cannot happen
          const double estimate = on_path.estimate[static_cast<std::size_t>(at - on_path.input.id)];
          if (estimate >= 0.0) {
            cached_estimate = estimate;
            found = true;
          }
        }
        assert(found);
        cached_server = serving;
      }
      interference = near_mw + std::max(0.0, far_mw - cached_estimate);
    }
    const double sinr = signal_mw / (ctx.noise_mw + interference);
    slot_interference_mw_[u] = interference;
    slot_sinr_db_[u] = 10.0 * std::log10(sinr);
    slot_rate_mbps_[u] = shannon_rate_mbps(sinr, ctx.radio.bandwidth_hz);
  }
}

}  // namespace uav
