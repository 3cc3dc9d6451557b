#pragma once
/// @file controllers/static.h
/// `[control] mode = "static"`: the UAVs hold their initial positions (u = 0), channels never change.
/// The floor any controller that moves must beat.

#include "uav/controller.h"

namespace uav {

class StaticController : public Controller {
 public:
  void control(const ControlView& view, ControlTerms& out) override;
};

}  // namespace uav
