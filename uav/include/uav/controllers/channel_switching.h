#pragma once
/// @file controllers/channel_switching.h
/// Algorithm 1 as a part any controller can use: wraps a controller, keeps its control input, and
/// decides channels with a ChannelSwitcher (channels.h) on the params' [control] switch_* keys. The
/// registered "qos" controller is QosController wrapped in it; "flocking + switching" is one more line.

#include "uav/channels.h"
#include "uav/controller.h"

#include <memory>

namespace uav {

class ChannelSwitchingController : public Controller {
 public:
  /// `inner` flies; Algorithm 1 on `params` picks channels for `uav_count` UAVs.
  ChannelSwitchingController(std::unique_ptr<Controller> inner, const ChannelSwitchParams& params, int uav_count)
      : inner_(std::move(inner)), switcher_(uav_count, params) {}
  /// Algorithm 1's decisions, then any the inner controller adds.
  void choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) override;
  void control(const ControlView& view, ControlTerms& out) override { inner_->control(view, out); }
  [[nodiscard]] long blocked_switches() const override { return switcher_.blocked() + inner_->blocked_switches(); }

  [[nodiscard]] const ChannelSwitcher& switcher() const { return switcher_; }
  [[nodiscard]] const Controller& inner() const { return *inner_; }

 private:
  std::unique_ptr<Controller> inner_;
  ChannelSwitcher switcher_;
};

}  // namespace uav
