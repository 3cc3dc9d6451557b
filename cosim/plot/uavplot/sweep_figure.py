"""The sweep figure: the three panels of the paper's Fig. 5 (served fraction, mean rate, satisfied
fraction, per class) against one axis of the sweep, one line per value of a second axis, with 95 %
confidence bands (mean ± ci95 of sweep.csv, Student's t over the seeds).

Which axes: --x defaults to the first axis of plan.json whose values are all numbers (else the first
axis, drawn as categories), --by to the next axis that varies independently of x (a key of the same
[axes.<group>], or any axis of a zip sweep, advances with x and is no second axis). Every further axis
that varies on its own gets one figure per combination of its values (sweep-<key>-<value>...png):
each figure then holds the points that share those values, so no two points are drawn as one.
"""

import math
import os
import re

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D

from . import style
from .outputs import PlotError

PANELS = (("served_frac", "served fraction", True),
          ("mean_rate_mbps", "mean rate [Mbps]", False),
          ("satisfied_frac", "satisfied fraction\n(fulfilled requirement)", True))
CLASS_STYLES = {"premium": {"ls": "-", "marker": "o"}, "regular": {"ls": (0, (4, 2)), "marker": "s"}}
MAX_FIGURES = 64


def _number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _is_numeric(rows, key):
    return all(_number(r[key]) is not None for r in rows)


def _determined(rows, keys, key):
    """True when the values of `keys` fix the value of `key` at every point (a group, or zip)."""
    seen = {}
    for r in rows:
        if seen.setdefault(tuple(r[k] for k in keys), r[key]) != r[key]:
            return False
    return True


def _ordered_values(rows, key):
    """The axis's values in plan order, or in numeric order when they are numbers."""
    values = list(dict.fromkeys(r[key] for r in rows))
    if all(_number(v) is not None for v in values):
        values.sort(key=_number)
    return values


def choose_axes(sweep, x_key, by_key):
    """(x, by or None, further independent axes) after checking the requested keys."""
    keys, rows = sweep.axis_keys, sweep.rows
    if not keys:
        raise PlotError(f"{sweep.folder}: the sweep has no axes (only repetitions): nothing to plot against")
    for option, key in (("--x", x_key), ("--by", by_key)):
        if key not in (None, "none") and key not in keys:
            raise PlotError(f"{option} {key}: not an axis of this sweep (its axes: {', '.join(keys)})")
    if x_key == "none":
        raise PlotError("--x none: the sweep figure needs an axis to plot against")
    if x_key is None:
        x_key = next((k for k in keys if _is_numeric(rows, k)), keys[0])
    if by_key is None:
        by_key = next((k for k in keys if k != x_key and not _determined(rows, [x_key], k)), None)
    elif by_key == "none":
        by_key = None
    elif by_key == x_key:
        raise PlotError(f"--by {by_key}: the same axis as --x")
    fixed = [x_key] + ([by_key] if by_key else [])
    further = []
    for k in keys:
        if k not in fixed and not _determined(rows, fixed + further, k):
            further.append(k)
    return x_key, by_key, further


def _file_name(further, values):
    if not further:
        return "sweep"
    parts = [f"{k}-{v}" for k, v in zip(further, values)]
    return "sweep-" + re.sub(r"[^A-Za-z0-9._=-]+", "_", "-".join(parts)).strip("_")


def _points(rows, x_key, x_values, numeric_x, column):
    """x positions and the column's mean and ci95 at each; NaN where no run has a value."""
    index = {v: i for i, v in enumerate(x_values)}
    xs, means, cis = [], [], []
    for r in sorted(rows, key=lambda r: index[r[x_key]]):
        xs.append(_number(r[x_key]) if numeric_x else index[r[x_key]])
        mean = _number(r.get(f"{column}_mean", ""))
        ci = _number(r.get(f"{column}_ci95", ""))
        means.append(np.nan if mean is None else mean)
        cis.append(0.0 if ci is None else ci)
    return np.array(xs, dtype=float), np.array(means), np.array(cis)


def _draw(sweep, rows, x_key, by_key, window, title_extra):
    prefix = "converged_" if window == "converged" else ""
    numeric_x = _is_numeric(rows, x_key)
    x_values = _ordered_values(sweep.rows, x_key)
    by_values = _ordered_values(rows, by_key) if by_key else [None]
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.2), layout="constrained")
    left_out = []
    for by_index, by_value in enumerate(by_values):
        series = [r for r in rows if by_key is None or r[by_key] == by_value]
        colour = style.series_colour(by_index)
        for (metric, label, is_fraction), ax in zip(PANELS, axes):
            for cls in style.CLASSES:
                column = f"{prefix}{cls}_{metric}"
                x, mean, ci = _points(series, x_key, x_values, numeric_x, column)
                missing = np.isnan(mean)
                for xi in x[missing]:
                    left_out.append((cls, metric, by_value, x_values[int(xi)] if not numeric_x else f"{xi:g}"))
                # NaN leaves a gap: a point whose runs failed (no mean) is not drawn, least of all as 0.
                ax.fill_between(x, mean - ci, mean + ci, color=colour, alpha=0.15, lw=0)
                ax.plot(x, mean, color=colour, lw=1.3, ms=4.5, **CLASS_STYLES[cls])
    # Limits after every line is drawn: a fixed limit would stop the autoscaling at the first series.
    for (metric, label, is_fraction), ax in zip(PANELS, axes):
        ax.set_ylabel(label)
        ax.set_xlabel(x_key)
        if is_fraction:
            ax.set_ylim(-0.03, 1.03)
        else:
            ax.set_ylim(bottom=0.0)
        if not numeric_x:
            ax.set_xticks(range(len(x_values)), x_values, rotation=20 if len(x_values) > 4 else 0)
        elif len(x_values) <= 12:
            ax.set_xticks([_number(v) for v in x_values])
    handles = [Line2D([], [], color="black", lw=1.3, ms=4.5, label=cls, **CLASS_STYLES[cls]) for cls in style.CLASSES]
    if by_key:
        handles += [Line2D([], [], color=style.series_colour(i), lw=4, alpha=0.8, label=f"{by_key} = {v}")
                    for i, v in enumerate(by_values)]
    # Beside the panels, where it covers no point.
    axes[-1].legend(handles=handles, loc="center left", bbox_to_anchor=(1.02, 0.5), frameon=False)
    # Seeds behind a point: its runs with a value (a point left out has none and is not counted).
    n_values = sorted({int(n) for r in rows for n in [_number(r.get(f"{prefix}premium_served_frac_n", ""))]
                       if n is not None and n > 0})
    n_text = (f"{n_values[0]}" if len(n_values) == 1 else f"{n_values[0]}-{n_values[-1]}") if n_values else "0"
    window_text = (f"converged window ({sweep.converged_window_text()})" if window == "converged"
                   else "whole run (time-averaged)")
    title = (f"{sweep.name()}: {window_text}; mean and 95 % confidence interval (Student's t) over "
             f"{n_text} seeds per point")
    if title_extra:
        title += f"\n{title_extra}"
    if left_out:
        points = len({(by_value, x_value) for _, _, by_value, x_value in left_out})
        title += (f"\n{points} point{'s' if points > 1 else ''} without a value for some curve left out "
                  "(their runs failed, or the class had no users)")
    fig.suptitle(title, fontsize=9.5)
    return fig, left_out


def _join_axes(sweep, joined):
    """`--by a+b`: one line per combination of the axes a and b (e.g. the controller of a group that sets
    control.mode and control.reading together), as an axis `a+b` whose values read "va / vb"."""
    parts = joined.split("+")
    missing = [k for k in parts if k not in sweep.axis_keys]
    if missing:
        raise PlotError(f"--by {joined}: {', '.join(missing)} not an axis of this sweep (its axes: "
                        f"{', '.join(sweep.axis_keys)})")
    for r in sweep.rows:
        r[joined] = " / ".join(r[k] for k in parts)
    sweep.axis_keys = [k for k in sweep.axis_keys if k not in parts] + [joined]


def plot_sweep(sweep, figures_dir, x_key=None, by_key=None, window="converged"):
    """sweep.png/svg, or one sweep-<combination>.png/svg per combination of the further axes. Returns
    the paths written, the axes chosen (x, by, further) and one line per point left out."""
    if by_key and "+" in by_key:
        _join_axes(sweep, by_key)
    x_key, by_key, further = choose_axes(sweep, x_key, by_key)
    combinations = list(dict.fromkeys(tuple(r[k] for k in further) for r in sweep.rows))
    if len(combinations) > MAX_FIGURES:
        raise PlotError(f"{len(combinations)} combinations of the further axes {', '.join(further)}: more than "
                        f"{MAX_FIGURES} figures; choose --x and --by among them")
    # Every earlier sweep figure goes, those of other --x/--by choices too: figures/ holds this plot's.
    style.remove_earlier(figures_dir, [n for n in sorted(os.listdir(figures_dir))
                                       if re.fullmatch(r"sweep(-.*)?\.(png|svg)", n)])
    written, notes, names = [], [], set()
    for values in combinations:
        rows = [r for r in sweep.rows if tuple(r[k] for k in further) == values]
        extra = ", ".join(f"{k} = {v}" for k, v in zip(further, values))
        fig, left_out = _draw(sweep, rows, x_key, by_key, window, extra)
        name = _file_name(further, values)
        while name in names:
            name += "_"
        names.add(name)
        written += style.save(fig, figures_dir, name)
        curves_of = {}
        for cls, metric, by_value, x_value in left_out:
            curves_of.setdefault((x_value, by_value), []).append(f"{cls} {metric}")
        for (x_value, by_value), curves in curves_of.items():
            where = f"{x_key} = {x_value}" + (f", {by_key} = {by_value}" if by_key else "") + (f", {extra}" if extra else "")
            which = "every curve" if len(curves) == len(PANELS) * len(style.CLASSES) else ", ".join(curves)
            notes.append(f"{name}: left out the point {where} from {which} (no complete run with a value)")
    return written, (x_key, by_key, further), notes
