// Aggregating a sweep from its recorded outputs: sweep.csv and failed.csv (collect.h).

#include "cosim/collect.h"

#include "cosim/build_id.h"

#include "cosim/sweep.h"
#include "cosim/sweep_runner.h"
#include "sweep/sweep_files.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace cosim {
namespace {

using nlohmann::json;
using detail::csv_field;
using detail::write_atomically;

// The regularized incomplete beta function I_x(a, b), by its continued fraction (modified Lentz), on the
// side of x where it converges fast.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incomplete_beta(b, a, 1.0 - x);
  const double tiny = 1e-300;
  const double log_front = a * std::log(x) + b * std::log1p(-x) - (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
  auto guard = [tiny](double v) { return std::abs(v) < tiny ? tiny : v; };
  double c = 1.0, d = 1.0 / guard(1.0 - (a + b) * x / (a + 1.0));
  double f = d;
  for (int m = 1; m <= 1000; ++m) {
    const double dm = static_cast<double>(m);
    const double even = dm * (b - dm) * x / ((a + 2 * dm - 1.0) * (a + 2 * dm));
    d = 1.0 / guard(1.0 + even * d);
    c = guard(1.0 + even / c);
    f *= d * c;
    const double odd = -(a + dm) * (a + b + dm) * x / ((a + 2 * dm) * (a + 2 * dm + 1.0));
    d = 1.0 / guard(1.0 + odd * d);
    c = guard(1.0 + odd / c);
    const double delta = d * c;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(log_front) * f / a;
}

std::optional<double> class_value(const json& window, const char* cls, const char* key) {
  const json& m = window.at(cls);
  if (m.value("steps_with_users", 0L) == 0) return std::nullopt;  // no users of the class: no figure
  return m.at(key).get<double>();
}

std::optional<double> nullable(const json& v) {
  if (v.is_null()) return std::nullopt;
  return v.get<double>();
}

struct MetricDef {
  SweepMetric doc;
  std::function<std::optional<double>(const json& summary)> read;
};

const std::vector<MetricDef>& metric_defs() {
  static const std::vector<MetricDef> defs = [] {
    std::vector<MetricDef> d;
    for (const char* cls : {"premium", "regular"}) {
      for (const auto& [window, prefix, what] :
           {std::tuple{"time_averaged", "", "averaged over the run"},
            std::tuple{"converged", "converged_", "averaged over the converged window (run.converged_window_frac)"}}) {
        const std::array<std::pair<const char*, const char*>, 4> keys{
            {{"served_frac", "fraction served"},
             {"satisfied_frac", "fraction at or above target"},
             {"fulfilment", "mean of min(rate/target, 1)"},
             {"mean_rate_mbps", "mean rate [Mbps]"}}};
        for (const auto& [key, meaning] : keys) {
          const std::string w = window, c = cls, k = key;
          d.push_back({{std::string(prefix) + cls + "_" + key, std::string(cls) + " users, " + meaning + ", " + what},
                       [w, c, k](const json& s) { return class_value(s.at(w), c.c_str(), k.c_str()); }});
        }
      }
    }
    d.push_back({{"min_uav_separation_m", "smallest distance between two alive UAVs over the run [m]"},
                 [](const json& s) { return nullable(s.at("min_uav_separation_m")); }});
    d.push_back({{"converged_min_uav_separation_m", "the same over the converged window [m]"},
                 [](const json& s) { return nullable(s.at("converged").at("min_uav_separation_m")); }});
    // Runs recorded before these two existed have no value for them (see _n), not a failed collect.
    d.push_back({{"converged_mean_min_uav_separation_m",
                  "each step's smallest distance between two alive UAVs, averaged over the converged window [m]"},
                 [](const json& s) -> std::optional<double> {
                   const json& c = s.at("converged");
                   if (!c.contains("mean_min_uav_separation_m")) return std::nullopt;
                   return nullable(c.at("mean_min_uav_separation_m"));
                 }});
    d.push_back({{"backhaul_connected_frac", "fraction of steps with a connected UAV backhaul"},
                 [](const json& s) { return s.at("backhaul_connected_frac").get<double>(); }});
    d.push_back({{"converged_backhaul_connected_frac", "the same over the converged window"},
                 [](const json& s) -> std::optional<double> {
                   const json& c = s.at("converged");
                   if (!c.contains("backhaul_connected_frac")) return std::nullopt;
                   return c.at("backhaul_connected_frac").get<double>();
                 }});
    // Older summaries (before the constrained reading) have no feasibility: an empty cell.
    d.push_back({{"converged_backhaul_feasible_frac",
                  "fraction of the converged window in which a connected swarm could reach every user at all"},
                 [](const json& s) -> std::optional<double> {
                   const json& c = s.at("converged");
                   if (!c.contains("backhaul_feasible_frac")) return std::nullopt;
                   return c.at("backhaul_feasible_frac").get<double>();
                 }});
    d.push_back({{"channel_switches", "channel switches in the run"},
                 [](const json& s) { return static_cast<double>(s.at("channel_switches").size()); }});
    d.push_back({{"blocked_channel_switches", "switch decisions that found no free channel"},
                 [](const json& s) { return s.at("blocked_channel_switches").get<double>(); }});
    for (const char* cls : {"premium", "regular"}) {
      const std::string c = cls;
      d.push_back({{c + "_recovery_s", c + " users: longest time back to the pre-failure satisfied fraction [s] "
                                           "(runs that never recovered, or had no failure, have no value: see _n)"},
                   [c](const json& s) { return nullable(s.at("recovery_s").at(c)); }});
    }
    d.push_back({{"mean_distance_flown_m", "horizontal distance flown per UAV [m]"},
                 [](const json& s) { return s.at("mean_distance_flown_m").get<double>(); }});
    d.push_back({{"uavs_alive_final", "UAVs alive at the end"},
                 [](const json& s) { return s.at("final").at("uavs_alive").get<double>(); }});
    d.push_back({{"persons_seen", "persons seen in the run (the crowd's size)"},
                 [](const json& s) { return s.at("persons_seen").get<double>(); }});
    d.push_back({{"peak_users", "most users at once"}, [](const json& s) { return s.at("peak_users").get<double>(); }});
    return d;
  }();
  return defs;
}

}  // namespace

double student_t_975(int dof) {
  if (dof < 1) throw std::invalid_argument("student_t_975: dof must be >= 1, got " + std::to_string(dof));
  // P(T > t) = I_{ν/(ν+t²)}(ν/2, 1/2) / 2 = 0.025, decreasing in t: bisection.
  const double nu = dof;
  double lo = 0.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double tail = 0.5 * incomplete_beta(nu / 2.0, 0.5, nu / (nu + mid * mid));
    (tail > 0.025 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleStats sample_stats(const std::vector<double>& values) {
  SampleStats s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  s.ci95 = student_t_975(static_cast<int>(s.n) - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

const std::vector<SweepMetric>& sweep_metrics() {
  static const std::vector<SweepMetric> metrics = [] {
    std::vector<SweepMetric> m;
    for (const MetricDef& d : metric_defs()) m.push_back(d.doc);
    return m;
  }();
  return metrics;
}

CollectOutcome collect_sweep(const std::filesystem::path& sweep_dir, bool reuse_other_builds) {
  const SweepPlan plan = read_plan(sweep_dir);
  CollectOutcome outcome;
  outcome.planned = plan.runs.size();
  if (!reuse_other_builds) {
    const std::vector<std::string> others = other_build_runs(plan, sweep_dir);
    if (!others.empty()) {
      json recorded;
      try {
        std::ifstream in(run_dir(sweep_dir, others.front()) / "summary.json");
        recorded = json::parse(in).value("build_id", json());
      } catch (const json::exception&) {
        recorded = json();  // read a moment ago; named as missing should it no longer read
      }
      throw SweepError(fmt::format(
          "run {} was written by another build ({}) than this uavcosim ({}){}: its results may not be this model's. "
          "Rerun the sweep to redo {}, or collect with --reuse-other-builds to keep {} (sweep.csv's runs_other_build "
          "then counts them)",
          others.front(), build_id_text(recorded), build_id_text(current_build_id()),
          others.size() > 1 ? fmt::format(", and so were {} more runs", others.size() - 1) : std::string(),
          others.size() > 1 ? "them" : "it", others.size() > 1 ? "them" : "it"));
    }
  }

  // Points in plan order; runs of a point in repetition order, so sums are taken in the same order always.
  struct Point {
    const PlannedRun* first = nullptr;
    std::size_t planned = 0, complete = 0, failed = 0, other_build = 0;
    std::vector<std::vector<double>> values;  // per metric
  };
  std::vector<Point> points;
  std::map<std::string, std::size_t> index;
  std::string failed_csv = "id,point,repetition,exit_code,signal,error\n";
  const auto& defs = metric_defs();
  for (const PlannedRun& run : plan.runs) {
    auto [it, inserted] = index.try_emplace(run.point, points.size());
    if (inserted) points.push_back({&run, 0, 0, 0, 0, std::vector<std::vector<double>>(defs.size())});
    Point& p = points[it->second];
    ++p.planned;
    const std::filesystem::path dir = run_dir(sweep_dir, run.id);
    RunState state = run_state(sweep_dir, run.id);
    // Refused above unless kept; one that appeared since (a task finishing meanwhile) is not collected.
    if (state == RunState::other_build && !reuse_other_builds) state = RunState::unfinished;
    switch (state) {
      case RunState::other_build:
        ++p.other_build;
        ++outcome.other_build;
        [[fallthrough]];
      case RunState::complete: {
        std::ifstream in(dir / "summary.json");
        const json summary = json::parse(in);
        ++p.complete;
        ++outcome.complete;
        for (std::size_t m = 0; m < defs.size(); ++m) {
          std::optional<double> v;
          try {
            v = defs[m].read(summary);
          } catch (const json::exception& e) {
            throw SweepError((dir / "summary.json").string() + ": lacks " + defs[m].doc.name + " (" + e.what() +
                             "): written by an older uavcosim? Rerun it");
          }
          if (v && std::isfinite(*v)) p.values[m].push_back(*v);
        }
        break;
      }
      case RunState::failed: {
        ++p.failed;
        outcome.failed_ids.push_back(run.id);
        json f;
        try {
          std::ifstream in(dir / "failed.json");
          f = json::parse(in);
        } catch (const json::exception&) {
          f = json::object();
        }
        auto field = [&f](const char* key) {
          return f.contains(key) && !f[key].is_null() ? (f[key].is_string() ? f[key].get<std::string>() : f[key].dump())
                                                      : std::string();
        };
        failed_csv += fmt::format("{},{},{},{},{},{}\n", run.id, run.point, run.repetition, field("exit_code"),
                                  field("signal"), csv_field(field("error")));
        break;
      }
      case RunState::unfinished: outcome.unfinished_ids.push_back(run.id); break;
    }
  }

  std::string csv = "point";
  for (const std::string& k : plan.axis_keys) csv += fmt::format(",{}", csv_field(k));
  csv += ",runs_planned,runs_complete,runs_failed,runs_other_build";
  for (const MetricDef& d : defs) {
    const std::string& n = d.doc.name;
    csv += fmt::format(",{0}_mean,{0}_sd,{0}_ci95,{0}_n", n);
  }
  csv += "\n";
  for (const Point& p : points) {
    csv += p.first->point;
    for (const KeyValue& kv : p.first->axis_values) csv += fmt::format(",{}", csv_field(display_value(kv.value)));
    csv += fmt::format(",{},{},{},{}", p.planned, p.complete, p.failed, p.other_build);
    for (const std::vector<double>& values : p.values) {
      const SampleStats s = sample_stats(values);
      if (s.n == 0) {
        csv += ",,,,0";
      } else {
        csv += fmt::format(",{},{},{},{}", s.mean, s.sd, s.ci95, s.n);
      }
    }
    csv += "\n";
  }
  outcome.sweep_csv = sweep_dir / "sweep.csv";
  write_atomically(outcome.sweep_csv, csv);
  write_atomically(sweep_dir / "failed.csv", failed_csv);
  return outcome;
}

}  // namespace cosim
