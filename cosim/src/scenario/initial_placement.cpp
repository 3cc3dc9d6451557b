// Where the UAVs start: `[uav] initial` and Scenario::initial_state().

#include "scenario/initial_placement.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace cosim {
namespace detail {

const char* placement_name(InitialPlacement::Kind kind) {
  switch (kind) {
    case InitialPlacement::Kind::random: return "random";
    case InitialPlacement::Kind::grid: return "grid";
    case InitialPlacement::Kind::explicit_positions: return "explicit";
  }
  return "?";
}

InitialPlacement::Kind parse_placement(const std::string& text) {
  if (text == "random") return InitialPlacement::Kind::random;
  if (text == "grid") return InitialPlacement::Kind::grid;
  if (text == "explicit") return InitialPlacement::Kind::explicit_positions;
  throw std::invalid_argument("[uav] initial = \"" + text + "\": must be \"random\", \"grid\" or \"explicit\"");
}

}  // namespace detail

uav::SwarmState Scenario::initial_state() const {
  Eigen::Matrix2Xd p(2, uav_count);
  const auto& [xmin, ymin, xmax, ymax] = initial.box_m;
  switch (initial.kind) {
    case InitialPlacement::Kind::random: {
      std::mt19937_64 rng(initial.seed);
      // Own uniform draw: std::uniform_real_distribution differs between standard libraries.
      auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
      for (int i = 0; i < uav_count; ++i) {
        const double x = xmin + (xmax - xmin) * unit();
        const double y = ymin + (ymax - ymin) * unit();
        p.col(i) = Eigen::Vector2d(x, y);
      }
      break;
    }
    case InitialPlacement::Kind::grid: {
      const double width = xmax - xmin, height = ymax - ymin;
      int columns = static_cast<int>(std::ceil(std::sqrt(uav_count * width / std::max(height, 1e-9))));
      columns = std::clamp(columns, 1, uav_count);
      const int rows = (uav_count + columns - 1) / columns;
      for (int i = 0; i < uav_count; ++i)
        p.col(i) = Eigen::Vector2d(xmin + width * ((i % columns) + 0.5) / columns, ymin + height * ((i / columns) + 0.5) / rows);
      break;
    }
    case InitialPlacement::Kind::explicit_positions:
      for (int i = 0; i < uav_count; ++i)
        p.col(i) = Eigen::Vector2d(initial.positions_m[static_cast<std::size_t>(i)][0],
                                   initial.positions_m[static_cast<std::size_t>(i)][1]);
      break;
  }
  return uav::SwarmState::at_rest(p);
}

}  // namespace cosim
