#include "uav/controllers/constrained.h"

#include <stdexcept>

namespace uav {

void ConstrainedController::control(const ControlView& view, ControlTerms& out) {
  inner_->control(view, out);
  if (!(view.step_s > 0.0))
    throw std::logic_error("ConstrainedController: the view has no step_s (the integration step the filter predicts)");
  // A malformed input is the inner controller's error, which the swarm reports naming it: leave it.
  const int m = view.state.size();
  if (out.total.rows() != 2 || out.total.cols() != m) return;
  for (int i = 0; i < m; ++i)
    if (view.state.alive[static_cast<std::size_t>(i)] && !out.total.col(i).allFinite()) return;
  filter_.apply(view.state, out.total, view.step_s, view.dynamics, corrected_, view.threads);
  out.total = corrected_;
}

}  // namespace uav
