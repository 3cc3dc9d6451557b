#pragma once
/// @file constraints.h
/// P0's two swarm constraints held as hard constraints, as a part any controller can use: a safety filter
/// that takes the frozen state and a controller's nominal input and returns an input under which, after
/// the integrator's step (dynamics.h), every pair of alive UAVs stays at least d apart and a spanning
/// tree of the alive UAVs keeps its links within r − margin.
///
/// Why a filter on the next state, with braking room: the integrator limits each UAV to a_max and v_max,
/// so a constraint that only reacts once two UAVs are at d cannot stop them. The filter keeps every
/// pair inside a set from which "every UAV brakes" (each decelerates at a_max along its own velocity
/// until it stops) keeps the constraints for good; that manoeuvre is always available, so the filter
/// always has an answer (docs/model.md, "The constrained reading", gives the proof).
///
/// The clearance of a pair. Braking from velocity p_i, UAV i moves along the segment from q_i to
/// q_i + e_i, e_i = p_i·‖p_i‖/(2·a_max) (the braking distance ‖p_i‖²/(2·a_max); semi-implicit Euler
/// brakes within it). Every relative position the pair can reach while both brake lies in the
/// parallelogram P_ij = {q_i − q_j + α·e_i − β·e_j : α, β ∈ [0, 1]}, whatever the timing, so
///   clearance C_ij = signed distance from the origin to P_ij   (negative inside: the paths cross)
///   span      S_ij = the largest ‖z‖ over P_ij                  (at one of its four corners)
/// bound the distance from below and above over the whole braking manoeuvre. Braking one step lands in a
/// sub-parallelogram, so C never falls and S never grows while everyone brakes. With p = 0 both are
/// ‖q_i − q_j‖.
///
/// The constraints on the next state (q', p') the integrator makes of the returned input:
///   separation  C'_ij ≥ f_ij,  f_ij = d when C_ij ≥ d − 1e-9 m now, else C_ij (a pair already too
///               close, or whose braking paths would bring it too close: never closer than now, and the
///               filter pushes it apart toward d at sqrt(a_max·(d − C_ij)), at most v_max);
///   backhaul    S'_ij ≤ g_ij on the links of a minimum spanning tree of the alive UAVs (weights S_ij),
///               g_ij = max(r − margin, S_ij): never longer than now once beyond r − margin. A link of
///               the tree longer than r − margin now (a bridge: a failure cut the graph, or the link is
///               opening fast) is also shortened: the projection aims at S_ij − h·w, a closing speed
///               w = min(v_max, sqrt(a_max·gap), gap/1 s) for the gap beyond r − margin, so the two parts
///               fly toward each other along their closest pair (the tree joins parts by it) and slow
///               as they meet; the tree's other links draw each part along.
///
/// How: Gauss–Seidel projection of the next velocities on the constraints (each one's gradient, then
/// the integrator's limits), a fixed number of passes, in an order fixed by the UAVs' positions. When
/// some pair is below d and the projected velocities violate a constraint (a packed group's targets
/// cannot all be had at once), a second projection starts every recovering group (UAVs joined by pairs
/// below d) that has a violated pair or link from its expansion about its centre (the rest keep the
/// first projection's velocities), the expansion rate growing at half of min(a·D/R², a/R) (D its
/// closest pair, R its farthest UAV from the centre), and aims each recovering pair at no more than
/// that expansion gives it, which opens every pair of the group at once. Then a check of every
/// constraint on the integrator's actual result, and for the UAVs of any pair still
/// violating, a blend of their corrected velocity toward braking, halved until every constraint holds
/// (braking satisfies all of them). Deterministic: single-threaded, every loop in the order of the UAVs'
/// positions (x, then y), so that the result does not depend on the UAVs' indices (except for UAVs at
/// exactly the same place) nor on any thread count. An input under which nothing is violated is
/// returned bit-identical.
///
/// Frames and units: the ground frame [m] (x east, y north), velocities [m/s], inputs [m/s²], the step [s].

#include "uav/dynamics.h"
#include "uav/state.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace uav {

/// What the filter holds. Every field: unit, valid range.
struct ConstraintParams {
  bool hard_separation = true;      ///< Hold every alive pair ≥ min_separation_m apart.
  bool keep_backhaul = true;        ///< Hold a spanning tree of links ≤ comm_range_m − backhaul_margin_m.
  double min_separation_m = 100.0;  ///< d [m], > 0.
  double comm_range_m = 300.0;      ///< r [m], > backhaul_margin_m.
  double backhaul_margin_m = 10.0;  ///< r − margin is the longest link the tree keeps [m], [0, r).
  int projection_passes = 64;       ///< Gauss–Seidel passes before the check [-], [1, 1000].
  /// Throws std::invalid_argument naming the field ("control.<field>", "uav.<field>").
  void validate() const;
};

/// What the filter did in one call (diagnostics for tests and benchmarks; no output reads them).
struct ConstraintReport {
  int separation_pairs = 0;      ///< Pairs checked for separation (within reach of each other).
  int separation_active = 0;     ///< Pairs whose constraint corrected the input in a projection pass.
  int separation_violated = 0;   ///< Pairs below d at the start (recovering).
  int tree_links = 0;            ///< Links of the spanning tree held.
  int links_active = 0;          ///< Tree links whose constraint corrected the input.
  int bridges = 0;               ///< Tree links longer than r − margin (parts to reconnect).
  int braked_uavs = 0;           ///< UAVs whose corrected velocity was blended toward braking.
  int expanded_groups = 0;       ///< Recovering groups aimed at their expansion (a second projection).
};

/// A distance-based lower and upper bound on a pair over "both brake" (the file comment): the clearance
/// C (signed) and the span S [m] of z = q_i − q_j with braking vectors e_i, e_j.
[[nodiscard]] double braking_clearance_m(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j);
[[nodiscard]] double braking_span_m(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j);
/// e = p·‖p‖/(2·a_max): where braking at a_max from velocity p [m/s] stops, relative to here [m].
[[nodiscard]] Eigen::Vector2d braking_vector_m(const Eigen::Vector2d& velocity_mps, double max_accel_mps2);

/// The safety filter. Keeps scratch buffers between calls (one instance per swarm).
class ConstraintFilter {
 public:
  explicit ConstraintFilter(ConstraintParams params);

  /// The input (2 x m) [m/s²] to integrate instead of `nominal_mps2` over `step_s` [s] > 0 from `state`
  /// under `limits`: written into `corrected_mps2` (resized; may alias nothing). Columns of failed UAVs
  /// are copied unchanged (the swarm zeroes them). Each corrected column is within the acceleration
  /// limit and keeps the next speed within the speed limit, so the integrator's clamps do not alter it.
  /// `threads` (0: one per core) may find the pairs and the tree at once; the result is the same bits
  /// for every thread count (the projection itself is sequential).
  void apply(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2, double step_s,
             const DynamicsParams& limits, Eigen::Matrix2Xd& corrected_mps2, int threads = 1);

  [[nodiscard]] const ConstraintParams& params() const { return params_; }
  /// What the last apply() did.
  [[nodiscard]] const ConstraintReport& last_report() const { return report_; }

 private:
  struct Pair {
    int first = 0, second = 0;  // UAV indices, `first` earlier in the position order
    double bound_m = 0.0;       // separation: the floor f; link: the ceiling g (the check's)
    double target_m = 0.0;      // what the projection aims at (a little inside the bound)
  };
  void order_alive(const SwarmState& state);
  void find_separation_pairs(const SwarmState& state, double step_s, const DynamicsParams& limits);
  void find_tree_links(const SwarmState& state, double step_s, const DynamicsParams& limits);
  void project(const SwarmState& state, double step_s, const DynamicsParams& limits);
  // Stores UAV i's speed, braking length and braking vector at `velocity_mps` in the members below.
  void keep_braking(int i, const Eigen::Vector2d& velocity_mps, double max_accel_mps2);
  // The next state (next_q_, next_v_) and inputs of the corrected velocities blended toward braking by
  // `lambda` (1: as corrected; 0: braking), and the constraints that state violates (violated_).
  void integrate_corrected(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2, const std::vector<double>& lambda,
                           double step_s, const DynamicsParams& limits, Eigen::Matrix2Xd& corrected_mps2);
  void find_violations(double max_accel_mps2);
  // For every recovering group (UAVs joined by pairs below d) that the projection left violating a
  // constraint (violated_): its members' corrected velocities set to the group's expansion about its
  // centre, and its recovering pairs' targets lowered to what that expansion gives them; the rest keep
  // theirs (docs/model.md, "A packed group that starts inside d").
  void aim_at_group_expansion(const SwarmState& state, double step_s, const DynamicsParams& limits);
  // `checked`: violated_ already holds the check of the corrected velocities (its first round's).
  void fall_back_to_braking(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2, double step_s,
                            const DynamicsParams& limits, bool checked, Eigen::Matrix2Xd& corrected_mps2);

  ConstraintParams params_;
  ConstraintReport report_;
  std::vector<int> order_;        // alive UAVs by position (x, then y, then index)
  std::vector<int> rank_;         // position of each UAV in order_ (-1: failed)
  std::vector<Pair> separation_;  // sorted by the ranks of (first, second)
  std::vector<Pair> links_;       // the tree's links, sorted likewise
  Eigen::Matrix2Xd velocity_;     // the next velocities being corrected [m/s]
  std::vector<std::uint8_t> changed_;  // velocity differs from the nominal one
  // keep_braking(): at each UAV's velocity being corrected (project) or next one (fall_back_to_braking) …
  std::vector<double> speed_;           // … ‖p‖ [m/s], …
  std::vector<double> braking_length_;  // … ‖e‖ [m] …
  Eigen::Matrix2Xd braking_vector_;     // … and e itself [m]
  Eigen::Matrix2Xd next_q_, next_v_;    // integrate_corrected()'s [m], [m/s]
  std::vector<const Pair*> violated_;   // find_violations()'s
  std::vector<std::uint8_t> expanding_; // aim_at_group_expansion(): UAV set to its group's expansion
  std::vector<Eigen::Matrix2Xd> after_pass_;  // project(): the velocities after its latest passes
};

}  // namespace uav
