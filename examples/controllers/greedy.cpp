// examples/controllers/greedy.cpp: a user's controller, compiled in with
//     cmake --preset release -DUAVCOSIM_CONTROLLERS=/path/to/examples/controllers
// and selected by a scenario with `[control] mode = "greedy"` (examples/controllers/greedy.toml).
// examples/controllers/greedy.py is the same controller in Python; a test checks that they agree.
//
// The rule, precisely:
//   * A UAV that serves somebody holds its users: it flies toward the centroid of the users it serves.
//   * An idle UAV (alive, serving nobody) flies toward the densest group of unsatisfied users it may
//     serve. "May serve": a premium user on any channel, a regular user only if the UAV is on channel 0
//     (the association's rule, association.h). "Group": the users of one square cell of a fixed grid
//     anchored at (0, 0), whose side R/√2 (R = sqrt(r² − H²), the horizontal coverage radius) is chosen
//     so that a UAV anywhere in the cell, its centroid included, has every user of the cell in range.
//     "Densest": the most users; ties go to the cell whose lowest user index is lower. Idle UAVs pick in
//     UAV index order and each takes the densest cell no lower-numbered idle UAV took this step (the
//     densest of all when every cell is taken), so that idle UAVs spread over groups instead of
//     converging on one.
//   * An idle UAV with no such user brakes to a hover.
// Every UAV tracks a desired velocity: u = k·(v_des − v), v_des = (k/4)·(target − p) capped at
// speed_mps. Unsaturated, that is p'' + k·p' + (k²/4)·p = (k²/4)·target: critically damped, no overshoot.
//
// Cost per step: O(n + m) to bin the users and find each UAV's served centroid, O(c log c) to rank the c
// occupied cells, O(m²) at worst for idle UAVs skipping taken cells; no user–user or user–UAV pairs.

#include "uav/controller.h"           // Controller, ControlView, ControlTerms: the interface we implement.
#include "uav/controller_registry.h"  // ControllerKey, ControllerSetup, UAVCOSIM_REGISTER_CONTROLLER.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

// An anonymous namespace: nothing here needs to be visible to the rest of the program; the registration
// line at the bottom is the only way in.
namespace {

class GreedyController final : public uav::Controller {
 public:
  // The keys this controller declares. The scenario sets them under [control.greedy] (or with
  // --set control.greedy.<key>=v); the loader checks each value's type and range against what is
  // declared here before the run starts, and `uavcosim keys` lists them with their units and defaults.
  static std::vector<uav::ControllerKey> keys() {
    uav::ControllerKey speed;
    speed.name = "speed_mps";
    speed.type = uav::KeyType::real;
    speed.unit = "m/s";
    speed.default_value = 10.0;
    speed.description = "The highest desired speed (the dynamics' max_speed_mps still applies), (0, 100].";
    speed.min = 0.0;
    speed.min_open = true;  // A speed of 0 would never move anyone: refuse it rather than hover forever.
    speed.max = 100.0;

    uav::ControllerKey gain;
    gain.name = "gain_per_s";
    gain.type = uav::KeyType::real;
    gain.unit = "1/s";
    gain.default_value = 1.0;
    gain.description = "k of u = k·(v_des − v), the velocity-tracking gain; v_des = (k/4)·(target − p), (0, 20].";
    gain.min = 0.0;
    gain.min_open = true;  // k = 0 ignores the target.
    gain.max = 20.0;       // Beyond 1/step the explicit integration of 0.1 s steps would ring.
    return {speed, gain};
  }

  // One line for `uavcosim keys`.
  static std::string description() {
    return "Greedy (example, examples/controllers/greedy.cpp): idle UAVs fly to the densest group of "
           "unsatisfied users they may serve; the others hold their users.";
  }

  // The factory calls this once per run; setup.options holds every declared key, defaults filled in, so
  // reading them cannot fail here.
  explicit GreedyController(const uav::ControllerSetup& setup)
      : speed_mps_(setup.options.real("speed_mps")), gain_per_s_(setup.options.real("gain_per_s")) {}

  // choose_channels is not overridden: this controller never switches channels (the default does
  // nothing), so every UAV stays on channel 0 and may serve everybody.

  void control(const uav::ControlView& view, uav::ControlTerms& out) override {
    const uav::SwarmState& s = view.state;
    const uav::Users& users = view.users;
    const int m = s.size();
    const int n = users.size();

    // The served centroid of every UAV: one pass over the users in index order (the Python version
    // sums in the same order, so the two agree to the last bit).
    std::vector<double> sum_x(static_cast<std::size_t>(m), 0.0), sum_y(static_cast<std::size_t>(m), 0.0);
    std::vector<int> served(static_cast<std::size_t>(m), 0);
    for (int j = 0; j < n; ++j) {
      const int i = view.association.serving_uav[static_cast<std::size_t>(j)];
      if (i < 0) continue;  // Unserved: nobody's centroid.
      sum_x[static_cast<std::size_t>(i)] += users.positions_m(0, j);
      sum_y[static_cast<std::size_t>(i)] += users.positions_m(1, j);
      ++served[static_cast<std::size_t>(i)];
    }

    // The grid's side: R/√2 makes the cell's diagonal R, so any point of the cell covers all of it.
    const double r = view.fleet.comm_range_m, h = view.fleet.altitude_m;
    const double side_m = std::sqrt(r * r - h * h) / std::sqrt(2.0);

    // The ranked cells, built only when an idle UAV needs them, once per "may serve" set: [0] every
    // unsatisfied user (UAVs on channel 0), [1] the unsatisfied premium users (UAVs on other channels).
    std::vector<Cell> ranked[2];
    bool built[2] = {false, false};
    std::set<std::pair<std::int64_t, std::int64_t>> taken;  // Cells idle UAVs took this step.

    for (int i = 0; i < m; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!s.alive[ui]) continue;  // The swarm zeroes failed UAVs' input anyway.
      bool has_target = false;
      double tx = 0.0, ty = 0.0;
      if (served[ui] > 0) {
        // Hold: the centroid of the users this UAV serves.
        tx = sum_x[ui] / served[ui];
        ty = sum_y[ui] / served[ui];
        has_target = true;
      } else {
        const int set = s.channels[ui] == 0 ? 0 : 1;
        if (!built[set]) {
          ranked[set] = rank_cells(view, side_m, /*premium_only=*/set == 1);
          built[set] = true;
        }
        const std::vector<Cell>& cells = ranked[set];
        if (!cells.empty()) {
          // The densest cell not taken yet; every cell taken: the densest.
          const Cell* pick = &cells.front();
          for (const Cell& c : cells)
            if (!taken.count(c.key)) {
              pick = &c;
              break;
            }
          taken.insert(pick->key);
          tx = pick->sum_x / pick->count;
          ty = pick->sum_y / pick->count;
          has_target = true;
        }
      }
      // v_des: toward the target with slope k/4 (critical damping), capped at speed_mps; 0 with no target.
      double vx = 0.0, vy = 0.0;
      if (has_target) {
        const double k4 = gain_per_s_ / 4.0;
        vx = (tx - s.positions_m(0, i)) * k4;
        vy = (ty - s.positions_m(1, i)) * k4;
        const double speed = std::sqrt(vx * vx + vy * vy);
        if (speed > speed_mps_) {
          // Scale by one factor so that the direction is kept exactly.
          const double f = speed_mps_ / speed;
          vx = vx * f;
          vy = vy * f;
        }
      }
      // The whole control input: the dynamics clamp it to max_accel_mps2 and the speed to max_speed_mps.
      out.total(0, i) = gain_per_s_ * (vx - s.velocities_mps(0, i));
      out.total(1, i) = gain_per_s_ * (vy - s.velocities_mps(1, i));
    }
  }

 private:
  // One occupied grid cell: its coordinates, its users' count and position sums, its lowest user index.
  struct Cell {
    std::pair<std::int64_t, std::int64_t> key;
    int count = 0;
    double sum_x = 0.0, sum_y = 0.0;
    int first = 0;
  };

  // The cells holding unsatisfied users (premium only, if asked), densest first, ties by lowest user index.
  static std::vector<Cell> rank_cells(const uav::ControlView& view, double side_m, bool premium_only) {
    const uav::Users& users = view.users;
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> index;  // Cell → position in `cells`.
    std::vector<Cell> cells;
    for (int j = 0; j < users.size(); ++j) {
      if (view.qos.satisfied[static_cast<std::size_t>(j)]) continue;  // Satisfied users need nobody new.
      if (premium_only && users.classes[static_cast<std::size_t>(j)] != uav::UserClass::premium) continue;
      const double x = users.positions_m(0, j), y = users.positions_m(1, j);
      const std::pair<std::int64_t, std::int64_t> key{static_cast<std::int64_t>(std::floor(x / side_m)),
                                                      static_cast<std::int64_t>(std::floor(y / side_m))};
      const auto [it, inserted] = index.try_emplace(key, cells.size());
      if (inserted) cells.push_back(Cell{key, 0, 0.0, 0.0, j});  // j is the cell's lowest index: users come in order.
      Cell& c = cells[it->second];
      ++c.count;
      c.sum_x += x;  // In user index order, as in Python's np.bincount.
      c.sum_y += y;
    }
    // A total order (first indices are distinct), so the ranking is deterministic.
    std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
      return a.count != b.count ? a.count > b.count : a.first < b.first;
    });
    return cells;
  }

  double speed_mps_;   // [control.greedy] speed_mps
  double gain_per_s_;  // [control.greedy] gain_per_s
};

}  // namespace

// The one line that makes `mode = "greedy"` exist: it registers the class, its keys() and description()
// when the program starts. The build compiles this file into an OBJECT library linked straight into the
// executable, so the linker keeps this static object (a static library would drop it, nothing referring to it).
UAVCOSIM_REGISTER_CONTROLLER("greedy", GreedyController);
