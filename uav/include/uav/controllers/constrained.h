#pragma once
/// @file controllers/constrained.h
/// P0's separation and backhaul constraints as a part any controller can use: wraps a controller, keeps
/// its channel decisions, and passes its control input through the safety filter of constraints.h, so
/// that after the integrator's step every alive pair is at least d apart and a spanning tree of the
/// alive UAVs keeps its links within r − margin. The registry wraps every controller in it when
/// `control.hard_separation` or `control.keep_backhaul` is on (the "constrained" reading turns both on).

#include "uav/constraints.h"
#include "uav/controller.h"

#include <memory>

namespace uav {

class ConstrainedController : public Controller {
 public:
  /// `inner` flies and picks channels; the filter on `params` corrects its input every step.
  ConstrainedController(std::unique_ptr<Controller> inner, const ConstraintParams& params)
      : inner_(std::move(inner)), filter_(params) {}
  /// The inner controller's decisions, unchanged.
  void choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) override {
    inner_->choose_channels(view, switches);
  }
  /// The inner controller's terms, with `total` replaced by the filtered input. Needs view.step_s > 0
  /// (the swarm sets it; a hand-built view must): the filter predicts the integrator's step.
  void control(const ControlView& view, ControlTerms& out) override;
  [[nodiscard]] long blocked_switches() const override { return inner_->blocked_switches(); }

  [[nodiscard]] const Controller& inner() const { return *inner_; }
  [[nodiscard]] const ConstraintFilter& filter() const { return filter_; }

 private:
  std::unique_ptr<Controller> inner_;
  ConstraintFilter filter_;
  Eigen::Matrix2Xd corrected_;
};

}  // namespace uav
