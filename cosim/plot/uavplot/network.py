"""The street network under a run's crowd, read with SUMO's own sumolib from the run's .sumocfg.

The .sumocfg is summary.json's config.sumo.config (an absolute path); its net-file is relative to it.
A run with fixed users (users.source = "static") has no network. A network that cannot be found (the
run's folder was moved to a machine without the scenario) is left out with a warning rather than
failing the figure: the crowd and the swarm are still what was recorded.
"""

import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np


def _import_sumolib():
    tools = os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools")
    if tools not in sys.path:
        sys.path.append(tools)
    try:
        import sumolib  # noqa: PLC0415  (only where a network is drawn)
    except ImportError:
        return None
    return sumolib


def net_file_of(sumocfg):
    """The network file the .sumocfg names, or None."""
    try:
        root = ElementTree.parse(sumocfg).getroot()
    except (OSError, ElementTree.ParseError):
        return None
    element = root.find(".//net-file")
    if element is None or not element.get("value"):
        return None
    return os.path.normpath(os.path.join(os.path.dirname(sumocfg), element.get("value")))


class Lanes:
    """The lanes of the network inside a frame: their centre lines [m] and widths [m]."""

    def __init__(self, shapes, widths_m, note=""):
        self.shapes = shapes
        self.widths_m = widths_m
        self.note = note  # why there is no network, for the figure's caption ("" when there is one)


def lanes_in_frame(run, frame):
    """The network's lanes that overlap frame = (x0, x1, y0, y1) [m], or Lanes with a note why none."""
    if run.static_users:
        return Lanes([], [], "fixed users: no street network")
    sumocfg = run.config.get("sumo", {}).get("config", "")
    net_file = net_file_of(sumocfg) if sumocfg else None
    if net_file is None or not os.path.exists(net_file):
        print(f"uavcosim plot: warning: no street network drawn: cannot find the net-file of {sumocfg or '(none)'}",
              file=sys.stderr)
        return Lanes([], [], "street network not found")
    sumolib = _import_sumolib()
    if sumolib is None:
        print("uavcosim plot: warning: no street network drawn: cannot import sumolib (Debian's sumo-tools; "
              "set SUMO_HOME if SUMO lives elsewhere than /usr/share/sumo)", file=sys.stderr)
        return Lanes([], [], "street network not drawn (no sumolib)")
    # Connections and right-of-way are not drawn: skipping them halves the time to read a city network.
    net = sumolib.net.readNet(net_file, withConnections=False, withFoes=False)
    x0, x1, y0, y1 = frame
    shapes, widths_m = [], []
    for edge in net.getEdges():
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=float)
            if shape.ndim != 2 or shape.shape[0] < 2:
                continue
            if shape[:, 0].max() < x0 or shape[:, 0].min() > x1 or shape[:, 1].max() < y0 or shape[:, 1].min() > y1:
                continue
            shapes.append(shape[:, :2])
            widths_m.append(float(lane.getWidth()))
    return Lanes(shapes, widths_m)
