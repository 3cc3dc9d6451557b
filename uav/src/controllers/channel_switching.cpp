#include "uav/controllers/channel_switching.h"

namespace uav {

void ChannelSwitchingController::choose_channels(const ControlView& view, std::vector<ChannelSwitch>& switches) {
  switches = switcher_.decide(view.time_s, view.users, view.association, view.qos, view.radio.channels, view.state,
                              view.fleet);
  inner_->choose_channels(view, switches);
}

}  // namespace uav
