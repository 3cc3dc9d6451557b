#!/usr/bin/env python3
"""uavcosim plot DIR: figures of a run's or a sweep's recorded outputs, into DIR/figures/ (or --out).

`uavcosim plot` runs this script (docs/figures.md); it also runs alone, with the same options:
    python3 cosim/plot/uavcosim_plot.py out/parade [--animate] [--times 0,150,300]
    python3 cosim/plot/uavcosim_plot.py out/fig5 [--x uav.count] [--by control.reading] [--window whole]
    python3 cosim/plot/uavcosim_plot.py /read-only/run --out figures/run

A run's folder gets timeline.png/svg and map.png/svg (and map.mp4, or map.gif without ffmpeg, with
--animate); a sweep's folder gets sweep.png/svg (one per combination of further axes). Only the
recorded files are read; nothing is run again.

Exit status: 0 written, 1 the folder or an option cannot be plotted, or the figures' folder cannot be
written (one line on stderr), 2 a bad command line, 3 matplotlib or numpy cannot be imported.
"""

import argparse
import importlib
import os
import sys
import tempfile
import time

EXIT_ERROR = 1
EXIT_MISSING_DEPENDENCY = 3
DEBIAN_PYTHON = "/usr/bin/python3"


def import_plotting_or_exit():
    """Imports matplotlib and numpy, or exits 3 saying what to install.

    Debian's python3-matplotlib is installed for Debian's /usr/bin/python3; a python3 found first on
    the PATH (pyenv, a virtualenv) may not see it, so such an interpreter hands over to Debian's once.
    """
    try:
        for module in ("matplotlib", "numpy"):
            importlib.import_module(module)
        return
    except ImportError as e:
        missing = e.name or str(e)
    here = os.path.realpath(sys.executable or "")
    if (os.environ.get("UAVCOSIM_PLOT_REEXEC") is None and os.path.exists(DEBIAN_PYTHON)
            and here != os.path.realpath(DEBIAN_PYTHON)):
        os.environ["UAVCOSIM_PLOT_REEXEC"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    print(f"uavcosim plot: error: {sys.executable} cannot import {missing}: install Debian's python3-matplotlib "
          "(scripts/setup.sh installs it)", file=sys.stderr)
    sys.exit(EXIT_MISSING_DEPENDENCY)


def check_writable(figures_dir, given):
    """Creates figures_dir and writes a probe file in it, or raises PlotError naming the folder.

    Checked before anything is drawn: a read-only run folder would otherwise end in a traceback from
    deep inside matplotlib. As root, permission bits do not stop a write, so only a real write tells.
    """
    try:
        os.makedirs(figures_dir, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=figures_dir, prefix=".write-test-"):
            pass
    except OSError as e:
        hint = "" if given else " (give another folder with --out DIR)"
        raise outputs_error(f"cannot write the figures to {figures_dir}: {e.strerror or e}{hint}") from None


def outputs_error(message):
    from uavplot import outputs  # noqa: PLC0415  (imported after the dependency check)
    return outputs.PlotError(message)


def parse_times(text):
    try:
        return [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of times in seconds") from None


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="uavcosim plot", description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="a run's folder (summary.json complete) or a sweep's (plan.json, sweep.csv)")
    parser.add_argument("--animate", action="store_true", help="run: also the map over time (map.mp4, or map.gif)")
    parser.add_argument("--times", type=parse_times, help="run: the map's panels, e.g. 0,150,300 [s] "
                        "(nearest recorded times; default the first, middle and last)")
    parser.add_argument("--x", dest="x_key", help="sweep: the axis along x (default the first numeric axis)")
    parser.add_argument("--by", dest="by_key", help="sweep: one line per value of this axis (default the next "
                        "axis; 'none' for one line per class)")
    parser.add_argument("--window", choices=("converged", "whole"), help="sweep: the converged window's "
                        "columns (default) or the whole run's")
    parser.add_argument("--out", dest="out_dir", help="the folder for the figures (created; default DIR/figures): "
                        "for a run or sweep folder you cannot write to")
    return parser.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    import_plotting_or_exit()
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from uavplot import outputs, style  # noqa: PLC0415  (after the dependency check)

    started = time.perf_counter()
    folder = os.path.normpath(args.dir)
    try:
        kind = outputs.classify(folder)
        if kind == "run" and (args.x_key or args.by_key or args.window):
            raise outputs.PlotError(f"{folder} is a run: --x, --by and --window apply to a sweep's folder")
        if kind == "sweep" and (args.times or args.animate):
            raise outputs.PlotError(f"{folder} is a sweep: --times and --animate apply to a run's folder "
                                    f"(plot one of its runs: uavcosim plot {os.path.join(folder, 'runs', '<id>')})")
        style.configure()
        figures_dir = os.path.normpath(args.out_dir) if args.out_dir else os.path.join(folder, "figures")
        check_writable(figures_dir, given=bool(args.out_dir))
        written = []
        if kind == "run":
            from uavplot import map_figure, timeline_figure  # noqa: PLC0415
            run = outputs.Run(folder)
            written += timeline_figure.plot_timeline(run, figures_dir)
            paths, times_s = map_figure.plot_map(run, figures_dir, args.times)
            written += paths
            print(f"uavcosim plot: {folder}: run, map at t = " + ", ".join(f"{t:g}" for t in times_s) + " s")
            if args.animate:
                from uavplot import animation  # noqa: PLC0415
                animation_started = time.perf_counter()
                path, frames = animation.animate(run, figures_dir)
                written.append(path)
                print(f"uavcosim plot: animation: {frames} frames at {animation.FRAMES_PER_S} frames/s in "
                      f"{time.perf_counter() - animation_started:.1f} s -> {path}")
        else:
            from uavplot import sweep_figure  # noqa: PLC0415
            sweep = outputs.Sweep(folder)
            paths, (x_key, by_key, further), notes = sweep_figure.plot_sweep(
                sweep, figures_dir, args.x_key, args.by_key, args.window or "converged")
            written += paths
            print(f"uavcosim plot: {folder}: sweep, x = {x_key}, by = {by_key or 'none'}"
                  + (f", one figure per {', '.join(further)}" if further else "")
                  + f", {args.window or 'converged'} window")
            for note in notes:
                print(f"uavcosim plot: {note}")
    except outputs.PlotError as e:
        print(f"uavcosim plot: error: {e}", file=sys.stderr)
        return EXIT_ERROR
    except OSError as e:
        # A file that cannot be read or written midway (a full disk): one line, not a traceback.
        print(f"uavcosim plot: error: {e.filename or folder}: {e.strerror or e}", file=sys.stderr)
        return EXIT_ERROR
    for path in written:
        print(f"uavcosim plot: wrote {path}")
    print(f"uavcosim plot: {len(written)} files in {time.perf_counter() - started:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
