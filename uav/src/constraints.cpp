#include "uav/constraints.h"

#include "uav/spatial_grid.h"

#include "braking_bounds.h"
#include "check.h"
#include "parallel.h"
#include "repeating_passes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace uav {

void ConstraintParams::validate() const {
  detail::check_positive("uav.min_separation_m", min_separation_m);
  detail::check_positive("uav.comm_range_m", comm_range_m);
  detail::check_range("control.backhaul_margin_m", backhaul_margin_m, 0.0, 1e5);
  if (!(backhaul_margin_m < comm_range_m))
    detail::fail_param("control.backhaul_margin_m", backhaul_margin_m,
                       "must be < uav.comm_range_m = " + std::to_string(comm_range_m));
  if (projection_passes < 1 || projection_passes > 1000)
    detail::fail_param("control.projection_passes", projection_passes, "must be an integer in [1, 1000]");
}

namespace {

using detail::braking_length_m;
using detail::clearance_surely_at_least;
using detail::clearance_surely_at_least_along_z;
using detail::span_surely_at_most;

// Below this a pair counts as at the floor (a check's rounding, not a violation) [m].
constexpr double kTolerance_m = 1e-9;
// The projection aims this fraction of d (of r) inside each bound, so that its last pass's
// linearisation error does not leave the check a violation to brake for.
constexpr double kSlack = 1e-4;
// project() cuts short a cycle of its passes up to this period (repeating_passes.h); longer ones run out.
constexpr int kLongestPassCycle = 8;
// From this many alive UAVs apply() finds the separation pairs and the tree on two threads.
constexpr std::size_t kParallelUavs = 128;
// After this many halvings a blend toward braking goes straight to braking.
constexpr int kHalvings = 30;
// A recovering group's expansion rate grows by this share of the most that keeps its closest chasing
// pair opening (a·D/R²) and of the acceleration limit (a/R).
constexpr double kExpansionShare = 0.5;
// A recovering pair then aims this share of the way from its floor to what the expansion gives it.
constexpr double kExpansionAim = 0.999;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The velocity the integrator makes of input u from velocity v (dynamics.cpp, the same expression).
Eigen::Vector2d next_velocity(const Eigen::Vector2d& v, const Eigen::Vector2d& u, double h, const DynamicsParams& limits) {
  const Eigen::Vector2d accel = clamp_norm(u, limits.max_accel_mps2);
  return clamp_norm(Eigen::Vector2d(v + accel * h), limits.max_speed_mps);
}

// The velocity the integrator reaches when asked for `wanted`: the limits applied as it applies them.
Eigen::Vector2d reachable(const Eigen::Vector2d& v, const Eigen::Vector2d& wanted, double h, const DynamicsParams& limits) {
  return next_velocity(v, Eigen::Vector2d((wanted - v) / h), h, limits);
}

// Braking at a_max for one step: the input and the velocity it gives.
Eigen::Vector2d braking_input(const Eigen::Vector2d& v, double h, const DynamicsParams& limits) {
  const double speed = v.norm();
  if (speed == 0.0) return Eigen::Vector2d::Zero();
  return -v * (std::min(limits.max_accel_mps2, speed / h) / speed);
}

// d e / d p for e = p‖p‖/(2a): (‖p‖ I + p pᵀ/‖p‖)/(2a), applied to w (the matrix is symmetric);
// `speed` is p.norm(), which the caller keeps.
Eigen::Vector2d braking_jacobian_times(const Eigen::Vector2d& p, double speed, const Eigen::Vector2d& w, double a) {
  if (speed == 0.0) return Eigen::Vector2d::Zero();
  return (speed * w + p * (p.dot(w) / speed)) / (2.0 * a);
}

// e = p·‖p‖/(2a) for a `speed` = p.norm() the caller has already (braking_vector_m's expression).
Eigen::Vector2d braking_vector_at_speed(const Eigen::Vector2d& p, double speed, double a) {
  return p * (speed / (2.0 * a));
}

// A bound with where it is attained: z + α·e_i − β·e_j, and the unit direction w in which moving that
// point raises the bound.
struct Witness {
  double value_m = 0.0;
  double alpha = 0.0, beta = 0.0;
  Eigen::Vector2d direction = Eigen::Vector2d(1.0, 0.0);
};

// Closest point of the segment [a, b] to the origin: its parameter t ∈ [0, 1], clamp(−a·d / ‖d‖², 0, 1)
// with d = b − a. The quotient is only computed where the clamp may keep it: a numerator below
// −‖d‖²·2^−1000 gives a quotient below zero that is no −0.0 (it cannot underflow), clamped to +0.0, and
// one above ‖d‖² a quotient ≥ 1, clamped to 1; so skipping the division there returns the same bits.
double closest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len_sq = d.squaredNorm();
  if (len_sq == 0.0) return 0.0;
  const double numerator = -a.dot(d);
  if (numerator < -len_sq * 0x1p-1000) return 0.0;
  if (numerator > len_sq) return 1.0;
  return std::clamp(numerator / len_sq, 0.0, 1.0);
}

Witness clearance_witness(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j) {
  // The four edges, each as (start, end, α and β at the start, dα and dβ along it).
  const std::array<Eigen::Vector2d, 4> corner{z, Eigen::Vector2d(z + e_i), Eigen::Vector2d(z - e_j),
                                              Eigen::Vector2d(z + e_i - e_j)};
  struct Edge { int from, to; double a0, b0, da, db; };
  constexpr std::array<Edge, 4> edges{{{0, 1, 0, 0, 1, 0}, {2, 3, 0, 1, 1, 0}, {0, 2, 0, 0, 0, 1}, {1, 3, 1, 0, 0, 1}}};
  Witness best;
  best.value_m = std::numeric_limits<double>::infinity();
  // The squared norm whose square root is best.value_m: an edge whose squared norm is not below it has
  // a norm not below best.value_m (the square root is monotone), so it needs no square root.
  double best_sq = best.value_m;
  Eigen::Vector2d best_point = z;
  for (const Edge& edge : edges) {
    const Eigen::Vector2d& a = corner[static_cast<std::size_t>(edge.from)];
    const Eigen::Vector2d& b = corner[static_cast<std::size_t>(edge.to)];
    const double t = closest_on_segment(a, b);
    const Eigen::Vector2d point = a + t * (b - a);
    const double sq = point.squaredNorm();
    if (!(sq < best_sq)) continue;
    const double dist = std::sqrt(sq);  // point.norm(), as Eigen computes it
    if (dist < best.value_m) {
      best_sq = sq;
      best.value_m = dist;
      best.alpha = edge.a0 + t * edge.da;
      best.beta = edge.b0 + t * edge.db;
      best_point = point;
    }
  }
  // Inside: z + α e_i − β e_j = 0 for some α, β in (0, 1) (a non-degenerate parallelogram).
  bool inside = false;
  const double det = -cross(e_i, e_j);  // of the columns [e_i, −e_j]
  if (std::abs(det) > 1e-12 * (e_i.squaredNorm() + e_j.squaredNorm()) && det != 0.0) {
    const double alpha = cross(-z, -e_j) / det;
    const double beta = cross(e_i, -z) / det;
    inside = alpha > 0.0 && alpha < 1.0 && beta > 0.0 && beta < 1.0;
  }
  if (best.value_m > 0.0) {
    best.direction = best_point / best.value_m;
    if (inside) best.direction = -best.direction;
  } else {
    const double zn = z.norm();
    best.direction = zn > 0.0 ? Eigen::Vector2d(z / zn) : Eigen::Vector2d(1.0, 0.0);
  }
  if (inside) best.value_m = -best.value_m;
  return best;
}

Witness span_witness(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j) {
  Witness best;
  best.value_m = -1.0;
  double best_sq = -1.0;  // as in clearance_witness: a corner whose squared norm is not above it is no farther
  for (int a = 0; a <= 1; ++a)
    for (int b = 0; b <= 1; ++b) {
      const Eigen::Vector2d corner = z + static_cast<double>(a) * e_i - static_cast<double>(b) * e_j;
      const double sq = corner.squaredNorm();
      if (!(sq > best_sq)) continue;
      const double dist = std::sqrt(sq);
      if (dist > best.value_m) {
        best_sq = sq;
        best.value_m = dist;
        best.alpha = a;
        best.beta = b;
        best.direction = dist > 0.0 ? Eigen::Vector2d(corner / dist) : Eigen::Vector2d(1.0, 0.0);
      }
    }
  return best;
}

}  // namespace

Eigen::Vector2d braking_vector_m(const Eigen::Vector2d& velocity_mps, double max_accel_mps2) {
  return braking_vector_at_speed(velocity_mps, velocity_mps.norm(), max_accel_mps2);
}

void ConstraintFilter::keep_braking(int i, const Eigen::Vector2d& velocity_mps, double max_accel_mps2) {
  const auto u = static_cast<std::size_t>(i);
  speed_[u] = velocity_mps.norm();
  braking_length_[u] = braking_length_m(velocity_mps, max_accel_mps2);
  braking_vector_.col(i) = braking_vector_at_speed(velocity_mps, speed_[u], max_accel_mps2);
}

double braking_clearance_m(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j) {
  return clearance_witness(z, e_i, e_j).value_m;
}

double braking_span_m(const Eigen::Vector2d& z, const Eigen::Vector2d& e_i, const Eigen::Vector2d& e_j) {
  return span_witness(z, e_i, e_j).value_m;
}

ConstraintFilter::ConstraintFilter(ConstraintParams params) : params_(params) { params_.validate(); }

// Pairs in the order of their UAVs' positions (rank: place in order_), first UAV then second: the order
// every pass visits them in, independent of the UAVs' indices.
namespace {
template <class PairList>
void sort_by_rank(PairList& pairs, const std::vector<int>& rank) {
  std::sort(pairs.begin(), pairs.end(), [&](const auto& p, const auto& q) {
    const int p0 = rank[static_cast<std::size_t>(p.first)], q0 = rank[static_cast<std::size_t>(q.first)];
    if (p0 != q0) return p0 < q0;
    return rank[static_cast<std::size_t>(p.second)] < rank[static_cast<std::size_t>(q.second)];
  });
}
}  // namespace

void ConstraintFilter::order_alive(const SwarmState& state) {
  const int m = state.size();
  order_.clear();
  for (int i = 0; i < m; ++i)
    if (state.alive[static_cast<std::size_t>(i)]) order_.push_back(i);
  // By position, so that every later loop visits UAVs in an order their indices do not change.
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    const double ax = state.positions_m(0, a), bx = state.positions_m(0, b);
    if (ax != bx) return ax < bx;
    const double ay = state.positions_m(1, a), by = state.positions_m(1, b);
    if (ay != by) return ay < by;
    return a < b;
  });
  rank_.assign(static_cast<std::size_t>(m), -1);
  for (std::size_t k = 0; k < order_.size(); ++k) rank_[static_cast<std::size_t>(order_[k])] = static_cast<int>(k);
}

void ConstraintFilter::find_separation_pairs(const SwarmState& state, double step_s, const DynamicsParams& limits) {
  separation_.clear();
  if (!params_.hard_separation || order_.size() < 2) return;
  const double d = params_.min_separation_m;
  const double a = limits.max_accel_mps2;
  const double v_max = limits.max_speed_mps;
  // No pair farther apart than this can come within d after one step plus both braking paths.
  const double reach_m = d + 2.0 * step_s * v_max + v_max * v_max / a + 1.0;
  std::vector<double> xs, ys;
  for (int i : order_) {
    xs.push_back(state.positions_m(0, i));
    ys.push_back(state.positions_m(1, i));
  }
  SpatialGrid grid;
  grid.build(xs, ys, order_, reach_m);
  const double reach_sq = reach_m * reach_m;
  for (int i : order_) {
    const Eigen::Vector2d qi = state.positions_m.col(i);
    grid.for_each_near(qi.x(), qi.y(), reach_m, [&](int slot) {
      const int j = grid.ids()[static_cast<std::size_t>(slot)];
      if (rank_[static_cast<std::size_t>(j)] <= rank_[static_cast<std::size_t>(i)]) return;
      if ((state.positions_m.col(j) - qi).squaredNorm() > reach_sq) return;
      Pair pair;
      pair.first = i;
      pair.second = j;
      const double now = braking_clearance_m(state.positions_m.col(i) - state.positions_m.col(j),
                                             braking_vector_m(state.velocities_mps.col(i), a),
                                             braking_vector_m(state.velocities_mps.col(j), a));
      if (now >= d - kTolerance_m) {
        pair.bound_m = d;
        pair.target_m = d * (1.0 + kSlack);
      } else {
        // Too close already: never closer than now, and apart toward d, slowing as it nears.
        ++report_.separation_violated;
        pair.bound_m = now;
        const double recovery_mps = std::min(v_max, std::sqrt(a * (d - now)));
        pair.target_m = std::min(d * (1.0 + kSlack), now + step_s * recovery_mps);
      }
      separation_.push_back(pair);
    });
  }
  sort_by_rank(separation_, rank_);
  report_.separation_pairs = static_cast<int>(separation_.size());
}

void ConstraintFilter::find_tree_links(const SwarmState& state, double step_s, const DynamicsParams& limits) {
  links_.clear();
  const std::size_t n = order_.size();
  if (!params_.keep_backhaul || n < 2) return;
  const double a = limits.max_accel_mps2;
  const double keep_m = params_.comm_range_m - params_.backhaul_margin_m;
  std::vector<Eigen::Vector2d> q(n), e(n);
  std::vector<std::uint8_t> finite(n);
  for (std::size_t k = 0; k < n; ++k) {
    q[k] = state.positions_m.col(order_[k]);
    e[k] = braking_vector_m(state.velocities_mps.col(order_[k]), a);
    finite[k] = e[k].allFinite() ? 1 : 0;
  }
  // Prim's minimum spanning tree on the spans S (dense, O(n²)), in rank order, ties to the lower rank:
  // the tree whose longest braking span is least, so its links are the last to break.
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, 0);
  std::vector<std::uint8_t> in_tree(n, 0);
  key[0] = 0.0;
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t next = n;
    for (std::size_t k = 0; k < n; ++k)
      if (!in_tree[k] && (next == n || key[k] < key[next])) next = k;
    in_tree[next] = 1;
    if (step > 0) {
      Pair link;
      const std::size_t lo = std::min(next, parent[next]), hi = std::max(next, parent[next]);
      link.first = order_[lo];
      link.second = order_[hi];
      const double now = key[next];
      if (now <= keep_m) {
        link.bound_m = keep_m;
        link.target_m = keep_m - kSlack * params_.comm_range_m;
      } else {
        // Beyond r − margin (a failure cut the graph, or the link is opening fast): never longer, and
        // shorter at a speed that slows as the gap closes.
        ++report_.bridges;
        const double gap_m = now - keep_m;
        const double closing_mps = std::min({limits.max_speed_mps, std::sqrt(a * gap_m), gap_m / 1.0});
        link.bound_m = now;
        link.target_m = now - closing_mps * step_s;
      }
      links_.push_back(link);
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (in_tree[k]) continue;
      const std::size_t lo = std::min(next, k), hi = std::max(next, k);
      const Eigen::Vector2d z = q[lo] - q[hi];
      // The span is at least ‖z‖, as computed (its first corner is z itself, span_witness, exactly where
      // z and both braking vectors are finite): where that already reaches the key, the span cannot
      // lower it, so its four corners need not be computed.
      const double z_sq = z.squaredNorm();
      if (finite[lo] && finite[hi] && std::isfinite(z_sq) && !(std::sqrt(z_sq) < key[k])) continue;
      const double s = braking_span_m(z, e[lo], e[hi]);
      if (s < key[k]) {
        key[k] = s;
        parent[k] = next;
      }
    }
  }
  sort_by_rank(links_, rank_);
  report_.tree_links = static_cast<int>(links_.size());
}

void ConstraintFilter::project(const SwarmState& state, double step_s, const DynamicsParams& limits) {
  const double h = step_s;
  const double a = limits.max_accel_mps2;
  std::vector<std::uint8_t> active_sep(separation_.size(), 0), active_link(links_.size(), 0);
  // Each UAV's speed and braking length and vector at its velocity being corrected, kept in step with it:
  // every pair visit reads them, and a UAV's velocity changes only where a constraint corrects it (the
  // same expressions of the same velocity, so the same bits as computing them at each visit).
  const auto refresh = [&](int i) { keep_braking(i, velocity_.col(i), a); };
  for (int i : order_) refresh(i);
  // One constraint's Gauss–Newton step on the two next velocities along the bound's gradient, then the
  // integrator's limits. `sign` +1: raise a floor (separation); −1: lower a ceiling (link).
  auto correct = [&](const Pair& pair, const Witness& w, double excess_m, double sign) {
    const int i = pair.first, j = pair.second;
    const Eigen::Vector2d vi = velocity_.col(i), vj = velocity_.col(j);
    const Eigen::Vector2d gi =
        h * w.direction + w.alpha * braking_jacobian_times(vi, speed_[static_cast<std::size_t>(i)], w.direction, a);
    const Eigen::Vector2d gj =
        -h * w.direction - w.beta * braking_jacobian_times(vj, speed_[static_cast<std::size_t>(j)], w.direction, a);
    const double norm_sq = gi.squaredNorm() + gj.squaredNorm();
    if (!(norm_sq > 0.0)) return;
    const double step = sign * excess_m / norm_sq;
    velocity_.col(i) = reachable(state.velocities_mps.col(i), Eigen::Vector2d(vi + step * gi), h, limits);
    velocity_.col(j) = reachable(state.velocities_mps.col(j), Eigen::Vector2d(vj + step * gj), h, limits);
    refresh(i);
    refresh(j);
    changed_[static_cast<std::size_t>(i)] = 1;
    changed_[static_cast<std::size_t>(j)] = 1;
  };
  // A pass is a function of the velocities being corrected alone (the pairs' targets are fixed, and
  // refresh() keeps the braking values as functions of those velocities), and marks the same pairs
  // active when repeated: a cycle of passes can be cut short (repeating_passes.h), the same bits.
  const auto pass = [&] {
    bool any = false;
    for (std::size_t k = 0; k < separation_.size(); ++k) {
      const Pair& pair = separation_[k];
      const int i = pair.first, j = pair.second;
      const Eigen::Vector2d z = state.positions_m.col(i) + h * velocity_.col(i) -
                                (state.positions_m.col(j) + h * velocity_.col(j));
      const double ei_m = braking_length_[static_cast<std::size_t>(i)];
      const double ej_m = braking_length_[static_cast<std::size_t>(j)];
      if (clearance_surely_at_least(z, ei_m, ej_m, pair.target_m) ||
          clearance_surely_at_least_along_z(z, braking_vector_.col(i), braking_vector_.col(j), ei_m, ej_m,
                                            pair.target_m))
        continue;
      const Witness w = clearance_witness(z, braking_vector_.col(i), braking_vector_.col(j));
      if (w.value_m >= pair.target_m) continue;
      correct(pair, w, pair.target_m - w.value_m, 1.0);
      active_sep[k] = 1;
      any = true;
    }
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const Pair& pair = links_[k];
      const int i = pair.first, j = pair.second;
      const Eigen::Vector2d z = state.positions_m.col(i) + h * velocity_.col(i) -
                                (state.positions_m.col(j) + h * velocity_.col(j));
      if (span_surely_at_most(z, braking_length_[static_cast<std::size_t>(i)],
                              braking_length_[static_cast<std::size_t>(j)], pair.target_m))
        continue;
      const Witness w = span_witness(z, braking_vector_.col(i), braking_vector_.col(j));
      if (w.value_m <= pair.target_m) continue;
      correct(pair, w, w.value_m - pair.target_m, -1.0);
      active_link[k] = 1;
      any = true;
    }
    return any;
  };
  detail::run_repeating_passes(params_.projection_passes, kLongestPassCycle, velocity_, after_pass_, pass,
                               [&] { for (int i : order_) refresh(i); });
  report_.separation_active = static_cast<int>(std::count(active_sep.begin(), active_sep.end(), 1));
  report_.links_active = static_cast<int>(std::count(active_link.begin(), active_link.end(), 1));
}

void ConstraintFilter::integrate_corrected(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2,
                                           const std::vector<double>& lambda, double step_s,
                                           const DynamicsParams& limits, Eigen::Matrix2Xd& corrected_mps2) {
  const double h = step_s;
  for (int i : order_) {
    const std::size_t iu = static_cast<std::size_t>(i);
    const Eigen::Vector2d v = state.velocities_mps.col(i);
    Eigen::Vector2d u;
    if (!changed_[iu] && lambda[iu] == 1.0) {
      u = nominal_mps2.col(i);  // untouched: bit-identical
    } else {
      const Eigen::Vector2d braked = next_velocity(v, braking_input(v, h, limits), h, limits);
      const Eigen::Vector2d wanted = braked + lambda[iu] * (velocity_.col(i) - braked);
      u = lambda[iu] == 0.0 ? braking_input(v, h, limits) : Eigen::Vector2d((wanted - v) / h);
    }
    corrected_mps2.col(i) = u;
    next_v_.col(i) = next_velocity(v, u, h, limits);
    next_q_.col(i) = state.positions_m.col(i) + next_v_.col(i) * h;
  }
}

void ConstraintFilter::find_violations(double max_accel_mps2) {
  violated_.clear();
  // Each UAV's braking length and vector at its next velocity, once per check (project()'s reason).
  for (int i : order_) keep_braking(i, next_v_.col(i), max_accel_mps2);
  for (const Pair& pair : separation_) {
    const Eigen::Vector2d z = next_q_.col(pair.first) - next_q_.col(pair.second);
    const double ei_m = braking_length_[static_cast<std::size_t>(pair.first)];
    const double ej_m = braking_length_[static_cast<std::size_t>(pair.second)];
    const double floor_m = pair.bound_m - kTolerance_m;
    if (clearance_surely_at_least(z, ei_m, ej_m, floor_m) ||
        clearance_surely_at_least_along_z(z, braking_vector_.col(pair.first), braking_vector_.col(pair.second), ei_m,
                                          ej_m, floor_m))
      continue;
    const double c = braking_clearance_m(z, braking_vector_.col(pair.first), braking_vector_.col(pair.second));
    if (c < floor_m) violated_.push_back(&pair);
  }
  for (const Pair& pair : links_) {
    const Eigen::Vector2d z = next_q_.col(pair.first) - next_q_.col(pair.second);
    if (span_surely_at_most(z, braking_length_[static_cast<std::size_t>(pair.first)],
                            braking_length_[static_cast<std::size_t>(pair.second)], pair.bound_m + kTolerance_m))
      continue;
    const double s = braking_span_m(z, braking_vector_.col(pair.first), braking_vector_.col(pair.second));
    if (s > pair.bound_m + kTolerance_m) violated_.push_back(&pair);
  }
}

void ConstraintFilter::fall_back_to_braking(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2,
                                            double step_s, const DynamicsParams& limits, bool checked,
                                            Eigen::Matrix2Xd& corrected_mps2) {
  const int m = state.size();
  std::vector<double> lambda(static_cast<std::size_t>(m), 1.0);
  std::vector<std::uint8_t> blend(static_cast<std::size_t>(m), 0);
  for (int round = 0;; ++round) {
    // The inputs of this round, the state the integrator makes of them, and every constraint on that
    // state; the UAVs of a violated one blend further toward braking. A pair that both brake holds
    // (braking keeps every bound), so the loop ends.
    // (Round 0 with `checked`: apply() has just made this check of the corrected velocities.)
    if (round > 0 || !checked) {
      integrate_corrected(state, nominal_mps2, lambda, step_s, limits, corrected_mps2);
      find_violations(limits.max_accel_mps2);
    }
    std::fill(blend.begin(), blend.end(), 0);
    bool any = false;
    for (const Pair* pair : violated_) {
      if (lambda[static_cast<std::size_t>(pair->first)] == 0.0 && lambda[static_cast<std::size_t>(pair->second)] == 0.0)
        continue;
      blend[static_cast<std::size_t>(pair->first)] = 1;
      blend[static_cast<std::size_t>(pair->second)] = 1;
      any = true;
    }
    if (!any) break;
    for (int i : order_)
      if (blend[static_cast<std::size_t>(i)]) lambda[static_cast<std::size_t>(i)] = round < kHalvings ? 0.5 * lambda[static_cast<std::size_t>(i)] : 0.0;
  }
  report_.braked_uavs = static_cast<int>(std::count_if(lambda.begin(), lambda.end(), [](double l) { return l < 1.0; }));
}

void ConstraintFilter::aim_at_group_expansion(const SwarmState& state, double step_s, const DynamicsParams& limits) {
  const double h = step_s;
  const double a = limits.max_accel_mps2;
  const std::size_t n = order_.size();
  expanding_.assign(static_cast<std::size_t>(state.size()), 0);
  // Groups: the UAVs joined by recovering pairs (union–find on ranks, the lower rank the root).
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  const auto find = [&](std::size_t k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  // A recovering pair: below d at the start (its floor is where it is, not d).
  const auto recovering = [&](const Pair& pair) { return pair.bound_m < params_.min_separation_m; };
  for (const Pair& pair : separation_) {
    if (!recovering(pair)) continue;
    const std::size_t r1 = find(static_cast<std::size_t>(rank_[static_cast<std::size_t>(pair.first)]));
    const std::size_t r2 = find(static_cast<std::size_t>(rank_[static_cast<std::size_t>(pair.second)]));
    if (r1 != r2) root[std::max(r1, r2)] = std::min(r1, r2);
  }
  // The groups that the first projection left violating a constraint (a pair or link of theirs); the
  // rest of the swarm keeps that projection's velocities.
  std::vector<std::uint8_t> failed(n, 0);
  for (const Pair* pair : violated_) {
    failed[find(static_cast<std::size_t>(rank_[static_cast<std::size_t>(pair->first)]))] = 1;
    failed[find(static_cast<std::size_t>(rank_[static_cast<std::size_t>(pair->second)]))] = 1;
  }
  std::vector<std::vector<int>> members(n);
  for (std::size_t k = 0; k < n; ++k) members[find(k)].push_back(order_[k]);
  std::vector<double> closest_m(n, std::numeric_limits<double>::infinity());
  for (const Pair& pair : separation_) {
    if (!recovering(pair)) continue;
    const double dist = (state.positions_m.col(pair.first) - state.positions_m.col(pair.second)).norm();
    const std::size_t group = find(static_cast<std::size_t>(rank_[static_cast<std::size_t>(pair.first)]));
    if (dist > 0.0) closest_m[group] = std::min(closest_m[group], dist);
  }
  for (std::size_t g = 0; g < n; ++g) {
    const std::vector<int>& group = members[g];
    if (!failed[g] || group.size() < 2 || !std::isfinite(closest_m[g])) continue;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(), mean_v = Eigen::Vector2d::Zero();
    for (int i : group) {
      centre += state.positions_m.col(i);
      mean_v += state.velocities_mps.col(i);
    }
    centre /= static_cast<double>(group.size());
    mean_v /= static_cast<double>(group.size());
    double radius_sq = 0.0, moment = 0.0, spread_sq = 0.0;
    for (int i : group) {
      const Eigen::Vector2d x = state.positions_m.col(i) - centre;
      radius_sq = std::max(radius_sq, x.squaredNorm());
      spread_sq += x.squaredNorm();
      moment += (state.velocities_mps.col(i) - mean_v).dot(x);
    }
    if (!(radius_sq > 0.0)) continue;
    const double radius = std::sqrt(radius_sq);
    const double rate_now = std::max(0.0, moment / spread_sq);  // [1/s]
    const double growth = kExpansionShare * std::min(a * closest_m[g] / radius_sq, a / radius);  // [1/s²]
    const double rate_next = rate_now + h * growth;
    ++report_.expanded_groups;
    for (int i : group) {
      const Eigen::Vector2d wanted = mean_v + rate_next * (state.positions_m.col(i) - centre);
      velocity_.col(i) = reachable(state.velocities_mps.col(i), wanted, h, limits);
      changed_[static_cast<std::size_t>(i)] = 1;
      expanding_[static_cast<std::size_t>(i)] = 1;
    }
  }
  // Each recovering pair aims at no more than the expansion gives it, so that its targets can all be had
  // at once.
  for (Pair& pair : separation_) {
    if (!recovering(pair) || !expanding_[static_cast<std::size_t>(pair.first)]) continue;
    const int i = pair.first, j = pair.second;
    const Eigen::Vector2d z = state.positions_m.col(i) + h * velocity_.col(i) - (state.positions_m.col(j) + h * velocity_.col(j));
    const double reached_m = braking_clearance_m(z, braking_vector_m(velocity_.col(i), a), braking_vector_m(velocity_.col(j), a));
    pair.target_m = reached_m > pair.bound_m ? std::min(pair.target_m, pair.bound_m + kExpansionAim * (reached_m - pair.bound_m))
                                             : pair.bound_m;
  }
}

void ConstraintFilter::apply(const SwarmState& state, const Eigen::Matrix2Xd& nominal_mps2, double step_s,
                             const DynamicsParams& limits, Eigen::Matrix2Xd& corrected_mps2, int threads) {
  const int m = state.size();
  if (nominal_mps2.rows() != 2 || nominal_mps2.cols() != m)
    throw std::invalid_argument("ConstraintFilter::apply: the nominal input must be 2 x " + std::to_string(m));
  if (!(step_s > 0.0) || !std::isfinite(step_s))
    throw std::invalid_argument("ConstraintFilter::apply: step_s must be > 0");
  report_ = {};
  corrected_mps2 = nominal_mps2;
  order_alive(state);
  // The pairs and the tree read the same order and write nothing of each other's (their own lists and
  // report fields): one task each, where each is worth waking a helper for (0.5 ms each at 300 UAVs).
  detail::for_each_task(2, order_.size() >= kParallelUavs ? threads : 1, [&](int, int task) {
    if (task == 0) {
      find_separation_pairs(state, step_s, limits);
    } else {
      find_tree_links(state, step_s, limits);
    }
  });
  if (separation_.empty() && links_.empty()) return;
  velocity_.setZero(2, m);
  speed_.resize(static_cast<std::size_t>(m));  // keep_braking()'s, for project() and fall_back_to_braking()
  braking_length_.resize(static_cast<std::size_t>(m));
  braking_vector_.resize(2, m);
  changed_.assign(static_cast<std::size_t>(m), 0);
  for (int i : order_)
    velocity_.col(i) = next_velocity(state.velocities_mps.col(i), nominal_mps2.col(i), step_s, limits);
  next_q_.resize(2, m);
  next_v_.resize(2, m);
  project(state, step_s, limits);
  bool checked = false;  // violated_ holds the check of the corrected velocities as they are
  if (report_.separation_violated > 0) {
    // A packed group can chase targets no input reaches and end with some pair closer than now, which the
    // check would brake: from rest, a fixed point. Then every group it could not hold starts again from
    // its own expansion, which opens all of its pairs at once.
    const std::vector<double> untouched(static_cast<std::size_t>(m), 1.0);
    integrate_corrected(state, nominal_mps2, untouched, step_s, limits, corrected_mps2);
    find_violations(limits.max_accel_mps2);
    checked = violated_.empty();
    if (!checked) {
      aim_at_group_expansion(state, step_s, limits);
      project(state, step_s, limits);
    }
  }
  fall_back_to_braking(state, nominal_mps2, step_s, limits, checked, corrected_mps2);
}

}  // namespace uav
