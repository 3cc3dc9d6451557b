// summary.json's time to recover after failures, recomputed from the recorded timeseries.csv; and
// `[run] failures = false`, which a sweep uses to compare runs with and without failures.

#include "test_support.h"

#include <gtest/gtest.h>

#include <optional>

namespace cosim {
namespace {

using testing::fresh_dir;
using testing::read_csv;
using testing::read_json;
using testing::run_uavcosim;
using testing::source_dir;

// The definition of docs/outputs.md, applied to the recorded rows of one class.
std::optional<double> recovery_from_rows(const std::vector<std::vector<std::string>>& rows, std::size_t column,
                                         double failure_time_s, double& before) {
  std::size_t first_after = 1;
  while (first_after < rows.size() && std::stod(rows[first_after][0]) < failure_time_s - 1e-9) ++first_after;
  before = std::stod(rows[first_after - 1][column]);
  if (before == 0.0) return std::nullopt;  // nothing to recover
  bool dropped = false;
  for (std::size_t r = first_after; r < rows.size(); ++r) {
    const double v = std::stod(rows[r][column]);
    if (!dropped && v < before - 1e-9) dropped = true;
    if (dropped && v >= before - 1e-9) return std::stod(rows[r][0]) - failure_time_s;
  }
  if (!dropped) return 0.0;
  return std::nullopt;
}

TEST(Recovery, SummaryRecoveryTimesFollowFromTheRecordedTimeseries) {
  const auto out = fresh_dir("recovery");
  const auto scenario = source_dir() / "routes/paper/rectangle.toml";
  const auto result = run_uavcosim("run '" + scenario.string() + "' --out '" + out.string() +
                                   "' --quiet --set control.reading=robust --set run.duration_s=40 --set run.record_users_every_s=0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = read_json(out / "summary.json");
  const auto rows = read_csv(out / "timeseries.csv");
  ASSERT_EQ(summary["recovery"].size(), 1U);  // one event: 30 % at 15 s
  const auto& event = summary["recovery"][0];
  const double failure_time_s = event["time_s"];
  EXPECT_DOUBLE_EQ(failure_time_s, summary["failures_fired"][0]["time_s"].get<double>());
  bool some_drop = false;
  for (const auto& [cls, column] : {std::pair{"premium", std::size_t{7}}, std::pair{"regular", std::size_t{8}}}) {
    ASSERT_EQ(rows[0][column], std::string("satisfied_frac_") + cls);
    double before = 0.0;
    const std::optional<double> expected = recovery_from_rows(rows, column, failure_time_s, before);
    if (before == 0.0) {
      EXPECT_TRUE(event[cls]["before_satisfied_frac"].is_null()) << cls;
    } else {
      EXPECT_NEAR(event[cls]["before_satisfied_frac"].get<double>(), before, 1e-6) << cls;
    }
    ASSERT_EQ(event[cls]["recovery_s"].is_null(), !expected.has_value()) << cls;
    if (expected) {
      EXPECT_NEAR(event[cls]["recovery_s"].get<double>(), *expected, 1e-6) << cls;
      EXPECT_NEAR(summary["recovery_s"][cls].get<double>(), *expected, 1e-6) << cls;  // one event: the longest
      some_drop = some_drop || *expected > 0.0;
    }
  }
  EXPECT_TRUE(some_drop) << "losing 30 % of the UAVs should cost some class service for a while";
}

TEST(Recovery, RunFailuresFalseFiresNoEventAndReportsNoRecovery) {
  const auto out = fresh_dir("no-failures");
  const auto scenario = source_dir() / "routes/paper/rectangle.toml";
  const auto result = run_uavcosim("run '" + scenario.string() + "' --out '" + out.string() +
                                   "' --quiet --set run.failures=false --set run.duration_s=20 --set run.record_users_every_s=0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = read_json(out / "summary.json");
  EXPECT_TRUE(summary["failures_fired"].empty());
  EXPECT_TRUE(summary["recovery"].empty());
  EXPECT_TRUE(summary["recovery_s"]["premium"].is_null());
  EXPECT_EQ(summary["final"]["uavs_alive"], 15);
  EXPECT_EQ(summary["config"]["run"]["failures"], false);
  EXPECT_TRUE(summary["config"]["failures"].empty());
}

}  // namespace
}  // namespace cosim
