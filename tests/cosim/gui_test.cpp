// `uavcosim run … --gui`: the real binary driving a real sumo-gui under a virtual display (xvfb-run -a).
// Tests that need a display skip, saying so, where xvfb-run or sumo-gui is missing (scripts/setup.sh
// installs both); the ones about having no display need neither.

#include "test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cosim {
namespace {

using namespace testing;
namespace fs = std::filesystem;

const std::string walk_scenario = fixture("scenarios/walk.toml").string();

// The colours libtraci_source.cpp draws UAV markers in: by channel, and failed.
const std::vector<std::string> channel_colours{"0,114,178",  "213,94,0",   "0,158,115", "204,121,167",
                                               "230,159,0",  "86,180,233", "148,103,189", "140,86,75"};
const std::string failed_colour = "170,170,170";

std::string missing_gui_tools() {
  for (const char* tool : {"xvfb-run", "sumo-gui"})
    if (std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) != 0)
      return std::string(tool) + " is not installed (scripts/setup.sh installs xvfb and sumo)";
  return {};
}

#define SKIP_WITHOUT_GUI_TOOLS()                                 \
  do {                                                           \
    const std::string missing = missing_gui_tools();             \
    if (!missing.empty()) {                                      \
      UAVCOSIM_SKIP_OR_FAIL(missing);                            \
    }                                                            \
  } while (false)

// `command` under its own virtual display; the server number search starts at a number of this process's
// so that tests running in parallel do not race for the same one. The exit code is the command's own.
// xvfb-run gets an authority file here (-f): with a temporary folder of its own, it twice failed to
// remove that folder after the test that kills sumo-gui (exit 5), and then left its Xvfb running.
CommandResult under_xvfb(const std::string& command) {
  static int scripts = 0;
  const std::string name = "xvfb-" + std::to_string(++scripts);
  const fs::path script = write_file(scratch_root(), name + ".sh", command + " 2>&1\necho \"command exit code: $?\"\n");
  const int first = 200 + static_cast<int>(::getpid() % 700);
  CommandResult r = run_command("xvfb-run -a -n " + std::to_string(first) + " -f '" + (scratch_root() / (name + ".xauth")).string() +
                                "' -s '-screen 0 1280x1024x24' sh '" + script.string() + "' 2>&1");
  const std::string marker = "command exit code: ";
  const std::size_t at = r.output.rfind(marker);
  if (at != std::string::npos) {
    r.exit_code = std::stoi(r.output.substr(at + marker.size()));
    r.output.erase(at, r.output.find('\n', at) - at);
  }
  return r;
}

CommandResult run_walk(const fs::path& out, const std::string& extra) {
  return run_uavcosim("run '" + walk_scenario + "' --out '" + out.string() + "' --quiet " + extra);
}

CommandResult run_walk_in_gui(const fs::path& out, const std::string& extra) {
  return under_xvfb(uavcosim_command() + " run '" + walk_scenario + "' --out '" + out.string() + "' --quiet --gui " + extra);
}

// Clusters (8-connected) of the pixels of an image that have exactly one of `colours` ("r,g,b"), of at
// least `min_pixels` each: colour -> number of clusters. Decoded by matplotlib (python3-matplotlib).
std::map<std::string, int> colour_clusters(const fs::path& image, const std::vector<std::string>& colours, int min_pixels) {
  const fs::path script = scratch_root() / "clusters.py";
  write_file(scratch_root(), "clusters.py", R"py(
import sys
import matplotlib.image
import numpy as np
rgb = (matplotlib.image.imread(sys.argv[1])[:, :, :3] * 255).round().astype(int)
min_pixels = int(sys.argv[2])
for spec in sys.argv[3:]:
    mask = (rgb == np.array([int(v) for v in spec.split(',')])).all(axis=2)
    seen = np.zeros_like(mask)
    clusters = 0
    for y, x in zip(*np.nonzero(mask)):
        if seen[y, x]:
            continue
        seen[y, x] = True
        stack, size = [(y, x)], 0
        while stack:
            cy, cx = stack.pop()
            size += 1
            for ny in (cy - 1, cy, cy + 1):
                for nx in (cx - 1, cx, cx + 1):
                    if 0 <= ny < mask.shape[0] and 0 <= nx < mask.shape[1] and mask[ny, nx] and not seen[ny, nx]:
                        seen[ny, nx] = True
                        stack.append((ny, nx))
        clusters += size >= min_pixels
    print(spec, clusters)
)py");
  // Debian's python3 has python3-matplotlib; a python3 earlier on PATH (pyenv, a venv) may not.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string command = python + " '" + script.string() + "' '" + image.string() + "' " + std::to_string(min_pixels);
  for (const std::string& c : colours) command += " " + c;
  const CommandResult r = run_command(command + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, int> clusters;
  std::istringstream lines(r.output);
  std::string colour;
  int count = 0;
  while (lines >> colour >> count) clusters[colour] = count;
  return clusters;
}

// The marker colour each UAV has at the last recorded time of uavs.csv.
std::vector<std::string> final_marker_colours(const fs::path& uavs_csv) {
  const auto rows = read_csv(uavs_csv);
  std::vector<std::string> colours;
  const std::string last_time = rows.back()[0];
  for (const auto& row : rows)
    if (row[0] == last_time)  // time_s, uav_id, x_m, y_m, z_m, vx_mps, vy_mps, channel, alive, n_users
      colours.push_back(row[8] == "1" ? channel_colours[std::stoul(row[7]) % channel_colours.size()] : failed_colour);
  return colours;
}

TEST(GuiRun, ScreenshotShowsOneMarkerPerUavInItsChannelColourOrGreyWhenFailed) {
  SKIP_WITHOUT_GUI_TOOLS();
  const auto out = fresh_dir("gui-screenshot");
  const fs::path shot = out / "view.png";
  // 8 s: UAV 1 has failed (t = 3 s), the others fly.
  const CommandResult r = run_walk_in_gui(out / "run", "--set run.duration_s=8 --screenshot '" + shot.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(shot)) << r.output;
  EXPECT_FALSE(fs::exists(out / "view.partial.png"));
  const nlohmann::json summary = read_json(out / "run/summary.json");
  EXPECT_EQ(summary["gui"]["screenshot_written"], true);

  const std::vector<std::string> expected = final_marker_colours(out / "run/uavs.csv");
  ASSERT_EQ(expected.size(), 3u);
  EXPECT_EQ(expected[1], failed_colour);
  std::map<std::string, int> markers_per_colour;
  for (const std::string& c : expected) ++markers_per_colour[c];
  std::vector<std::string> colours = channel_colours;
  colours.push_back(failed_colour);
  const std::map<std::string, int> found = colour_clusters(shot, colours, 40);
  for (const std::string& c : colours)
    EXPECT_EQ(found.count(c) ? found.at(c) : -1, markers_per_colour.count(c) ? markers_per_colour[c] : 0)
        << "markers of colour " << c;
}

TEST(GuiRun, SumoGuiAloneDrawsNoneOfTheMarkerColours) {
  SKIP_WITHOUT_GUI_TOOLS();
  // The same network and crowd in sumo-gui without uavcosim: the colours counted above are ours alone.
  const auto out = fresh_dir("gui-plain");
  const fs::path shot = out / "plain.png";
  write_file(out, "view.xml", "<viewsettings><snapshot file=\"" + shot.string() + "\" time=\"7\"/></viewsettings>\n");
  const CommandResult r = under_xvfb("sumo-gui -c '" + fixture("walk/walk.sumocfg").string() +
                                     "' --start --quit-on-end --end 8 --window-size 1280,900 -g '" + (out / "view.xml").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(shot)) << r.output;
  std::vector<std::string> colours = channel_colours;
  colours.push_back(failed_colour);
  for (const auto& [colour, clusters] : colour_clusters(shot, colours, 1)) EXPECT_EQ(clusters, 0) << colour;
}

TEST(GuiRun, WritesByteIdenticalCsvsAndASummaryThatDiffersOnlyInWallTimesAndGui) {
  SKIP_WITHOUT_GUI_TOOLS();
  const auto plain = fresh_dir("gui-same-plain");
  const auto gui = fresh_dir("gui-same-gui");
  ASSERT_EQ(run_walk(plain, "").exit_code, 0);
  const CommandResult r = run_walk_in_gui(gui, "--gui-links");  // links too: all drawing on
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"timeseries.csv", "uavs.csv", "users.csv"}) {
    const std::string expected = read_text(plain / name);
    EXPECT_FALSE(expected.empty()) << name;
    EXPECT_TRUE(read_text(gui / name) == expected) << name << " differs with --gui";
  }
  nlohmann::json a = read_json(plain / "summary.json");
  nlohmann::json b = read_json(gui / "summary.json");
  EXPECT_EQ(b["gui"]["program"], "sumo-gui");
  EXPECT_EQ(b["gui"]["links"], true);
  EXPECT_TRUE(b["gui"]["screenshot"].is_null());
  EXPECT_TRUE(b["wall_time_s"].contains("gui"));
  EXPECT_FALSE(a.contains("gui"));
  for (nlohmann::json* s : {&a, &b}) {
    s->erase("wall_time_s");
    s->erase("gui");
  }
  EXPECT_EQ(a, b);
}

TEST(GuiRun, NoDisplayFailsAtOnceSayingHowToGetOne) {
  const auto out = fresh_dir("gui-no-display");
  const auto start = std::chrono::steady_clock::now();
  const CommandResult unset = run_command("env -u DISPLAY " + uavcosim_command() + " run '" + walk_scenario + "' --out '" +
                                          (out / "unset").string() + "' --gui 2>&1");
  // A display nobody serves: a number with no X socket.
  int number = 4000 + static_cast<int>(::getpid() % 1000);
  while (fs::exists("/tmp/.X11-unix/X" + std::to_string(number))) ++number;
  const CommandResult silent = run_command("DISPLAY=:" + std::to_string(number) + " " + uavcosim_command() + " run '" +
                                           walk_scenario + "' --out '" + (out / "silent").string() + "' --gui 2>&1");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // "At once" against libtraci's own wait: it retries for 60 s per run, so two runs that waited would take
  // 120 s. The bound leaves room for the sanitizer build on a loaded machine (14 s seen, 1 s unloaded).
  EXPECT_LT(seconds, 40.0) << "two runs without a display took that long";
  for (const CommandResult* r : {&unset, &silent}) {
    EXPECT_EQ(r->exit_code, 1) << r->output;  // an error, not SIGPIPE (141)
    EXPECT_NE(r->output.find("needs an X display"), std::string::npos) << r->output;
    EXPECT_NE(r->output.find("xvfb-run -a"), std::string::npos) << r->output;
  }
  EXPECT_NE(unset.output.find("DISPLAY is not set"), std::string::npos) << unset.output;
  EXPECT_NE(silent.output.find("does not answer"), std::string::npos) << silent.output;
  EXPECT_FALSE(fs::exists(out / "unset")) << "a run refused before it starts writes nothing";
}

TEST(GuiRun, SumoGuiDyingMidRunFailsTheRunWithAClearErrorAndAFailedSummary) {
  SKIP_WITHOUT_GUI_TOOLS();
  const auto out = fresh_dir("gui-killed");
  // Stands in for sumo-gui (UAVCOSIM_SUMO_GUI): starts it, kills it 2 s after the run has begun (its
  // outputs exist only once sumo-gui has accepted the connection: on a loaded machine a fixed delay from
  // the start could kill it before), then itself.
  const fs::path partial = out / "run" / "timeseries.csv.partial";
  const fs::path wrapper = write_file(out, "dying-sumo-gui.sh",
                                      "#!/bin/sh\nsumo-gui \"$@\" &\npid=$!\n"
                                      "while [ ! -e '" + partial.string() + "' ] && kill -0 \"$pid\" 2>/dev/null; do sleep 0.1; done\n"
                                      "sleep 2\nkill -9 \"$pid\"\nwait \"$pid\"\nkill -9 $$\n");
  fs::permissions(wrapper, fs::perms::owner_all);
  // --gui-delay 300: 20 s of walk take 6 s in the GUI, so it dies mid-run.
  const CommandResult r = under_xvfb("env UAVCOSIM_SUMO_GUI='" + wrapper.string() + "' " + uavcosim_command() + " run '" +
                                     walk_scenario + "' --out '" + (out / "run").string() + "' --quiet --gui --gui-delay 300");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("uavcosim: error: SUMO"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("was killed by signal 9"), std::string::npos) << r.output;
  const nlohmann::json summary = read_json(out / "run/summary.json");
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["error"].get<std::string>().find("killed by signal 9"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "run/timeseries.csv"));
}

TEST(GuiRun, FixedUsersHaveNoSumoToShowAndAreRefused) {
  const auto out = fresh_dir("gui-static");
  const CommandResult r = run_uavcosim("run '" + fixture("static/four.toml").string() + "' --out '" + (out / "run").string() + "' --gui");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("users are fixed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "run"));
}

TEST(GuiRun, GuiOptionsNeedGui) {
  const auto out = fresh_dir("gui-options");
  for (const char* option : {"--screenshot x.png", "--gui-delay 10", "--gui-links"}) {
    const CommandResult r = run_uavcosim("run '" + walk_scenario + "' --out '" + (out / "run").string() + "' " + option);
    EXPECT_NE(r.exit_code, 0) << option;
    EXPECT_NE(r.output.find("requires --gui"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace cosim
