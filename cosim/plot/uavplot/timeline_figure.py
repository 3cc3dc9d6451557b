"""The timeline: per class, the mean rate against its target and the satisfied (and served) fraction at
every step of timeseries.csv, the UAVs alive, with the failure instants and the channel switches of
summary.json marked and the converged window shaded.
"""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from . import style
from .outputs import PlotError

CONVERGED_COLOUR = "#f1efe4"
SWITCH_COLOUR = "#7b3294"


def _class_series(ts, name, cls):
    """The column of a class, NaN where the class had no users: the file writes 0 there (docs/outputs.md),
    which would read as a result."""
    values = ts[name.format(cls=cls)].copy()
    values[ts[f"users_{cls}"] <= 0] = np.nan
    return values


def _other_targets(run, cls, default_mbps):
    """Targets of persons of the class other than the class default (vType qos.target_mbps), from users.csv.
    The timeline needs only timeseries.csv: a users.csv that does not read leaves these out (and the map,
    which needs it, reports it)."""
    try:
        users = run.users
    except PlotError:
        return []
    if not users["target_mbps"].size:
        return []
    mask = users["premium"] if cls == "premium" else ~users["premium"]
    targets = np.unique(users["target_mbps"][mask])
    return [float(t) for t in targets if abs(t - default_mbps) > 1e-9]


def _mark_events(axes, run, top_ax):
    summary = run.summary
    for event in summary.get("failures_fired", []):
        t = float(event["time_s"])
        for ax in axes:
            ax.axvline(t, color=style.FAILURE_COLOUR, lw=1.1, ls=(0, (5, 2)), zorder=4)
        ids = event.get("uav_ids", [])
        text = f"UAV {ids[0]} fails" if len(ids) == 1 else f"{len(ids)} UAVs fail"
        top_ax.annotate(text, (t, 1.0), xycoords=("data", "axes fraction"), xytext=(3, -3),
                        textcoords="offset points", va="top", fontsize=7.5, zorder=6)


def plot_timeline(run, figures_dir):
    """timeline.png and timeline.svg. Returns the paths written."""
    style.remove_earlier(figures_dir, ["timeline.png", "timeline.svg"])
    ts = run.timeseries
    summary, config = run.summary, run.config
    t = ts["time_s"]
    fig, axes = plt.subplots(4, 1, figsize=(11.0, 7.6), sharex=True, layout="constrained",
                             gridspec_kw={"height_ratios": [1.0, 1.0, 1.25, 0.75]})
    rate_axes = {"premium": axes[0], "regular": axes[1]}
    fraction_ax, uav_ax = axes[2], axes[3]

    converged_from_s = summary.get("converged", {}).get("from_time_s")
    if converged_from_s is not None:
        for ax in axes:
            ax.axvspan(float(converged_from_s), float(t[-1]), color=CONVERGED_COLOUR, lw=0, zorder=0)

    for cls, ax in rate_axes.items():
        colour = style.CLASS_COLOURS[cls]
        target_mbps = float(config["qos"][f"{cls}_target_mbps"])
        ax.plot(t, _class_series(ts, "mean_rate_{cls}_mbps", cls), color=colour, lw=1.2, label=f"mean rate, {cls}")
        ax.axhline(target_mbps, color=colour, lw=1.0, ls="--", label=f"target {target_mbps:g} Mbps (class default)")
        others = _other_targets(run, cls, target_mbps)
        for other in others:
            ax.axhline(other, color=colour, lw=0.8, ls=":")
        if others:
            ax.plot([], [], color=colour, lw=0.8, ls=":",
                    label="own targets of some users: " + ", ".join(f"{o:g}" for o in others) + " Mbps")
        ax.set_ylabel(f"{cls} mean\nrate [Mbps]")
        ax.set_ylim(bottom=0.0)
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)

    for cls in style.CLASSES:
        colour = style.CLASS_COLOURS[cls]
        fraction_ax.plot(t, _class_series(ts, "satisfied_frac_{cls}", cls), color=colour, lw=1.2,
                         label=f"satisfied, {cls}")
        fraction_ax.plot(t, _class_series(ts, "served_frac_{cls}", cls), color=colour, lw=0.8, ls=(0, (1, 1.5)),
                         label=f"served, {cls}")
    fraction_ax.set_ylim(-0.03, 1.03)
    fraction_ax.set_ylabel("fraction of\nthe class")
    fraction_ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)

    count = run.uav_count
    uav_ax.step(t, ts["uavs_alive"], where="post", color="black", lw=1.2)
    switches = summary.get("channel_switches", [])
    switch_t = [float(s["time_s"]) for s in switches]
    if switch_t:
        # A rug: one tick per switch decision, at the bottom of the panel.
        uav_ax.plot(switch_t, np.full(len(switch_t), 0.08), ls="", marker="|", ms=9, mew=1.0, color=SWITCH_COLOUR,
                    transform=uav_ax.get_xaxis_transform(), zorder=5)
    uav_ax.set_ylim(-0.5, count + 0.8)
    uav_ax.set_ylabel("UAVs alive")
    uav_ax.set_xlabel("time [s] (SUMO's clock)")
    if t[-1] > t[0]:  # a run of one step has no span to fit
        uav_ax.set_xlim(float(t[0]), float(t[-1]))

    _mark_events(axes, run, axes[0])
    fired = summary.get("failures_fired", [])
    handles = [Line2D([], [], color="black", lw=1.2, label=f"UAVs alive (of {count})"),
               Line2D([], [], ls="", marker="|", ms=9, mew=1.0, color=SWITCH_COLOUR,
                      label=f"channel switch ({len(switches)})"),
               Line2D([], [], color=style.FAILURE_COLOUR, lw=1.1, ls=(0, (5, 2)),
                      label=f"failure event ({len(fired)})")]
    if converged_from_s is not None:
        handles.append(Patch(color=CONVERGED_COLOUR, label=f"converged window (from t = {float(converged_from_s):.0f} s)"))
    uav_ax.legend(handles=handles, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    fig.suptitle(run.title(), fontsize=9.5)
    return style.save(fig, figures_dir, "timeline")
