// Unit tests of the plan predictor's geometry (walk_path.h): no SUMO. Expected values are closed forms on
// straight lanes and right-angle corners.

#include "cosim/walk_path.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace {

using cosim::chain_lanes;
using cosim::LaneShape;
using cosim::WalkPath;
using V = Eigen::Vector2d;

constexpr double kTol = 1e-9;

void expect_point(const V& got, double x, double y) {
  EXPECT_NEAR(got.x(), x, kTol);
  EXPECT_NEAR(got.y(), y, kTol);
}

TEST(WalkPath, AStraightPathGivesArcLengthAndSignedLateralOffset) {
  const WalkPath path({V(0, 0), V(100, 0)});
  EXPECT_NEAR(path.length_m(), 100.0, kTol);
  const WalkPath::Place left = path.project(V(30, 2));
  EXPECT_NEAR(left.along_m, 30.0, kTol);
  EXPECT_NEAR(left.lateral_m, 2.0, kTol);  // y up is left of walking east
  const WalkPath::Place right = path.project(V(70, -3));
  EXPECT_NEAR(right.along_m, 70.0, kTol);
  EXPECT_NEAR(right.lateral_m, -3.0, kTol);
  EXPECT_NEAR(right.distance_m, 3.0, kTol);
}

TEST(WalkPath, APointAheadOnAStraightWalkIsTheSpeedTimesTFurther) {
  const WalkPath path({V(0, 0), V(100, 0)});
  const WalkPath::Place p = path.project(V(20, 1));
  // 1.3 m/s for 10 s: 13 m further, the same 1 m to the left.
  expect_point(path.at(p.along_m + 1.3 * 10.0, p.lateral_m), 33.0, 1.0);
}

TEST(WalkPath, AWalkPastTheEndStaysAtTheEnd) {
  const WalkPath path({V(0, 0), V(10, 0)});
  expect_point(path.at(25.0), 10.0, 0.0);
  expect_point(path.at(-5.0), 0.0, 0.0);
}

TEST(WalkPath, RoundACornerTheLateralOffsetTurnsWithThePath) {
  // East 10 m, then north 10 m: 4 m past the corner is (10, 4); 1 m to the left there is x = 9.
  const WalkPath path({V(0, 0), V(10, 0), V(10, 10)});
  expect_point(path.at(14.0), 10.0, 4.0);
  expect_point(path.at(14.0, 1.0), 9.0, 4.0);
}

TEST(WalkPath, AWindowLocatesAPersonOnTheRightPassOfAPathThatDoublesBack) {
  // Out along y = 0 and back along y = 1: the point (5, 0.5) is 0.5 m from both passes.
  const WalkPath path({V(0, 0), V(10, 0), V(10, 1), V(0, 1)});
  EXPECT_NEAR(path.project(V(5, 0.5)).along_m, 5.0, kTol);  // ties: the first pass
  EXPECT_NEAR(path.project(V(5, 0.5), 12.0, 21.0).along_m, 16.0, kTol);  // within the window: the second
}

TEST(WalkPath, BadPointsAreRefused) {
  EXPECT_THROW(WalkPath(std::vector<V>{}), std::invalid_argument);
  EXPECT_THROW(WalkPath({V(0, 0), V(NAN, 1)}), std::invalid_argument);
  EXPECT_THROW((void)WalkPath().at(0.0), std::logic_error);
}

TEST(ChainLanes, OneLaneIsWalkedFromTheDepartToTheArrivalPosition) {
  const LaneShape lane{V(0, 0), V(100, 0)};
  const WalkPath forward = chain_lanes({lane}, 20.0, 70.0);
  expect_point(forward.points().front(), 20.0, 0.0);
  expect_point(forward.points().back(), 70.0, 0.0);
  // Depart beyond the arrival: walked backward, west.
  const WalkPath backward = chain_lanes({lane}, 70.0, 20.0);
  expect_point(backward.points().front(), 70.0, 0.0);
  expect_point(backward.points().back(), 20.0, 0.0);
  // A negative position counts from the lane's end (SUMO's convention).
  expect_point(chain_lanes({lane}, 0.0, -10.0).points().back(), 90.0, 0.0);
}

TEST(ChainLanes, AJunctionIsCrossedFromOneLanesExitToTheNextLanesEntry) {
  // networks/turn's corner: e1 ends at x = 994 on y = 0, n0 starts at y = 6 on x = 1000.
  const LaneShape e1{V(500, 0), V(994, 0)};
  const LaneShape n0{V(1000, 6), V(1000, 500)};
  const WalkPath path = chain_lanes({e1, n0}, 480.0, 200.0);
  expect_point(path.points().front(), 980.0, 0.0);
  expect_point(path.points().back(), 1000.0, 206.0);
  // 14 m to the corner's exit, the straight crossing of sqrt(6² + 6²), then 200 m north.
  EXPECT_NEAR(path.length_m(), 14.0 + std::sqrt(72.0) + 200.0, kTol);
}

TEST(ChainLanes, AnInstantCrossingAddsNoLengthAndJumpsToTheNextLane) {
  // SUMO's nonInteracting walkers: 14 m to e1's end, then at once on n0 at y = 6.
  const LaneShape e1{V(500, 0), V(994, 0)};
  const LaneShape n0{V(1000, 6), V(1000, 500)};
  const WalkPath path = chain_lanes({e1, n0}, 480.0, 200.0, cosim::JunctionCrossing::instant);
  EXPECT_NEAR(path.length_m(), 14.0 + 200.0, kTol);
  expect_point(path.at(13.0), 993.0, 0.0);
  expect_point(path.at(15.0), 1000.0, 7.0);
  // Nobody is located on the jump: a point near its middle goes to one of the lanes.
  const WalkPath::Place p = path.project(V(997, 3));
  EXPECT_NEAR(p.along_m, 14.0, kTol);
}

TEST(ChainLanes, LanesWalkedAgainstTheirDirectionAreEnteredAtTheirEnd) {
  // networks/turn walked backward: down n0 to the corner, then west along e1 to x = 900.
  const LaneShape e1{V(500, 0), V(994, 0)};
  const LaneShape n0{V(1000, 6), V(1000, 500)};
  const WalkPath path = chain_lanes({n0, e1}, 60.0, 400.0);
  expect_point(path.points().front(), 1000.0, 66.0);
  expect_point(path.points().back(), 900.0, 0.0);
  EXPECT_NEAR(path.length_m(), 60.0 + std::sqrt(72.0) + 94.0, kTol);
  // 70 m along: past the crossing, on e1 walking west.
  const double crossing = 60.0 + std::sqrt(72.0);
  expect_point(path.at(crossing + 10.0), 984.0, 0.0);
}

TEST(ChainLanes, AnEmptyWalkIsRefused) {
  EXPECT_THROW((void)chain_lanes({}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)chain_lanes({LaneShape{}}, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
