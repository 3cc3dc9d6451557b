// Unit tests of the velocity predictor (velocity_predictor.h), every source's fallback: no SUMO. The smoothed
// velocity is an exponential average, so after k updates Δt apart it has closed forms.

#include "cosim/velocity_predictor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

uav::Users one_user(double x, double y, std::uint64_t id = 7) {
  uav::Users users;
  users.positions_m = Eigen::Matrix2Xd(2, 1);
  users.positions_m << x, y;
  users.classes = {uav::UserClass::regular};
  users.target_rate_mbps = {10.0};
  users.ids = {id};
  return users;
}

TEST(VelocityPredictor, AUserSeenOnceIsPredictedWhereItStands) {
  cosim::VelocityPredictor predictor(1.0);
  Eigen::Matrix2Xd predicted;
  predictor.update(one_user(3.0, 4.0), 0.0, 10.0, predicted);
  EXPECT_DOUBLE_EQ(predicted(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(predicted(1, 0), 4.0);
}

TEST(VelocityPredictor, AConstantWalkIsLearntAsOneMinusExpOfTimeOverTau) {
  // 1.5 m/s east from t = 0, updates every 0.1 s, τ = 1 s: after k updates v = 1.5·(1 − e^{−0.1k}).
  cosim::VelocityPredictor predictor(1.0);
  Eigen::Matrix2Xd predicted;
  const int k = 30;
  for (int step = 0; step <= k; ++step) predictor.update(one_user(1.5 * 0.1 * step, 0.0), 0.1 * step, 10.0, predicted);
  const double v = 1.5 * (1.0 - std::exp(-0.1 * k));
  EXPECT_NEAR(predictor.velocity_mps(7).x(), v, 1e-12);
  EXPECT_NEAR(predictor.velocity_mps(7).y(), 0.0, 1e-12);
  EXPECT_NEAR(predicted(0, 0), 1.5 * 0.1 * k + 10.0 * v, 1e-9);
}

TEST(VelocityPredictor, APersonThatStopsIsForgottenAsExpOfTimeOverTau) {
  // Walks at 1 m/s long enough to be learnt, then stands: v decays as v0·e^{−t/τ}.
  cosim::VelocityPredictor predictor(2.0);
  Eigen::Matrix2Xd predicted;
  int step = 0;
  for (; step <= 400; ++step) predictor.update(one_user(0.1 * step, 0.0), 0.1 * step, 5.0, predicted);
  const double v0 = predictor.velocity_mps(7).x();
  const double x_stop = 0.1 * (step - 1);
  const double t_stop = 0.1 * (step - 1);
  for (int k = 1; k <= 20; ++k) predictor.update(one_user(x_stop, 0.0), t_stop + 0.1 * k, 5.0, predicted);
  EXPECT_NEAR(predictor.velocity_mps(7).x(), v0 * std::exp(-2.0 / 2.0), 1e-12);
}

TEST(VelocityPredictor, UsersAreFollowedByIdAndForgottenWhenTheyLeave) {
  cosim::VelocityPredictor predictor(1.0);
  Eigen::Matrix2Xd predicted;
  predictor.update(one_user(0.0, 0.0, 1), 0.0, 1.0, predicted);
  predictor.update(one_user(1.0, 0.0, 1), 1.0, 1.0, predicted);
  EXPECT_GT(predictor.velocity_mps(1).x(), 0.0);
  predictor.update(one_user(50.0, 0.0, 2), 2.0, 1.0, predicted);  // user 1 left, 2 is new
  EXPECT_DOUBLE_EQ(predictor.velocity_mps(1).x(), 0.0);
  EXPECT_DOUBLE_EQ(predicted(0, 0), 50.0);
}

TEST(VelocityPredictor, AnUpdateAtTheSameTimeChangesNothing) {
  cosim::VelocityPredictor predictor(1.0);
  Eigen::Matrix2Xd predicted;
  predictor.update(one_user(0.0, 0.0), 0.0, 1.0, predicted);
  predictor.update(one_user(1.0, 0.0), 1.0, 1.0, predicted);
  const double v = predictor.velocity_mps(7).x();
  predictor.update(one_user(1.0, 0.0), 1.0, 1.0, predicted);  // a swarm substep: the users stand still
  EXPECT_DOUBLE_EQ(predictor.velocity_mps(7).x(), v);
}

TEST(VelocityPredictor, ANonPositiveSmoothingTimeIsRefused) {
  EXPECT_THROW(cosim::VelocityPredictor(0.0), std::invalid_argument);
  EXPECT_THROW(cosim::VelocityPredictor(NAN), std::invalid_argument);
}

}  // namespace
