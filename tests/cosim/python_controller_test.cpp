// The "python" controller (cosim/src/controllers/python_controller.cpp), end to end through the uavcosim
// binary: the shipped example agrees with its C++ twin, the protocol (state, channels()) works, and bad
// input is refused before a run writes anything or stops the run with the Python traceback. Not built
// under the sanitizers (tests/CMakeLists.txt).

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace cosim {
namespace {

using namespace testing;

const std::filesystem::path python_scenario = fixture("controllers/greedy-python.toml");
const std::filesystem::path cpp_scenario = fixture("controllers/greedy.toml");

// Runs the fixture's Python scenario with the module `module` (and `extra` arguments) into dir/out.
CommandResult run_module(const std::filesystem::path& dir, const std::filesystem::path& module, const std::string& extra = "") {
  return run_uavcosim("run '" + python_scenario.string() + "' --out '" + (dir / "out").string() +
                      "' --quiet --set 'control.python.module=" + module.string() + "' " + extra);
}

// A module whose Controller.control returns `expression` (numpy as np, n the number of UAVs).
std::filesystem::path control_returning(const std::filesystem::path& dir, const std::string& expression) {
  return write_file(dir, "ctl.py",
                    "import numpy as np\n"
                    "class Controller:\n"
                    "    def __init__(self, params, fleet):\n"
                    "        pass\n"
                    "    def control(self, state):\n"
                    "        n = len(state.uav_alive)\n"
                    "        return " + expression + "\n");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The uavs.csv of two runs agree: the same rows, every number within `tolerance`.
void expect_same_uavs(const std::filesystem::path& a, const std::filesystem::path& b, double tolerance) {
  const auto ra = read_csv(a / "uavs.csv"), rb = read_csv(b / "uavs.csv");
  ASSERT_EQ(ra.size(), rb.size());
  ASSERT_GT(ra.size(), 2U);
  int moved = 0;
  for (std::size_t i = 1; i < ra.size(); ++i) {
    ASSERT_EQ(ra[i].size(), rb[i].size()) << "row " << i;
    for (std::size_t k = 0; k < ra[i].size(); ++k)
      ASSERT_NEAR(std::stod(ra[i][k]), std::stod(rb[i][k]), tolerance) << "row " << i << " column " << ra[0][k];
    if (std::abs(std::stod(ra[i][5])) > 0.1) ++moved;  // vx_mps
  }
  EXPECT_GT(moved, 0) << "the UAVs never moved: the comparison says nothing";
}

TEST(PythonController, GreedyPythonAgreesWithGreedyCppOnFixedUsers) {
  const auto dir = fresh_dir("py-agree-static");
  const CommandResult cpp = run_uavcosim("run '" + cpp_scenario.string() + "' --out '" + (dir / "cpp").string() + "' --quiet");
  ASSERT_EQ(cpp.exit_code, 0) << cpp.output;
  const CommandResult py = run_uavcosim("run '" + python_scenario.string() + "' --out '" + (dir / "py").string() + "' --quiet");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  // uavcosim prints positions to 1 mm; the two are expected bit-identical, which shows as equal text.
  expect_same_uavs(dir / "cpp", dir / "py", 1e-6);
  EXPECT_EQ(read_text(dir / "cpp/uavs.csv"), read_text(dir / "py/uavs.csv"));
}

TEST(PythonController, GreedyPythonAgreesWithGreedyCppOnASumoRun) {
  const auto dir = fresh_dir("py-agree-sumo");
  const std::string walk = "run '" + fixture("scenarios/walk.toml").string() + "' --quiet --set control.mode=";
  const CommandResult cpp = run_uavcosim(walk + "greedy --out '" + (dir / "cpp").string() + "'");
  ASSERT_EQ(cpp.exit_code, 0) << cpp.output;
  const CommandResult py = run_uavcosim(walk + "python --set 'control.python.module=" +
                                        (source_dir() / "examples/controllers/greedy.py").string() + "' --out '" +
                                        (dir / "py").string() + "'");
  ASSERT_EQ(py.exit_code, 0) << py.output;
  expect_same_uavs(dir / "cpp", dir / "py", 1e-6);
}

TEST(PythonController, StateExposesTheDocumentedReadOnlyArrays) {
  const auto dir = fresh_dir("py-state");
  const auto module = write_file(dir, "ctl.py", R"(import numpy as np
class Controller:
    def __init__(self, params, fleet):
        assert params == {"speed_mps": 12.0, "gain_per_s": 1.5}, params
        for k in ("altitude_m", "comm_range_m", "min_separation_m", "capacity", "channels", "max_speed_mps", "max_accel_mps2",
                  "tx_power_dbm", "noise_dbm", "bandwidth_hz", "carrier_hz", "pathloss_exponent", "eta_los_db",
                  "eta_nlos_db", "env_a", "env_b"):
            assert k in fleet, k
        assert fleet["capacity"] == 80 and fleet["channels"] == 8 and fleet["altitude_m"] == 100.0, fleet
    def control(self, state):
        n, m = 5, 600
        assert isinstance(state.time_s, float)
        for name, shape, kind in (("uav_position_m", (n, 2), "f"), ("uav_velocity_mps", (n, 2), "f"),
                                  ("uav_alive", (n,), "b"), ("uav_channel", (n,), "i"),
                                  ("user_position_m", (m, 2), "f"), ("user_key", (m,), "i"),
                                  ("user_premium", (m,), "b"), ("user_target_mbps", (m,), "f"),
                                  ("user_rate_mbps", (m,), "f"), ("user_uav", (m,), "i"),
                                  ("user_sinr_db", (m,), "f"), ("user_anticipated_position_m", (m, 2), "f")):
            a = getattr(state, name)
            assert isinstance(a, np.ndarray) and a.shape == shape and a.dtype.kind == kind, (name, a.shape, a.dtype)
            assert not a.flags.writeable, name
        if state.time_s < 0.15:
            # The fixture's explicit start, row by row.
            assert state.uav_position_m[1].tolist() == [100.0, 200.0], state.uav_position_m
            assert state.user_premium.sum() > 0 and not state.user_premium.all()
            assert len(set(state.user_key.tolist())) == m
        # No control.anticipation_s: the anticipated positions are the present ones.
        assert state.anticipation_s == 0.0
        assert (state.user_anticipated_position_m == state.user_position_m).all()
        d = np.sqrt(((state.user_position_m - state.uav_position_m[0]) ** 2).sum(axis=1))
        near = state.users_in_range(0)
        assert near.tolist() == np.flatnonzero(d * d <= 300.0**2 - 100.0**2).tolist()
        assert ((state.user_uav >= -1) & (state.user_uav < n)).all()
        return np.zeros((n, 2))
)");
  const CommandResult r = run_module(dir, module);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has_complete_summary(dir / "out"));
}

TEST(PythonController, ChannelsSwitchUavZeroToChannelOne) {
  const auto dir = fresh_dir("py-channels");
  const auto module = write_file(dir, "ctl.py", R"(import numpy as np
class Controller:
    def __init__(self, params, fleet):
        pass
    def channels(self, state):
        c = np.array(state.uav_channel)
        if state.time_s >= 1.0:
            c[0] = 1
        return c
    def control(self, state):
        return np.zeros((len(state.uav_alive), 2))
)");
  const CommandResult r = run_module(dir, module);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  bool before = false, after = false;
  for (const auto& row : read_csv(dir / "out/uavs.csv")) {
    if (row[0] == "time_s") continue;
    const double t = std::stod(row[0]);
    const int uav = std::stoi(row[1]), channel = std::stoi(row[7]);
    if (uav != 0) {
      EXPECT_EQ(channel, 0) << "t = " << t << ", UAV " << uav;
    }
    if (uav == 0 && t < 0.95) before = before || channel == 0;
    if (uav == 0 && t > 1.15) {
      EXPECT_EQ(channel, 1) << "t = " << t;
      after = true;
    }
  }
  EXPECT_TRUE(before && after);
}

// The received-power helper is the rates' own table and sum: the link budget's closed form for one
// transmitter (within the table's stated 5e-6), sums in transmitter order, and every served user's SINR
// and rate recomputed from it bit for bit, on two channels (UAV 0 moves to channel 1 at t = 0.5 s).
TEST(PythonController, ReceivedPowerIsTheRatesOwnTableAndReproducesEveryUsersSinrAndRate) {
  const auto dir = fresh_dir("py-power");
  const auto module = write_file(dir, "power.py", R"(import math, os
import numpy as np
class Controller:
    def __init__(self, params, fleet):
        self.f = fleet
        self.checks = []
    def closed_form_mw(self, d):
        # radio.cpp's received_power_mw: Al-Hourani's mean path loss at horizontal distance d.
        f = self.f
        h = f["altitude_m"]
        theta = math.atan2(h, d) * 180.0 / math.pi
        p_los = 1.0 / (1.0 + f["env_a"] * math.exp(-f["env_b"] * (theta - f["env_a"])))
        free = 4.0 * math.pi * f["carrier_hz"] * math.hypot(d, h) / 299792458.0
        loss = 10.0 * f["pathloss_exponent"] * math.log10(free) + p_los * f["eta_los_db"] + (1.0 - p_los) * f["eta_nlos_db"]
        return 10.0 ** ((f["tx_power_dbm"] - loss) / 10.0)
    def channels(self, state):
        c = np.array(state.uav_channel)
        if state.time_s >= 0.5:
            c[0] = 1
        return c
    def control(self, state):
        n = len(state.uav_alive)
        if len(self.checks) < 2 or (state.time_s >= 1.0 and len(self.checks) < 4):
            self.check(state)
        return np.zeros((n, 2))
    def check(self, state):
        for d in (0.0, 0.5, 7.0, 100.0, 282.0, 1000.0, 5000.0):
            got = state.received_power_mw([[d, 0.0]], [[0.0, 0.0]])
            assert got.shape == (1,) and got.dtype == np.float64, (got.shape, got.dtype)
            want = self.closed_form_mw(d)
            assert abs(got[0] - want) <= 5e-6 * want, (d, got[0], want)
        tx = np.array([[0.0, 0.0], [30.0, -40.0], [250.0, 10.0]])
        rx = np.array([[5.0, 5.0], [100.0, 0.0]])
        both = state.received_power_mw(rx, tx)
        for r in range(2):
            one_by_one = 0.0
            for t in range(3):
                one_by_one += state.received_power_mw(rx[r:r + 1], tx[t:t + 1])[0]
            assert both[r] == one_by_one, (r, both[r], one_by_one)
        assert state.received_power_mw(np.zeros((0, 2)), tx).shape == (0,)
        assert (state.received_power_mw(rx, np.zeros((0, 2))) == 0.0).all()
        # rates.cpp: the serving channel's alive UAVs in index order, less the serving UAV's own term.
        noise_mw = 10.0 ** (self.f["noise_dbm"] / 10.0)
        served = np.flatnonzero(state.user_uav >= 0)
        assert len(served) > 100, len(served)
        for k in served:
            i = int(state.user_uav[k])
            group = np.flatnonzero(state.uav_alive & (state.uav_channel == state.uav_channel[i]))
            me = state.user_position_m[k:k + 1]
            total = state.received_power_mw(me, state.uav_position_m[group])[0]
            signal = state.received_power_mw(me, state.uav_position_m[i:i + 1])[0]
            sinr = signal / (noise_mw + max(0.0, total - signal))
            assert 10.0 * math.log10(sinr) == state.user_sinr_db[k], (k, 10.0 * math.log10(sinr), state.user_sinr_db[k])
            assert self.f["bandwidth_hz"] * math.log2(1.0 + sinr) / 1e6 == state.user_rate_mbps[k], k
        assert np.isneginf(state.user_sinr_db[state.user_uav < 0]).all()
        self.checks.append((round(state.time_s, 1), len(served), int((state.uav_channel == 1).sum())))
        with open(os.path.join(os.path.dirname(__file__), "checks.txt"), "w") as out:
            out.write(repr(self.checks))
)");
  const CommandResult r = run_module(dir, module);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The checks ran at 0.1 and 0.2 s (one channel), then at 1.0 and 1.1 s (UAV 0 on channel 1).
  EXPECT_EQ(read_text(dir / "checks.txt").substr(0, 7), "[(0.1, ") << read_text(dir / "checks.txt");
  EXPECT_TRUE(contains(read_text(dir / "checks.txt"), "(1.1, ")) << read_text(dir / "checks.txt");
  EXPECT_TRUE(contains(read_text(dir / "checks.txt"), ", 1)]")) << read_text(dir / "checks.txt");
}

TEST(PythonController, ReceivedPowerOfBadPositionsStopsTheRunWithAClearMessage) {
  const auto dir = fresh_dir("py-power-shape");
  const CommandResult r =
      run_module(dir, control_returning(dir, "np.zeros((n, 2)) + state.received_power_mw(np.zeros(3), [[0.0, 0.0]])[0]"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128);
  EXPECT_TRUE(contains(r.output, "received_power_mw: receivers must have shape (n, 2), got (3,)")) << r.output;
  EXPECT_FALSE(has_complete_summary(dir / "out"));
  const auto dir2 = fresh_dir("py-power-nan");
  const CommandResult nan = run_module(
      dir2, control_returning(dir2, "np.zeros((n, 2)) + state.received_power_mw([[0.0, 0.0]], [[1.0, 2.0], [np.nan, 0.0]])[0]"));
  EXPECT_NE(nan.exit_code, 0);
  EXPECT_TRUE(contains(nan.output, "received_power_mw: transmitters[1] is not finite")) << nan.output;
}

// --- refused before the run starts: nothing written ---------------------------------------------------

TEST(PythonController, MissingModuleIsRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("py-missing");
  const CommandResult r = run_module(dir, dir / "nowhere.py");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "nowhere.py")) << r.output;
  EXPECT_TRUE(contains(r.output, "no such file")) << r.output;
  EXPECT_TRUE(contains(r.output, "greedy-python.toml")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(PythonController, SyntaxErrorIsRefusedBeforeAnythingIsWrittenNamingFileAndLine) {
  const auto dir = fresh_dir("py-syntax");
  const auto module = write_file(dir, "broken_syntax.py", "import numpy\n\nclass Controller(:\n    pass\n");
  const CommandResult r = run_module(dir, module);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "broken_syntax.py")) << r.output;
  EXPECT_TRUE(contains(r.output, "SyntaxError")) << r.output;
  EXPECT_TRUE(contains(r.output, "line 3")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(PythonController, MissingClassIsRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("py-noclass");
  const auto module = write_file(dir, "no_class.py", "class Other:\n    def control(self, state):\n        return None\n");
  const CommandResult r = run_module(dir, module);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "no_class.py")) << r.output;
  EXPECT_TRUE(contains(r.output, "class_name = \"Controller\"")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // class_name selects another class: this one has control().
  EXPECT_EQ(run_module(fresh_dir("py-noclass-other"), module, "--set control.python.class_name=Other --set run.duration_s=0.1")
                .exit_code,
            1);  // Other.control returns None: refused during the run (below), but the check passed.
}

TEST(PythonController, ClassWithoutControlIsRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("py-nocontrol");
  const auto module = write_file(dir, "no_control.py", "class Controller:\n    def __init__(self, params, fleet):\n        pass\n");
  const CommandResult r = run_module(dir, module);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "no_control.py")) << r.output;
  EXPECT_TRUE(contains(r.output, "has no method control")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(PythonController, ConstructorRefusingItsParamsIsRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("py-params");
  std::string text = read_text(python_scenario);
  text.replace(text.find("speed_mps = 12.0"), 16, "speed_mps = 0.0");
  text.replace(text.find("../../../routes"), 15, (source_dir() / "routes").string());
  text.replace(text.find("../../../examples"), 17, (source_dir() / "examples").string());
  const auto scenario = write_file(dir, "zero-speed.toml", text);
  const CommandResult r = run_uavcosim("run '" + scenario.string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_TRUE(contains(r.output, "zero-speed.toml")) << r.output;
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "speed_mps")) << r.output;
  EXPECT_TRUE(contains(r.output, "Traceback")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// --- stopped during the run: the traceback, a non-zero exit, no complete summary -------------------------

TEST(PythonController, ExceptionInControlStopsTheRunWithThePythonTraceback) {
  const auto dir = fresh_dir("py-raise");
  const auto module = write_file(dir, "raising.py", R"(import numpy as np
class Controller:
    def __init__(self, params, fleet):
        pass
    def control(self, state):
        if state.time_s > 0.5:
            helper(state.time_s)
        return np.zeros((len(state.uav_alive), 2))
def helper(t):
    raise ValueError(f"boom at {t:.1f}")
)");
  const CommandResult r = run_module(dir, module);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128) << "a crash, not an error exit";
  EXPECT_TRUE(contains(r.output, "Traceback (most recent call last)")) << r.output;
  EXPECT_TRUE(contains(r.output, "raising.py\", line 10, in helper")) << r.output;
  EXPECT_TRUE(contains(r.output, "ValueError: boom at 0.6")) << r.output;
  EXPECT_TRUE(contains(r.output, "Controller.control(state) at t = 0.6 s raised")) << r.output;
  EXPECT_FALSE(has_complete_summary(dir / "out"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/uavs.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/uavs.csv"));
}

TEST(PythonController, WrongShapeStopsTheRunWithAClearMessage) {
  const auto dir = fresh_dir("py-shape");
  const CommandResult r = run_module(dir, control_returning(dir, "np.zeros((n, 3))"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128);
  EXPECT_TRUE(contains(r.output, "returned an array of shape (5, 3): expected (5, 2)")) << r.output;
  EXPECT_FALSE(has_complete_summary(dir / "out"));
}

TEST(PythonController, NanStopsTheRunWithAClearMessage) {
  const auto dir = fresh_dir("py-nan");
  const CommandResult r = run_module(dir, control_returning(dir, "np.where(np.arange(n)[:, None] == 2, np.nan, 0.0) + np.zeros((n, 2))"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128);
  EXPECT_TRUE(contains(r.output, "non-finite control input for UAV 2")) << r.output;
  EXPECT_FALSE(has_complete_summary(dir / "out"));
}

TEST(PythonController, WrongDtypeStopsTheRunWithAClearMessage) {
  const auto dir = fresh_dir("py-dtype");
  const CommandResult r = run_module(dir, control_returning(dir, "np.zeros((n, 2), dtype=np.float32)"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128);
  EXPECT_TRUE(contains(r.output, "dtype float32: expected float64")) << r.output;
  EXPECT_FALSE(has_complete_summary(dir / "out"));
  // A list is not an array either.
  const auto dir2 = fresh_dir("py-list");
  const CommandResult l = run_module(dir2, control_returning(dir2, "[[0.0, 0.0]] * n"));
  EXPECT_NE(l.exit_code, 0);
  EXPECT_TRUE(contains(l.output, "returned a list: expected a numpy.ndarray of float64")) << l.output;
}

TEST(PythonController, RunsAreDeterministic) {
  const auto dir = fresh_dir("py-determinism");
  const auto module = write_file(dir, "sets.py", R"(import numpy as np
class Controller:
    def __init__(self, params, fleet):
        pass
    def control(self, state):
        # Set iteration order of strings depends on the hash seed, which uavcosim fixes.
        order = list({"a" + str(i) for i in range(len(state.uav_alive))})
        u = np.zeros((len(state.uav_alive), 2))
        for k, name in enumerate(order):
            u[k, 0] = int(name[1:]) - 2.0
        return u
)");
  ASSERT_EQ(run_module(dir / "1", module).exit_code, 0);
  ASSERT_EQ(run_module(dir / "2", module).exit_code, 0);
  EXPECT_EQ(read_text(dir / "1/out/uavs.csv"), read_text(dir / "2/out/uavs.csv"));
}

}  // namespace
}  // namespace cosim
