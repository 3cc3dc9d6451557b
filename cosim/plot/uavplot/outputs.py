"""Reading a run's or a sweep's recorded outputs, and checking that they are complete.

A run's folder is complete exactly when its summary.json says "status": "complete" (docs/outputs.md);
a sweep's folder has plan.json and, once collected, sweep.csv (docs/sweeps.md). Anything else is
refused with one line naming the folder and what is missing.

users.csv of a 300 s, 600-person run has ~130k rows: numpy's loadtxt (C code since numpy 1.23) reads
the columns a figure needs in ~0.15 s, where the csv module takes ~1 s (no pandas: Debian's
python3-pandas is not a dependency).
"""

import csv
import json
import os
import warnings

import numpy as np


class PlotError(Exception):
    """A folder or an option that cannot be plotted: reported as one line, exit status 1."""


def _read_json(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise PlotError(f"{path}: {what} does not read as JSON ({e})") from None
    except OSError as e:
        raise PlotError(f"{path}: cannot read {what} ({e.strerror})") from None


def classify(folder):
    """'run' or 'sweep', or PlotError saying why the folder is neither."""
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise PlotError(f"{folder} is a file, not a run's or a sweep's folder (give the folder that holds "
                        "summary.json, or plan.json and sweep.csv)")
    if not os.path.isdir(folder):
        raise PlotError(f"{folder}: no such folder")
    if os.path.isfile(os.path.join(folder, "plan.json")):
        if not os.path.isfile(os.path.join(folder, "sweep.csv")):
            raise PlotError(f"{folder}: a sweep folder without sweep.csv (its runs are not collected yet): "
                            f"run `uavcosim collect {folder}` first")
        return "sweep"
    summary_path = os.path.join(folder, "summary.json")
    if not os.path.isfile(summary_path):
        partial = sorted(n for n in os.listdir(folder) if n.endswith(".csv.partial"))
        if partial:
            raise PlotError(f"{folder}: not a complete run: no summary.json, only {', '.join(partial)} "
                            "(the run is still going, was killed, or could not write)")
        raise PlotError(f"{folder}: neither a run (no summary.json) nor a sweep (no plan.json and sweep.csv)")
    summary = _read_json(summary_path, "summary.json")
    status = summary.get("status")
    if status != "complete":
        error = summary.get("error")
        raise PlotError(f"{folder}: not a complete run: summary.json says status \"{status}\""
                        + (f" ({error})" if error else "") + "; only a complete run's outputs are plotted")
    missing = [n for n in ("timeseries.csv", "uavs.csv", "users.csv") if not os.path.isfile(os.path.join(folder, n))]
    if missing:
        raise PlotError(f"{folder}: summary.json says complete but {', '.join(missing)} "
                        f"{'is' if len(missing) == 1 else 'are'} missing")
    return "run"


def _loadtxt(path, columns, dtype):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # "input contained no data": read_table checks for rows itself
            return np.loadtxt(path, delimiter=",", skiprows=1, usecols=columns, dtype=dtype, ndmin=2,
                              comments=None, quotechar='"', encoding="utf-8")
    except ValueError as e:
        raise PlotError(f"{path}: {e} (a damaged file?)") from None


def read_table(path, numbers=(), texts=(), optional_numbers=()):
    """The named columns of a CSV file as numpy arrays: `numbers` as floats, `texts` as strings, and
    `optional_numbers` as floats with NaN for an empty field (where the format allows one)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            header = next(csv.reader([f.readline()]), None)
            has_rows = bool(f.readline().strip())
    except OSError as e:
        raise PlotError(f"{path}: cannot read ({e.strerror})") from None
    if not header:
        raise PlotError(f"{path}: empty (not even a header)")
    index = {name: i for i, name in enumerate(header)}
    for name in (*numbers, *texts, *optional_numbers):
        if name not in index:
            raise PlotError(f"{path}: no column {name}")
    table = {}
    if not has_rows:
        table.update({name: np.zeros(0) for name in (*numbers, *optional_numbers)})
        table.update({name: np.zeros(0, dtype=str) for name in texts})
        return table
    if numbers:
        values = _loadtxt(path, [index[n] for n in numbers], float)
        table.update({name: values[:, i] for i, name in enumerate(numbers)})
    if texts or optional_numbers:
        values = _loadtxt(path, [index[n] for n in (*texts, *optional_numbers)], str)
        table.update({name: values[:, i] for i, name in enumerate(texts)})
        for i, name in enumerate(optional_numbers, start=len(texts)):
            try:
                table[name] = np.where(values[:, i] == "", "nan", values[:, i]).astype(float)
            except ValueError:
                raise PlotError(f"{path}: column {name} holds a field that is not a number") from None
    return table


TIMESERIES_COLUMNS = ("time_s", "users_premium", "users_regular", "served_frac_premium", "served_frac_regular",
                      "mean_rate_premium_mbps", "mean_rate_regular_mbps", "satisfied_frac_premium",
                      "satisfied_frac_regular", "uavs_alive")


class Run:
    """One complete run's outputs, each file read on first use."""

    def __init__(self, folder):
        self.folder = folder
        self.summary = _read_json(os.path.join(folder, "summary.json"), "summary.json")
        self.config = self.summary.get("config", {})
        self._timeseries = self._uavs = self._users = None

    def path(self, name):
        return os.path.join(self.folder, name)

    @property
    def uav_count(self):
        return int(self.config["uav"]["count"])

    @property
    def static_users(self):
        return self.config.get("users", {}).get("source") == "static"

    def title(self):
        """What run this is, in a line: the scenario, the reading, the seed, the fleet."""
        control = self.config.get("control", {})
        return (f"{self.summary.get('scenario_file', '?')}: {control.get('mode', '?')} control, "
                f"reading \"{control.get('reading', '?')}\", seed {self.summary.get('seed', '?')}, "
                f"{self.uav_count} UAVs, {self.config.get('radio', {}).get('channels', '?')} channels")

    @property
    def timeseries(self):
        """timeseries.csv's columns of the timeline as float arrays (min_uav_separation_m NaN where empty)."""
        if self._timeseries is None:
            path = self.path("timeseries.csv")
            self._timeseries = read_table(path, numbers=TIMESERIES_COLUMNS, optional_numbers=("min_uav_separation_m",))
            if self._timeseries["time_s"].size == 0:
                raise PlotError(f"{path}: no rows (the run co-simulated no step)")
        return self._timeseries

    @property
    def uavs(self):
        """uavs.csv as arrays of shape (steps, UAVs): time_s (steps,), x_m, y_m, channel, alive."""
        if self._uavs is None:
            path = self.path("uavs.csv")
            table = read_table(path, numbers=("time_s", "uav_id", "x_m", "y_m", "channel", "alive"))
            time_s, uav_id = table["time_s"], table["uav_id"].astype(int)
            count = self.uav_count
            if time_s.size == 0 or time_s.size % count != 0:
                raise PlotError(f"{path}: {time_s.size} rows, not a whole number of steps of {count} UAVs")
            # Rows are by time, then uav_id; sorting makes sure before the reshape trusts it.
            order = np.lexsort((uav_id, time_s))
            shape = (time_s.size // count, count)
            if not np.array_equal(uav_id[order].reshape(shape), np.broadcast_to(np.arange(count), shape)):
                raise PlotError(f"{path}: the steps do not each hold UAVs 0 to {count - 1} once")
            self._uavs = {
                "time_s": time_s[order].reshape(shape)[:, 0],
                "x_m": table["x_m"][order].reshape(shape),
                "y_m": table["y_m"][order].reshape(shape),
                "channel": table["channel"][order].reshape(shape).astype(int),
                "alive": table["alive"][order].reshape(shape) > 0.5,
            }
        return self._uavs

    @property
    def users(self):
        """users.csv as flat arrays (time_s, x_m, y_m, rate_mbps, target_mbps, premium, served) and the
        distinct recorded times with the slice of rows of each (`times_s`, `starts`, `ends`)."""
        if self._users is None:
            path = self.path("users.csv")
            table = read_table(path, numbers=("time_s", "x_m", "y_m", "rate_mbps", "target_mbps"),
                               texts=("class", "uav_id"))
            time_s = table["time_s"]
            if time_s.size and np.any(np.diff(time_s) < 0):
                raise PlotError(f"{path}: rows are not in time order")
            users = {name: table[name] for name in ("time_s", "x_m", "y_m", "rate_mbps", "target_mbps")}
            users["premium"] = table["class"] == "premium"
            # An unserved person has an empty uav_id (docs/outputs.md).
            users["served"] = table["uav_id"] != ""
            boundaries = np.flatnonzero(np.diff(time_s)) + 1
            users["starts"] = np.concatenate(([0], boundaries)).astype(int) if time_s.size else np.zeros(0, dtype=int)
            users["ends"] = np.concatenate((boundaries, [time_s.size])).astype(int) if time_s.size else np.zeros(0, dtype=int)
            users["times_s"] = time_s[users["starts"]] if time_s.size else np.zeros(0)
            self._users = users
        return self._users


class Sweep:
    """A collected sweep: plan.json's axes and sweep.csv's rows (one per parameter point, plan order)."""

    def __init__(self, folder):
        self.folder = folder
        self.plan = _read_json(os.path.join(folder, "plan.json"), "plan.json")
        self.axis_keys = list(self.plan.get("axis_keys", []))
        path = os.path.join(folder, "sweep.csv")
        # A few dozen rows of text: the csv module, which keeps every field as written.
        try:
            with open(path, newline="", encoding="utf-8") as f:
                self.rows = list(csv.DictReader(f))
        except OSError as e:
            raise PlotError(f"{path}: cannot read ({e.strerror})") from None
        if not self.rows:
            raise PlotError(f"{path}: no rows (the plan has no points)")
        for key in self.axis_keys:
            if key not in self.rows[0]:
                raise PlotError(f"{path}: no column {key}, an axis of plan.json")

    def name(self):
        return os.path.basename(self.plan.get("sweep_file", self.folder))

    def converged_window_text(self):
        """How long the converged window is, from the runs' own summaries (the first complete one)."""
        if "run.converged_window_frac" in self.axis_keys:
            return "the last run.converged_window_frac of each run"
        for run in self.plan.get("runs", []):
            path = os.path.join(self.folder, "runs", run["id"], "summary.json")
            if not os.path.isfile(path):
                continue
            try:
                with open(path, encoding="utf-8") as f:
                    summary = json.load(f)
            except (OSError, json.JSONDecodeError):
                continue
            if summary.get("status") == "complete":
                frac = summary["config"]["run"]["converged_window_frac"]
                return f"the last {_fraction_text(frac)} of each run"
        return "the converged window of each run"


def _fraction_text(frac):
    for denominator in (2, 3, 4, 5, 10):
        numerator = frac * denominator
        if abs(numerator - round(numerator)) < 1e-9:
            n = int(round(numerator))
            if n == 1:
                return {2: "half", 3: "third", 4: "quarter", 5: "fifth", 10: "tenth"}[denominator]
            return f"{n}/{denominator}"
    return f"{frac:g}"
