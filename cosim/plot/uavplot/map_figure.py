"""The map (as the paper's Fig. 2): the street network, the crowd at chosen times, the UAVs' trajectories
and positions with their channels, failed UAVs crossed out. One panel per chosen time, all in one frame:
the crowd and the swarm over the whole run (not the whole network: a city's network is kilometres wide).
The animation (animation.py) draws the same panel at every recorded time.
"""

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from . import network, style
from .outputs import PlotError

MAX_PANELS = 12


def frame_of(run):
    """(x0, x1, y0, y1) [m]: the crowd over the whole run and the UAVs that could serve it.

    The UAVs count where they start and wherever they come within the horizontal range of the link
    budget (summary.json link_budget.range_horizontal_m, the farthest a UAV can serve a user from) of the
    crowd's extent: a UAV that flies kilometres away (as under the paper's reading) would otherwise shrink
    the crowd to a dot. Outside the frame a UAV is drawn at its edge (MapPanel.show). With no users
    recorded, the frame is every UAV position.
    """
    users, uavs = run.users, run.uavs
    ux, uy = uavs["x_m"], uavs["y_m"]
    if users["x_m"].size:
        range_m = float(run.summary.get("link_budget", {}).get("range_horizontal_m", 0.0))
        cx0, cx1 = users["x_m"].min() - range_m, users["x_m"].max() + range_m
        cy0, cy1 = users["y_m"].min() - range_m, users["y_m"].max() + range_m
        near = (ux >= cx0) & (ux <= cx1) & (uy >= cy0) & (uy <= cy1)
        # Failed UAVs stay where they failed: their crosses are in the frame too.
        failed = ~uavs["alive"][-1]
        x = np.concatenate((users["x_m"], ux[0], ux[near], ux[-1][failed]))
        y = np.concatenate((users["y_m"], uy[0], uy[near], uy[-1][failed]))
    else:
        x, y = ux.ravel(), uy.ravel()
    x0, x1, y0, y1 = float(x.min()), float(x.max()), float(y.min()), float(y.max())
    # A margin so that markers at the edge are whole; at least 200 m across so that one standing user
    # still shows some ground around it.
    margin_m = max(0.06 * max(x1 - x0, y1 - y0), 30.0)
    x0, x1, y0, y1 = x0 - margin_m, x1 + margin_m, y0 - margin_m, y1 + margin_m
    if x1 - x0 < 200.0:
        x0, x1 = 0.5 * (x0 + x1) - 100.0, 0.5 * (x0 + x1) + 100.0
    if y1 - y0 < 200.0:
        y0, y1 = 0.5 * (y0 + y1) - 100.0, 0.5 * (y0 + y1) + 100.0
    return x0, x1, y0, y1


def recorded_times(run):
    """The times a map can show: users.csv's, or uavs.csv's steps when users.csv has no rows."""
    users = run.users
    return users["times_s"] if users["times_s"].size else run.uavs["time_s"]


def choose_times(run, requested_s):
    """The panels' times: the recorded times nearest to the requested ones (default: start, middle, end)."""
    times = recorded_times(run)
    if requested_s is None:
        middle = times[int(np.argmin(np.abs(times - 0.5 * (times[0] + times[-1]))))]
        chosen = [times[0], middle, times[-1]]
    else:
        period_s = float(np.median(np.diff(times))) if times.size > 1 else 0.0
        chosen = []
        for t in requested_s:
            if t < times[0] - period_s - 1e-9 or t > times[-1] + period_s + 1e-9:
                raise PlotError(f"--times {t:g}: outside the recorded times, {times[0]:g} to {times[-1]:g} s")
            chosen.append(times[int(np.argmin(np.abs(times - t)))])
    unique = []
    for t in chosen:
        if not any(abs(t - u) < 1e-9 for u in unique):
            unique.append(float(t))
    if len(unique) > MAX_PANELS:
        raise PlotError(f"--times: {len(unique)} times, at most {MAX_PANELS} panels fit a map (use --animate for all)")
    return unique


def lane_polygon(shape_m, width_m):
    """A lane as a polygon of its width around its centre line, so streets are drawn to scale."""
    d = np.diff(shape_m, axis=0)
    length = np.hypot(d[:, 0], d[:, 1])
    keep = length > 1e-9
    if not keep.any():
        return None
    points = np.vstack((shape_m[:1], shape_m[1:][keep]))
    d = d[keep] / length[keep][:, None]
    normals = np.column_stack((-d[:, 1], d[:, 0]))
    # A vertex is offset along the mean of its two segments' normals, 1 / cos(half the turn) further so
    # that both sides keep the width (capped where the turn is almost a U).
    before = np.vstack((normals[:1], normals))
    after = np.vstack((normals, normals[-1:]))
    vertex_normals = before + after
    norms = np.linalg.norm(vertex_normals, axis=1)
    straight_back = norms < 1e-9
    vertex_normals[straight_back] = after[straight_back]
    norms[straight_back] = 1.0
    vertex_normals /= norms[:, None]
    cos_half = np.clip(np.einsum("ij,ij->i", vertex_normals, after), 0.25, 1.0)
    offset = vertex_normals * (0.5 * width_m / cos_half)[:, None]
    return np.vstack((points + offset, (points - offset)[::-1]))


def draw_lanes(ax, lanes):
    polygons = [p for p in (lane_polygon(s, w) for s, w in zip(lanes.shapes, lanes.widths_m)) if p is not None]
    if polygons:
        # The edge line keeps a narrow lane visible in a large frame.
        ax.add_collection(PolyCollection(polygons, facecolors=style.NETWORK_COLOUR, edgecolors=style.NETWORK_COLOUR,
                                         linewidths=0.6, zorder=1))


class MapPanel:
    """One map panel's artists, drawn once and then moved to any recorded time (show)."""

    def __init__(self, ax, run, lanes, frame):
        self.ax = ax
        self.run = run
        self.frame = frame
        x0, x1, y0, y1 = frame
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        # The aspect stays free until the layout is known (fit_frame_to_axes): then the frame is widened
        # to the panel's shape, so that the scales are equal and the panel has no blank margins.
        ax.set_xlabel("x [m] (east)")
        ax.set_ylabel("y [m] (north)")
        draw_lanes(ax, lanes)
        uavs = run.uavs
        self.tracks = [ax.plot([], [], color=style.TRAJECTORY_COLOUR, lw=0.8, alpha=0.75, zorder=2)[0]
                       for _ in range(uavs["x_m"].shape[1])]
        self.crowd = {}
        for cls in style.CLASSES:
            colour = style.CLASS_COLOURS[cls]
            self.crowd[(cls, True)] = ax.scatter([], [], s=7, c=colour, linewidths=0, zorder=3)
            self.crowd[(cls, False)] = ax.scatter([], [], s=9, facecolors="none", edgecolors=colour, linewidths=0.6,
                                                  zorder=3)
        # Not clipped: a UAV beyond the frame sits on its edge and stays whole.
        self.alive = ax.scatter([], [], s=70, marker="^", edgecolors="black", linewidths=0.7, zorder=5, clip_on=False)
        self.failed = ax.scatter([], [], s=60, marker="X", c=style.FAILURE_COLOUR, linewidths=0, zorder=5, clip_on=False)
        self.labels = [ax.annotate("", (0.0, 0.0), xytext=(5, 4), textcoords="offset points", fontsize=6.5, zorder=6,
                                   annotation_clip=True) for _ in range(uavs["x_m"].shape[1])]

    def moving_artists(self):
        """What show() changes, in drawing order (the animation redraws only these)."""
        return [*self.tracks, *self.crowd.values(), self.alive, self.failed, *self.labels, self.ax.title]

    def fit_frame_to_axes(self):
        """After a draw (the layout is then known): widens the frame in one direction to the panel's
        shape, equal scales on both axes. UAVs beyond the frame are then put on the visible edge."""
        box = self.ax.get_window_extent()
        x0, x1, y0, y1 = self.frame
        metres_per_px = max((x1 - x0) / box.width, (y1 - y0) / box.height)
        half_w, half_h = 0.5 * metres_per_px * box.width, 0.5 * metres_per_px * box.height
        cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        self.frame = (cx - half_w, cx + half_w, cy - half_h, cy + half_h)
        self.ax.set_xlim(cx - half_w, cx + half_w)
        self.ax.set_ylim(cy - half_h, cy + half_h)
        self.ax.set_aspect("equal", adjustable="box")

    def show(self, t_s):
        """Moves the panel to recorded time t_s: the crowd then, the trajectories until then, the UAVs then."""
        uavs, users = self.run.uavs, self.run.users
        k = int(np.argmin(np.abs(uavs["time_s"] - t_s)))
        x, y = uavs["x_m"], uavs["y_m"]
        for u, track in enumerate(self.tracks):
            track.set_data(x[:k + 1, u], y[:k + 1, u])
        counts = {}
        if users["times_s"].size:
            i = int(np.argmin(np.abs(users["times_s"] - t_s)))
            rows = slice(users["starts"][i], users["ends"][i])
            ux, uy = users["x_m"][rows], users["y_m"][rows]
            premium, served = users["premium"][rows], users["served"][rows]
            for (cls, is_served), artist in self.crowd.items():
                mask = (premium if cls == "premium" else ~premium) & (served if is_served else ~served)
                artist.set_offsets(np.column_stack((ux[mask], uy[mask])))
            for cls, mask in (("premium", premium), ("regular", ~premium)):
                counts[cls] = (int(mask.sum()), int((mask & served).sum()))
        alive = uavs["alive"][k]
        channel = uavs["channel"][k]
        # A UAV outside the frame is drawn on its edge, its label saying how far out it is.
        x0, x1, y0, y1 = self.frame
        inset_x, inset_y = 0.012 * (x1 - x0), 0.012 * (y1 - y0)
        px = np.clip(x[k], x0 + inset_x, x1 - inset_x)
        py = np.clip(y[k], y0 + inset_y, y1 - inset_y)
        out_m = np.hypot(x[k] - px, y[k] - py)
        self.alive.set_offsets(np.column_stack((px[alive], py[alive])))
        self.alive.set_facecolors([style.channel_colour(c) for c in channel[alive]])
        self.failed.set_offsets(np.column_stack((px[~alive], py[~alive])))
        # UAVs beyond the frame pile up where they cross its edge: one label per pile.
        piled = {}
        for u in np.flatnonzero(out_m > 1.0):
            key = (round(float(px[u]) / (6 * inset_x)), round(float(py[u]) / (6 * inset_y)))
            piled.setdefault(key, []).append(int(u))
        pile_of = {members[0]: members for members in piled.values()}
        for u, label in enumerate(self.labels):
            label.xy = (float(px[u]), float(py[u]))
            # Labels on the right half go to the left of their marker, to stay inside the panel.
            right = px[u] > 0.5 * (x0 + x1)
            upper = py[u] > 0.5 * (y0 + y1)
            label.set_horizontalalignment("right" if right else "left")
            label.set_verticalalignment("top" if upper else "bottom")
            label.set_position((-5 if right else 5, -5 if upper else 4))
            if out_m[u] <= 1.0:
                label.set_text(f"ch{channel[u]}" if alive[u] else f"UAV {u}")
            elif u in pile_of:
                members = pile_of[u]
                distances = out_m[members]
                span = _distance_text(distances.min(), distances.max())
                who = (f"ch{channel[u]}" if alive[u] else f"UAV {u}") if len(members) == 1 else f"{len(members)} UAVs"
                label.set_text(f"{who}, {span} out")
            else:
                label.set_text("")
        served = [f"{cls} {counts[cls][1] / counts[cls][0]:.0%} of {counts[cls][0]}" if counts[cls][0] else f"no {cls}"
                  for cls in style.CLASSES if cls in counts]
        self.ax.set_title(f"t = {t_s:g} s, {int(alive.sum())} of {alive.size} UAVs alive\n"
                          + ("served: " + ", ".join(served) if served else "no users recorded"))


def _distance_text(low_m, high_m):
    """'850 m', '1.2 km' or a range of them, '0.9-1.4 km'."""
    if high_m < 1000.0:
        low, high, unit = f"{low_m:.0f}", f"{high_m:.0f}", "m"
    else:
        low, high, unit = f"{low_m / 1000.0:.1f}", f"{high_m / 1000.0:.1f}", "km"
    return f"{low} {unit}" if low == high else f"{low}-{high} {unit}"


def legend_handles(run, beyond_frame):
    handles = []
    for cls in style.CLASSES:
        colour = style.CLASS_COLOURS[cls]
        handles.append(Line2D([], [], ls="", marker="o", ms=4, color=colour, label=f"{cls} user, served"))
        handles.append(Line2D([], [], ls="", marker="o", ms=4.5, mfc="none", mec=colour, mew=0.8,
                              label=f"{cls} user, unserved"))
    handles.append(Line2D([], [], ls="", marker="^", ms=8, mfc=style.channel_colour(1), mec="black",
                          label="UAV: colour and label give its channel"))
    handles.append(Line2D([], [], ls="", marker="X", ms=8, color=style.FAILURE_COLOUR, mew=0,
                          label="failed UAV (labelled with its id)"))
    if beyond_frame:
        handles.append(Line2D([], [], ls="", marker="", label="beyond the frame: at its edge, \"… out\""))
    handles.append(Line2D([], [], color=style.TRAJECTORY_COLOUR, lw=0.8, label="UAV trajectory from the start"))
    if not run.static_users:
        handles.append(Patch(color=style.NETWORK_COLOUR, label="street lanes (to scale)"))
    return handles


def grid_shape(n, panel_aspect):
    """Columns and rows for n panels of width/height panel_aspect: a row or a column for up to three
    (whichever is closer to a wide page, 2.2:1), else the grid closest to it."""
    candidates = [(n, 1), (1, n)] if n <= 3 else [(c, math.ceil(n / c)) for c in range(1, n + 1)]
    return min(candidates, key=lambda cr: abs(math.log(cr[0] * panel_aspect / cr[1] / 2.2)))


def make_figure(run, lanes, frame, n_panels, figure_width_in=None):
    """A figure with n_panels map axes and a legend row below them."""
    x0, x1, y0, y1 = frame
    aspect = (x1 - x0) / (y1 - y0)
    ncols, nrows = grid_shape(n_panels, aspect)
    width_in = figure_width_in or (min(15.0, 5.2 * ncols) if ncols > 1 else 9.0)
    # The axes are narrower than their share of the width by the y labels (~0.8 in), and taller by the
    # two-line title and the x label (~0.8 in).
    panel_height_in = min((width_in / ncols - 0.8) / aspect + 0.8, 7.5)
    # A legend wider than the figure would squeeze the panels: as many columns as fit, ~2.4 in each.
    uavs = run.uavs
    beyond_frame = bool(np.any((uavs["x_m"] < x0) | (uavs["x_m"] > x1) | (uavs["y_m"] < y0) | (uavs["y_m"] > y1)))
    handles = legend_handles(run, beyond_frame)
    legend_columns = max(2, int(width_in / 2.4))
    legend_in = 0.2 * math.ceil(len(handles) / legend_columns) + 0.15
    fig = plt.figure(figsize=(width_in, nrows * panel_height_in + legend_in + 0.35), layout="constrained")
    grid = fig.add_gridspec(nrows + 1, ncols, height_ratios=[panel_height_in] * nrows + [legend_in])
    axes = [fig.add_subplot(grid[i // ncols, i % ncols]) for i in range(n_panels)]
    legend_ax = fig.add_subplot(grid[nrows, :])
    legend_ax.axis("off")
    legend_ax.legend(handles=handles, loc="center", ncol=legend_columns, frameon=False)
    title = run.title()
    if lanes.note:
        title += f" ({lanes.note})"
    fig.suptitle(title, fontsize=9.5)
    return fig, [MapPanel(ax, run, lanes, frame) for ax in axes]


def plot_map(run, figures_dir, times_s=None):
    """map.png and map.svg. Returns the paths written and the panels' times [s]."""
    style.remove_earlier(figures_dir, ["map.png", "map.svg"])
    chosen = choose_times(run, times_s)
    frame = frame_of(run)
    lanes = network.lanes_in_frame(run, frame)
    fig, panels = make_figure(run, lanes, frame, len(chosen))
    for panel, t_s in zip(panels, chosen):
        panel.show(t_s)
    # The layout (and so each panel's limits) is known after a draw; the UAVs beyond the frame are then
    # moved to its visible edge. Their labels change, the titles do not, so the layout stays.
    fig.canvas.draw()
    for panel, t_s in zip(panels, chosen):
        panel.fit_frame_to_axes()
        panel.show(t_s)
    return style.save(fig, figures_dir, "map"), chosen
