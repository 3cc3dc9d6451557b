#pragma once
/// @file controller_registry.h
/// The controllers a scenario can select by name (`[control] mode = "name"`), each with the keys it
/// declares (unit, default, valid range, meaning) and a factory.
///
/// The built-in controllers (qos, flocking, static, kmeans) are always registered. A user adds one
/// without editing the project: a `.cpp` file with a class implementing `Controller` and the line
///
///     UAVCOSIM_REGISTER_CONTROLLER("greedy", GreedyController);
///
/// compiled in with `cmake -DUAVCOSIM_CONTROLLERS=/path/to/folder` (docs/controllers.md). The class
/// needs a constructor `GreedyController(const uav::ControllerSetup&)`; it may declare
///     static std::vector<uav::ControllerKey> keys();   // its keys, under [control.greedy]
///     static std::string description();                // one line for `uavcosim keys`
///
/// Keys: a built-in controller's keys are spelt flat in `[control]` (every spelling of earlier versions
/// stays valid with every mode) and bound to fields of SwarmParams; any other controller's keys live
/// under `[control.<name>]`, are kept in ControlParams::options, and reach its constructor through
/// ControllerSetup::options with every declared default filled in. A key no controller declares is
/// refused naming the known ones; a key of another controller than the selected one is accepted,
/// checked and recorded (sweeps mix modes).

#include "uav/control_params.h"
#include "uav/controller.h"

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace uav {

struct SwarmParams;

/// The type of a controller key's value.
enum class KeyType {
  real,     ///< A number (an integer is accepted).
  integer,  ///< A whole number.
  boolean,  ///< true or false.
  text,     ///< A string; with `choices`, one of them.
  path,     ///< A file path: the scenario loader resolves it against the scenario file's folder.
  table,    ///< A table of any values, handed over as JSON text (the Python controller's `params`).
};
const char* to_string(KeyType type);

/// One key a controller declares.
struct ControllerKey {
  std::string name;         ///< e.g. "replan_interval_s"
  KeyType type = KeyType::real;
  std::string unit = "-";   ///< e.g. "s", "m/s²"; "-" for none.
  OptionValue default_value = 0.0;
  std::string description;  ///< Meaning, with the valid range in words.
  double min = -std::numeric_limits<double>::infinity();  ///< real, integer: lowest valid value.
  double max = std::numeric_limits<double>::infinity();   ///< real, integer: highest valid value.
  bool min_open = false;    ///< real: the lowest value itself is invalid, (min, max].
  std::vector<std::string> choices;  ///< text: the valid words; empty = any text.
  /// Built-in controllers bind a key to a field of SwarmParams (set throws std::invalid_argument for a
  /// word it does not know); empty for every other controller, whose values stay in ControlParams::options.
  std::function<void(SwarmParams&, const OptionValue&)> set;
  std::function<OptionValue(const SwarmParams&)> get;

  /// The value converted to this key's type and checked against its range and choices; throws
  /// std::invalid_argument "<qualified_name> = <value>: <what is wrong>".
  [[nodiscard]] OptionValue checked(const OptionValue& value, const std::string& qualified_name) const;
  /// The default as the scenario file spells it, for documentation.
  [[nodiscard]] std::string default_text() const;
};

/// A controller's own keys, every declared one present (given or default), read by type.
class ControllerOptions {
 public:
  ControllerOptions() = default;
  ControllerOptions(std::string controller, std::map<std::string, OptionValue> values)
      : controller_(std::move(controller)), values_(std::move(values)) {}
  /// The value of a declared key; asking for an undeclared key or the wrong type is API misuse
  /// (std::logic_error naming the key).
  [[nodiscard]] double real(const std::string& key) const;
  [[nodiscard]] std::int64_t integer(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] const std::string& text(const std::string& key) const;  ///< Also path and table keys.
  [[nodiscard]] const std::map<std::string, OptionValue>& values() const { return values_; }

 private:
  const OptionValue& at(const std::string& key) const;
  std::string controller_;
  std::map<std::string, OptionValue> values_;
};

/// What a controller is made from: the whole model, the number of UAVs, and its own keys' values.
struct ControllerSetup {
  const SwarmParams& params;
  int uav_count = 0;
  ControllerOptions options;
};

/// A registered controller.
struct ControllerInfo {
  std::string name;         ///< What `[control] mode` selects.
  std::string description;  ///< One line.
  bool builtin = false;     ///< Keys flat in [control] and bound to SwarmParams fields.
  std::vector<ControllerKey> keys;
  std::function<std::unique_ptr<Controller>(const ControllerSetup&)> make;
  /// Optional: checks that need more than the keys' declarations (a Python module that must import),
  /// run when a scenario selects this controller, before a run writes anything. Throws
  /// std::invalid_argument with a message a user can act on.
  std::function<void(const ControllerSetup&)> check;
};

/// Registers `info`; returns true. A second controller of the same name is API misuse
/// (std::logic_error). Thread-safe with respect to static initialisation order.
bool register_controller(ControllerInfo info);
/// Every registered controller: the built-in ones first (qos, flocking, static, kmeans), then the
/// others by name.
[[nodiscard]] std::vector<const ControllerInfo*> registered_controllers();
/// The controller registered as `name`, or null.
[[nodiscard]] const ControllerInfo* find_controller(const std::string& name);
/// "qos, flocking, static, kmeans, …" for messages.
[[nodiscard]] std::string known_controller_names();
/// The key `key` of controller `info`, or null.
[[nodiscard]] const ControllerKey* find_key(const ControllerInfo& info, const std::string& key);
/// The setup of controller `info` for `params`: its declared keys' values from ControlParams::options
/// (or the bound fields of a built-in one), defaults filled in.
[[nodiscard]] ControllerSetup setup_for(const ControllerInfo& info, const SwarmParams& params, int uav_count);
/// Makes the controller `params.control.mode` names; throws std::invalid_argument naming the known
/// ones when none does.
[[nodiscard]] std::unique_ptr<Controller> make_controller(const SwarmParams& params, int uav_count);

namespace detail {
template <class T>
ControllerInfo controller_info_of(const char* name) {
  ControllerInfo info;
  info.name = name;
  if constexpr (requires { T::description(); }) info.description = T::description();
  if constexpr (requires { T::keys(); }) info.keys = T::keys();
  if constexpr (requires(const ControllerSetup& s) { T::check(s); })
    info.check = [](const ControllerSetup& s) { T::check(s); };
  info.make = [](const ControllerSetup& setup) -> std::unique_ptr<Controller> { return std::make_unique<T>(setup); };
  return info;
}
}  // namespace detail

}  // namespace uav

#define UAVCOSIM_CONCAT_INNER(a, b) a##b
#define UAVCOSIM_CONCAT(a, b) UAVCOSIM_CONCAT_INNER(a, b)
/// Registers controller class `CLASS` under `NAME` when the program starts (see the file comment).
#define UAVCOSIM_REGISTER_CONTROLLER(NAME, CLASS)                                      \
  [[maybe_unused]] static const bool UAVCOSIM_CONCAT(uavcosim_registered_, __LINE__) = \
      ::uav::register_controller(::uav::detail::controller_info_of<CLASS>(NAME))
