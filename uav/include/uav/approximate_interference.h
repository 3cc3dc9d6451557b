#pragma once
/// @file approximate_interference.h
/// The interference sum with a proven relative error, for `radio.interference_tolerance` = ε > 0
/// (rates.h dispatches here; ε = 0 is the exact sum, the paper's). Not the paper's: an option for city
/// scale, off by default. docs/model.md ("Approximate interference") has the proof and the measurements.
///
/// Why: the exact sum is every served user × every alive UAV on its serving channel, ~80 M pairs a step
/// at 100,000 users / 1,000 UAVs. Far from a UAV, the users of a small box all receive nearly the same
/// power from it, so one shared value can stand for all of them, with an error bounded by the spread.
///
/// The scheme. The served users of each channel are sorted into a quadtree of square cells over their
/// bounding square (Morton order): a cell with more than `leaf_users` users splits into its non-empty
/// quarters (quartered again while all its users fall in one), so that the cells follow the crowd's
/// density; each cell keeps the tight bounding box of its users. For a cell B and a UAV j on the channel,
/// let ρ_min and ρ_max be the least and greatest horizontal distances from j to B, and P_hi ≥ P(ρ_min),
/// P_lo ≤ P(ρ_max) bounds of the table's P there (ReceivedPowerTable::box_bounds). The table's P never
/// grows with the distance (ReceivedPowerTable::non_increasing_in_distance, checked), so every user of B
/// receives from j a power p in [P_lo, P_hi]. j is *far* for B when
///     P_hi − P_lo ≤ 2ε·max((1 − θ)·P_lo, θ·L_B / M),
/// M the number of alive UAVs on the channel, θ = budget_share, L_B a lower bound on the interference of
/// every user of B (below). Each cell, from the root down, tests the UAVs that were far for none of its
/// ancestors (vectorised, in UAV order): its users share the far ones' estimates (P_hi + P_lo)/2, each
/// within (P_hi − P_lo)/2 of p, and it hands the others to its children. At a leaf, those left are
/// *near*: summed exactly for each of its users (ReceivedPowerTable::sum_at over their gathered list). A
/// leaf of fewer than `min_test_users` users takes every UAV that reaches it as near, untested (a test
/// costs about as much as two exact terms).
///
/// The bound. For a user k with serving UAV s: the near terms are exact, and a term far for cell B errs
/// by at most ε(1 − θ)·P_lo ≤ ε(1 − θ)·p or by ε·θ·L_B/M. Summed over the at most M − 1 interferers,
/// |I' − I| ≤ ε(1 − θ)·I + ε·θ·I = ε·I, since L_B ≤ I for every cell B on k's path. L_B = Σ_j lo_j −
/// max_j lo_j over every UAV of the channel, lo_j the lower bound of j's term from B if j is a candidate
/// of B, from the ancestor where j was far otherwise: at most Σ_{j ≠ s} P_r(k, j) = I for every user k
/// of B, whatever its server. The serving term never enters I': if s is near, the leaf's exact sum
/// includes it and its exact P_r(k, s) is subtracted (as the exact path does); if s is far, the estimate
/// it added on the way down (kept per cell of the path) is subtracted again. Then SINR' lies in
/// [SINR/(1 + ε), SINR/(1 − ε)] and, log(1 + x) being concave and 0 at 0, the rate within −ε/(1 + ε)
/// and +ε/(1 − ε) of the exact rate, relatively (docs/model.md writes the steps out). A margin of 1e-9 on
/// the test absorbs the rounding of the look-ups (one ulp where two samples meet), of the bounds, of the
/// estimate and of L_B. The bound is relative to the exact sum of the same table (itself within 1e-5 of
/// the closed form, radio.h), for the sums of the same terms: adding them in another order differs by
/// rounding (~1e-15 of I + P_r(k, s)).
///
/// Order of the sums (fixed: the result is deterministic and does not depend on `threads`):
///     far_c  = far_parent + A_c down the path root → k's leaf (0 above the root), A_c the estimates of
///              the UAVs far for cell c, added in UAV index order;
///     near_k = Σ over the leaf's near UAVs in index order (sum_at);
///     I'_k   = max(0, near_k − P_r(k, s)) + far_leaf        when s is near,
///              near_k + max(0, far_leaf − estimate of s)    when s is far.
/// The work is cut into task cells (from the root, every non-leaf cell is replaced by its children until
/// there are at least `min_tasks` or only leaves), each computed whole by one thread, its path from the
/// root included, from the same inputs whichever thread runs it.
///
/// Units: positions in metres, powers in mW.

#include "uav/association.h"
#include "uav/radio.h"
#include "uav/rates.h"
#include "uav/state.h"
#include "uav/types.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace uav {

/// What the last ApproximateInterference::compute did, summed over channels. exact_pairs +
/// estimated_pairs is every served user × every alive UAV on its channel (the exact sum's pairs).
struct InterferenceStats {
  std::int64_t exact_pairs = 0;      ///< (user, UAV) terms computed exactly: near UAVs, the server included.
  std::int64_t estimated_pairs = 0;  ///< (user, UAV) terms replaced by a cell's shared estimate.
  std::int64_t bound_tests = 0;      ///< (cell, UAV) tests, two table look-ups each (the lower bounds' too).
  std::int64_t cells = 0;            ///< Cells of the trees.
  std::int64_t leaves = 0;           ///< Leaf cells.
  std::int64_t tasks = 0;            ///< Task cells (parallel work units).
};

/// Tuning of the scheme; the defaults are measured (docs/model.md). Any value keeps the bound.
struct ApproximateInterferenceTuning {
  int leaf_users = 16;      ///< A cell with at most this many users is a leaf [-], ≥ 1.
  int min_test_users = 4;   ///< A leaf with fewer users sums every UAV that reaches it exactly, untested [-].
  double budget_share = 0.25;  ///< θ, the share of ε given to the absolute test [-], [0, 1).
  int min_tasks = 16;       ///< Task cells per channel, at least (parallel work units) [-], ≥ 1.
};

/// The approximate interference sum and its buffers (reused across calls: no allocation in steady state
/// beyond growth).
class ApproximateInterference {
 public:
  ApproximateInterference() = default;
  explicit ApproximateInterference(const ApproximateInterferenceTuning& tuning) : tuning_(tuning) {}

  /// Fills `out` as compute_rates does (rates.h), with each served user's interference within
  /// ε = radio.interference_tolerance (> 0) of the exact sum, relatively. `power` must be built for
  /// `radio` and the fleet's altitude. Throws std::invalid_argument naming radio.interference_tolerance if
  /// `power` is not non_increasing_in_distance(). `threads`: as compute_rates; the result does not depend
  /// on it. `interference_mw`, when not null, receives each user's I' [mW] (0 when unserved): for tests
  /// and error studies.
  void compute(const Users& users, const SwarmState& state, const Association& association, const RadioParams& radio,
               const ReceivedPowerTable& power, UserQos& out, int threads,
               std::vector<double>* interference_mw = nullptr);

  [[nodiscard]] const InterferenceStats& stats() const { return stats_; }
  [[nodiscard]] const ApproximateInterferenceTuning& tuning() const { return tuning_; }

 private:
  struct Cell {
    double x0, x1, y0, y1;       // tight bounding box of its users [m]
    int user_begin, user_end;    // its users: sorted_users_[user_begin, user_end)
    int child_begin, child_end;  // its children, contiguous; empty for a leaf
    int parent;                  // -1 for a root
  };
  struct Task {
    int channel;
    int cell;
  };
  // A list of UAVs as structure of arrays, in UAV index order.
  struct View {
    const double* x;
    const double* y;
    const int* id;  // UAV indices
    std::size_t n;
  };
  // One cell of the current path from the root: its candidates (the UAVs not far for any cell above),
  // their bounds and estimates, and those it passes on.
  struct Level {
    View input{};
    bool tested = false;                // false: a small leaf, every candidate near
    std::vector<double> hi, lo;         // bounds of each candidate [mW]
    std::vector<double> estimate;       // per candidate: (hi + lo)/2 if far, −1 if not
    std::vector<double> x, y;           // the candidates not far, passed on
    std::vector<int> id;
  };
  // One thread's buffers.
  struct Worker {
    std::vector<int> chain;     // cells from the root to the task cell
    std::vector<Level> levels;  // by depth
  };
  struct Context;
  // The lower bounds of the terms already far for a cell's ancestors: their sum and largest [mW].
  struct LowerBound {
    double sum_mw = 0.0;
    double largest_mw = 0.0;
  };

  // Sorts the channel's served users into quadtree order and appends its cells and task cells.
  void build_tree(const Users& users, int channel);
  // One task cell's sums and its users' outputs; writes only its own cells, users and stats.
  void run_task(const Task& task, Worker& w, InterferenceStats& stats, const SwarmState& state,
                const RadioParams& radio, const ReceivedPowerTable& power);
  // The cell at `depth` of the path, given the UAVs not far for any cell above it and far_parent [mW];
  // then its children, or its users.
  void visit(Context& ctx, int id, std::size_t depth, View input, double far_parent, LowerBound above);

  ApproximateInterferenceTuning tuning_;
  InterferenceStats stats_;
  double epsilon_ = 0.0;

  // Alive UAVs by channel, index order: slots [uav_begin_[c], uav_begin_[c + 1]).
  std::vector<int> uav_begin_;
  std::vector<double> uav_x_, uav_y_;
  std::vector<int> uav_index_;
  // Served users by channel, each channel's in quadtree (Morton) order: [user_begin_[c], user_begin_[c + 1]).
  std::vector<int> user_begin_;
  std::vector<int> sorted_users_;
  // Per sorted slot: the user's position, server and target, and its results (scattered back at the end).
  std::vector<double> slot_x_, slot_y_;
  std::vector<int> slot_serving_;
  std::vector<double> slot_target_;
  std::vector<double> slot_sinr_db_, slot_rate_mbps_, slot_interference_mw_;
  std::vector<std::uint64_t> codes_, codes_scratch_;
  std::vector<int> users_scratch_;
  std::vector<int> counts_;
  std::vector<int> bucket_;
  std::vector<int> frontier_, next_frontier_;
  // Every channel's cells, breadth first: a cell's children are contiguous and follow it.
  std::vector<Cell> cells_;
  std::vector<int> cell_shift_;  // per cell: the code bits its users share
  std::vector<Task> tasks_;
  std::vector<InterferenceStats> task_stats_;
  std::vector<Worker> workers_;
};

}  // namespace uav
