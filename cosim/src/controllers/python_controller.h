#pragma once
/// @file python_controller.h
/// The "python" controller: a class in a Python module flies the swarm (docs/controllers.md).
///
///     [control]
///     mode = "python"
///     [control.python]
///     module = "my_controller.py"   # relative to the scenario file
///     class_name = "Controller"     # the default
///     [control.python.params]       # any table: handed to the constructor as a dict
///
/// The module's class: `__init__(self, params: dict, fleet: dict)`, `control(self, state) -> ndarray`
/// (float64, shape (UAVs, 2), each UAV's whole control input [m/s²]) and optionally
/// `channels(self, state) -> ndarray` (integers, shape (UAVs,)). `state` exposes read-only numpy views
/// of the frozen step (controller.h: ControlView) by attribute.
///
/// The interpreter (pybind11 embedding) starts on first use and lives until the process ends; it is
/// never finalised (numpy cannot be initialised twice in one process). Its GIL is released between
/// calls, so any thread may call a Python controller. The controller registers itself when the program
/// starts (python_controller.cpp is compiled into an OBJECT library linked into the executable).

#include "uav/controller_registry.h"

namespace cosim {

/// Starts the embedded interpreter once per process (thread-safe; later calls do nothing), with the hash
/// seed PYTHONHASHSEED (0 unless set), so that str hashes and set orders repeat from run to run.
void start_python();

/// The registration of "python" (also done by the static registration in python_controller.cpp; this
/// returns its info so a caller can refer to the object file explicitly).
const uav::ControllerInfo* python_controller_info();

}  // namespace cosim
