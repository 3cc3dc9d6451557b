// `uavcosim plot`, end to end: real outputs of short runs and of a short sweep, plotted by the real
// binary (which runs cosim/plot/uavcosim_plot.py). Each figure is checked as an image (PNG signature,
// size, decoded pixels that are not a blank canvas), for byte-identical files from the same outputs, for
// different files from other data, and for clear errors. Skipped only where python3-matplotlib cannot be
// imported (exit status 3 with the script's "cannot import" message).

#include "cosim/plot_command.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_set>

namespace cosim {
namespace {

using testing::fixture;
using testing::fresh_dir;
using testing::read_csv;
using testing::read_text;
using testing::run_uavcosim;
using testing::write_file;

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// The uavcosim binary with `args`, its environment changed by `env` ("NAME=value ..."); stdout and stderr.
testing::CommandResult run_uavcosim_with(const std::string& env, const std::string& args) {
  return testing::run_command(env + " " + testing::uavcosim_command() + " " + args + " 2>&1");
}

// `uavcosim plot ARGS` (with an optional environment); the test is skipped when matplotlib cannot be
// imported, the one case the script reports as "cannot import" with exit status 3.
#define PLOT_OR_SKIP(result, args, ...)                                                                     \
  const testing::CommandResult result = run_uavcosim_with(std::string(__VA_ARGS__), "plot " + std::string(args)); \
  if (result.exit_code == kPlotMissingDependency && result.output.find("cannot import") != std::string::npos) { \
    UAVCOSIM_SKIP_OR_FAIL("python3-matplotlib is not importable: " + result.output);                        \
  }

// The runs and the sweep the plot tests plot are made once, by PlotSetup.MakeTheRunsThePlotTestsShare
// (a ctest fixture: FIXTURES_SETUP plot_runs, which every Plot* test requires), into a fixed folder of
// the build tree; each test plots a copy of its own, since plotting writes into the folder and some
// tests damage it. A test run by itself, outside ctest, makes what is missing there first.
const std::filesystem::path shared_runs = UAVCOSIM_PLOT_RUNS_DIR;

std::filesystem::path shared_walk_run(const std::string& extra) {
  const auto out = shared_runs / (extra.empty() ? std::string("walk") : "walk-seed-43");
  if (std::filesystem::exists(out / "summary.json")) return out;
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const auto result = run_uavcosim("run " + quoted(fixture("scenarios/walk.toml")) + " --out " + quoted(out) +
                                   " --quiet " + extra);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return out;
}

// The plot tests' sweep (tests/fixtures/sweeps/plot.sweep.toml: uav.count x reading x 2 seeds, 4 s).
std::filesystem::path shared_plot_sweep() {
  const auto out = shared_runs / "sweep";
  if (std::filesystem::exists(out / "sweep.csv")) return out;
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const auto result = run_uavcosim("sweep " + quoted(fixture("sweeps/plot.sweep.toml")) + " --out " + quoted(out) +
                                   " --jobs 2 --quiet");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return out;
}

std::filesystem::path copy_of(const std::filesystem::path& from, const std::string& name) {
  const auto out = fresh_dir(name);
  std::filesystem::copy(from, out, std::filesystem::copy_options::recursive);
  return out;
}

// A complete run of the walk fixture (six walkers, 3 UAVs, a failure at 3 s, 20 s) in a fresh folder:
// `extra` is "" or "--set sumo.seed=43", the two the fixture makes.
std::filesystem::path walk_run(const std::string& name, const std::string& extra = "") {
  EXPECT_TRUE(extra.empty() || extra == "--set sumo.seed=43") << extra;
  return copy_of(shared_walk_run(extra), name);
}

std::filesystem::path plot_sweep(const std::string& name) { return copy_of(shared_plot_sweep(), name); }

TEST(PlotSetup, MakeTheRunsThePlotTestsShare) {
  std::filesystem::remove_all(shared_runs);  // made afresh by each ctest run: never an older binary's
  EXPECT_TRUE(std::filesystem::exists(shared_walk_run("") / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(shared_walk_run("--set sumo.seed=43") / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(shared_plot_sweep() / "sweep.csv"));
}

struct Png {
  std::uint32_t width = 0, height = 0;
  std::size_t distinct_colours = 0;
  double non_white_fraction = 0.0;
  std::string error;  // empty when the file decoded
};

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

// Decodes an 8-bit RGB or RGBA PNG (what matplotlib's Agg writes) far enough to count its colours.
Png decode_png(const std::filesystem::path& path) {
  Png png;
  const std::string data = read_text(path);
  if (data.size() < 33 || data.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    png.error = "no PNG signature";
    return png;
  }
  std::string idat;
  int colour_type = -1, bit_depth = -1;
  for (std::size_t at = 8; at + 12 <= data.size();) {
    const std::uint32_t length = big_endian(data, at);
    const std::string type = data.substr(at + 4, 4);
    if (at + 12 + length > data.size()) break;
    if (type == "IHDR") {
      if (length < 13) break;
      png.width = big_endian(data, at + 8);
      png.height = big_endian(data, at + 12);
      bit_depth = std::uint8_t(data[at + 16]);
      colour_type = std::uint8_t(data[at + 17]);
    } else if (type == "IDAT") {
      idat += data.substr(at + 8, length);
    }
    at += 12 + length;
  }
  if (bit_depth != 8 || (colour_type != 2 && colour_type != 6)) {
    png.error = "not 8-bit RGB(A)";
    return png;
  }
  const std::size_t channels = colour_type == 6 ? 4 : 3, stride = png.width * channels;
  std::vector<std::uint8_t> raw(png.height * (stride + 1));
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) !=
          Z_OK ||
      raw_size != raw.size()) {
    png.error = "IDAT does not inflate to the image's size";
    return png;
  }
  std::vector<std::uint8_t> pixels(png.height * stride), previous(stride, 0);
  std::unordered_set<std::uint32_t> colours;
  std::size_t non_white = 0;
  for (std::size_t y = 0; y < png.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &pixels[y * stride];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= channels ? row[i - channels] : 0, b = previous[i], c = i >= channels ? previous[i - channels] : 0;
      int predicted = 0;
      if (filter == 1) predicted = a;
      if (filter == 2) predicted = b;
      if (filter == 3) predicted = (a + b) / 2;
      if (filter == 4) predicted = paeth(a, b, c);
      row[i] = static_cast<std::uint8_t>(in[i] + predicted);
    }
    for (std::size_t x = 0; x < png.width; ++x) {
      const std::uint8_t* p = &row[x * channels];
      colours.insert((std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]);
      non_white += (p[0] < 250 || p[1] < 250 || p[2] < 250) ? 1 : 0;
    }
    std::copy(row, row + stride, previous.begin());
  }
  png.distinct_colours = colours.size();
  png.non_white_fraction = static_cast<double>(non_white) / (static_cast<double>(png.width) * png.height);
  return png;
}

// A figure that is an image with content: decodes, is of a useful size, and is not a blank canvas (a
// figure with axes, text and data has hundreds of anti-aliased colours; an empty one has one).
void expect_figure(const std::filesystem::path& figures, const std::string& name) {
  SCOPED_TRACE(name);
  const Png png = decode_png(figures / (name + ".png"));
  ASSERT_EQ(png.error, "") << (figures / (name + ".png"));
  EXPECT_GE(png.width, 600U);
  EXPECT_GE(png.height, 300U);
  EXPECT_GE(png.distinct_colours, 50U);
  EXPECT_GT(png.non_white_fraction, 0.03);
  const std::string svg = read_text(figures / (name + ".svg"));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_GT(svg.size(), 20000U);
}

// Every file in the folder (name -> bytes).
std::map<std::string, std::string> files_in(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files[entry.path().filename().string()] = read_text(entry.path());
  return files;
}

// No temporary (partial) figure was left behind.
void expect_no_partial_files(const std::filesystem::path& figures) {
  if (!std::filesystem::exists(figures)) return;
  for (const auto& entry : std::filesystem::directory_iterator(figures))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST(PlotRun, TimelineAndMapArePngAndSvgImagesWithContent) {
  const auto run = walk_run("content");
  PLOT_OR_SKIP(result, quoted(run));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  expect_figure(run / "figures", "timeline");
  expect_figure(run / "figures", "map");
  // The default panels: the first, middle and last recorded time of users.csv (every 0.5 s to 20 s).
  EXPECT_NE(result.output.find("map at t = 0.5, 10, 20 s"), std::string::npos) << result.output;
  // The map draws the walk's street from its .sumocfg through sumolib: the street's grey is in the SVG.
  EXPECT_NE(read_text(run / "figures/map.svg").find("#d5d5d5"), std::string::npos);
  expect_no_partial_files(run / "figures");
}

TEST(PlotRun, PlottingTheSameOutputsTwiceGivesByteIdenticalFiles) {
  const auto run = walk_run("twice");
  PLOT_OR_SKIP(first, quoted(run));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = files_in(run / "figures");
  ASSERT_EQ(before.size(), 4U);
  const auto second = run_uavcosim("plot " + quoted(run));
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(files_in(run / "figures"), before);
  // The same outputs in another folder: the figures do not depend on where they are.
  const auto copy = fresh_dir("twice-copy") / "run";
  std::filesystem::copy(run, copy, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(copy / "figures");
  ASSERT_EQ(run_uavcosim("plot " + quoted(copy)).exit_code, 0);
  EXPECT_EQ(files_in(copy / "figures"), before);
}

TEST(PlotRun, TheFiguresChangeWhenTheDataChanges) {
  const auto a = walk_run("seed-42");
  const auto b = walk_run("seed-43", "--set sumo.seed=43");
  ASSERT_NE(read_text(a / "users.csv"), read_text(b / "users.csv"));  // another seed, other walking speeds
  PLOT_OR_SKIP(plot_a, quoted(a));
  ASSERT_EQ(plot_a.exit_code, 0) << plot_a.output;
  ASSERT_EQ(run_uavcosim("plot " + quoted(b)).exit_code, 0);
  for (const char* name : {"map.png", "map.svg", "timeline.png", "timeline.svg"}) {
    EXPECT_NE(read_text(a / "figures" / name), read_text(b / "figures" / name)) << name;
  }
}

TEST(PlotRun, FixedUsersGetAMapWithoutAStreetNetwork) {
  const auto out = fresh_dir("static");
  ASSERT_EQ(run_uavcosim("run " + quoted(fixture("static/four.toml")) + " --out " + quoted(out) + " --quiet").exit_code, 0);
  PLOT_OR_SKIP(result, quoted(out));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  expect_figure(out / "figures", "map");
  expect_figure(out / "figures", "timeline");
  EXPECT_EQ(read_text(out / "figures/map.svg").find("#d5d5d5"), std::string::npos);  // no street drawn
}

TEST(PlotRun, TimesPickTheMapPanelsAndTimesOutsideTheRunAreRefused) {
  const auto run = walk_run("times");
  PLOT_OR_SKIP(result, quoted(run) + " --times 2,10.3");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // The nearest recorded times (users.csv every 0.5 s).
  EXPECT_NE(result.output.find("map at t = 2, 10.5 s"), std::string::npos) << result.output;
  const std::string two_panels = read_text(run / "figures/map.png");
  ASSERT_EQ(run_uavcosim("plot " + quoted(run)).exit_code, 0);
  EXPECT_NE(read_text(run / "figures/map.png"), two_panels);

  const auto outside = run_uavcosim("plot " + quoted(run) + " --times 5,500");
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.output.find("--times 500: outside the recorded times, 0.5 to 20 s"), std::string::npos)
      << outside.output;
}

TEST(PlotRun, AnimateWritesAPlayableVideo) {
  const auto run = walk_run("animate");
  PLOT_OR_SKIP(result, quoted(run) + " --animate");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("animation: 40 frames"), std::string::npos) << result.output;  // one per users.csv time
  const auto mp4 = run / "figures/map.mp4";
  if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
    ASSERT_TRUE(std::filesystem::exists(mp4)) << result.output;
    EXPECT_EQ(read_text(mp4).substr(4, 4), "ftyp");
    // ffmpeg decodes every frame without an error.
    EXPECT_EQ(std::system(("ffmpeg -nostdin -v error -i " + quoted(mp4) + " -f null - 2>&1").c_str()), 0);
  } else {
    EXPECT_EQ(read_text(run / "figures/map.gif").substr(0, 6), "GIF89a");
  }
  expect_no_partial_files(run / "figures");
}

TEST(PlotRun, WithoutFfmpegTheAnimationIsAGif) {
  const auto run = walk_run("gif");
  // UAVCOSIM_FFMPEG names the ffmpeg to use: a missing one stands for a machine without ffmpeg.
  PLOT_OR_SKIP(result, quoted(run) + " --animate", "UAVCOSIM_FFMPEG=/nonexistent/ffmpeg");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(std::filesystem::exists(run / "figures/map.mp4"));
  const std::string bytes = read_text(run / "figures/map.gif");
  ASSERT_GE(bytes.size(), 13U);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  // The logical screen's width, little-endian, after the signature.
  const unsigned width = std::uint8_t(bytes[6]) | (std::uint8_t(bytes[7]) << 8);
  EXPECT_GE(width, 400U);
  EXPECT_GT(bytes.size(), 50000U);  // 40 frames of a map, not one blank one
  expect_no_partial_files(run / "figures");
}

TEST(PlotFolder, AFolderThatIsNotACompleteRunOrSweepIsOneClearError) {
  const auto root = fresh_dir("not-a-run");
  struct Case {
    std::string name, expected;
  };
  std::filesystem::create_directories(root / "empty");
  std::filesystem::create_directories(root / "killed");
  write_file(root / "killed", "uavs.csv.partial", "time_s\n");
  std::filesystem::create_directories(root / "failed");
  write_file(root / "failed", "summary.json", R"({"status": "failed", "error": "bad vType param"})");
  std::filesystem::create_directories(root / "uncollected");
  write_file(root / "uncollected", "plan.json", R"({"format": "uavcosim sweep plan v1", "axis_keys": [], "runs": []})");
  const std::vector<Case> cases = {
      {"missing", "missing: no such folder"},
      {"empty", "empty: neither a run (no summary.json) nor a sweep (no plan.json and sweep.csv)"},
      {"killed", "killed: not a complete run: no summary.json, only uavs.csv.partial"},
      {"failed", "failed: not a complete run: summary.json says status \"failed\" (bad vType param)"},
      {"uncollected", "uncollected: a sweep folder without sweep.csv"},
  };
  for (const Case& c : cases) {
    PLOT_OR_SKIP(result, quoted(root / c.name));
    EXPECT_EQ(result.exit_code, 1) << c.name;
    EXPECT_NE(result.output.find("uavcosim plot: error: " + (root / c.expected).string()), std::string::npos)
        << result.output;
    // One line: the error and nothing else (no traceback).
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
    EXPECT_FALSE(std::filesystem::exists(root / c.name / "figures")) << c.name;
  }
}

TEST(PlotFolder, OptionsOfTheOtherKindOfFolderAreRefused) {
  const auto run = walk_run("wrong-options");
  PLOT_OR_SKIP(result, quoted(run) + " --x uav.count");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("is a run: --x, --by and --window apply to a sweep's folder"), std::string::npos)
      << result.output;
}

TEST(PlotFolder, ADamagedFileFailsWithoutLeavingAFigureThatLooksComplete) {
  const auto run = walk_run("damaged");
  PLOT_OR_SKIP(good, quoted(run));
  ASSERT_EQ(good.exit_code, 0) << good.output;
  // users.csv cut in the middle of a row (as a disk that filled up would leave it).
  const std::string users = read_text(run / "users.csv");
  write_file(run, "users.csv", users.substr(0, users.size() / 2));
  const auto result = run_uavcosim("plot " + quoted(run));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find((run / "users.csv").string()), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("a damaged file"), std::string::npos) << result.output;
  // The map of the earlier plot is gone too: what is left is this plot's, complete (the timeline, drawn
  // before the map from the undamaged timeseries.csv).
  EXPECT_FALSE(std::filesystem::exists(run / "figures/map.png"));
  EXPECT_FALSE(std::filesystem::exists(run / "figures/map.svg"));
  expect_figure(run / "figures", "timeline");
  expect_no_partial_files(run / "figures");
}

TEST(PlotSweep, TheThreePanelFigureIsAnImageWithContentAndTheSameEachTime) {
  const auto sweep = plot_sweep("sweep-figure");
  PLOT_OR_SKIP(result, quoted(sweep));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Defaults: x the first numeric axis, one line per value of the next, the converged window.
  EXPECT_NE(result.output.find("sweep, x = uav.count, by = control.reading, converged window"), std::string::npos)
      << result.output;
  expect_figure(sweep / "figures", "sweep");
  const auto converged = files_in(sweep / "figures");
  ASSERT_EQ(run_uavcosim("plot " + quoted(sweep)).exit_code, 0);
  EXPECT_EQ(files_in(sweep / "figures"), converged);
  // The whole run's columns are other numbers.
  ASSERT_EQ(run_uavcosim("plot " + quoted(sweep) + " --window whole").exit_code, 0);
  EXPECT_NE(read_text(sweep / "figures/sweep.png"), converged.at("sweep.png"));
  const auto bad = run_uavcosim("plot " + quoted(sweep) + " --x uav.nosuch");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("--x uav.nosuch: not an axis of this sweep (its axes: uav.count, control.reading)"),
            std::string::npos)
      << bad.output;
}

TEST(PlotSweep, AxesBesidesXAndByGetOneFigurePerCombination) {
  const auto sweep = plot_sweep("sweep-combinations");
  PLOT_OR_SKIP(result, quoted(sweep) + " --by none");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("one figure per control.reading"), std::string::npos) << result.output;
  expect_figure(sweep / "figures", "sweep-control.reading-paper");
  expect_figure(sweep / "figures", "sweep-control.reading-robust");
  EXPECT_NE(read_text(sweep / "figures/sweep-control.reading-paper.svg"),
            read_text(sweep / "figures/sweep-control.reading-robust.svg"));
}

TEST(PlotSweep, PointsWithoutAMeanAreLeftOutNotDrawnAsZero) {
  const auto sweep = plot_sweep("sweep-left-out");
  auto csv = read_csv(sweep / "sweep.csv");
  ASSERT_EQ(csv.size(), 5U);  // header + 4 points
  // As collect writes a point whose runs all failed: no value in any *_mean, *_sd, *_ci95; _n 0.
  auto rewrite = [&](const std::string& value) {
    auto rows = csv;
    for (std::size_t i = 0; i < rows[0].size(); ++i) {
      const std::string& column = rows[0][i];
      if (column.ends_with("_mean") || column.ends_with("_sd") || column.ends_with("_ci95")) rows[1][i] = value;
      if (column.ends_with("_n")) rows[1][i] = "0";
    }
    std::string text;
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i) text += (i > 0 ? "," : "") + row[i];
      text += "\n";
    }
    write_file(sweep, "sweep.csv", text);
  };
  rewrite("");
  PLOT_OR_SKIP(result, quoted(sweep));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("left out the point uav.count = " + csv[1][1] + ", control.reading = " + csv[1][2] +
                               " from every curve"),
            std::string::npos)
      << result.output;
  expect_figure(sweep / "figures", "sweep");
  const std::string left_out = read_text(sweep / "figures/sweep.svg");
  rewrite("0");
  ASSERT_EQ(run_uavcosim("plot " + quoted(sweep)).exit_code, 0);
  EXPECT_NE(read_text(sweep / "figures/sweep.svg"), left_out);
}

TEST(PlotCommand, AMissingInterpreterOrScriptIsAClearError) {
  const auto run = walk_run("missing-python");
  const auto python = run_uavcosim_with("UAVCOSIM_PYTHON=/nonexistent/python3", "plot " + quoted(run));
  EXPECT_EQ(python.exit_code, kPlotMissingDependency);
  EXPECT_NE(python.output.find("cannot run /nonexistent/python3: No such file or directory"), std::string::npos)
      << python.output;
  const auto script = run_uavcosim_with("UAVCOSIM_PLOT_SCRIPT=/nonexistent/uavcosim_plot.py", "plot " + quoted(run));
  EXPECT_EQ(script.exit_code, kPlotMissingDependency);
  EXPECT_NE(script.output.find("the plotting script /nonexistent/uavcosim_plot.py is not there"), std::string::npos)
      << script.output;
  EXPECT_FALSE(std::filesystem::exists(run / "figures"));
}

}  // namespace
}  // namespace cosim
