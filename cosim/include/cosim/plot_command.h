#pragma once
/// @file plot_command.h
/// `uavcosim plot DIR`: figures of a run's or a sweep's recorded outputs into DIR/figures/ (or --out)
/// (docs/figures.md). The figures are drawn by a Python script (cosim/plot/uavcosim_plot.py, matplotlib
/// and SUMO's sumolib); this side finds the interpreter and the script, runs it, and passes on its exit
/// status. main.cpp only parses the command line and calls plot_command.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim {

struct PlotCommand {
  std::filesystem::path dir;       ///< A run's folder (complete summary.json) or a sweep's (plan.json, sweep.csv).
  bool animate = false;            ///< Run: also the map over time (map.mp4, or map.gif without ffmpeg).
  std::vector<double> times_s;     ///< Run: the map's panels [s]; empty = first, middle and last recorded time.
  std::string x_key;               ///< Sweep: the axis along x; "" = the first numeric axis.
  std::string by_key;              ///< Sweep: one line per value of this axis; "" = the next axis, "none" = none.
  std::string window;              ///< Sweep: "converged" (default when "") or "whole".
  std::filesystem::path out_dir;   ///< Where the figures go; empty = DIR/figures.
};

/// Exit status of `uavcosim plot` when python3, matplotlib or the script cannot be found.
inline constexpr int kPlotMissingDependency = 3;

/// The plotting script: $UAVCOSIM_PLOT_SCRIPT when set, else the source tree's cosim/plot/uavcosim_plot.py
/// (its path compiled in by CMake).
[[nodiscard]] std::filesystem::path plot_script();

/// Runs the plotting script with the interpreter $UAVCOSIM_PYTHON, else Debian's /usr/bin/python3 (which
/// Debian's python3-matplotlib is installed for), else python3 on the PATH, and returns its exit status: 0 figures written, 1 the folder or an option cannot be plotted (its message on stderr),
/// 3 python3, matplotlib or the script is missing.
int plot_command(const PlotCommand& command);

}  // namespace cosim
