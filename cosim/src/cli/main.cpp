// uavcosim: the command line. `run` co-simulates a scenario (`--gui`: live in sumo-gui); `linkbudget` reports what its targets
// need of the radio; `keys` prints every scenario key with unit and default; `sweep`, `collect` and
// `task` plan, run and aggregate many runs (sweep_commands.h); `plot` draws the figures of a run's or
// a sweep's outputs (plot_command.h).

#include "cosim/build_id.h"
#include "cosim/edit_distance.h"
#include "cosim/cosim.h"
#include "cosim/plot_command.h"
#include "cosim/scenario.h"
#include "cosim/sweep_commands.h"
#include "uav/controller_registry.h"
#include "uav/kernels.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string_view>
#include <unistd.h>

namespace {

using nlohmann::json;

std::string reach_text(const json& t) {
  if (!t["feasible"].get<bool>())
    return fmt::format("{:.1f} Mbps INFEASIBLE: above the best rate any user can get", t["target_mbps"].get<double>());
  return fmt::format("{:.1f} Mbps reachable up to {:.1f} m horizontally{}", t["target_mbps"].get<double>(),
                     t["max_horizontal_m"].get<double>(),
                     t["limited_by_range"].get<bool>() ? " (the communication range is the limit)" : "");
}

void print_link_budget(const json& budget, std::FILE* out) {
  fmt::print(out, "link budget (no interference): best SNR {:.2f} dB, best rate {:.1f} Mbps directly under a UAV\n",
             budget["best_snr_db"].get<double>(), budget["best_rate_mbps"].get<double>());
  fmt::print(out, "  premium target {}\n", reach_text(budget["premium"]));
  fmt::print(out, "  regular target {}\n", reach_text(budget["regular"]));
}

void warn_infeasible(const json& budget) {
  for (const char* cls : {"premium", "regular"}) {
    const json& t = budget[cls];
    if (!t["feasible"].get<bool>())
      fmt::print(stderr,
                 "uavcosim: warning: the {} target {:.1f} Mbps exceeds the best rate any user can get ({:.1f} Mbps): "
                 "no placement can satisfy it (docs/model.md, 'Table 1 cannot hold')\n",
                 cls, t["target_mbps"].get<double>(), budget["best_rate_mbps"].get<double>());
  }
}

void print_summary(const json& s, const std::string& out_dir) {
  const json& f = s["final"];
  const json& a = s["time_averaged"];
  fmt::print("\nuavcosim: {} -> {} ({})\n", s["scenario_file"].get<std::string>(), out_dir, s["status"].get<std::string>());
  fmt::print("{}, seed {}, {} steps to t = {:.1f} s, {} persons seen (peak {} at once), {} of {} UAVs alive at the end\n",
             s["sumo_version"].get<std::string>(), s["seed"].get<std::uint64_t>(), s["steps"].get<long>(),
             s["end_time_s"].get<double>(), s["persons_seen"].get<long>(), s["peak_users"].get<long>(),
             f["uavs_alive"].get<int>(), s["config"]["uav"]["count"].get<int>());
  fmt::print("\n  {:<36} {:>10} {:>10}\n", "", "premium", "regular");
  // A class with no users in the window has no figure ("-"), rather than a 0 that reads as a result.
  auto value = [](const json& m, const char* key, const char* format) {
    const bool empty = m.contains("steps_with_users") ? m["steps_with_users"].get<long>() == 0 : m["users"].get<int>() == 0;
    return empty ? std::string("-") : fmt::format(fmt::runtime(format), m[key].get<double>());
  };
  auto row = [&](const std::string& label, const json& p, const json& r, const char* key, const char* format) {
    fmt::print("  {:<36} {:>10} {:>10}\n", label, value(p, key, format), value(r, key, format));
  };
  fmt::print("  {:<36} {:>10} {:>10}\n", "users at the end", f["premium"]["users"].get<int>(), f["regular"]["users"].get<int>());
  fmt::print("  {:<36} {:>10.1f} {:>10.1f}\n", "target [Mbps]", s["config"]["qos"]["premium_target_mbps"].get<double>(),
             s["config"]["qos"]["regular_target_mbps"].get<double>());
  row("served, at the end", f["premium"], f["regular"], "served_frac", "{:.3f}");
  row("satisfied, at the end", f["premium"], f["regular"], "satisfied_frac", "{:.3f}");
  row("mean rate [Mbps], at the end", f["premium"], f["regular"], "mean_rate_mbps", "{:.2f}");
  row("served, time-averaged", a["premium"], a["regular"], "served_frac", "{:.3f}");
  row("satisfied, time-averaged", a["premium"], a["regular"], "satisfied_frac", "{:.3f}");
  row("fulfilment, time-averaged", a["premium"], a["regular"], "fulfilment", "{:.3f}");
  row("mean rate [Mbps], time-avg", a["premium"], a["regular"], "mean_rate_mbps", "{:.2f}");
  const json& c = s["converged"];
  const std::string window = fmt::format("from t = {:.0f} s", c["from_time_s"].get<double>());
  row("served, " + window, c["premium"], c["regular"], "served_frac", "{:.3f}");
  row("satisfied, " + window, c["premium"], c["regular"], "satisfied_frac", "{:.3f}");
  row("mean rate [Mbps], " + window, c["premium"], c["regular"], "mean_rate_mbps", "{:.2f}");
  const json& w = s["wall_time_s"];
  fmt::print("\n  reading \"{}\", {} channels: channel switches {}, blocked (no free channel) {}, failure events fired {}\n",
             s["config"]["control"]["reading"].get<std::string>(), s["config"]["radio"]["channels"].get<int>(),
             s["channel_switches"].size(), s["blocked_channel_switches"].get<long>(), s["failures_fired"].size());
  fmt::print("  UAVs: {:.0f} m flown each on average, closest two {} m apart over the run\n",
             s["mean_distance_flown_m"].get<double>(),
             s["min_uav_separation_m"].is_null() ? std::string("-") : fmt::format("{:.1f}", s["min_uav_separation_m"].get<double>()));
  fmt::print("  wall time {:.2f} s: SUMO {:.2f} s, swarm {:.2f} s, recording {:.2f} s\n", w["total"].get<double>(),
             w["sumo"].get<double>(), w["swarm"].get<double>(), w["recording"].get<double>());
  if (!s["infeasible_targets_mbps"].empty())
    fmt::print("  INFEASIBLE targets in this crowd [Mbps]: {} (above the best rate {:.1f} Mbps)\n",
               s["infeasible_targets_mbps"].dump(), s["link_budget"]["best_rate_mbps"].get<double>());
}

// One line, rewritten in place, at most every 0.2 s of wall time.
class ProgressLine {
 public:
  void operator()(const cosim::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && p.elapsed_s < p.duration_s - 1e-9) return;
    last_ = now;
    fmt::print(stderr, "\r  t {:7.1f}/{:.0f} s | users {:5d} P {:5d} R | satisfied P {:5.3f} R {:5.3f} | UAVs {:3d} | switches {:3d}",
               p.elapsed_s, p.duration_s, p.qos.premium.users, p.qos.regular.users, p.qos.premium.satisfied_frac,
               p.qos.regular.satisfied_frac, p.uavs_alive, p.channel_switches);
    if (p.elapsed_s >= p.duration_s - 1e-9) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::chrono::steady_clock::time_point last_{};
};

// The exit statuses of every subcommand (also in README.md, "Exit status").
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr const char* kExitCodes =
    "Exit status: 0 success; 1 error (one message on stderr; sweep, collect: some runs failed or are unfinished);\n"
    "2 usage (a bad command line); 3 plot: python3, matplotlib or the plotting script is missing;\n"
    "130 interrupted (Ctrl-C; a sweep also on SIGTERM, and resumes when rerun); 128+N: task or plot whose child was killed by signal N.\n";

// What --version prints: ours and the commit this binary was built from (the build_id summary.json
// records, build_id.h: one source for both), libsumo's, and the build of the hot kernels this CPU runs
// (uav/kernels.h; the same bits in every build, so it is not in summary.json). Call once UAVCOSIM_ISA is
// known to be valid.
std::string version_text() {
  const nlohmann::json& id = cosim::current_build_id();
  const std::string commit = id.value("commit", "unknown");
  return fmt::format("uavcosim {} (commit {}{})\n{}\nkernels: {} (this CPU runs {}; UAVCOSIM_ISA caps it)",
                     id.value("version", "?"), commit.substr(0, 12), id.value("modified", false) ? ", modified" : "",
                     cosim::libsumo_version(), uav::kernel_isa(), fmt::join(uav::kernel_isas_available(), ", "));
}

// The first argument that is not an option names the subcommand (the program itself has only --help and
// --version). When it names none, says so with the closest one, as git does, and returns false: CLI11 would
// only say "The following argument was not expected".
bool subcommand_known(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with('-')) continue;
    std::string closest;
    std::size_t best = std::string::npos;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->get_name() == arg) return true;
      const std::size_t d = cosim::edit_distance(arg, sub->get_name());
      if (d < best) best = d, closest = sub->get_name();
    }
    fmt::print(stderr, "uavcosim: '{}' is not a command{}\nRun with --help for the commands.\n", arg,
               best <= std::max<std::size_t>(2, arg.size() / 2) ? "; did you mean '" + closest + "'?" : std::string());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // A wrong UAVCOSIM_ISA is refused here, before any command starts, not at the first kernel of a run.
  try {
    (void)uav::kernel_isa();
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "uavcosim: error: {}\n", e.what());
    return kExitUsage;
  }
  CLI::App app{"uavcosim: UAV small cells serving a SUMO crowd (Wang & Farooq's QoS-driven swarm)"};
  app.require_subcommand(1);
  // `uavcosim --build-id`: this binary's summary.json build_id as JSON, for scripts that reuse runs
  // (scripts/reading-study.py). Answered while parsing, before the subcommand is required.
  app.add_flag_callback("--build-id", [] {
       fmt::print("{}\n", cosim::current_build_id().dump());
       throw CLI::Success();
     }, "Print this binary's build_id (summary.json) as JSON and exit")
      ->trigger_on_parse();
  const std::string version = version_text();

  std::string scenario_path, out_dir, mode;
  std::vector<std::string> overrides;
  bool quiet = false;

  CLI::App* run = app.add_subcommand("run", "Co-simulate a scenario and write its outputs");
  run->add_option("scenario", scenario_path, "Scenario file (TOML)")->required();
  run->add_option("--out", out_dir, "Output folder (created; earlier outputs in it are replaced)")->required();
  // One value per --set (repeat it for more): a --set taking every value would swallow the scenario after it.
  run->add_option("--set", overrides, "Override a scenario key: section.key=value (repeatable)")->allow_extra_args(false);
  run->add_option("--mode", mode, "Shorthand for --set control.mode=MODE (" + uav::known_controller_names() + ")");
  run->add_flag("--quiet", quiet, "No progress line and no summary table");
  bool gui = false;
  cosim::GuiOptions gui_options;
  CLI::Option* gui_flag = run->add_flag("--gui", gui, "Show the run live in sumo-gui (needs an X display: xvfb-run -a without one)");
  run->add_option("--screenshot", gui_options.screenshot, "With --gui: save the view at the end to FILE (.png), framed on swarm and crowd")
      ->needs(gui_flag);
  run->add_option("--gui-delay", gui_options.delay_ms, "With --gui: sumo-gui's --delay, wall ms per simulated second (1000: real time)")
      ->needs(gui_flag)->check(CLI::NonNegativeNumber);
  run->add_flag("--gui-links", gui_options.links, "With --gui: a line from each served premium user to its UAV")->needs(gui_flag);

  CLI::App* budget = app.add_subcommand("linkbudget", "Best rate and per-class reach of a scenario's targets");
  budget->add_option("scenario", scenario_path, "Scenario file (TOML)")->required();
  budget->add_option("--set", overrides, "Override a scenario key: section.key=value (repeatable)")->allow_extra_args(false);

  CLI::App* keys = app.add_subcommand("keys", "Print every scenario key with unit and default (Markdown)");

  cosim::SweepCommand sweep_args;
  std::string sweep_dir, run_id;
  CLI::App* sweep = app.add_subcommand("sweep", "Plan, run (N at a time, resumable) and collect a sweep of runs");
  sweep->add_option("sweep_file", sweep_args.sweep_file, "Sweep file (TOML)")->required();
  sweep->add_option("--out", sweep_args.out_dir, "Sweep folder (plan, runs/<id>/, sweep.csv); rerun to resume")->required();
  sweep->add_option("--jobs", sweep_args.jobs, "Runs at a time (default: one per core; with --emit slurm: array limit)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--emit", sweep_args.emit, "Plan only, and print GNU parallel commands (jobs) or write slurm.sh (slurm)")
      ->check(CLI::IsMember({"jobs", "slurm"}));
  sweep->add_flag("--quiet", sweep_args.quiet, "No progress line");
  const char* const reuse_help = "Keep complete runs of another build (summary.json build_id) instead of redoing them";
  sweep->add_flag("--reuse-other-builds", sweep_args.reuse_other_builds, reuse_help);
  bool reuse_other_builds = false;

  CLI::App* collect = app.add_subcommand("collect", "Aggregate a sweep folder into sweep.csv (mean, sd, 95 % CI)");
  collect->add_option("dir", sweep_dir, "Sweep folder")->required();
  collect->add_flag("--reuse-other-builds", reuse_other_builds, reuse_help);

  CLI::App* task = app.add_subcommand("task", "Run one planned run of a sweep (what --emit jobs/slurm call)");
  task->add_option("dir", sweep_dir, "Sweep folder")->required();
  task->add_option("id", run_id, "Run id (plan.csv)")->required();
  task->add_flag("--reuse-other-builds", reuse_other_builds, reuse_help);

  cosim::PlotCommand plot_args;
  CLI::App* plot = app.add_subcommand("plot", "Figures of a run's or a sweep's outputs into DIR/figures/ (PNG, SVG)");
  plot->add_option("dir", plot_args.dir, "A run's folder or a sweep's folder")->required();
  plot->add_flag("--animate", plot_args.animate, "Run: also the map over time (map.mp4, or map.gif without ffmpeg)");
  plot->add_option("--times", plot_args.times_s, "Run: the map's panels [s], e.g. 0,150,300 (default first, middle, last)")
      ->delimiter(',')->allow_extra_args(false);
  plot->add_option("--x", plot_args.x_key, "Sweep: the axis along x (default the first numeric axis)");
  plot->add_option("--by", plot_args.by_key, "Sweep: one line per value of this axis (default the next axis; none)");
  plot->add_option("--window", plot_args.window, "Sweep: converged (default) or whole-run columns")
      ->check(CLI::IsMember({"converged", "whole"}));

  plot->add_option("--out", plot_args.out_dir, "Folder for the figures (default DIR/figures; for a read-only DIR)");

  for (CLI::App* a : std::vector<CLI::App*>{&app, run, budget, keys, sweep, collect, task, plot}) {
    a->set_version_flag("--version", version, "Print the version of uavcosim, its commit and SUMO's, and exit");
    a->footer(kExitCodes);
  }

  if (!subcommand_known(app, argc, argv)) return kExitUsage;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (105, 106, …) say nothing a script can rely on: any bad command line is 2.
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }

  try {
    if (*keys) {
      std::string section, controller;
      for (const cosim::ScenarioKey& k : cosim::scenario_keys()) {
        if (k.section != section || k.controller != controller) {
          section = k.section;
          controller = k.controller;
          const std::string heading = section == "failures" ? "[failures]" : section;
          if (controller.empty() || section != "control")
            fmt::print("\n### [{}]\n\n", heading);
          else
            fmt::print("\n### [control], keys of mode = \"{}\"\n\n", controller);
          if (!controller.empty())
            if (const uav::ControllerInfo* info = uav::find_controller(controller))
              fmt::print("{}\n\n", info->description);
          fmt::print("| key | unit | default | meaning, valid range |\n|---|---|---|---|\n");
        }
        fmt::print("| `{}` | {} | `{}` | {} |\n", k.key, k.unit, k.default_value, k.description);
      }
      // Controllers that declare no key have no table above; they are modes all the same.
      bool any_without_keys = false;
      for (const uav::ControllerInfo* info : uav::registered_controllers()) {
        if (!info->keys.empty()) continue;
        if (!any_without_keys) fmt::print("\n### [control], modes without keys of their own\n\n| mode | what |\n|---|---|\n");
        any_without_keys = true;
        fmt::print("| `{}` | {} |\n", info->name, info->description);
      }
      return 0;
    }
    if (*sweep) return cosim::sweep_command(sweep_args);
    if (*collect) return cosim::collect_command(sweep_dir, reuse_other_builds);
    if (*task) return cosim::task_command(sweep_dir, run_id, reuse_other_builds);
    if (*plot) return cosim::plot_command(plot_args);
    if (!mode.empty()) overrides.push_back("control.mode=" + mode);
    const cosim::Scenario scenario = cosim::load_scenario(scenario_path, overrides);
    if (*budget) {
      print_link_budget(cosim::link_budget_report(scenario), stdout);
      return 0;
    }
    const json report = cosim::link_budget_report(scenario);
    warn_infeasible(report);
    gui_options.out_dir = out_dir;
    auto source = cosim::open_person_source(scenario, out_dir, gui ? std::optional(gui_options) : std::nullopt);
    for (const std::string& note : cosim::take_sumo_notes())
      if (!quiet) fmt::print(stderr, "uavcosim: note: {}\n", note);
    cosim::ProgressCallback progress;
    if (!quiet && isatty(STDERR_FILENO)) progress = ProgressLine{};
    json summary;
    try {
      const cosim::SigintStop sigint;  // Ctrl-C: the run stops between steps and says so, below
      summary = cosim::run_cosimulation(scenario, *source, out_dir, progress, &sigint.requested());
    } catch (const cosim::RunInterrupted& e) {
      // A progress line ends with the run: without this newline the shell's prompt would follow it.
      fmt::print(stderr, "{}uavcosim: {}: outputs left as .partial files in {}; rerun to redo\n", progress ? "\n" : "",
                 e.what(), out_dir);
      return 130;
    }
    if (!quiet) print_summary(summary, out_dir);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "uavcosim: error: {}\n", e.what());
    return kExitError;
  }
}
