#pragma once
/// @file walk_path.h
/// The way a person still has to walk, as one polyline, and where the person will be on it: the
/// geometry of the plan predictor (control.anticipation_predictor = "plan"), without SUMO.
///
/// A SUMO walk is a list of edges; a pedestrian walks each edge's sidewalk lane, forward or backward,
/// and crosses the junction between two edges on a walking area. `chain_lanes` turns the lanes' shapes
/// into the polyline walked: each lane is entered at its end nearer the previous lane's exit (so the
/// direction of a lane needs no network lookup), junctions are crossed in a straight line from one lane's
/// exit to the next one's entry (a walking area's path is close to that line), and the path ends at the
/// walk's arrival position. A person is then located on it by projection (`project`), which carries the
/// person's sideways offset from the lane's centre line, and `at` gives the point a walking distance
/// further on, keeping that offset.
///
/// Frame: SUMO's network coordinates [m], x east, y north; "left" is to the left of the walking direction.

#include <Eigen/Core>

#include <vector>

namespace cosim {

/// A polyline walked from its first point to its last, with its arc length.
class WalkPath {
 public:
  /// An empty path (length 0; `at` is then API misuse).
  WalkPath() = default;
  /// The path through `points` [m] in order; consecutive points closer than 1 mm are merged. Where
  /// `jumps` (empty, or one flag per point) flags a point, the path jumps to it from the point before,
  /// with no arc length in between (a junction SUMO's nonInteracting walkers cross in no time). Throws
  /// std::invalid_argument when `points` is empty, holds a non-finite coordinate, or `jumps` has another size.
  explicit WalkPath(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& jumps = {});

  /// Total arc length [m], ≥ 0.
  [[nodiscard]] double length_m() const { return cumulative_m_.empty() ? 0.0 : cumulative_m_.back(); }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  [[nodiscard]] const std::vector<Eigen::Vector2d>& points() const { return points_; }

  /// A point's place on the path: the arc length of its nearest point on the path [m] and its signed
  /// distance from the path there [m] (positive to the left of the walking direction).
  struct Place {
    double along_m = 0.0;
    double lateral_m = 0.0;
    double distance_m = 0.0;  ///< |point − nearest point on the path| [m], ≥ 0.
  };
  /// The nearest place to `point` among the path's points with arc length in [from_m, to_m] (clamped to
  /// the path); ties go to the smaller arc length, so a path that passes the same spot twice locates a
  /// person on its first pass within the window. Requires a non-empty path.
  [[nodiscard]] Place project(const Eigen::Vector2d& point, double from_m, double to_m) const;
  /// The same over the whole path.
  [[nodiscard]] Place project(const Eigen::Vector2d& point) const { return project(point, 0.0, length_m()); }

  /// The point at arc length `along_m` (clamped to [0, length]), `lateral_m` to the left of the walking
  /// direction of the segment it lies on [m]. Requires a non-empty path.
  [[nodiscard]] Eigen::Vector2d at(double along_m, double lateral_m = 0.0) const;

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_m_;  // arc length at each point; cumulative_m_[0] = 0
  std::vector<bool> jump_;            // jump_[k]: the path jumps from point k − 1 to point k
};

/// How a walk crosses the junction between two of its lanes.
enum class JunctionCrossing {
  straight,  ///< Walked in a straight line from one lane's exit to the next one's entry (SUMO's striping
             ///< model walks the walking area, a path close to that line).
  instant,   ///< In no time (SUMO's nonInteracting model puts the walker on the next lane at once).
};

/// One lane of a walk: its shape as SUMO gives it (from the lane's start to its end) [m].
using LaneShape = std::vector<Eigen::Vector2d>;

/// The path walked along `lanes` (a walk's edges' pedestrian lanes in walking order): from `depart_pos_m`
/// on the first lane to `arrival_pos_m` on the last, both measured along their lane from the lane's start
/// (SUMO's departPos and arrivalPos; a negative value counts from the lane's end). The first lane is walked
/// toward its end nearer the second lane (with one lane: from the depart toward the arrival position), every
/// further lane from its end nearer the previous exit. Throws std::invalid_argument when `lanes` is empty or
/// a lane has no point.
[[nodiscard]] WalkPath chain_lanes(const std::vector<LaneShape>& lanes, double depart_pos_m, double arrival_pos_m,
                                   JunctionCrossing crossing = JunctionCrossing::straight);

}  // namespace cosim
