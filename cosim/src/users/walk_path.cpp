#include "cosim/walk_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cosim {

namespace {

constexpr double kMergeM = 1e-3;  // points closer than this are one point

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Arc length of a lane's shape at each of its points.
std::vector<double> arc_lengths(const LaneShape& shape) {
  std::vector<double> s(shape.size(), 0.0);
  for (std::size_t k = 1; k < shape.size(); ++k) s[k] = s[k - 1] + (shape[k] - shape[k - 1]).norm();
  return s;
}

// The point of `shape` at arc length `pos_m` (clamped).
Eigen::Vector2d point_on(const LaneShape& shape, const std::vector<double>& s, double pos_m) {
  pos_m = std::clamp(pos_m, 0.0, s.back());
  const auto k = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), pos_m) - s.begin());
  if (k >= shape.size()) return shape.back();
  const double seg = s[k] - s[k - 1];
  const double t = seg > 0.0 ? (pos_m - s[k - 1]) / seg : 0.0;
  return shape[k - 1] + t * (shape[k] - shape[k - 1]);
}

// Appends the part of `shape` from arc length `from_m` to `to_m` (backward when to_m < from_m).
void append_part(const LaneShape& shape, double from_m, double to_m, std::vector<Eigen::Vector2d>& out) {
  const std::vector<double> s = arc_lengths(shape);
  from_m = std::clamp(from_m, 0.0, s.back());
  to_m = std::clamp(to_m, 0.0, s.back());
  out.push_back(point_on(shape, s, from_m));
  if (to_m >= from_m) {
    for (std::size_t k = 0; k < shape.size(); ++k)
      if (s[k] > from_m && s[k] < to_m) out.push_back(shape[k]);
  } else {
    for (std::size_t k = shape.size(); k-- > 0;)
      if (s[k] < from_m && s[k] > to_m) out.push_back(shape[k]);
  }
  out.push_back(point_on(shape, s, to_m));
}

// SUMO's lane positions: a negative one counts from the lane's end.
double lane_pos(double pos_m, double length_m) { return pos_m < 0.0 ? length_m + pos_m : pos_m; }

// Whether a lane is entered at its start (walked forward) given the point the walk arrives from.
bool entered_at_start(const LaneShape& lane, const Eigen::Vector2d& from) {
  return (lane.front() - from).squaredNorm() <= (lane.back() - from).squaredNorm();
}

}  // namespace

WalkPath::WalkPath(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& jumps) {
  if (points.empty()) throw std::invalid_argument("WalkPath: a path needs at least one point");
  if (!jumps.empty() && jumps.size() != points.size())
    throw std::invalid_argument("WalkPath: one jump flag per point, or none");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d& p = points[k];
    if (!p.allFinite()) throw std::invalid_argument("WalkPath: a point is not finite");
    if (!points_.empty() && (p - points_.back()).norm() < kMergeM) continue;
    const bool jump = !points_.empty() && !jumps.empty() && jumps[k];
    cumulative_m_.push_back(points_.empty() ? 0.0 : cumulative_m_.back() + (jump ? 0.0 : (p - points_.back()).norm()));
    jump_.push_back(jump);
    points_.push_back(p);
  }
}

WalkPath::Place WalkPath::project(const Eigen::Vector2d& point, double from_m, double to_m) const {
  if (points_.empty()) throw std::logic_error("WalkPath::project: the path is empty");
  from_m = std::clamp(from_m, 0.0, length_m());
  to_m = std::clamp(to_m, from_m, length_m());
  Place best;
  double best_sq = std::numeric_limits<double>::infinity();
  // Only the points and segments within the window: the first is found by bisection (a city walk has
  // hundreds of points, and a person is located every step).
  const auto first = static_cast<std::size_t>(
      std::lower_bound(cumulative_m_.begin(), cumulative_m_.end(), from_m) - cumulative_m_.begin());
  const std::size_t begin = first > 0 ? first - 1 : 0;
  // The path's points too (a path of one point, or pieces between jumps that are single points).
  for (std::size_t k = begin; k < points_.size() && cumulative_m_[k] <= to_m; ++k) {
    if (cumulative_m_[k] < from_m) continue;
    const double sq = (point - points_[k]).squaredNorm();
    if (sq < best_sq) {
      best_sq = sq;
      best.along_m = cumulative_m_[k];
      best.distance_m = std::sqrt(sq);
      best.lateral_m = 0.0;
    }
  }
  for (std::size_t k = std::max<std::size_t>(begin, 1); k < points_.size(); ++k) {
    const double s0 = cumulative_m_[k - 1], s1 = cumulative_m_[k];
    if (s0 > to_m) break;
    if (jump_[k] || s1 < from_m) continue;  // nobody walks a jump
    const Eigen::Vector2d a = points_[k - 1];
    const Eigen::Vector2d d = points_[k] - a;
    const double len = s1 - s0;
    // The segment's part inside the window, as parameters of its length.
    const double t_lo = std::max(0.0, (from_m - s0) / len), t_hi = std::min(1.0, (to_m - s0) / len);
    const double t = std::clamp((point - a).dot(d) / (len * len), t_lo, t_hi);
    const Eigen::Vector2d q = a + t * d;
    const double sq = (point - q).squaredNorm();
    // Ties: the smaller arc length; at equal arc length the segment, which knows the side.
    if (sq < best_sq || (sq == best_sq && s0 + t * len <= best.along_m)) {
      best_sq = sq;
      best.along_m = s0 + t * len;
      best.distance_m = std::sqrt(sq);
      best.lateral_m = cross(d, point - q) >= 0.0 ? best.distance_m : -best.distance_m;
    }
  }
  return best;
}

Eigen::Vector2d WalkPath::at(double along_m, double lateral_m) const {
  if (points_.empty()) throw std::logic_error("WalkPath::at: the path is empty");
  if (points_.size() == 1) return points_.front();
  along_m = std::clamp(along_m, 0.0, length_m());
  auto k = static_cast<std::size_t>(std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), along_m) -
                                    cumulative_m_.begin());
  k = std::clamp<std::size_t>(k, 1, points_.size() - 1);
  if (jump_[k]) return points_[k];  // at a jump's arc length: the piece after it begins
  const Eigen::Vector2d a = points_[k - 1];
  const Eigen::Vector2d d = points_[k] - a;
  const double len = cumulative_m_[k] - cumulative_m_[k - 1];
  const Eigen::Vector2d left(-d.y() / len, d.x() / len);
  return a + (along_m - cumulative_m_[k - 1]) / len * d + lateral_m * left;
}

WalkPath chain_lanes(const std::vector<LaneShape>& lanes, double depart_pos_m, double arrival_pos_m,
                     JunctionCrossing crossing) {
  if (lanes.empty()) throw std::invalid_argument("chain_lanes: a walk needs at least one lane");
  for (const LaneShape& lane : lanes)
    if (lane.empty()) throw std::invalid_argument("chain_lanes: a lane has no shape");
  std::vector<Eigen::Vector2d> points;
  std::vector<bool> jumps;
  const std::size_t n = lanes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const LaneShape& lane = lanes[i];
    const double length = arc_lengths(lane).back();
    double from_m = 0.0, to_m = 0.0;
    if (i == 0) {
      from_m = lane_pos(depart_pos_m, length);
      if (n == 1) {
        to_m = lane_pos(arrival_pos_m, length);
      } else {
        // Toward the end nearer the next lane (either of its ends: it may be walked either way).
        const LaneShape& next = lanes[1];
        const double to_front = std::min((lane.front() - next.front()).squaredNorm(), (lane.front() - next.back()).squaredNorm());
        const double to_back = std::min((lane.back() - next.front()).squaredNorm(), (lane.back() - next.back()).squaredNorm());
        to_m = to_back <= to_front ? length : 0.0;
      }
    } else {
      const bool forward = entered_at_start(lane, points.back());
      from_m = forward ? 0.0 : length;
      to_m = i + 1 == n ? lane_pos(arrival_pos_m, length) : (forward ? length : 0.0);
    }
    // The junction between two lanes: the segment from the previous part's last point to this part's
    // first, walked (straight) or jumped (instant).
    const std::size_t first = points.size();
    append_part(lane, from_m, to_m, points);
    jumps.resize(points.size(), false);
    if (i > 0 && crossing == JunctionCrossing::instant) jumps[first] = true;
  }
  return WalkPath(points, jumps);
}

}  // namespace cosim
