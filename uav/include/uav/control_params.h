#pragma once
/// @file control_params.h
/// The `[control]` section: which controller flies the swarm, the reading its model choices start from,
/// the gains shared by several controllers, and the values given for any controller's own keys.
///
/// A controller's own keys are declared by the controller (controller_registry.h): the built-in ones are
/// spelt flat in `[control]` (`control.attraction`), as they always were; any other controller's live
/// under `[control.<name>]` and are kept here, in `options`, for its factory to read.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>

namespace uav {

/// A named set of the model's choices: the paper as printed, the project's recommended departures
/// (robust), those plus anticipation of the crowd (proactive), or plus the paper's constraints held
/// as hard constraints (constrained). apply_reading (swarm.h) defines each.
enum class Reading { paper, robust, proactive, constrained };
Reading parse_reading(std::string_view text);  ///< "paper" | "robust" | "proactive" | "constrained"
const char* to_string(Reading reading);

/// Where a controller's user terms look when control.anticipation_s > 0 (Users::predicted_positions_m).
enum class AnticipationPredictor {
  plan,      ///< The person source's own prediction (SUMO: the rest of the walk along the lane shapes);
             ///< sources without plans (fixed users) fall back to velocity.
  velocity,  ///< Every source: the person's recent velocity, extrapolated in a straight line.
};
AnticipationPredictor parse_anticipation_predictor(std::string_view text);  ///< "plan" | "velocity"
const char* to_string(AnticipationPredictor predictor);

/// The value of one controller key: a boolean, an integer, a real or a text (also paths, resolved by
/// the scenario loader, and tables, carried as JSON text).
using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

/// Shared controller parameters. Defaults: Table 1 and the paper's printed equations (Reading::paper).
/// Every field: unit, valid range.
struct ControlParams {
  std::string mode = "qos";         ///< The controller's registered name (controller_registry.h): "qos" (the
                                    ///< paper), "flocking" (its baseline), "flocking_switching", "static", "kmeans", or a user's.
  Reading reading = Reading::paper;  ///< The preset the model choices started from (recorded; see
                                     ///< apply_reading in swarm.h). Changing it alone changes nothing.
  double epsilon = 0.1;   ///< ε of the σ-norm [1/m²] (ε·‖z‖² is dimensionless), (0, 1].
  double a = 5.0;         ///< a of φ, also the over-capacity ramp's gain [m/s²], > 0, a ≤ b.
  double b = 5.0;         ///< b of φ [m/s²], ≥ a.
  double bump_h = 0.2;    ///< h of the bump α_h of Φ and g_i [-], (0, 1).
  double c1 = 6.0;        ///< Repulsion gain of R_i (qos) [m/s²], ≥ 0.
  double separation_barrier_mps2 = 0.0;  ///< k_s of the lattice's barrier below d [m/s²], ≥ 0; 0 = none
                                         ///< (the paper's lattice alone).
  double lattice_range_m = 0.0;  ///< r of N_i, α_h and g_i [m], [0, 1e5]; 0 = the communication range
                                 ///< (the paper). Olfati-Saber's lattices use ≈ 1.2·d.
  /// T [s], [0, 120]: the controller's user terms are evaluated where each user is predicted to be T
  /// ahead (Users::predicted_positions_m, filled by the co-simulation); association and rates stay at
  /// the users' present positions. 0 = off (the paper: the controller reacts to where users are).
  /// Valid with every mode; a controller that reads only Users::positions_m ignores it.
  double anticipation_s = 0.0;
  AnticipationPredictor anticipation_predictor = AnticipationPredictor::plan;  ///< How T ahead is predicted.
  /// Hold d = uav.min_separation_m as a hard constraint: every controller's input passes the safety
  /// filter of constraints.h, so that after each step no alive pair is closer than d (braking room
  /// included); pairs already closer are pushed apart and never come closer. false = off (the paper:
  /// the lattice alone). Valid with every mode.
  bool hard_separation = false;
  /// Hold the backhaul: the filter keeps a spanning tree of the alive UAVs with links ≤ r −
  /// backhaul_margin_m and draws parts cut apart back together. false = off (the paper). Valid with
  /// every mode.
  bool keep_backhaul = false;
  double backhaul_margin_m = 10.0;  ///< r − this is the longest link keep_backhaul keeps [m], [0, 1e5] and
                                    ///< < uav.comm_range_m (checked by SwarmParams::validate).
  /// The values given for controllers' own keys that are not fields of a built-in controller's
  /// parameters: controller name → key → value ([control.<name>] of the scenario). Values are checked
  /// against the keys' declarations by SwarmParams::validate; undeclared keys are refused there.
  std::map<std::string, std::map<std::string, OptionValue>> options;

  /// Throws std::invalid_argument naming the field ("control.<field>").
  void validate() const;
};

}  // namespace uav
