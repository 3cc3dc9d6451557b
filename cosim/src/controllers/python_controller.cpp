#include "python_controller.h"

#include "uav/swarm.h"

#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace cosim {

namespace {

// What control() and channels() read: the frozen view of one step. Valid during one call only; the
// arrays it hands out are views of the view's memory (no copy), so a controller must copy what it keeps.
struct StateView {
  const uav::ControlView* view = nullptr;
  std::vector<std::int64_t> keys;  // user_key, built on first use
};

// Horizontal positions [m] handed to State.received_power_mw, as coordinate columns.
struct Positions {
  std::vector<double> xs, ys;
};

// `value` as an (n, 2) array of finite float64 positions (anything numpy.asarray converts: lists too),
// split into columns; a ValueError naming `name` otherwise. Call with the GIL held.
Positions positions_argument(const py::object& value, const char* name) {
  const py::module_ numpy = py::module_::import("numpy");
  py::array a;
  try {
    a = numpy.attr("asarray")(value, py::arg("dtype") = "float64");
  } catch (py::error_already_set& e) {
    throw py::value_error(std::string("received_power_mw: ") + name + " must be an array of float64 positions [m], shape (n, 2): " +
                          py::str(e.value()).cast<std::string>());
  }
  if (a.ndim() != 2 || a.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d > 0 ? ", " : "") + std::to_string(a.shape(d));
    if (a.ndim() == 1) shape += ",";
    throw py::value_error(std::string("received_power_mw: ") + name + " must have shape (n, 2), got " + shape + ")");
  }
  const auto u = py::array_t<double>(a).unchecked<2>();
  Positions p;
  p.xs.resize(static_cast<std::size_t>(u.shape(0)));
  p.ys.resize(p.xs.size());
  for (py::ssize_t r = 0; r < u.shape(0); ++r) {
    p.xs[static_cast<std::size_t>(r)] = u(r, 0);
    p.ys[static_cast<std::size_t>(r)] = u(r, 1);
    if (!std::isfinite(u(r, 0)) || !std::isfinite(u(r, 1)))
      throw py::value_error(std::string("received_power_mw: ") + name + "[" + std::to_string(r) + "] is not finite");
  }
  return p;
}

}  // namespace

}  // namespace cosim

// The module the state's class lives in; registered before the interpreter starts (a static object).
PYBIND11_EMBEDDED_MODULE(_uavcosim, m) {
  using cosim::StateView;
  m.doc() = "uavcosim's embedded module: the State a Python controller reads.";

  // A read-only array viewing `data` (or, when it is null, a new empty one), kept alive by `base`.
  auto view_of = [](const py::dtype& dtype, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                    const void* data, const py::handle& base) {
    py::array a(dtype, std::move(shape), std::move(strides), data, base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
  };
  auto state = [](const py::object& self) -> StateView& {
    StateView& s = self.cast<StateView&>();
    if (!s.view) throw std::runtime_error("this state belongs to a step that is over: copy what you keep (numpy.array(x))");
    return s;
  };
  // Eigen's 2 x n column-major matrices read as (n, 2) row-major arrays: the same memory, transposed.
  auto matrix = [view_of](const Eigen::Matrix2Xd& x, const py::handle& base) {
    return view_of(py::dtype::of<double>(), {x.cols(), 2}, {2 * py::ssize_t(sizeof(double)), py::ssize_t(sizeof(double))},
                   x.data(), base);
  };
  auto vector = [view_of](const py::dtype& dtype, std::size_t size, std::size_t item, const void* data, const py::handle& base) {
    return view_of(dtype, {py::ssize_t(size)}, {py::ssize_t(item)}, data, base);
  };

  py::class_<StateView>(m, "State", "The frozen state of one step (read-only numpy views; valid during the call).")
      .def_property_readonly("time_s", [state](const py::object& self) { return state(self).view->time_s; })
      .def_property_readonly("uav_position_m",
                             [state, matrix](const py::object& self) { return matrix(state(self).view->state.positions_m, self); })
      .def_property_readonly("uav_velocity_mps",
                             [state, matrix](const py::object& self) { return matrix(state(self).view->state.velocities_mps, self); })
      .def_property_readonly("uav_alive",
                             [state, vector](const py::object& self) {
                               const auto& a = state(self).view->state.alive;  // uint8 0/1: the bytes of a bool array
                               return vector(py::dtype::of<bool>(), a.size(), 1, a.data(), self);
                             })
      .def_property_readonly("uav_channel",
                             [state, vector](const py::object& self) {
                               const auto& c = state(self).view->state.channels;
                               return vector(py::dtype::of<int>(), c.size(), sizeof(int), c.data(), self);
                             })
      .def_property_readonly("user_position_m",
                             [state, matrix](const py::object& self) { return matrix(state(self).view->users.positions_m, self); })
      // control.anticipation_s: where each user is predicted to be T ahead (the present position without).
      .def_property_readonly("user_anticipated_position_m",
                             [state, matrix](const py::object& self) {
                               return matrix(state(self).view->users.anticipated_positions_m(), self);
                             })
      .def_property_readonly("anticipation_s",
                             [state](const py::object& self) { return state(self).view->users.prediction_horizon_s; })
      .def_property_readonly("user_key",
                             [state, vector](const py::object& self) {
                               StateView& s = state(self);
                               const uav::Users& users = s.view->users;
                               if (s.keys.empty() && users.size() > 0) {
                                 s.keys.resize(static_cast<std::size_t>(users.size()));
                                 for (std::size_t j = 0; j < s.keys.size(); ++j)
                                   s.keys[j] = users.ids.empty() ? static_cast<std::int64_t>(j)
                                                                 : static_cast<std::int64_t>(users.ids[j]);
                               }
                               return vector(py::dtype::of<std::int64_t>(), s.keys.size(), sizeof(std::int64_t), s.keys.data(), self);
                             })
      .def_property_readonly("user_premium",
                             [state, vector](const py::object& self) {
                               const auto& c = state(self).view->users.classes;  // UserClass: 0 regular, 1 premium
                               static_assert(sizeof(uav::UserClass) == 1 && static_cast<int>(uav::UserClass::premium) == 1);
                               return vector(py::dtype::of<bool>(), c.size(), 1, c.data(), self);
                             })
      .def_property_readonly("user_target_mbps",
                             [state, vector](const py::object& self) {
                               const auto& t = state(self).view->users.target_rate_mbps;
                               return vector(py::dtype::of<double>(), t.size(), sizeof(double), t.data(), self);
                             })
      .def_property_readonly("user_rate_mbps",
                             [state, vector](const py::object& self) {
                               const auto& r = state(self).view->qos.rate_mbps;
                               return vector(py::dtype::of<double>(), r.size(), sizeof(double), r.data(), self);
                             })
      .def_property_readonly("user_uav",
                             [state, vector](const py::object& self) {
                               const auto& u = state(self).view->association.serving_uav;
                               return vector(py::dtype::of<int>(), u.size(), sizeof(int), u.data(), self);
                             })
      .def_property_readonly("user_sinr_db",
                             [state, vector](const py::object& self) {
                               const auto& q = state(self).view->qos.sinr_db;
                               return vector(py::dtype::of<double>(), q.size(), sizeof(double), q.data(), self);
                             })
      .def(
          "received_power_mw",
          [state](const py::object& self, const py::object& receivers, const py::object& transmitters) {
            const uav::ControlView& v = *state(self).view;
            if (v.power == nullptr) throw std::runtime_error("received_power_mw: this state has no link budget");
            const auto rx = cosim::positions_argument(receivers, "receivers");
            const auto tx = cosim::positions_argument(transmitters, "transmitters");
            py::array_t<double> totals(static_cast<py::ssize_t>(rx.xs.size()));
            v.power->sum_at_each(tx.xs.data(), tx.ys.data(), tx.xs.size(), rx.xs.data(), rx.ys.data(), rx.xs.size(),
                                 totals.mutable_data());
            return totals;
          },
          py::arg("receivers"), py::arg("transmitters"),
          "Received power [mW] at each receiver (k, 2) [m], summed over the transmitters (j, 2) [m] in their order "
          "at the UAVs' altitude: the table and the order of the swarm's interference sums (radio.h).")
      .def(
          "users_in_range",
          [state, vector](const py::object& self, long i) {
            const uav::ControlView& v = *state(self).view;
            if (i < 0 || i >= v.state.size())
              throw py::index_error("users_in_range(" + std::to_string(i) + "): UAV index out of [0, " +
                                    std::to_string(v.state.size()) + ")");
            const uav::UsersInRange& r = v.users_in_range();
            const int begin = r.offsets[static_cast<std::size_t>(i)];
            return vector(py::dtype::of<int>(), static_cast<std::size_t>(r.count(static_cast<int>(i))), sizeof(int),
                          r.users.data() + begin, self);
          },
          py::arg("uav"), "The indices of the users within range of UAV `uav` (3-D distance <= r), increasing.");
}

namespace cosim {

namespace {

// The text of a Python error: its traceback, as Python prints it.
std::string python_error_text(const py::error_already_set& e) {
  try {
    const py::list lines = py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
    std::string text;
    for (const py::handle line : lines) text += line.cast<std::string>();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  } catch (const std::exception&) {
    return e.what();
  }
}

std::string type_name(const py::handle& h) { return py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>(); }

// A module file: executed anew for each controller (module-level state does not leak between runs), under
// its file's stem in sys.modules, with its folder first on sys.path so that it can import its neighbours.
py::module_ import_file(const std::string& path) {
  const std::filesystem::path file(path);
  const std::string name = file.stem().string();
  py::list sys_path = py::module_::import("sys").attr("path");
  const py::str folder(file.parent_path().string());
  if (!sys_path.contains(folder)) sys_path.insert(0, folder);
  const py::module_ machinery = py::module_::import("importlib.machinery");
  const py::module_ util = py::module_::import("importlib.util");
  const py::object loader = machinery.attr("SourceFileLoader")(name, path);
  const py::object spec = util.attr("spec_from_loader")(name, loader);
  py::module_ module = py::reinterpret_borrow<py::module_>(util.attr("module_from_spec")(spec));
  py::module_::import("sys").attr("modules")[py::str(name)] = module;
  loader.attr("exec_module")(module);
  return module;
}

struct Names {
  std::string module, class_name, params_json;
  [[nodiscard]] std::string where() const { return "[control.python] module = \"" + module + "\""; }
};

Names names_of(const uav::ControllerSetup& setup) {
  Names n{setup.options.text("module"), setup.options.text("class_name"), setup.options.text("params")};
  if (n.module.empty())
    throw std::invalid_argument("[control.python] module is missing: the Python file that defines the controller class "
                                "(mode = \"python\", docs/controllers.md)");
  return n;
}

py::dict fleet_dict(const uav::ControllerSetup& setup) {
  const uav::SwarmParams& p = setup.params;
  py::dict fleet;
  fleet["altitude_m"] = p.fleet.altitude_m;
  fleet["comm_range_m"] = p.fleet.comm_range_m;
  fleet["min_separation_m"] = p.fleet.min_separation_m;
  fleet["capacity"] = p.fleet.capacity;
  fleet["channels"] = p.radio.channels;
  fleet["max_speed_mps"] = p.dynamics.max_speed_mps;
  fleet["max_accel_mps2"] = p.dynamics.max_accel_mps2;
  fleet["uav_count"] = setup.uav_count;
  // The link budget (radio.h), for a controller that computes SINR or rate itself.
  fleet["tx_power_dbm"] = p.radio.tx_power_dbm;
  fleet["noise_dbm"] = p.radio.noise_dbm;
  fleet["bandwidth_hz"] = p.radio.bandwidth_hz;
  fleet["carrier_hz"] = p.radio.carrier_hz;
  fleet["pathloss_exponent"] = p.radio.pathloss_exponent;
  fleet["eta_los_db"] = p.radio.eta_los_db;
  fleet["eta_nlos_db"] = p.radio.eta_nlos_db;
  fleet["env_a"] = p.radio.env_a;
  fleet["env_b"] = p.radio.env_b;
  return fleet;
}

// The module imported, the class found and checked, an instance made: everything check() vouches for.
// Call with the GIL held. Throws std::invalid_argument naming the file.
py::object make_instance(const Names& n, const uav::ControllerSetup& setup) {
  if (!std::filesystem::is_regular_file(n.module))
    throw std::invalid_argument(n.where() + ": no such file (a path relative to the scenario file)");
  py::module_ module;
  try {
    module = import_file(n.module);
  } catch (py::error_already_set& e) {
    throw std::invalid_argument(n.where() + " does not import:\n" + python_error_text(e));
  }
  if (!py::hasattr(module, n.class_name.c_str()))
    throw std::invalid_argument(n.where() + " defines no class_name = \"" + n.class_name + "\"");
  const py::object cls = module.attr(n.class_name.c_str());
  if (!py::isinstance<py::type>(cls))
    throw std::invalid_argument(n.where() + ": " + n.class_name + " is a " + type_name(cls) + ", not a class");
  if (!py::hasattr(cls, "control") || !PyCallable_Check(cls.attr("control").ptr()))
    throw std::invalid_argument(n.where() + ": class " + n.class_name +
                                " has no method control(self, state) (it returns each UAV's control input)");
  try {
    const py::object params = py::module_::import("json").attr("loads")(n.params_json);
    return cls(params, fleet_dict(setup));
  } catch (py::error_already_set& e) {
    throw std::invalid_argument(n.where() + ": " + n.class_name + "(params, fleet) raised:\n" + python_error_text(e));
  }
}

// check() makes the instance the run then uses, so that the module runs and the class is constructed once
// per run (and a constructor that refuses its params stops the run before it writes anything).
struct Pending {
  std::string module, class_name, params_json;
  int uav_count = 0;
  py::object instance;
};
Pending* pending = nullptr;  // Guarded by the GIL; never destroyed (the interpreter outlives main).

class PythonController final : public uav::Controller {
 public:
  static std::vector<uav::ControllerKey> keys() {
    uav::ControllerKey module;
    module.name = "module";
    module.type = uav::KeyType::path;
    module.default_value = std::string();
    module.description = "The Python file defining the controller class, relative to the scenario file (required).";
    uav::ControllerKey class_name;
    class_name.name = "class_name";
    class_name.type = uav::KeyType::text;
    class_name.default_value = std::string("Controller");
    class_name.description = "The class in `module`: __init__(self, params, fleet), control(self, state), optionally channels(self, state).";
    uav::ControllerKey params;
    params.name = "params";
    params.type = uav::KeyType::table;
    params.default_value = std::string("{}");
    params.description = "Any table ([control.python.params]), handed to the class's constructor as a dict.";
    return {module, class_name, params};
  }

  static std::string description() {
    return "Python: a class in a Python module flies the swarm (docs/controllers.md); numpy views of each step.";
  }

  static void check(const uav::ControllerSetup& setup) {
    const Names n = names_of(setup);
    start_python();
    py::gil_scoped_acquire gil;
    py::object instance = make_instance(n, setup);
    if (!pending) pending = new Pending;
    *pending = Pending{n.module, n.class_name, n.params_json, setup.uav_count, std::move(instance)};
  }

  explicit PythonController(const uav::ControllerSetup& setup) : names_(names_of(setup)), uav_count_(setup.uav_count) {
    start_python();
    py::gil_scoped_acquire gil;
    if (pending && pending->module == names_.module && pending->class_name == names_.class_name &&
        pending->params_json == names_.params_json && pending->uav_count == uav_count_) {
      instance_ = std::move(pending->instance);
      *pending = Pending{};
    } else {
      try {
        instance_ = make_instance(names_, setup);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(e.what());
      }
    }
    control_ = instance_.attr("control");
    if (py::hasattr(instance_, "channels")) channels_ = instance_.attr("channels");
  }

  ~PythonController() override {
    py::gil_scoped_acquire gil;
    channels_ = py::object();
    control_ = py::object();
    instance_ = py::object();
  }
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  void choose_channels(const uav::ControlView& view, std::vector<uav::ChannelSwitch>& switches) override {
    py::gil_scoped_acquire gil;
    if (!channels_) return;  // No channels(): channels never change.
    const py::object result = call(channels_, "channels", view);
    const std::string what = "channels(state) at t = " + time_text(view.time_s);
    const py::array a = py::module_::import("numpy").attr("asarray")(result);
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u')
      fail(what + " returned an array of dtype " + py::str(a.dtype()).cast<std::string>() +
           ": expected integers (one channel per UAV)");
    const int m = view.state.size();
    if (a.ndim() != 1 || a.shape(0) != m)
      fail(what + " returned an array of shape " + shape_text(a) + ": expected (" + std::to_string(m) + ",), one channel per UAV");
    const py::array_t<std::int64_t> c = a.attr("astype")("int64");
    const auto r = c.unchecked<1>();
    for (int i = 0; i < m; ++i) {
      if (!view.state.alive[static_cast<std::size_t>(i)]) continue;  // A failed UAV's channel is ignored.
      const std::int64_t to = r(i);
      if (to < 0 || to >= view.radio.channels)
        fail(what + " returned channel " + std::to_string(to) + " for UAV " + std::to_string(i) + ": must be in [0, " +
             std::to_string(view.radio.channels) + ") ([radio] channels)");
      const int from = view.state.channels[static_cast<std::size_t>(i)];
      if (to != from) switches.push_back({i, from, static_cast<int>(to), view.time_s});
    }
  }

  void control(const uav::ControlView& view, uav::ControlTerms& out) override {
    py::gil_scoped_acquire gil;
    const py::object result = call(control_, "control", view);
    const std::string what = "control(state) at t = " + time_text(view.time_s);
    const int m = view.state.size();
    if (!py::isinstance<py::array>(result))
      fail(what + " returned a " + type_name(result) + ": expected a numpy.ndarray of float64, shape (" +
           std::to_string(m) + ", 2)");
    const py::array a = py::reinterpret_borrow<py::array>(result);
    if (!py::isinstance<py::array_t<double>>(a))
      fail(what + " returned an array of dtype " + py::str(a.dtype()).cast<std::string>() + ": expected float64");
    if (a.ndim() != 2 || a.shape(0) != m || a.shape(1) != 2)
      fail(what + " returned an array of shape " + shape_text(a) + ": expected (" + std::to_string(m) +
           ", 2), one row [ax, ay] per UAV [m/s²]");
    const auto u = py::reinterpret_borrow<py::array_t<double>>(a).unchecked<2>();
    for (int i = 0; i < m; ++i) {
      if (!view.state.alive[static_cast<std::size_t>(i)]) continue;  // Ignored: the swarm zeroes it.
      const double ax = u(i, 0), ay = u(i, 1);
      if (!std::isfinite(ax) || !std::isfinite(ay))
        fail(what + " returned a non-finite control input for UAV " + std::to_string(i) + ": [" + number_text(ax) + ", " +
             number_text(ay) + "]");
      out.total(0, i) = ax;
      out.total(1, i) = ay;
    }
  }

 private:
  // Calls method(state) with a State of `view`, which it invalidates afterwards (the arrays it gave out
  // stay readable but are views of memory the next step overwrites).
  py::object call(const py::object& method, const char* name, const uav::ControlView& view) {
    py::object state = py::cast(StateView{&view, {}});
    try {
      py::object result = method(state);
      state.cast<StateView&>().view = nullptr;
      return result;
    } catch (py::error_already_set& e) {
      state.cast<StateView&>().view = nullptr;
      fail(std::string(name) + "(state) at t = " + time_text(view.time_s) + " raised:\n" + python_error_text(e));
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("python controller " + names_.module + ": " + names_.class_name + "." + what);
  }

  static std::string time_text(double t) {
    std::ostringstream s;
    s << t << " s";
    return s.str();
  }
  static std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  static std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  Names names_;
  int uav_count_;
  py::object instance_, control_, channels_;
};

}  // namespace

void start_python() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;  // Someone else embeds Python in this process.
    // pybind11's own configuration (isolated from the user's site, environment variables read), with
    // two changes: no signal handlers (Ctrl-C keeps stopping the run as without Python) and a fixed hash
    // seed, so that str hashes (set iteration order) repeat from run to run: PYTHONHASHSEED, 0 unless set
    // ("random": randomised, as Python's default).
    PyConfig config;
    PyConfig_InitIsolatedConfig(&config);
    config.isolated = 0;
    config.use_environment = 1;
    config.install_signal_handlers = 0;
    const char* seed = std::getenv("PYTHONHASHSEED");
    if (seed == nullptr || std::string(seed) != "random") {
      config.use_hash_seed = 1;
      config.hash_seed = seed ? std::strtoul(seed, nullptr, 10) : 0UL;
    }
    // Leaked on purpose: the interpreter lives until the process ends and is never finalised (numpy cannot
    // be initialised twice in one process).
    static py::scoped_interpreter* interpreter =
        new py::scoped_interpreter(&config, 0, nullptr, /*add_program_dir_to_path=*/false);
    (void)interpreter;
    py::module_::import("_uavcosim");  // The State class.
    // Release the GIL: every call takes it (py::gil_scoped_acquire), from whichever thread it runs on.
    static py::gil_scoped_release* released = new py::gil_scoped_release();
    (void)released;
  });
}

const uav::ControllerInfo* python_controller_info() { return uav::find_controller("python"); }

UAVCOSIM_REGISTER_CONTROLLER("python", PythonController);

}  // namespace cosim
