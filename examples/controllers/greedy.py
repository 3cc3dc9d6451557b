"""examples/controllers/greedy.py: the greedy controller of greedy.cpp, in Python.

Selected by a scenario with (examples/controllers/greedy-python.toml):

    [control]
    mode = "python"
    [control.python]
    module = "greedy.py"              # relative to the scenario file
    class_name = "Controller"         # the default
    [control.python.params]
    speed_mps = 10.0                  # the C++ version's [control.greedy] keys, same meaning and range
    gain_per_s = 1.0

The rule (see greedy.cpp for the why): a UAV serving somebody flies toward the centroid of its users; an
idle UAV flies toward the centroid of the densest grid cell (side R/sqrt(2), R = sqrt(r^2 - H^2)) of
unsatisfied users it may serve (premium on any channel, regular only on channel 0), idle UAVs taking
distinct cells in UAV index order; u = k (v_des - v), v_des = (k/4)(target - p) capped at speed_mps.

Every sum is taken in user index order (np.bincount accumulates in input order) and every product in the
C++ version's order, so that both give the same numbers: a test compares their uavs.csv.
"""

import math

import numpy as np


def _real(params, key, default, low, high):
    """A key of [control.python.params], checked as greedy.cpp's declaration checks it: (low, high]."""
    value = params.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"[control.python.params] {key} = {value!r}: must be a number")
    value = float(value)
    if not (low < value <= high):
        raise ValueError(f"[control.python.params] {key} = {value!r}: must be in ({low}, {high}]")
    return value


class Controller:
    def __init__(self, params, fleet):
        # Raising here stops the run before it starts stepping, with this message.
        unknown = set(params) - {"speed_mps", "gain_per_s"}
        if unknown:
            raise ValueError(f"[control.python.params] unknown keys {sorted(unknown)}: known are speed_mps, gain_per_s")
        self.speed_mps = _real(params, "speed_mps", 10.0, 0.0, 100.0)
        self.gain_per_s = _real(params, "gain_per_s", 1.0, 0.0, 20.0)
        r, h = fleet["comm_range_m"], fleet["altitude_m"]
        # The same expression as greedy.cpp: sqrt(r*r - h*h) / sqrt(2).
        self.side_m = math.sqrt(r * r - h * h) / math.sqrt(2.0)

    def _rank_cells(self, state, premium_only):
        """The occupied cells of unsatisfied users, densest first, ties by lowest user index:
        (keys (c, 2), centroids (c, 2))."""
        wanted = state.user_rate_mbps < state.user_target_mbps  # unsatisfied (rates.h: satisfied = rate >= target)
        if premium_only:
            wanted &= state.user_premium
        idx = np.flatnonzero(wanted)
        if idx.size == 0:
            return np.empty((0, 2), np.int64), np.empty((0, 2))
        pos = state.user_position_m[idx]
        keys = np.floor(pos / self.side_m).astype(np.int64)
        cells, first, inverse, count = np.unique(keys, axis=0, return_index=True, return_inverse=True,
                                                 return_counts=True)
        inverse = inverse.reshape(-1)
        sum_x = np.bincount(inverse, weights=pos[:, 0], minlength=len(cells))
        sum_y = np.bincount(inverse, weights=pos[:, 1], minlength=len(cells))
        # `first` indexes idx, which is increasing: the lower it is, the lower the user index.
        order = np.lexsort((first, -count))
        centroids = np.stack([sum_x[order] / count[order], sum_y[order] / count[order]], axis=1)
        return cells[order], centroids

    def control(self, state):
        n = len(state.uav_alive)
        served_by = state.user_uav
        served_mask = served_by >= 0
        # Served centroids, summed in user index order like greedy.cpp.
        sum_x = np.bincount(served_by[served_mask], weights=state.user_position_m[served_mask, 0], minlength=n)
        sum_y = np.bincount(served_by[served_mask], weights=state.user_position_m[served_mask, 1], minlength=n)
        served = np.bincount(served_by[served_mask], minlength=n)

        ranked = [None, None]
        taken = set()
        u = np.zeros((n, 2))
        k = self.gain_per_s
        k4 = k / 4.0
        for i in range(n):
            if not state.uav_alive[i]:
                continue
            target = None
            if served[i] > 0:
                target = (sum_x[i] / served[i], sum_y[i] / served[i])
            else:
                which = 0 if state.uav_channel[i] == 0 else 1
                if ranked[which] is None:
                    ranked[which] = self._rank_cells(state, premium_only=which == 1)
                cells, centroids = ranked[which]
                if len(cells):
                    pick = 0
                    for c in range(len(cells)):
                        if (cells[c, 0], cells[c, 1]) not in taken:
                            pick = c
                            break
                    taken.add((cells[pick, 0], cells[pick, 1]))
                    target = (centroids[pick, 0], centroids[pick, 1])
            vx = vy = 0.0
            px, py = state.uav_position_m[i]
            if target is not None:
                vx = (float(target[0]) - float(px)) * k4
                vy = (float(target[1]) - float(py)) * k4
                speed = math.sqrt(vx * vx + vy * vy)
                if speed > self.speed_mps:
                    f = self.speed_mps / speed
                    vx = vx * f
                    vy = vy * f
            wx, wy = state.uav_velocity_mps[i]
            u[i, 0] = k * (vx - float(wx))
            u[i, 1] = k * (vy - float(wy))
        return u
