// -*- C++ -*-
/// @file sumo_coupling.inc
/// The SUMO side of the co-simulation, written once against `sumo_api::` and compiled twice:
/// libsumo_source.cpp includes it after `<libsumo/libsumo.h>` with `namespace sumo_api = ::libsumo;`,
/// libtraci_source.cpp after `<libsumo/libtraci.h>` with `namespace sumo_api = ::libtraci;`. (One
/// translation unit cannot include both libraries: they share their headers and differ only in the
/// namespace.) Each includer puts it in its own anonymous namespace inside `cosim`, so the two compiled
/// `SumoCoupling` classes are distinct, and derives from it how SUMO is started and stopped.
///
/// What every SUMO source asks SUMO is here: stepping, reading persons and their vTypes. Drawing the
/// swarm is the live view's (LiveView, live_view.h), so it is in libtraci_source.cpp alone. Things SUMO
/// 1.15 does that shape this file (/work/shared/notes/libsumo-1.15-facts.md):
/// - Calls before load / after close throw SUMO's `ProcessError`, whose header is not installed, and
///   libtraci throws `tcpip::SocketException` when sumo-gui is gone: every call catches std::exception and
///   rethrows SumoError, with what the derived class knows of the cause (failure_context()).
/// - Reading persons: in libsumo plain getters beat subscriptions (0.06 ms at 600 walkers); over TraCI a
///   getter is a ~33 µs round trip per person, and per-person VAR_POSITION subscriptions (their results
///   come with the step's answer) are 20x cheaper. Both ways give the same values in SUMO's order.
///   libsumo reads `departed`: the id list kept from each step's departed and arrived persons instead of
///   Person.getIDList(), which builds every id anew each step (at 20,000 walkers a third of the reading,
///   bench/sumo_floor, docs/performance.md); the same ids in the same order.
///
/// Include it at file scope, after the library's header and after declaring the alias in the anonymous
/// namespace it fills:
///
///     #include <libsumo/libtraci.h>
///     namespace cosim { namespace { namespace sumo_api = ::libtraci; } }
///     #include "sumo/sumo_coupling.inc"

#include "sumo/align_by_id.h"

#include <algorithm>
#include <cstddef>
#include <exception>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cosim/person_source.h"
#include "cosim/walk_path.h"
#include "sumo/sumo_common.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace cosim {
namespace {

class SumoCoupling : public PersonSource {
 protected:
  /// Appended to a failed call's message: what the derived class knows of the cause (e.g. that
  /// sumo-gui has exited). Empty by default.
  [[nodiscard]] virtual std::string failure_context() const { return {}; }

  /// Runs one SUMO call, turning any exception (TraCIException, SUMO's uninstalled ProcessError, a
  /// socket error) into SumoError.
  template <class Call>
  decltype(auto) call(const char* what, Call&& sumo_call) const {
    try {
      return std::forward<Call>(sumo_call)();
    } catch (const std::exception& e) {
      throw SumoError(fmt::format("SUMO {} failed: {}{}", what, e.what(), failure_context()));
    }
  }

 public:
  /// How read_persons() reads positions (see the file comment).
  enum class Reading { getters, subscriptions, departed };

  void step() override {
    call("step", [] { sumo_api::Simulation::step(); });
    if (reading_ == Reading::departed) call("reading departed and arrived persons", [&] { track_departures(); });
  }
  [[nodiscard]] double time_s() const override {
    return call("getTime", [] { return sumo_api::Simulation::getTime(); });
  }
  [[nodiscard]] double step_length_s() const override { return step_length_s_; }
  [[nodiscard]] int expected_remaining() const override {
    return call("getMinExpectedNumber", [] { return sumo_api::Simulation::getMinExpectedNumber(); });
  }

  void read_persons(std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) override {
    call("reading persons", [&] {
      if (reading_ == Reading::departed) {
        ids = in_simulation_;  // element-wise: the strings reuse the buffers ids already holds
      } else {
        ids = sumo_api::Person::getIDList();
      }
      const auto n = static_cast<Eigen::Index>(ids.size());
      if (positions_m.cols() != n) positions_m.resize(2, n);  // Keeps the buffer while the count holds.
      if (reading_ != Reading::subscriptions) {
        for (Eigen::Index i = 0; i < n; ++i) {
          // z is INVALID_DOUBLE_VALUE on 2-D networks; the swarm's users stand on the ground anyway.
          const libsumo::TraCIPosition p = sumo_api::Person::getPosition(ids[static_cast<std::size_t>(i)]);
          positions_m(0, i) = p.x;
          positions_m(1, i) = p.y;
        }
      } else {
        read_subscribed(ids, positions_m);
      }
    });
  }

  [[nodiscard]] std::string type_of(const std::string& person_id) override {
    return call("Person.getTypeID", [&] { return sumo_api::Person::getTypeID(person_id); });
  }

  [[nodiscard]] std::optional<std::string> type_parameter(const std::string& type_id,
                                                          const std::string& key) override {
    std::string value =
        call("VehicleType.getParameter", [&] { return sumo_api::VehicleType::getParameter(type_id, key); });
    // SUMO answers "" for a missing key, so an explicitly empty value counts as missing too.
    if (value.empty()) return std::nullopt;
    return value;
  }

  bool predict_persons(double horizon_s, const std::vector<std::string>& ids, const Eigen::Matrix2Xd& positions_m,
                       Eigen::Matrix2Xd& predicted_m) override {
    call("predicting persons from their plans", [&] {
      const auto n = static_cast<Eigen::Index>(ids.size());
      predicted_m.resize(2, n);
      // Each person's plan by its index in `ids`, kept in step with them (no look-up per person).
      if (ids != plan_ids_) detail::align_by_id(ids, plan_ids_, plans_, aligned_plans_);
      const double now_s = sumo_api::Simulation::getTime();
      for (Eigen::Index i = 0; i < n; ++i) {
        const std::string& id = ids[static_cast<std::size_t>(i)];
        const Eigen::Vector2d x = positions_m.col(i);
        std::unique_ptr<PersonPlan>& slot = plans_[static_cast<std::size_t>(i)];
        if (!slot) slot = std::make_unique<PersonPlan>();  // a person new to the predictor
        PersonPlan& plan = *slot;
        // A new stage (SUMO counts the stages left) means a new walk, a wait, or neither: read it once.
        // A walk ends only where its path does, so a person located on its walk farther than
        // kStageEndM + kStageEndS·speed from the walk's end (as of the last step; a pedestrian covers a
        // fraction of that in a step) is still on it: SUMO is not asked (at 20,000 walkers the question
        // cost 1.0 s of a 30 s run, ~170 ns a person and step).
        const bool still_walking = plan.read && plan.walking && plan.located &&
                                   plan.path.length_m() - plan.along_m > kStageEndM + kStageEndS * plan.speed_mps;
        if (!still_walking) {
          const int remaining = sumo_api::Person::getRemainingStages(id);
          if (!plan.read || plan.remaining_stages != remaining) read_plan(id, remaining, now_s, x, plan);
        }
        predicted_m.col(i) = plan.walking ? predict_walking(id, x, now_s, horizon_s, plan)
                                          : predict_waiting(x, now_s, horizon_s, plan);
      }
    });
    return true;
  }

  [[nodiscard]] std::string version() const override {
    return call("getVersion", [] { return sumo_api::Simulation::getVersion().second; });
  }

 protected:
  explicit SumoCoupling(Reading reading) : reading_(reading) {}

  /// Once SUMO has loaded: reads its step length.
  void loaded() {
    step_length_s_ = call("getDeltaT", [] { return sumo_api::Simulation::getDeltaT(); });
    // SUMO's nonInteracting walkers cross a junction in no time, the striping ones walk its walking area.
    try {
      if (sumo_api::Simulation::getOption("pedestrian.model") == "nonInteracting") crossing_ = JunctionCrossing::instant;
    } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): an older SUMO; straight is the default
    }
  }

  /// Closes the simulation, ignoring SUMO's complaints (closing an unloaded libsumo may throw; a dead
  /// sumo-gui's socket does).
  static void close_quietly() noexcept {
    try {
      sumo_api::Simulation::close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): nothing to recover, the process is clean either way.
    }
  }

 private:
  void read_subscribed(const std::vector<std::string>& ids, Eigen::Matrix2Xd& positions_m) {
    // Results of earlier subscriptions arrived with the last step's answer; a person that is new
    // here is subscribed (its results come from the next step on) and read once by a getter.
    const libsumo::SubscriptionResults results = sumo_api::Person::getAllSubscriptionResults();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto col = static_cast<Eigen::Index>(i);
      const auto found = results.find(ids[i]);
      const libsumo::TraCIPosition* p = nullptr;
      if (found != results.end()) {
        const auto value = found->second.find(libsumo::VAR_POSITION);
        if (value != found->second.end()) p = dynamic_cast<const libsumo::TraCIPosition*>(value->second.get());
      }
      if (p != nullptr) {
        positions_m(0, col) = p->x;
        positions_m(1, col) = p->y;
      } else {
        sumo_api::Person::subscribe(ids[i], {libsumo::VAR_POSITION});
        const libsumo::TraCIPosition q = sumo_api::Person::getPosition(ids[i]);
        positions_m(0, col) = q.x;
        positions_m(1, col) = q.y;
      }
    }
  }

  // Reading::departed: Person.getIDList() kept up to date from the step's departed and arrived persons,
  // in the same (id) order, so that reading does not build 20,000 new strings every step.
  void track_departures() {
    std::vector<std::string> joined = sumo_api::Simulation::getDepartedPersonIDList();
    std::vector<std::string> left = sumo_api::Simulation::getArrivedPersonIDList();
    if (!left.empty()) {
      std::sort(left.begin(), left.end());
      std::erase_if(in_simulation_, [&](const std::string& id) { return std::binary_search(left.begin(), left.end(), id); });
      // A person that departs and arrives within one step is in neither list's remainder.
      std::erase_if(joined, [&](const std::string& id) { return std::binary_search(left.begin(), left.end(), id); });
    }
    if (!joined.empty()) {
      std::sort(joined.begin(), joined.end());
      merged_.clear();
      merged_.reserve(in_simulation_.size() + joined.size());
      std::merge(std::make_move_iterator(in_simulation_.begin()), std::make_move_iterator(in_simulation_.end()),
                 std::make_move_iterator(joined.begin()), std::make_move_iterator(joined.end()),
                 std::back_inserter(merged_));
      in_simulation_.swap(merged_);
    }
  }

  // predict_persons(): each person's current stage, read when it changes. A walk is a path (walk_path.h);
  // a wait of known duration followed by a walk keeps that walk's path, to walk on when the wait ends.
  struct PersonPlan {
    bool read = false;
    int remaining_stages = -1;
    bool walking = false;     // the current stage is a walk along `path`
    WalkPath path;            // walking: the walk; waiting: the walk after the wait (empty: none)
    double wait_ends_s = 0.0; // waiting: when the wait ends [s] (infinite when SUMO gives no duration)
    double along_m = 0.0;     // walking: where on the path the person was last located [m] …
    double time_s = 0.0;      // … and when [s]
    bool has_speed = false;
    double speed_mps = 0.0;   // the walking speed, smoothed progress along its walks [m/s]
    bool located = false;     // walking: the person was within kLostM of its walk when last located
  };
  static constexpr double kBackWindowM = 2.0;     // a located person is searched from 2 m behind …
  static constexpr double kAheadWindowM = 25.0;   // … to 25 m ahead of where it was last located
  static constexpr double kLostM = 15.0;          // farther from the window than this: search the whole walk
  static constexpr double kSpeedSmoothingS = 1.0; // τ of the walking speed's exponential average [s]
  static constexpr double kStageEndM = 50.0;      // nearer a walk's end than kStageEndM + kStageEndS·speed …
  static constexpr double kStageEndS = 20.0;      // … SUMO is asked each step whether the stage changed

  Eigen::Vector2d predict_walking(const std::string& id, const Eigen::Vector2d& x, double now_s, double horizon_s,
                                  PersonPlan& plan) {
    // Locate the person near where it was (it walked at most a few metres since): a search of the whole
    // walk could jump to a later pass of the same spot. Lost (far from the window): search it all.
    WalkPath::Place place = plan.path.project(x, plan.along_m - kBackWindowM, plan.along_m + kAheadWindowM);
    if (place.distance_m > kLostM) place = plan.path.project(x);
    plan.located = place.distance_m <= kLostM;
    // The walking speed is the person's progress along its walk, smoothed over kSpeedSmoothingS: SUMO's
    // momentary speed swings while a striping walker dodges others (with it, the mean error at T = 10 s
    // on the parade was twice as large, docs/model.md). A person first seen walking starts from SUMO's speed.
    if (!plan.has_speed) {
      plan.speed_mps = std::max(sumo_api::Person::getSpeed(id), 0.0);
      plan.has_speed = true;
    } else if (now_s > plan.time_s) {
      const double dt = now_s - plan.time_s;
      const double measured = std::max(place.along_m - plan.along_m, 0.0) / dt;
      // The same share for every person located one step ago (nearly all of them): computed once per dt.
      if (dt != smoothing_dt_s_) {
        smoothing_dt_s_ = dt;
        smoothing_share_ = 1.0 - std::exp(-dt / kSpeedSmoothingS);
      }
      plan.speed_mps += smoothing_share_ * (measured - plan.speed_mps);
    }
    plan.along_m = place.along_m;
    plan.time_s = now_s;
    return plan.path.at(place.along_m + plan.speed_mps * horizon_s, place.lateral_m);
  }

  // A waiting person stays where it is until its wait ends, then walks the next walk at its last walking
  // speed; any other stage (riding, or a wait of unknown length) stays where it is.
  static Eigen::Vector2d predict_waiting(const Eigen::Vector2d& x, double now_s, double horizon_s, const PersonPlan& plan) {
    const double walk_s = now_s + horizon_s - plan.wait_ends_s;
    if (plan.path.empty() || !plan.has_speed || !(walk_s > 0.0)) return x;
    return plan.path.at(plan.speed_mps * walk_s);
  }

  void read_plan(const std::string& id, int remaining, double now_s, const Eigen::Vector2d& x, PersonPlan& plan) {
    plan.read = true;
    plan.remaining_stages = remaining;
    plan.walking = false;
    plan.path = WalkPath();
    plan.wait_ends_s = std::numeric_limits<double>::infinity();
    const libsumo::TraCIStage stage = sumo_api::Person::getStage(id, 0);
    if (stage.type == libsumo::STAGE_WALKING) {
      plan.path = walk_of(stage);
      plan.walking = !plan.path.empty();
      if (plan.walking) plan.along_m = plan.path.project(x).along_m;
      plan.time_s = now_s;
      return;
    }
    // A stop's duration is the stage's travelTime; the wait is first seen at most a step after it began.
    if (stage.type != libsumo::STAGE_WAITING || remaining < 2) return;
    if (stage.travelTime != libsumo::INVALID_DOUBLE_VALUE && stage.travelTime >= 0.0) plan.wait_ends_s = now_s + stage.travelTime;
    const libsumo::TraCIStage next = sumo_api::Person::getStage(id, 1);
    if (next.type == libsumo::STAGE_WALKING) plan.path = walk_of(next);
  }

  // A walking stage's path along its edges' pedestrian lanes, from its departPos to its arrivalPos.
  WalkPath walk_of(const libsumo::TraCIStage& stage) {
    if (stage.edges.empty()) return {};
    std::vector<LaneShape> lanes;
    lanes.reserve(stage.edges.size());
    for (const std::string& edge : stage.edges) lanes.push_back(pedestrian_lane_shape(edge));
    const double depart = stage.departPos == libsumo::INVALID_DOUBLE_VALUE ? 0.0 : stage.departPos;
    // No arrival position given: the walk ends at its last lane's end (chain_lanes clamps to the lane).
    const double arrival = stage.arrivalPos == libsumo::INVALID_DOUBLE_VALUE ? 1e300 : stage.arrivalPos;
    return chain_lanes(lanes, depart, arrival, crossing_);
  }

  // The shape of the edge's first lane that pedestrians may use (SUMO puts the sidewalk first), cached.
  const LaneShape& pedestrian_lane_shape(const std::string& edge) {
    auto [it, added] = lane_shapes_.try_emplace(edge);
    if (!added) return it->second;
    const int lanes = sumo_api::Edge::getLaneNumber(edge);
    std::string lane = edge + "_0";
    for (int k = 0; k < lanes; ++k) {
      const std::string candidate = edge + "_" + std::to_string(k);
      const std::vector<std::string> allowed = sumo_api::Lane::getAllowed(candidate);
      if (allowed.empty() || std::find(allowed.begin(), allowed.end(), "pedestrian") != allowed.end()) {
        lane = candidate;
        break;
      }
    }
    for (const libsumo::TraCIPosition& p : sumo_api::Lane::getShape(lane).value) it->second.emplace_back(p.x, p.y);
    return it->second;
  }

  Reading reading_;
  double step_length_s_ = 0.0;
  // predict_persons: one plan per id of its last call, in that order, and those ids (align_by_id.h keeps
  // the two in step). Held by pointer, so that realigning 20,000 plans while a crowd departs moves
  // pointers, not plans (3.4 ms a step when it moved them).
  std::vector<std::unique_ptr<PersonPlan>> plans_;
  std::vector<std::string> plan_ids_;
  std::vector<std::unique_ptr<PersonPlan>> aligned_plans_;  // align_by_id()'s buffer
  double smoothing_dt_s_ = std::numeric_limits<double>::quiet_NaN();  // predict_walking(): the dt [s] …
  double smoothing_share_ = 0.0;                                        // … and its 1 − exp(−dt/τ)
  std::unordered_map<std::string, LaneShape> lane_shapes_;
  JunctionCrossing crossing_ = JunctionCrossing::straight;
  std::vector<std::string> in_simulation_;  // Reading::departed: the persons in the simulation, id order
  std::vector<std::string> merged_;
};

}  // namespace
}  // namespace cosim
