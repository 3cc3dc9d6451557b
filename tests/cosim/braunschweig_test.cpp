// The co-simulation on a real city: Braunschweig north, shipped in networks/ and routes/braunschweig-nord,
// with persons who enter and leave, cross streets and wait at lights, 30 % of them premium.

#include "test_support.h"

#include <gtest/gtest.h>

#include <set>

namespace cosim {
namespace {

using namespace testing;

TEST(Braunschweig, TheRealCityRunsWithPersonsEnteringAndLeaving) {
  const auto out = fresh_dir("braunschweig");
  const CommandResult r = run_uavcosim("run '" + (source_dir() / "routes/braunschweig-nord/braunschweig-nord.toml").string() +
                                       "' --out '" + out.string() + "' --quiet --set run.duration_s=60");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["status"], "complete");
  EXPECT_NEAR(s["end_time_s"].get<double>(), 1860.0, 1e-6);  // the window starts at SUMO's --begin 1800
  // Persons both entered and left within the minute: more were seen than were ever there at once.
  EXPECT_GT(s["persons_seen"].get<long>(), s["peak_users"].get<long>());
  EXPECT_GT(s["peak_users"].get<long>(), 300);
  std::set<int> counts;
  for (const auto& row : read_csv(out / "timeseries.csv"))
    if (row[0] != "time_s") counts.insert(std::stoi(row[2]));
  EXPECT_GT(counts.size(), 5u);  // the crowd's size changes as people come and go
  EXPECT_GT(s["final"]["regular"]["served_frac"].get<double>(), 0.0);
  // The premium class: about 30 % of the persons on foot (a hash of the id picks them).
  const double premium = s["final"]["premium"]["users"].get<double>(), regular = s["final"]["regular"]["users"].get<double>();
  EXPECT_NEAR(premium / (premium + regular), 0.3, 0.08);
  EXPECT_GT(s["final"]["premium"]["served_frac"].get<double>(), 0.0);
}

TEST(Braunschweig, TheShippedCityIsWhatTheImportScriptMakesOfItsSource) {
  const auto source = source_dir() / "../shared/scenarios/braunschweig-nord";
  if (!std::filesystem::exists(source / "bs_nord_walkcut.rou.xml"))
    UAVCOSIM_SKIP_OR_FAIL("the source of the shipped city is not at " + source.lexically_normal().string() +
                          " (only a development machine has it; the shipped copy runs without it)");
  const auto out = fresh_dir("braunschweig-import");
  const std::string command = "python3 '" + (source_dir() / "scripts/import-braunschweig.py").string() + "' '" +
                              source.string() + "' --out '" + out.string() + "' > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  for (const char* file : {"networks/braunschweig-nord/bs_nord_cut.net.xml.gz", "networks/braunschweig-nord/README.md",
                           "routes/braunschweig-nord/bs_nord_walkcut.rou.xml.gz", "routes/braunschweig-nord/bs_nord_walkcut.sumocfg",
                           "routes/braunschweig-nord/README.md"})
    EXPECT_EQ(read_text(out / file), read_text(source_dir() / file)) << file;
}

}  // namespace
}  // namespace cosim
