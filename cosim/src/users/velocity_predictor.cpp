#include "cosim/velocity_predictor.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim {

VelocityPredictor::VelocityPredictor(double smoothing_s) : smoothing_s_(smoothing_s) {
  if (!(smoothing_s > 0.0) || !std::isfinite(smoothing_s))
    throw std::invalid_argument("VelocityPredictor: the smoothing time must be > 0 s, not " + std::to_string(smoothing_s));
}

void VelocityPredictor::update(const uav::Users& users, double time_s, double horizon_s, Eigen::Matrix2Xd& predicted_m) {
  const int n = users.size();
  predicted_m.resize(2, n);
  ++update_;
  for (int k = 0; k < n; ++k) {
    // Without stable ids the index is the identity (uav::Users::ids).
    const std::uint64_t id = users.ids.empty() ? static_cast<std::uint64_t>(k) : users.ids[static_cast<std::size_t>(k)];
    const Eigen::Vector2d x = users.positions_m.col(k);
    auto [it, added] = tracks_.try_emplace(id);
    Track& t = it->second;
    if (added) {
      t.position_m = x;
      t.time_s = time_s;
    } else if (time_s > t.time_s) {
      const double dt = time_s - t.time_s;
      const Eigen::Vector2d measured = (x - t.position_m) / dt;
      const double w = 1.0 - std::exp(-dt / smoothing_s_);
      t.velocity_mps += w * (measured - t.velocity_mps);
      t.position_m = x;
      t.time_s = time_s;
    }
    t.seen = update_;
    predicted_m.col(k) = x + horizon_s * t.velocity_mps;
  }
  // Forget users that left (the map stays the size of the crowd).
  if (tracks_.size() > static_cast<std::size_t>(n))
    std::erase_if(tracks_, [&](const auto& entry) { return entry.second.seen != update_; });
}

Eigen::Vector2d VelocityPredictor::velocity_mps(std::uint64_t id) const {
  const auto it = tracks_.find(id);
  return it == tracks_.end() ? Eigen::Vector2d::Zero() : it->second.velocity_mps;
}

}  // namespace cosim
