#include "uav/controllers/static.h"

namespace uav {

// The swarm hands over zeros (ControlTerms::reset): holding still is leaving them so.
void StaticController::control(const ControlView& /*view*/, ControlTerms& /*out*/) {}

}  // namespace uav
