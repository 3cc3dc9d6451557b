// Integration tests of the plan predictor (PersonSource::predict_persons, sumo_coupling.inc) against real
// SUMO, on tests/fixtures/plans: seven walkers at exactly 1 m/s (nonInteracting) whose walks are closed forms
// (plans.rou.xml). Each test predicts at one time and compares with where SUMO has the person T later.

#include "cosim/person_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Every person's position at every step, and the plan predictions asked for at (time, horizon).
struct Trace {
  std::map<long, std::map<std::string, Eigen::Vector2d>> at;                 // step -> id -> position
  std::map<long, std::map<std::string, Eigen::Vector2d>> predicted;          // step -> id -> prediction
};

// Runs the fixture to `last_step`, predicting `horizon_s` ahead at `predict_step` (and, as a run does, at
// every step before with the same horizon, so the predictor's smoothing has the run's history).
Trace run(long predict_step, double horizon_s, long last_step) {
  cosim::SumoLaunch launch;
  launch.config = fs::path(UAVCOSIM_SOURCE_DIR) / "tests/fixtures/plans/plans.sumocfg";
  launch.step_length_s = 0.1;
  std::unique_ptr<cosim::PersonSource> source = cosim::open_libsumo(launch);
  Trace trace;
  std::vector<std::string> ids;
  Eigen::Matrix2Xd positions, predicted;
  for (long step = 1; step <= last_step; ++step) {
    source->step();
    source->read_persons(ids, positions);
    EXPECT_TRUE(source->predict_persons(horizon_s, ids, positions, predicted));
    for (std::size_t j = 0; j < ids.size(); ++j) {
      trace.at[step][ids[j]] = positions.col(static_cast<Eigen::Index>(j));
      if (step == predict_step) trace.predicted[step][ids[j]] = predicted.col(static_cast<Eigen::Index>(j));
    }
  }
  return trace;
}

TEST(PlanPrediction, AStraightWalkIsPredictedAtItsSpeedTimesT) {
  // At t = 20 s "straight" is at x = 620; 10 s at 1 m/s later at x = 630, as SUMO has it then.
  const Trace t = run(200, 10.0, 300);
  const Eigen::Vector2d p = t.predicted.at(200).at("straight");
  const Eigen::Vector2d truth = t.at.at(300).at("straight");
  EXPECT_NEAR(p.x(), 630.0, 0.05);
  EXPECT_NEAR(p.y(), 0.0, 0.05);
  EXPECT_LT((p - truth).norm(), 0.05);
}

TEST(PlanPrediction, ATurnAtAJunctionIsFollowedOntoTheNextLane) {
  // At t = 5 s "turn" is at x = 985, 9 m before e1's end; 30 s later SUMO has it on n0 at y = 27, going
  // north (its nonInteracting walkers cross the walking area in no time, and so does the predictor on
  // such a network), where extrapolating its velocity misses by 30 m.
  const Trace t = run(50, 30.0, 350);
  const Eigen::Vector2d p = t.predicted.at(50).at("turn");
  const Eigen::Vector2d truth = t.at.at(350).at("turn");
  EXPECT_NEAR(p.x(), 1000.0, 0.05);
  EXPECT_NEAR(p.y(), 6.0 + 21.0, 0.05);
  EXPECT_LT((p - truth).norm(), 0.05);
  const Eigen::Vector2d straight_on = t.at.at(50).at("turn") + Eigen::Vector2d(30.0, 0.0);
  EXPECT_GT((straight_on - truth).norm(), 25.0);
}

TEST(PlanPrediction, AWalkWalkedAgainstItsLanesIsPredictedBackward) {
  // "back" walks n0 south from y = 66, then e1 west: at t = 10 s it is at y = 56; 80 s later on e1 west of
  // the corner, at x = 964.
  const Trace t = run(100, 80.0, 900);
  const Eigen::Vector2d p = t.predicted.at(100).at("back");
  const Eigen::Vector2d truth = t.at.at(900).at("back");
  // 50 m to n0's start, then 30 m west from x = 994.
  EXPECT_NEAR(p.y(), 0.0, 0.05);
  EXPECT_NEAR(p.x(), 994.0 - 30.0, 0.05);
  EXPECT_LT((p - truth).norm(), 0.05);
}

TEST(PlanPrediction, APersonWhoJoinsAfterOthersLeftGetsAPlanOfItsOwnAndTheOthersKeepTheirs) {
  // "end" leaves at t ≈ 20 s and "late" departs at t = 30 s between "far" and "straight" in id order (the
  // predictor's plans follow that list). At t = 50 s "late" is where "straight" was at t = 20 s, x = 620:
  // 10 s ahead it is at x = 630; "straight", on since t = 0, at x = 650 + 10.
  const Trace t = run(500, 10.0, 600);
  ASSERT_EQ(t.at.at(500).count("end"), 0U);
  const Eigen::Vector2d late = t.predicted.at(500).at("late");
  EXPECT_NEAR(late.x(), 630.0, 0.05);
  EXPECT_NEAR(late.y(), 0.0, 0.05);
  EXPECT_LT((late - t.at.at(600).at("late")).norm(), 0.05);
  const Eigen::Vector2d straight = t.predicted.at(500).at("straight");
  EXPECT_NEAR(straight.x(), 660.0, 0.05);
  EXPECT_LT((straight - t.at.at(600).at("straight")).norm(), 0.05);
}

TEST(PlanPrediction, APersonWhoseWalkEndsWithinTIsPredictedAtItsArrival) {
  // "end" walks from x = 800 to its arrival at x = 820 (t ≈ 20 s): at t = 5 s, 30 s ahead is the arrival.
  const Trace t = run(50, 30.0, 60);
  const Eigen::Vector2d p = t.predicted.at(50).at("end");
  EXPECT_NEAR(p.x(), 820.0, 0.05);
  EXPECT_NEAR(p.y(), 0.0, 0.05);
}

TEST(PlanPrediction, AWaitingPersonStaysUntilItsWaitEndsThenWalksOn) {
  // "wait" waits 60 s at x = 710 from t ≈ 10 s. At t = 30 s: 20 s ahead it is still waiting, where it
  // stands; 50 s ahead (t = 80 s) it has walked about 10 m on.
  const Trace short_t = run(300, 20.0, 300);
  EXPECT_LT((short_t.predicted.at(300).at("wait") - short_t.at.at(300).at("wait")).norm(), 1e-12);
  const Trace long_t = run(300, 50.0, 800);
  const Eigen::Vector2d p = long_t.predicted.at(300).at("wait");
  const Eigen::Vector2d truth = long_t.at.at(800).at("wait");
  EXPECT_GT(p.x(), 715.0);
  EXPECT_LT((p - truth).norm(), 1.5);
}

TEST(PlanPrediction, TheEndOfAWalkLongerThanTheMarginIsSeenAndTheWaitAfterItPredicted) {
  // "far" walks 100 m to x = 620 (t ≈ 100 s); for its first ~30 m the predictor does not ask SUMO whether
  // the stage changed (sumo_coupling.inc: a walk ends only where its path does). At t = 105 s it waits
  // (until t ≈ 130 s): 40 s ahead it has walked about 15 m on, which a predictor still on the first walk
  // would put at that walk's end, x = 620.
  const Trace t = run(1050, 40.0, 1450);
  const Eigen::Vector2d p = t.predicted.at(1050).at("far");
  const Eigen::Vector2d truth = t.at.at(1450).at("far");
  EXPECT_NEAR(t.at.at(1050).at("far").x(), 620.0, 0.05);  // waiting at the first walk's end
  EXPECT_GT(p.x(), 630.0);
  EXPECT_LT((p - truth).norm(), 1.5);
}

}  // namespace
