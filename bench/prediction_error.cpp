/// @file prediction_error.cpp
/// How far the anticipation's predictions land from where each person really is T later
/// (control.anticipation_s; docs/model.md, "Anticipation"), on a scenario's own crowd.
///
///     build/release/bench/prediction_error SCENARIO [--set key=value ...] [--horizons 2,5,10,20] [--every-s 1]
///
/// It opens the scenario's person source (SUMO, or fixed users), steps it over the run (warm-up, then
/// run.duration_s) and, every `--every-s` of simulated time, predicts every walking person T ahead with
/// both predictors (the source's plans, "plan", where it has them; the smoothed velocity, "velocity")
/// and, as the reference a reactive controller amounts to, "present" (the person stays where it is).
/// When the person is still walking T later, the distance between prediction and truth is one sample.
/// Prints CSV: predictor, horizon_s, samples, mean_m, p50_m, p90_m, p99_m. No swarm runs.

#include "cosim/cosim.h"
#include "cosim/crowd.h"
#include "cosim/scenario.h"
#include "cosim/velocity_predictor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

struct Pending {
  std::string id;
  Eigen::Vector2d predicted;
  int predictor;  // 0 plan, 1 velocity, 2 present
  std::size_t horizon;
};

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return NAN;
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

int usage() {
  std::fputs("usage: prediction_error SCENARIO [--set key=value ...] [--horizons 2,5,10,20] [--every-s 1]\n", stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string file;
  std::vector<std::string> overrides;
  std::vector<double> horizons{2.0, 5.0, 10.0, 20.0};
  double every_s = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) {
      overrides.emplace_back(argv[++i]);
    } else if (a == "--horizons" && i + 1 < argc) {
      horizons.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');) horizons.push_back(std::stod(item));
    } else if (a == "--every-s" && i + 1 < argc) {
      every_s = std::stod(argv[++i]);
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    } else {
      return usage();
    }
  }
  if (file.empty() || horizons.empty() || !(every_s > 0.0)) return usage();

  const cosim::Scenario scenario = cosim::load_scenario(file, overrides);
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "uavcosim-prediction-error";
  std::unique_ptr<cosim::PersonSource> source = cosim::open_person_source(scenario, scratch);
  cosim::Crowd crowd(scenario.qos);  // maps ids to stable keys, as the co-simulation does
  cosim::VelocityPredictor velocity;
  const double step_s = source->step_length_s();
  for (long k = 0, warm = std::lround(scenario.run.warmup_s / step_s); k < warm; ++k) source->step();
  const long steps = std::lround(scenario.run.duration_s / step_s);
  const long every = std::max(1L, std::lround(every_s / step_s));

  // Samples due at a step, checked when the step comes: the person's true position then.
  std::map<long, std::vector<Pending>> due;
  std::vector<std::vector<std::vector<double>>> errors(3, std::vector<std::vector<double>>(horizons.size()));
  bool any_plan = false;
  Eigen::Matrix2Xd plan_m, velocity_m;
  std::unordered_map<std::string, Eigen::Index> where;
  for (long step = 1; step <= steps; ++step) {
    source->step();
    crowd.update(*source);
    const uav::Users& users = crowd.users();
    const std::vector<std::string>& ids = crowd.ids();
    velocity.update(users, source->time_s(), 0.0, velocity_m);  // keeps the velocities current every step
    if (auto it = due.find(step); it != due.end()) {
      where.clear();
      for (std::size_t j = 0; j < ids.size(); ++j) where.emplace(ids[j], static_cast<Eigen::Index>(j));
      for (const Pending& p : it->second) {
        const auto found = where.find(p.id);
        if (found == where.end()) continue;  // arrived meanwhile: no truth to compare with
        errors[static_cast<std::size_t>(p.predictor)][p.horizon].push_back((users.positions_m.col(found->second) - p.predicted).norm());
      }
      due.erase(it);
    }
    // Every step, as in a run (the plan predictor smooths each person's progress between calls).
    if (step % every != 0) {
      (void)source->predict_persons(0.0, ids, users.positions_m, plan_m);
      continue;
    }
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      const long at = step + std::lround(horizons[h] / step_s);
      if (at > steps) continue;
      const bool planned = source->predict_persons(horizons[h], ids, users.positions_m, plan_m);
      any_plan = any_plan || planned;
      std::vector<Pending>& list = due[at];
      for (std::size_t j = 0; j < ids.size(); ++j) {
        const auto c = static_cast<Eigen::Index>(j);
        const std::uint64_t key = users.ids[j];
        if (planned) list.push_back({ids[j], plan_m.col(c), 0, h});
        list.push_back({ids[j], Eigen::Vector2d(users.positions_m.col(c) + horizons[h] * velocity.velocity_mps(key)), 1, h});
        list.push_back({ids[j], users.positions_m.col(c), 2, h});
      }
    }
  }
  std::puts("predictor,horizon_s,samples,mean_m,p50_m,p90_m,p99_m");
  const char* names[] = {"plan", "velocity", "present"};
  for (int p = 0; p < 3; ++p) {
    if (p == 0 && !any_plan) continue;
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      std::vector<double>& e = errors[static_cast<std::size_t>(p)][h];
      double mean = 0.0;
      for (double x : e) mean += x;
      mean = e.empty() ? NAN : mean / static_cast<double>(e.size());
      const std::size_t n = e.size();
      const double p50 = quantile(e, 0.5), p90 = quantile(e, 0.9), p99 = quantile(e, 0.99);
      fmt::print("{},{:g},{},{:.2f},{:.2f},{:.2f},{:.2f}\n", names[p], horizons[h], n, mean, p50, p90, p99);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "prediction_error: %s\n", e.what());
  return 1;
}
