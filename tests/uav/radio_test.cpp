#include "uav/radio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace uav {
namespace {

// Closed form of Table 1's best case, written out independently of the implementation.
double table1_best_rate_mbps() {
  const double c = 299'792'458.0;
  const double fspl_db = 20.0 * std::log10(4.0 * std::numbers::pi * 2.0e9 * 100.0 / c);  // D = H = 100 m
  const double p_los = 1.0 / (1.0 + 4.88 * std::exp(-0.43 * (90.0 - 4.88)));            // θ = 90°
  const double pl_db = fspl_db + p_los * 0.1 + (1.0 - p_los) * 21.0;
  const double snr = std::pow(10.0, (37.0 - pl_db - (-80.0)) / 10.0);
  return 15.0e6 * std::log2(1.0 + snr) / 1e6;
}

TEST(LinkBudget, Table1BestRateIsAbout191_5MbpsInClosedForm) {
  const LinkBudget budget = link_budget(RadioParams{}, 100.0, 300.0, {});
  EXPECT_NEAR(budget.best_rate_mbps, table1_best_rate_mbps(), 1e-9);
  EXPECT_NEAR(budget.best_rate_mbps, 191.5, 0.05);
  EXPECT_NEAR(budget.best_snr_db, 38.44, 0.01);
}

TEST(LinkBudget, PaperPremiumTargetIsInfeasibleAndRegularIsNot) {
  const LinkBudget budget = link_budget(RadioParams{}, 100.0, 300.0, {300.0, 100.0});
  ASSERT_EQ(budget.targets.size(), 2u);
  EXPECT_FALSE(budget.targets[0].feasible);
  EXPECT_EQ(budget.targets[0].max_horizontal_m, 0.0);
  EXPECT_TRUE(budget.targets[1].feasible);
  // 100 Mbps reaches beyond the communication range, so the range is the limit.
  EXPECT_TRUE(budget.targets[1].limited_by_range);
  EXPECT_NEAR(budget.targets[1].max_horizontal_m, std::sqrt(300.0 * 300.0 - 100.0 * 100.0), 1e-9);
}

TEST(LinkBudget, MaxHorizontalDistanceIsWhereTheRateEqualsTheTarget) {
  const RadioParams radio;
  const LinkBudget budget = link_budget(radio, 100.0, 5000.0, {150.0});
  ASSERT_TRUE(budget.targets[0].feasible);
  ASSERT_FALSE(budget.targets[0].limited_by_range);
  const double d = budget.targets[0].max_horizontal_m;
  const double noise_mw = dbm_to_mw(radio.noise_dbm);
  EXPECT_NEAR(shannon_rate_mbps(received_power_mw(d, 100.0, radio) / noise_mw, radio.bandwidth_hz), 150.0, 1e-6);
  EXPECT_LT(shannon_rate_mbps(received_power_mw(d + 1.0, 100.0, radio) / noise_mw, radio.bandwidth_hz), 150.0);
}

TEST(Radio, LosProbabilityAtElevationEqualToAIsOneOverOnePlusA) {
  RadioParams radio;
  EXPECT_NEAR(los_probability(radio.env_a, radio), 1.0 / (1.0 + radio.env_a), 1e-15);
  EXPECT_GT(los_probability(90.0, radio), 0.999);
  EXPECT_LT(los_probability(0.0, radio), 0.2);
}

TEST(Radio, PathLossWithoutExcessIsFreeSpaceRaisedToDelta) {
  RadioParams radio;
  radio.eta_los_db = 0.0;
  radio.eta_nlos_db = 0.0;
  radio.pathloss_exponent = 3.0;
  const double d = std::hypot(120.0, 100.0);
  const double expected = 30.0 * std::log10(4.0 * std::numbers::pi * radio.carrier_hz * d / speed_of_light_mps);
  EXPECT_NEAR(path_loss_db(120.0, 100.0, radio), expected, 1e-12);
}

TEST(Radio, ElevationIsNinetyDegreesStraightBelow) {
  EXPECT_DOUBLE_EQ(elevation_deg(0.0, 100.0), 90.0);
  EXPECT_NEAR(elevation_deg(100.0, 100.0), 45.0, 1e-12);
}

TEST(Radio, ShannonRateOfSinrOneIsTheBandwidth) {
  EXPECT_DOUBLE_EQ(shannon_rate_mbps(1.0, 15e6), 15.0);
  EXPECT_DOUBLE_EQ(shannon_rate_mbps(0.0, 15e6), 0.0);
}

TEST(ReceivedPowerTable, MatchesTheExactFormulaWithin5e6AtAnyDistanceUpTo1000H) {
  // The lerp's error is set by the bin width (2^-10 of w) and the curvature of P_r in w: largest where
  // line of sight is lost (steep environments) and with a large exponent; measured at most 2.5e-6.
  RadioParams dense_urban;
  dense_urban.env_a = 27.23, dense_urban.env_b = 0.08, dense_urban.eta_los_db = 2.3, dense_urban.eta_nlos_db = 34.0;
  for (const RadioParams& environment : {RadioParams{}, dense_urban})
  for (double delta : {2.0, 2.7, 4.0})
  for (double altitude : {10.0, 100.0, 1000.0}) {
    RadioParams radio = environment;
    radio.pathloss_exponent = delta;
    const ReceivedPowerTable table(radio, altitude);
    // Steps that are no multiple of a bin: directly below, then out to 1000·H on a geometric grid.
    for (double d = 0.0; d <= 1000.0 * altitude; d = d < altitude ? d + 0.0173 * altitude : d * 1.0031) {
      const double exact = received_power_mw(d, altitude, radio);
      EXPECT_NEAR(table.at_sq(d * d) / exact, 1.0, 5e-6) << "delta " << delta << " H " << altitude << " d " << d;
    }
  }
}

TEST(ReceivedPowerTable, MeetsTheFormulaDirectlyBelowAndIsFlatBeyondItsLastBin) {
  const RadioParams radio;
  const ReceivedPowerTable table(radio, 100.0);
  for (const double altitude : {64.0, 100.0, 1000.0}) {
    const ReceivedPowerTable at(radio, altitude);
    EXPECT_NEAR(at.at_sq(0.0) / received_power_mw(0.0, altitude, radio), 1.0, 1e-12) << altitude;
  }
  // Beyond 2^20·H the power is held at its value there, far below anything a sum could notice.
  const double last = table.at_sq(1e4 * std::exp2(41.0));
  EXPECT_EQ(table.at_sq(1e4 * std::exp2(45.0)), last);
  EXPECT_EQ(table.at_sq(std::numeric_limits<double>::max()), last);
  EXPECT_LT(last, 1e-12 * table.at_sq(0.0));
  EXPECT_GT(last, 0.0);
}

TEST(RadioParams, RefusesBadValuesNamingTheParameter) {
  auto message_of = [](RadioParams radio) {
    try {
      radio.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  RadioParams r;
  r.bandwidth_hz = -1.0;
  EXPECT_NE(message_of(r).find("radio.bandwidth_hz"), std::string::npos);
  r = {};
  r.tx_power_dbm = std::nan("");
  EXPECT_NE(message_of(r).find("radio.tx_power_dbm"), std::string::npos);
  r = {};
  r.bandwidth_hz = 0.0;
  EXPECT_NE(message_of(r).find("radio.bandwidth_hz"), std::string::npos);
  r = {};
  r.channels = 0;
  EXPECT_NE(message_of(r).find("radio.channels"), std::string::npos);
  r = {};
  r.pathloss_exponent = 0.5;
  EXPECT_NE(message_of(r).find("radio.pathloss_exponent"), std::string::npos);
  EXPECT_EQ(message_of(RadioParams{}), "accepted");
}

}  // namespace
}  // namespace uav
