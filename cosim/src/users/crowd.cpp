/// @file crowd.cpp
/// SUMO persons -> dense uav::Users, once per step.
///
/// Cost model: persons that stay from one update to the next cost two string comparisons (is_sorted and the
/// merge) and no hashing; joiners and leavers cost a hash-map insert or erase. Should a source list persons
/// out of id order, a slower path does one lookup per person and a sweep of the map. SUMO is asked about a
/// person's vType only when the person is first seen, and about a vType's params once per vType.

#include "cosim/crowd.h"

#include "users/sorted_id_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace cosim {
namespace {

constexpr const char* kClassParam = "qos.class";
constexpr const char* kTargetParam = "qos.target_mbps";

std::string_view trim(std::string_view text) {
  constexpr std::string_view space = " \t\r\n";
  const std::size_t first = text.find_first_not_of(space);
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(space);
  return text.substr(first, last - first + 1);
}

void check_default_target(double target_mbps, const char* field) {
  if (!(std::isfinite(target_mbps) && target_mbps > 0.0)) {
    throw std::invalid_argument(fmt::format("QosTargets.{} must be finite and > 0 Mbps, got {}", field, target_mbps));
  }
}

}  // namespace

Crowd::Crowd(QosTargets targets) : targets_(targets) {
  check_default_target(targets_.premium_target_mbps, "premium_target_mbps");
  check_default_target(targets_.regular_target_mbps, "regular_target_mbps");
}

void Crowd::update(PersonSource& source) {
  // The previous snapshot becomes the reference of the merge below; swapping keeps every buffer's capacity,
  // so once the crowd has reached its peak size an update allocates nothing of its own.
  std::swap(ids_, previous_ids_);
  std::swap(users_.classes, previous_classes_);
  std::swap(users_.target_rate_mbps, previous_targets_mbps_);
  std::swap(users_.ids, previous_keys_);
  const bool previous_sorted = ids_sorted_;

  source.read_persons(ids_, users_.positions_m);
  users_.classes.resize(ids_.size());
  users_.target_rate_mbps.resize(ids_.size());
  users_.ids.resize(ids_.size());
  ids_sorted_ = std::is_sorted(ids_.begin(), ids_.end());
  ++update_counter_;

  joined_last_ = 0;
  left_last_ = 0;
  if (previous_sorted && ids_sorted_) {
    merge_sorted(source);
  } else {
    update_by_lookup(source);
  }
  predict(source);
}

void Crowd::set_anticipation(double horizon_s, uav::AnticipationPredictor predictor) {
  if (!(horizon_s >= 0.0) || !std::isfinite(horizon_s))
    throw std::invalid_argument("control.anticipation_s = " + std::to_string(horizon_s) + ": must be >= 0 s");
  horizon_s_ = horizon_s;
  predictor_ = predictor;
}

// After the ids are mapped: the velocity predictor follows users by their stable ids.
void Crowd::predict(PersonSource& source) {
  users_.prediction_horizon_s = horizon_s_;
  predictor_used_ = "";
  if (!(horizon_s_ > 0.0)) {
    users_.predicted_positions_m.resize(2, 0);
    return;
  }
  if (predictor_ == uav::AnticipationPredictor::plan &&
      source.predict_persons(horizon_s_, ids_, users_.positions_m, users_.predicted_positions_m)) {
    predictor_used_ = "plan";
    return;
  }
  velocity_.update(users_, source.time_s(), horizon_s_, users_.predicted_positions_m);
  predictor_used_ = "velocity";
}

// SUMO lists persons in id order: merging the sorted lists (sorted_id_merge.h) finds joiners and leavers
// with string comparisons on contiguous memory; persons that stay cost no hashing, only joiners and
// leavers touch known_.
void Crowd::merge_sorted(PersonSource& source) {
  detail::merge_sorted_ids(
      previous_ids_, ids_,
      [&](std::size_t i, std::size_t j) {
        users_.classes[i] = previous_classes_[j];
        users_.target_rate_mbps[i] = previous_targets_mbps_[j];
        users_.ids[i] = previous_keys_[j];
      },
      [&](std::size_t i) {
        const Known& known = admit(source, ids_[i]);
        users_.classes[i] = known.qos.user_class;
        users_.target_rate_mbps[i] = known.qos.target_mbps;
        users_.ids[i] = known.key;
      },
      [&](std::size_t j) {
        known_.erase(previous_ids_[j]);
        ++left_last_;
      });
}

// Any order: one lookup per person, then a sweep of the persons not seen in this update.
void Crowd::update_by_lookup(PersonSource& source) {
  const std::size_t n = ids_.size();
  for (std::size_t i = 0; i < n; ++i) {
    auto it = known_.find(ids_[i]);
    if (it == known_.end()) {
      admit(source, ids_[i]);
      it = known_.find(ids_[i]);
    }
    it->second.last_seen_update = update_counter_;
    users_.classes[i] = it->second.qos.user_class;
    users_.target_rate_mbps[i] = it->second.qos.target_mbps;
    users_.ids[i] = it->second.key;
  }
  // Every listed person is in known_ now; any beyond n were not listed: they left.
  if (known_.size() > n) {
    left_last_ = static_cast<int>(known_.size() - n);
    const long now = update_counter_;
    std::erase_if(known_, [now](const auto& entry) { return entry.second.last_seen_update != now; });
  }
}

const Crowd::Known& Crowd::admit(PersonSource& source, const std::string& id) {
  const PersonQos qos = resolve_type(source, source.type_of(id));
  ++joined_last_;
  // The serial number of this sighting is the user's identity for the swarm (uav::Users::ids).
  const auto key = static_cast<std::uint64_t>(total_seen_++);
  return known_.insert_or_assign(id, Known{qos, update_counter_, key}).first->second;
}

PersonQos Crowd::resolve_type(PersonSource& source, const std::string& type_id) {
  if (const auto cached = type_cache_.find(type_id); cached != type_cache_.end()) return cached->second;

  PersonQos qos;
  if (const auto value = source.type_parameter(type_id, kClassParam)) {
    const std::string_view text = trim(*value);
    if (text == "premium") {
      qos.user_class = uav::UserClass::premium;
    } else if (text == "regular") {
      qos.user_class = uav::UserClass::regular;
    } else {
      throw std::runtime_error(fmt::format(
          "vType '{}': param {} has invalid value '{}' (expected \"premium\" or \"regular\")", type_id,
          kClassParam, *value));
    }
  }
  qos.target_mbps = qos.user_class == uav::UserClass::premium ? targets_.premium_target_mbps
                                                               : targets_.regular_target_mbps;

  if (const auto value = source.type_parameter(type_id, kTargetParam)) {
    const std::string_view text = trim(*value);
    double target_mbps = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), target_mbps);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size() || !std::isfinite(target_mbps) ||
        target_mbps <= 0.0) {
      throw std::runtime_error(fmt::format(
          "vType '{}': param {} has invalid value '{}' (expected a positive number of Mbps)", type_id,
          kTargetParam, *value));
    }
    qos.target_mbps = target_mbps;
  }

  type_cache_.emplace(type_id, qos);
  return qos;
}

}  // namespace cosim
