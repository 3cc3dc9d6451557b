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

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "cosim/person_source.h"
#include "sumo/sumo_common.h"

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

  [[nodiscard]] std::string version() const override {
    return call("getVersion", [] { return sumo_api::Simulation::getVersion().second; });
  }

 protected:
  explicit SumoCoupling(Reading reading) : reading_(reading) {}

  /// Once SUMO has loaded: reads its step length.
  void loaded() {
    step_length_s_ = call("getDeltaT", [] { return sumo_api::Simulation::getDeltaT(); });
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

  Reading reading_;
  double step_length_s_ = 0.0;
  std::vector<std::string> in_simulation_;  // Reading::departed: the persons in the simulation, id order
  std::vector<std::string> merged_;
};

}  // namespace
}  // namespace cosim
