// The statistics of a run's summary.json (run_statistics.h).

#include "run/run_statistics.h"

#include <algorithm>
#include <cmath>

namespace cosim::detail {

using nlohmann::json;

json class_json(const uav::ClassMetrics& m) {
  return {{"users", m.users},
          {"served_frac", m.served_frac},
          {"mean_rate_mbps", m.mean_rate_mbps},
          {"satisfied_frac", m.satisfied_frac},
          {"fulfilment", m.fulfilment}};
}

json finite_or_null(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

void ClassAverage::add(const uav::ClassMetrics& m) {
  if (m.users == 0) return;
  ++steps;
  served += m.served_frac;
  rate += m.mean_rate_mbps;
  satisfied += m.satisfied_frac;
  fulfilment += m.fulfilment;
}

json ClassAverage::to_json() const {
  const double n = steps > 0 ? static_cast<double>(steps) : 1.0;
  return {{"steps_with_users", steps},
          {"served_frac", served / n},
          {"mean_rate_mbps", rate / n},
          {"satisfied_frac", satisfied / n},
          {"fulfilment", fulfilment / n}};
}

void WindowStats::add(const uav::QosMetrics& qos, const SwarmFigures& figures) {
  premium.add(qos.premium);
  regular.add(qos.regular);
  ++steps;
  connected_steps += figures.backhaul_connected;
  feasible_steps += figures.backhaul_feasible;
  min_separation_m = std::min(min_separation_m, figures.min_uav_separation_m);
  if (std::isfinite(figures.min_uav_separation_m)) {
    separation_sum_m += figures.min_uav_separation_m;
    ++separation_steps;
  }
}

double WindowStats::mean_min_separation_m() const {
  return separation_steps > 0 ? separation_sum_m / static_cast<double>(separation_steps)
                              : std::numeric_limits<double>::infinity();
}

double WindowStats::backhaul_connected_frac() const {
  return steps > 0 ? static_cast<double>(connected_steps) / static_cast<double>(steps) : 0.0;
}

double WindowStats::backhaul_feasible_frac() const {
  return steps > 0 ? static_cast<double>(feasible_steps) / static_cast<double>(steps) : 0.0;
}

RecoveryTracker::RecoveryTracker(double time_s, const uav::QosMetrics& last_qos, bool recorded_before)
    : event_time_s(time_s) {
  const std::array<const uav::ClassMetrics*, 2> metrics{&last_qos.premium, &last_qos.regular};
  for (std::size_t c = 0; c < 2; ++c)
    if (recorded_before && metrics[c]->users > 0 && metrics[c]->satisfied_frac > 0.0)
      classes[c].before = metrics[c]->satisfied_frac;
}

// 1e-9: satisfied fractions are ratios of counts, equal levels compare equal.
void RecoveryTracker::add(double time_s, const uav::QosMetrics& qos) {
  const std::array<double, 2> now{qos.premium.satisfied_frac, qos.regular.satisfied_frac};
  for (std::size_t c = 0; c < 2; ++c) {
    ClassState& k = classes[c];
    if (k.done || !k.before) continue;
    if (!k.dropped && now[c] < *k.before - 1e-9) k.dropped = true;
    if (k.dropped && now[c] >= *k.before - 1e-9) {
      k.recovery_s = time_s - event_time_s;
      k.done = true;
    }
  }
}

std::optional<double> RecoveryTracker::result(std::size_t c) const {
  const ClassState& k = classes[c];
  if (!k.before) return std::nullopt;
  if (!k.dropped) return 0.0;
  return k.recovery_s;
}

json RecoveryTracker::to_json() const {
  json out = {{"time_s", event_time_s}};
  const std::array<const char*, 2> names{"premium", "regular"};
  for (std::size_t c = 0; c < 2; ++c) {
    const std::optional<double> r = result(c);
    out[names[c]] = {{"before_satisfied_frac", classes[c].before ? json(*classes[c].before) : json(nullptr)},
                     {"recovery_s", r ? json(*r) : json(nullptr)}};
  }
  return out;
}

json worst_recovery_s(const std::vector<RecoveryTracker>& recoveries, std::size_t c) {
  if (recoveries.empty()) return nullptr;
  double worst = 0.0;
  for (const RecoveryTracker& r : recoveries) {
    const std::optional<double> v = r.result(c);
    if (!v) return nullptr;
    worst = std::max(worst, *v);
  }
  return worst;
}

}  // namespace cosim::detail
