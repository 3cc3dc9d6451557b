// Integration tests of cosim::open_libsumo against real SUMO (no mocks), on tests/fixtures/walk and
// tests/fixtures/broken. libsumo holds one simulation per process; ctest runs each test in its own process,
// and tests that open SUMO twice do so one after the other.

#include "cosim/person_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = fs::path(UAVCOSIM_SOURCE_DIR) / "tests/fixtures";
const fs::path kWalkConfig = kFixtures / "walk/walk.sumocfg";

cosim::SumoLaunch walk_launch() {
  cosim::SumoLaunch launch;
  launch.config = kWalkConfig;
  launch.step_length_s = 0.1;
  launch.seed = 42;
  return launch;
}

cosim::SumoLaunch broken_launch(const std::string& name) {
  cosim::SumoLaunch launch = walk_launch();
  launch.config = kFixtures / "broken" / (name + ".sumocfg");
  return launch;
}

/// Time in whole milliseconds, SUMO's own time resolution, as a map key.
long to_ms(double time_s) { return std::lround(time_s * 1000.0); }

using Snapshot = std::map<std::string, std::pair<double, double>>;  // person id -> (x, y) [m]

Snapshot snapshot(cosim::PersonSource& source) {
  std::vector<std::string> ids;
  Eigen::Matrix2Xd positions_m;
  source.read_persons(ids, positions_m);
  EXPECT_EQ(static_cast<Eigen::Index>(ids.size()), positions_m.cols());
  Snapshot result;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    result[ids[i]] = {positions_m(0, col), positions_m(1, col)};
  }
  return result;
}

/// A scratch directory unique to this process (ctest may run tests in parallel).
fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() /
                       ("uavcosim_libsumo_test_" + std::to_string(static_cast<long>(::getpid())));
  fs::create_directories(dir);
  return dir;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

/// Person positions per time step [ms] from a `sumo --fcd-output` file.
std::map<long, Snapshot> read_fcd(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  const std::regex timestep(R"re(<timestep time="([^"]+)")re");
  const std::regex person(R"re(<person id="([^"]+)" x="([^"]+)" y="([^"]+)")re");
  std::map<long, Snapshot> result;
  long now_ms = -1;
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_search(line, match, timestep)) {
      now_ms = to_ms(std::stod(match[1].str()));
      result[now_ms];  // Steps with nobody walking exist too.
    } else if (std::regex_search(line, match, person)) {
      result[now_ms][match[1].str()] = {std::stod(match[2].str()), std::stod(match[3].str())};
    }
  }
  return result;
}

template <class Call>
std::string sumo_error_of(Call&& call) {
  try {
    call();
  } catch (const cosim::SumoError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a cosim::SumoError";
  return {};
}

// The strongest check of read_persons: SUMO's own binary, run on the same config with the same seed and step,
// writes every person's position at every step (--precision 6); libsumo must report the same at the same time.
TEST(LibsumoSource, PositionsEqualSumoBinaryFcdOutputAtEveryStep) {
  const fs::path dir = scratch_dir();
  const fs::path fcd = dir / "walk.fcd.xml";
  const std::string command = "sumo -c " + shell_quote(kWalkConfig.string()) +
                              " --step-length 0.1 --seed 42 --no-step-log true --duration-log.disable true" +
                              " --precision 6 --fcd-output " + shell_quote(fcd.string()) + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::map<long, Snapshot> expected = read_fcd(fcd);
  fs::remove_all(dir);
  ASSERT_GT(expected.size(), 1000U);

  auto source = cosim::open_libsumo(walk_launch());
  int compared_positions = 0;
  int compared_steps = 0;
  while (source->expected_remaining() > 0) {
    source->step();
    // fcd's timestep T holds the state after the step that started at T, i.e. what libsumo shows once
    // time_s() has advanced to T + dt.
    const long fcd_ms = to_ms(source->time_s() - source->step_length_s());
    const auto it = expected.find(fcd_ms);
    ASSERT_NE(it, expected.end()) << "no fcd timestep " << fcd_ms << " ms";
    const Snapshot actual = snapshot(*source);
    ASSERT_EQ(actual.size(), it->second.size()) << "at " << fcd_ms << " ms";
    for (const auto& [id, xy] : it->second) {
      const auto found = actual.find(id);
      ASSERT_NE(found, actual.end()) << id << " at " << fcd_ms << " ms";
      // --precision 6 rounds to 5e-7 m.
      EXPECT_NEAR(found->second.first, xy.first, 1e-6) << id << " x at " << fcd_ms << " ms";
      EXPECT_NEAR(found->second.second, xy.second, 1e-6) << id << " y at " << fcd_ms << " ms";
      ++compared_positions;
    }
    ++compared_steps;
  }
  EXPECT_GT(compared_steps, 1000);
  EXPECT_GT(compared_positions, 3000);
}

// Known geometry: the street runs from (0,0) to (200,0) with one 6 m lane centred on y = 0.
TEST(LibsumoSource, WalkersStayOnTheLaneAndWalkEastAlongIt) {
  auto source = cosim::open_libsumo(walk_launch());
  std::map<std::string, double> last_x_m;
  while (source->expected_remaining() > 0) {
    source->step();
    for (const auto& [id, xy] : snapshot(*source)) {
      const auto [x_m, y_m] = xy;
      EXPECT_GE(x_m, 0.0) << id;
      EXPECT_LE(x_m, 200.0) << id;
      EXPECT_GE(y_m, -3.0) << id;
      EXPECT_LE(y_m, 3.0) << id;
      if (const auto it = last_x_m.find(id); it != last_x_m.end()) {
        EXPECT_GE(x_m, it->second) << id;
      }
      last_x_m[id] = x_m;
    }
  }
  EXPECT_EQ(last_x_m.size(), 6U);
}

TEST(LibsumoSource, ReadPersonsKeepsThePositionBufferWhileTheCountHolds) {
  auto source = cosim::open_libsumo(walk_launch());
  std::vector<std::string> ids;
  Eigen::Matrix2Xd positions_m;
  source->step();
  source->read_persons(ids, positions_m);
  ASSERT_EQ(positions_m.cols(), 3);
  const double* buffer = positions_m.data();
  const double x0_m = positions_m(0, 0);
  for (int i = 0; i < 10; ++i) source->step();  // t = 1.1 s: still the same three walkers.
  source->read_persons(ids, positions_m);
  ASSERT_EQ(positions_m.cols(), 3);
  EXPECT_EQ(positions_m.data(), buffer);
  EXPECT_GT(positions_m(0, 0), x0_m);  // Overwritten, not stale.
}

TEST(LibsumoSource, PersonsJoinAtTheirDepartureAndVanishOnArrival) {
  auto source = cosim::open_libsumo(walk_launch());
  std::map<std::string, double> first_seen_s;
  std::map<std::string, double> last_seen_s;
  while (source->expected_remaining() > 0 && source->time_s() < 300.0) {
    source->step();
    for (const auto& entry : snapshot(*source)) {
      first_seen_s.try_emplace(entry.first, source->time_s());
      last_seen_s[entry.first] = source->time_s();
    }
  }
  EXPECT_EQ(source->expected_remaining(), 0);
  EXPECT_TRUE(snapshot(*source).empty());
  const std::set<std::string> early{"r0", "p0", "v0"};
  ASSERT_EQ(first_seen_s.size(), 6U);
  for (const auto& [id, t_s] : first_seen_s) {
    const double depart_s = early.contains(id) ? 0.0 : 5.0;
    EXPECT_NEAR(t_s, depart_s + 0.1, 1e-9) << id;  // Seen after the step in which it departs.
  }
  // walk.rou.xml's walks are 80..170 m long at about 1.39 m/s: arrivals between ~50 s and ~160 s.
  for (const auto& [id, t_s] : last_seen_s) {
    EXPECT_GT(t_s, 40.0) << id;
    EXPECT_LT(t_s, 170.0) << id;
  }
  EXPECT_LT(last_seen_s.at("r0"), last_seen_s.at("p1"));  // 80 m against 170 m.
}

// cosim::Crowd's fast path relies on it (and falls back to a slower one should it ever change).
TEST(LibsumoSource, ListsPersonsInIdOrder) {
  auto source = cosim::open_libsumo(walk_launch());
  std::vector<std::string> ids;
  Eigen::Matrix2Xd positions_m;
  std::size_t most = 0;
  while (source->expected_remaining() > 0) {
    source->step();
    source->read_persons(ids, positions_m);
    ASSERT_TRUE(std::is_sorted(ids.begin(), ids.end())) << "at " << source->time_s() << " s";
    most = std::max(most, ids.size());
  }
  EXPECT_EQ(most, 6U);
}

TEST(LibsumoSource, ReportsStepLengthTimeAndVersion) {
  auto source = cosim::open_libsumo(walk_launch());
  EXPECT_DOUBLE_EQ(source->step_length_s(), 0.1);
  EXPECT_DOUBLE_EQ(source->time_s(), 0.0);
  for (int i = 0; i < 10; ++i) source->step();
  EXPECT_NEAR(source->time_s(), 1.0, 1e-9);
  // 3 walking, 3 due at 5 s: SUMO 1.15 counts the waiting ones as 1 (a lower bound, see the header).
  EXPECT_GE(source->expected_remaining(), 4);
  EXPECT_EQ(source->version().rfind("SUMO ", 0), 0U) << source->version();
}

TEST(LibsumoSource, LaunchStepLengthOverridesTheConfig) {
  cosim::SumoLaunch launch = walk_launch();
  launch.step_length_s = 0.25;  // walk.sumocfg says 0.1.
  auto source = cosim::open_libsumo(launch);
  EXPECT_DOUBLE_EQ(source->step_length_s(), 0.25);
  for (int i = 0; i < 4; ++i) source->step();
  EXPECT_NEAR(source->time_s(), 1.0, 1e-9);
}

TEST(LibsumoSource, TypeParameterReadsVTypeParamsAndIsNulloptWhenMissing) {
  auto source = cosim::open_libsumo(walk_launch());
  source->step();
  EXPECT_EQ(source->type_of("v0"), "vip");
  EXPECT_EQ(source->type_of("r0"), "regular");
  EXPECT_EQ(source->type_parameter("vip", "qos.target_mbps"), std::optional<std::string>("42"));
  EXPECT_EQ(source->type_parameter("premium", "qos.class"), std::optional<std::string>("premium"));
  EXPECT_EQ(source->type_parameter("regular", "qos.class"), std::nullopt);
}

TEST(LibsumoSource, UnknownPersonThrowsSumoError) {
  auto source = cosim::open_libsumo(walk_launch());
  const std::string message = sumo_error_of([&] { (void)source->type_of("nobody"); });
  EXPECT_NE(message.find("nobody"), std::string::npos) << message;
}

TEST(LibsumoSource, MissingConfigThrowsSumoErrorNamingTheFile) {
  cosim::SumoLaunch launch = walk_launch();
  launch.config = kFixtures / "walk/no_such.sumocfg";
  const std::string message = sumo_error_of([&] { (void)cosim::open_libsumo(launch); });
  EXPECT_NE(message.find("no_such.sumocfg"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(LibsumoSource, RouteWithUnknownEdgeThrowsSumoErrorWithSumosMessageNamingTheEdge) {
  const std::string message = sumo_error_of([] { (void)cosim::open_libsumo(broken_launch("unknown_edge")); });
  EXPECT_NE(message.find("unknown_edge.sumocfg"), std::string::npos) << message;
  EXPECT_NE(message.find("'nowhere'"), std::string::npos) << message;
  EXPECT_NE(message.find("not known"), std::string::npos) << message;
}

TEST(LibsumoSource, MalformedRouteXmlThrowsSumoErrorNamingFileAndLine) {
  const std::string message = sumo_error_of([] { (void)cosim::open_libsumo(broken_launch("malformed")); });
  EXPECT_NE(message.find("malformed.sumocfg"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed.rou.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("line/column 8/"), std::string::npos) << message;
}

TEST(LibsumoSource, MissingNetFileThrowsSumoErrorNamingTheNetFile) {
  const std::string message = sumo_error_of([] { (void)cosim::open_libsumo(broken_launch("missing_net")); });
  EXPECT_NE(message.find("missing_net.sumocfg"), std::string::npos) << message;
  EXPECT_NE(message.find("does_not_exist.net.xml"), std::string::npos) << message;
}

TEST(LibsumoSource, UnknownExtraArgumentThrowsSumoErrorWithSumosDetails) {
  cosim::SumoLaunch launch = walk_launch();
  launch.extra_args = {"--no-such-option", "1"};
  const std::string message = sumo_error_of([&] { (void)cosim::open_libsumo(launch); });
  EXPECT_NE(message.find("no-such-option"), std::string::npos) << message;
}

TEST(LibsumoSource, ExtraArgsMayTurnSumosStepLogBackOn) {
  cosim::SumoLaunch launch = walk_launch();
  launch.extra_args = {"--no-step-log", "false", "--duration-log.disable=false"};
  EXPECT_NO_THROW((void)cosim::open_libsumo(launch));
}

TEST(LibsumoSource, ExtraArgsRepeatingTheSeedThrowSumoErrorNamingTheOption) {
  cosim::SumoLaunch launch = walk_launch();
  launch.extra_args = {"--seed", "3"};
  const std::string message = sumo_error_of([&] { (void)cosim::open_libsumo(launch); });
  EXPECT_NE(message.find("'seed' was already set"), std::string::npos) << message;
}

TEST(LibsumoSource, FailedLoadsLeaveTheProcessCleanForAGoodConfig) {
  for (const char* name : {"unknown_edge", "malformed", "missing_net"}) {
    EXPECT_THROW((void)cosim::open_libsumo(broken_launch(name)), cosim::SumoError) << name;
    auto source = cosim::open_libsumo(walk_launch());
    EXPECT_DOUBLE_EQ(source->time_s(), 0.0) << name;
    source->step();
    EXPECT_EQ(snapshot(*source).size(), 3U) << "after " << name;  // The good demand, not a half-loaded one.
  }
}

TEST(LibsumoSource, SecondConcurrentOpenThrowsLogicErrorAndLeavesTheFirstRunning) {
  auto first = cosim::open_libsumo(walk_launch());
  first->step();
  EXPECT_THROW((void)cosim::open_libsumo(walk_launch()), std::logic_error);
  first->step();
  EXPECT_NEAR(first->time_s(), 0.2, 1e-9);
  EXPECT_EQ(snapshot(*first).size(), 3U);
}

TEST(LibsumoSource, DestroyingTheSourceClosesSumoSoANewOneStartsAfresh) {
  auto first = cosim::open_libsumo(walk_launch());
  for (int i = 0; i < 20; ++i) first->step();
  first.reset();
  auto second = cosim::open_libsumo(walk_launch());
  EXPECT_DOUBLE_EQ(second->time_s(), 0.0);
}

TEST(LibsumoSource, InvalidLaunchFieldsThrowInvalidArgumentNamingTheField) {
  const auto message_of = [](const cosim::SumoLaunch& launch) -> std::string {
    try {
      (void)cosim::open_libsumo(launch);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected std::invalid_argument";
    return {};
  };
  for (const double step_s : {0.0, -0.1, 10.5, std::numeric_limits<double>::quiet_NaN(), 0.0005}) {
    cosim::SumoLaunch launch = walk_launch();
    launch.step_length_s = step_s;
    EXPECT_NE(message_of(launch).find("step_length_s"), std::string::npos) << step_s;
  }
  cosim::SumoLaunch launch = walk_launch();
  launch.seed = std::uint64_t{1} << 31;
  EXPECT_NE(message_of(launch).find("seed"), std::string::npos);
  // The limits themselves are fine.
  launch.seed = (std::uint64_t{1} << 31) - 1;
  launch.step_length_s = 10.0;
  EXPECT_NO_THROW((void)cosim::open_libsumo(launch));
}

std::vector<Snapshot> trajectory(std::uint64_t seed) {
  cosim::SumoLaunch launch = walk_launch();
  launch.seed = seed;
  auto source = cosim::open_libsumo(launch);
  std::vector<Snapshot> result;
  for (int i = 0; i < 300; ++i) {
    source->step();
    result.push_back(snapshot(*source));
  }
  return result;
}

TEST(LibsumoSource, SameSeedGivesIdenticalPositionsAcrossLoads) {
  const std::vector<Snapshot> first = trajectory(7);
  const std::vector<Snapshot> second = trajectory(7);
  EXPECT_EQ(first, second);  // Bit-identical, not just close.
}

TEST(LibsumoSource, DifferentSeedsGiveDifferentPositions) {
  // The walkers' speed factors are random: proof that the seed reaches SUMO.
  EXPECT_NE(trajectory(7).back(), trajectory(8).back());
}

TEST(LibsumoSource, PrintsNothingOnStdoutWhenSumoRunsFine) {
  testing::internal::CaptureStdout();
  {
    auto source = cosim::open_libsumo(walk_launch());
    for (int i = 0; i < 100; ++i) source->step();
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(LibsumoSource, TheKnownHarmlessIgnoreAccidentsWarningBecomesANoteAndOtherWarningsStillReachStderr) {
  // SUMO 1.15 warns that walk.sumocfg's ignore-accidents is deprecated (it is kept: see the facts note, and
  // docs/crowds.md): that one warning is held back and its note handed to the caller, once.
  (void)cosim::take_sumo_notes();
  // Another warning SUMO gives during load (an action step that is no multiple of the step): still seen.
  cosim::SumoLaunch launch = walk_launch();
  launch.extra_args = {"--default.action-step-length", "0.15"};
  testing::internal::CaptureStderr();
  { auto source = cosim::open_libsumo(launch); }
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("Warning: The parameter action-step-length must be"), std::string::npos) << printed;
  EXPECT_EQ(printed.find("ignore-accidents"), std::string::npos) << printed;
  const std::vector<std::string> notes = cosim::take_sumo_notes();
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_NE(notes[0].find("harmless here (docs/crowds.md)"), std::string::npos) << notes[0];
  EXPECT_TRUE(cosim::take_sumo_notes().empty());
}

TEST(LibsumoSource, LoadErrorsTravelInTheExceptionAndAreNotPrintedTwice) {
  testing::internal::CaptureStderr();
  std::string message;
  try {
    (void)cosim::open_libsumo(broken_launch("missing_net"));
  } catch (const cosim::SumoError& e) {
    message = e.what();
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("does_not_exist.net.xml"), std::string::npos) << message;
  EXPECT_EQ(printed.find("does_not_exist.net.xml"), std::string::npos) << printed;
}

}  // namespace
