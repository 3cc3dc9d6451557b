#pragma once
/// @file placement.h
/// The centralised reference an operator would compute instead of the paper's distributed controller
/// (`control.mode = "kmeans"`): every `control.replan_interval_s`, cluster the users where they are now
/// into at most one cluster per alive UAV, none above the capacity N^max; send the UAVs to the cluster
/// centres by minimum total travel; give premium-heavy clusters private channels while channels last.
///
/// It sees every user's position, which the paper's UAVs do not (they see only users in range): it is a
/// reference for what placement alone can achieve, not a competitor on equal terms (docs/model.md).
///
///   capacity_kmeans:       Lloyd iterations from a deterministic farthest-point start; each assignment
///                          step gives every user its nearest centre that still has room, taking the
///                          (user, centre) pairs in order of distance. Users beyond k·N^max stay out.
///   min_travel_assignment: Hungarian algorithm on the UAV-to-centre distances (a rectangular
///                          assignment: more UAVs than centres leaves some UAVs without one).
///   plan_kmeans:           both, and the channels: clusters whose users are mostly premium, most
///                          premium users first, take channels 1 … K−1; the others stay on channel 0.
/// The flight to the targets is the controller's `kmeans` mode (controller.h): the same speed and
/// acceleration limits as every mode.

#include "uav/state.h"
#include "uav/types.h"

#include <Eigen/Core>

#include <vector>

namespace uav {

/// A capacity-constrained clustering of users.
struct Clustering {
  Eigen::Matrix2Xd centres_m;          ///< 2 x k cluster centres [m] (the mean of their users).
  std::vector<int> cluster_of_user;    ///< n: the user's cluster, or −1 when capacity left it out.
  std::vector<int> sizes;              ///< k: users per cluster, each ≤ capacity.
  std::vector<int> premium_users;      ///< k: premium users per cluster.
};

/// The assignment-and-update rounds capacity_kmeans runs at most unless told otherwise (plan_kmeans's).
inline constexpr int kKmeansMaxIterations = 50;

/// Clusters `users` into min(k, n) clusters of at most `capacity` users each (k ≥ 1, capacity ≥ 1).
/// Deterministic: the same users in the same order give the same clusters, for every `threads` (worker
/// threads of the assignment steps' nearest-centre queries, 0: one per core).
[[nodiscard]] Clustering capacity_kmeans(const Users& users, int k, int capacity,
                                         int max_iterations = kKmeansMaxIterations, int threads = 1);

/// The assignment of rows to columns of `cost` (r x c) with the least total cost: for each row, its
/// column, or −1 when r > c left the row out. Every column gets a row when r ≥ c. O(max(r, c)³).
[[nodiscard]] std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

/// Where each UAV flies and on which channel.
struct Placement {
  Eigen::Matrix2Xd targets_m;    ///< 2 x m: the assigned centre, or the UAV's own position (no centre, or failed).
  std::vector<int> channels;     ///< m: the channel each UAV takes now.
  std::vector<int> cluster_of_uav;  ///< m: its cluster in `clustering`, or −1.
  Clustering clustering;
};

/// Plans the kmeans reference for the alive UAVs of `state` and `users` (n ≥ 1), with `channels` = K, on
/// `threads` worker threads (0: one per core; the plan does not depend on it).
[[nodiscard]] Placement plan_kmeans(const Users& users, const SwarmState& state, const FleetParams& fleet, int channels,
                                    int threads = 1);

}  // namespace uav
