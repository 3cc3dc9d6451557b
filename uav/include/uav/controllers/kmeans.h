#pragma once
/// @file controllers/kmeans.h
/// The centralised reference (`[control] mode = "kmeans"`, placement.h): every replan_interval_s, and at
/// once after a UAV fails, plan_kmeans clusters every user (it sees them all, which the paper's UAVs do
/// not), assigns the alive UAVs to the cluster centres by minimum total travel and gives premium-heavy
/// clusters private channels (requested as channel switches). Between plans each UAV flies to its target:
///   u_i = k·(v_des − p_i), k = 2/s, v_des toward the target at min(v_max, sqrt(a_max·d), d/1 s)
/// (the speed from which it can still brake, slowing linearly within the last metres). No f, g, h.

#include "uav/controller.h"
#include "uav/placement.h"

#include <optional>

namespace uav {

/// k-means' own parameters (flat keys of [control]). Every field: unit, valid range.
struct KmeansParams {
  double replan_interval_s = 10.0;  ///< Time between re-plans [s], (0, 1e6]; a failure re-plans at once.
  /// Throws std::invalid_argument naming the field ("control.<field>").
  void validate() const;
};

class KmeansController : public Controller {
 public:
  explicit KmeansController(const KmeansParams& params) : params_(params) {}
  /// Re-plans when due and requests the plan's channels.
  void choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) override;
  void control(const ControlView& view, ControlTerms& out) override;
  /// The plan in force (null before the first one).
  [[nodiscard]] const Placement* placement() const { return placement_ ? &*placement_ : nullptr; }

 private:
  KmeansParams params_;
  std::optional<Placement> placement_;
  double next_replan_s_ = 0.0;
  int placement_alive_ = -1;  // alive UAVs when placement_ was made
};

}  // namespace uav
