#pragma once
// The qos controller's repulsion set, found once per bin of users instead of once per user.
//
// A user below target pushes every alive UAV within the horizontal range r of it (qos.cpp). Asking the
// UAV grid for each of 20,000 users cost more per pushed UAV than the push itself (a grid walk, an id
// lookup and branches per candidate: ~15 ns a pair against ~3 ns for the interference sum's). Here the
// pushing users are binned; each bin gets, once, the list of alive UAVs within r of its rectangle (a
// superset of every one of its users' sets, structure of arrays), and each user runs a vectorised loop
// over its bin's list (repulsion_kernel) before the exact per-pair tests. The pushed set of a user and
// every term are those of the per-user query, bit for bit; the sums run per list (qos.cpp says in which
// order).

#include "uav/spatial_grid.h"
#include "uav/state.h"

#include "../cpu_dispatch.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace uav::detail {

/// The alive UAVs that may lie within `range_m` of some user of a bin: coordinates [m], ids and channels.
struct CandidateList {
  std::vector<double> x_m, y_m;
  std::vector<int> id, channel;
  std::vector<double> id_d, channel_d;  // the same as doubles (repulsion_terms)
};

class RepulsionCandidates {
 public:
  /// Bins the users k with `pushes[k]` (at `user_at_m`, [m]) into squares of about range_m / 8 (larger
  /// when the users are spread so far that the bins would outnumber 4·pushing users + 64), and lists for
  /// each bin that holds one the alive UAVs of `alive_grid` (ids index `state`) within `range_m` of the
  /// bin's square, with a margin against rounding, in increasing id order. With `pushed_channel` (one
  /// entry per user; empty: none) a user k with pushed_channel[k] ≥ 0 gets its bin's list of the UAVs on
  /// that channel only (the robust reading's co-channel set; -1: every channel). Why: the UAVs off the
  /// channel are outside such a user's set, and listing them cost a term and a scatter of +0.0 each.
  /// The bins' and lists' making runs on `threads` worker threads (0: one per core; parallel.h), the
  /// same lists in the same order for every count.
  void build(const Eigen::Matrix2Xd& user_at_m, const std::vector<std::uint8_t>& pushes,
             const std::vector<int>& pushed_channel, const SpatialGrid& alive_grid, const SwarmState& state,
             double range_m, int threads = 1);

  /// The list of user k's bin; k must be a pushing user of the last build.
  [[nodiscard]] const CandidateList& for_user(int k) const;

  /// The index of user k's list (k a pushing user of the last build), in [0, lists()), and that list.
  [[nodiscard]] int list_of(int k) const;
  [[nodiscard]] const CandidateList& list(int l) const { return lists_[static_cast<std::size_t>(l)]; }
  /// Number of lists of the last build, and their candidates in all (scratch sizes).
  [[nodiscard]] int lists() const { return static_cast<int>(lists_.size()); }
  [[nodiscard]] std::size_t entries() const { return entries_; }

  /// The longest list [-] (scratch sizes).
  [[nodiscard]] std::size_t longest() const { return longest_; }

 private:
  std::vector<int> list_of_user_;  // -1: not pushing
  std::vector<int> found_of_bin_;  // -1: no pushing user there; else its entry in found_
  struct BinUavs {
    std::vector<int> uavs;                          // every alive UAV within reach of the bin, by id
    std::vector<std::pair<int, int>> list_of_channel;  // (channel or -1, its list in lists_)
  };
  std::vector<BinUavs> found_;
  std::vector<CandidateList> lists_;
  std::size_t longest_ = 0;
  std::size_t entries_ = 0;
};

/// For each candidate c of `list`, the repulsion term of the user at (x, y) [m] on it, as qos.cpp's
/// per-pair term computes it: z = (x − list.x_m[c], y − list.y_m[c]), t = weight · z / sqrt(1 + ε‖z‖²)
/// (sigma_gradient's operations and order, then the weight), subtracted from (acc_x, acc_y)[c] and 1.0
/// added to acc_count[c] when the candidate is in the user's set (its id is neither `serving` nor
/// `attractor`, its channel is `pushed_channel` unless that is -1, and ‖z‖² ≤ `range_sq_m2`); the
/// accumulators are left as they were (−0.0 included) otherwise. Why accumulate per candidate: the users
/// of a bin share its list, so their sums stay in the list's order, in vector lanes, instead of a scalar
/// scatter into every pushed UAV's column per pair (qos.cpp adds each list's sums to the columns once per
/// chunk of users). One branch-free loop that GCC vectorises (repulsion_kernel.cpp is compiled with
/// -fno-math-errno, which changes no result), with AVX2 or AVX-512 when the CPU has them (the same bits:
/// cpu_dispatch.h).
void repulsion_accumulate(const CandidateList& list, double x, double y, double epsilon_per_m2, double weight,
                          int serving, int attractor, int pushed_channel, double range_sq_m2, double* acc_x,
                          double* acc_y, double* acc_count);

/// repulsion_accumulate built for `isa` (which must be isa_available()): tests compare the builds' bits.
void repulsion_accumulate_for(Isa isa, const CandidateList& list, double x, double y, double epsilon_per_m2,
                              double weight, int serving, int attractor, int pushed_channel, double range_sq_m2,
                              double* acc_x, double* acc_y, double* acc_count);

}  // namespace uav::detail
