#pragma once
/// @file crowd.h
/// The boundary between SUMO's string ids and the swarm's dense indices.
///
/// Each update reads the walking persons once, maps ids to dense indices 0..n-1 (in SUMO's order),
/// and resolves a person's QoS class and target only the first time the person is seen (from its
/// vType's `qos.class` and optional `qos.target_mbps` params, cached per vType).

#include "cosim/person_source.h"
#include "cosim/velocity_predictor.h"
#include "uav/control_params.h"
#include "uav/types.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace cosim {

/// A person's quality-of-service demand as the route file declares it.
struct PersonQos {
  uav::UserClass user_class = uav::UserClass::regular;
  double target_mbps = 0.0;  ///< [Mbps], > 0.
};

/// Default targets applied when a vType carries no `qos.target_mbps` param.
struct QosTargets {
  double premium_target_mbps = 0.0;  ///< [Mbps], > 0.
  double regular_target_mbps = 0.0;  ///< [Mbps], > 0.
};

class Crowd {
 public:
  /// Throws std::invalid_argument unless both default targets are finite and > 0.
  explicit Crowd(QosTargets targets);

  /// From the next update on, fills users().predicted_positions_m with where each person will be
  /// `horizon_s` [s] ahead (control.anticipation_s; 0: no prediction, the default): with `plan`, the
  /// source's own prediction where it has plans (PersonSource::predict_persons), else, and with
  /// `velocity`, each person's smoothed velocity (velocity_predictor.h). Throws std::invalid_argument
  /// for a negative or non-finite horizon.
  void set_anticipation(double horizon_s, uav::AnticipationPredictor predictor);
  /// The predictor the last update used: "plan", "velocity", or "" (no prediction).
  [[nodiscard]] const char* predictor_used() const { return predictor_used_; }

  /// Reads the walking persons from `source` and rebuilds the dense snapshot.
  /// Throws std::runtime_error naming the vType when its `qos.class` is neither "premium" nor
  /// "regular", or its `qos.target_mbps` is not a positive number. After a throw the snapshot is
  /// partly updated: discard the Crowd.
  void update(PersonSource& source);

  /// The users of the last update, dense and in SUMO's order.
  [[nodiscard]] const uav::Users& users() const { return users_; }
  /// Dense index -> SUMO person id, for the last update.
  [[nodiscard]] const std::vector<std::string>& ids() const { return ids_; }
  /// Persons seen for the first time in the last update.
  [[nodiscard]] int joined_last_update() const { return joined_last_; }
  /// Persons of the previous update that are gone in the last one (arrived).
  [[nodiscard]] int left_last_update() const { return left_last_; }
  /// Persons seen since construction (a person that leaves and comes back counts twice).
  [[nodiscard]] long total_seen() const { return total_seen_; }
  /// Persons the crowd keeps state for: those of the last update (the ones that left are forgotten).
  [[nodiscard]] std::size_t tracked() const { return known_.size(); }

 private:
  struct Known {
    PersonQos qos;              // Resolved once, when the person is first seen.
    long last_seen_update = 0;  // Kept only by update_by_lookup(), which sweeps the ones it did not see.
    std::uint64_t key = 0;      // Serial number of the sighting: uav::Users::ids.
  };

  void merge_sorted(PersonSource& source);
  void predict(PersonSource& source);
  void update_by_lookup(PersonSource& source);
  const Known& admit(PersonSource& source, const std::string& id);
  PersonQos resolve_type(PersonSource& source, const std::string& type_id);

  QosTargets targets_;
  uav::Users users_;
  std::vector<std::string> ids_;
  bool ids_sorted_ = true;  // Whether ids_ is in ascending order (SUMO's), so the next update may merge.
  // The previous update's snapshot, swapped with the current one at each update (buffers are reused).
  std::vector<std::string> previous_ids_;
  std::vector<uav::UserClass> previous_classes_;
  std::vector<double> previous_targets_mbps_;
  std::vector<std::uint64_t> previous_keys_;
  // Invariant after each update: the keys are exactly ids_ (persons that left are erased).
  std::unordered_map<std::string, Known> known_;           // person id -> state
  std::unordered_map<std::string, PersonQos> type_cache_;  // vType id -> QoS
  double horizon_s_ = 0.0;
  uav::AnticipationPredictor predictor_ = uav::AnticipationPredictor::plan;
  VelocityPredictor velocity_;
  const char* predictor_used_ = "";
  long update_counter_ = 0;
  long total_seen_ = 0;
  int joined_last_ = 0;
  int left_last_ = 0;
};

}  // namespace cosim
