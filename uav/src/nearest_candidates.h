#pragma once
// Association's nearest-UAV queries, answered once per bin of users instead of once per user.
//
// Each user connects to its nearest eligible UAV (association.h). At city scale a grid query per user
// (SpatialGrid::nearest: its rings, a cell walk and a branch per visited UAV) cost ~135–285 ns a user,
// the largest part of the association stage. Here the users are binned; each bin gets, once, the list
// of UAVs that can be nearest to some place in its square (a UAV whose least distance to the square
// exceeds the least, over all UAVs, of the greatest distance to it cannot be, with a margin against
// rounding), in increasing id order, and each user scans its bin's short list with the distance
// expression and the strict `<` of the per-user query. So every user gets the same UAV (least squared
// distance, ties to the lowest id) and the same squared distance, bit for bit.
//
// Units: metres, ground frame (types.h).

#include "uav/spatial_grid.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace uav::detail {

class NearestCandidates {
 public:
  /// Bins the users k with `member[k]` (at `user_at_m` [m]; non-finite ones get no bin) into squares of
  /// about the side of `points`' cells (larger when the bins would outnumber 4·members + 64), and lists
  /// for each bin that holds one the points of `points` that may be nearest to a place in it. `points`
  /// must outlive the queries and not change between them.
  void build(const Eigen::Matrix2Xd& user_at_m, const std::vector<std::uint8_t>& member, const SpatialGrid& points);

  /// The id of the point nearest to user k (a member of the last build) at (x, y) = its position [m]:
  /// least dx² + dy² (dx = point x − x), ties to the lowest id, as SpatialGrid::nearest with an
  /// accept-all predicate gives; `best_sq_m2` receives that squared distance. -1 (and +inf) when the
  /// position is not finite or no point is at a finite distance.
  [[nodiscard]] int nearest(int k, double x, double y, double& best_sq_m2) const;

  /// Number of bins that got a list, and the longest list (for the tests).
  [[nodiscard]] std::size_t lists() const { return list_start_.empty() ? 0 : list_start_.size() - 1; }
  [[nodiscard]] std::size_t longest() const { return longest_; }

 private:
  // Appends to the candidate arrays the points that may be nearest to a place in [lo_x, lo_x + side] ×
  // [lo_y, lo_y + side], in increasing id order.
  void list_square(double lo_x, double lo_y, double side, const SpatialGrid& points);

  std::vector<int> list_of_user_;  // index into list_start_, -1: no list (not a member, or not finite)
  std::vector<int> list_start_;    // candidates of list l: [list_start_[l], list_start_[l + 1])
  std::vector<double> x_m_, y_m_;  // the candidates, list after list
  std::vector<int> id_;
  std::vector<int> list_of_bin_;  // scratch
  std::vector<int> found_;        // scratch: slots of `points`
  std::size_t longest_ = 0;
};

}  // namespace uav::detail
