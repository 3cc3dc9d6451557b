#!/usr/bin/env python3
"""Markdown tables of the study's sweeps, written into docs/reproduction.md between markers.

Reads only the sweeps' recorded outputs: their aggregates (`DIR/sweep.csv` from `uavcosim collect`) and,
for the anticipation study's manoeuvre windows and worst recoveries, each run's `timeseries.csv` and
`summary.json` (`DIR/plan.json`, `DIR/runs/<id>/`). It replaces every region of the page of the form

    <!-- study-table NAME -->
    ...
    <!-- end study-table -->

with the table NAME (below), so the page says what the runs say. Cells are mean ± 95 % confidence
half-width over the seeds (Student t, sweep.csv's _ci95); "–" where no run has a value (e.g. no
failure recovered), with the number of runs behind a value where it is not all of them.

    scripts/study-tables.py [--out-root out/study] [--page docs/reproduction.md] [--print NAME] [--only NAME]

--only NAME rewrites that one region and leaves the others as they are (e.g. the anticipation table from
its four sweeps alone: --only anticipation).
"""
import argparse
import csv
import json
import math
import os
import sys

from page_regions import fill_regions

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CONTROLLERS = {("qos", "paper"): "paper (as printed)", ("qos", "robust"): "robust",
               ("qos", "proactive"): "proactive", ("qos", "constrained"): "constrained",
               ("flocking", "paper"): "flocking", ("flocking_switching", "paper"): "flocking + switching",
               ("static", "paper"): "static", ("kmeans", "paper"): "kmeans (centralised)"}

VERDICT_COLUMNS = [
    ("P satisfied", "converged_premium_satisfied_frac", 2),
    ("R satisfied", "converged_regular_satisfied_frac", 2),
    ("P fulfilment", "converged_premium_fulfilment", 2),
    ("R fulfilment", "converged_regular_fulfilment", 2),
    ("P recovery [s]", "premium_recovery_s", 1),
    ("R recovery [s]", "regular_recovery_s", 1),
    ("flown per UAV [m]", "mean_distance_flown_m", 0),
    # P0's two constraints besides QoS: d <= |q_i - q_j| (each step's smallest distance, averaged over the
    # converged window; d = 100 m in every study crowd) and the backhaul (links <= r) connected.
    ("min separation [m]", "converged_mean_min_uav_separation_m", 0),
    ("backhaul connected", "converged_backhaul_connected_frac", 2),
]

STARVE_COLUMNS = [
    ("P satisfied", "converged_premium_satisfied_frac", 2),
    ("R served", "converged_regular_served_frac", 2),
    ("R satisfied", "converged_regular_satisfied_frac", 2),
    ("R mean rate [Mbps]", "converged_regular_mean_rate_mbps", 2),
    ("switches", "channel_switches", 1),
]

FIG5_COLUMNS = [
    ("P served", "converged_premium_served_frac", 2),
    ("P mean rate [Mbps]", "converged_premium_mean_rate_mbps", 1),
    ("P satisfied", "converged_premium_satisfied_frac", 2),
    ("R served", "converged_regular_served_frac", 2),
    ("R mean rate [Mbps]", "converged_regular_mean_rate_mbps", 1),
    ("R satisfied", "converged_regular_satisfied_frac", 2),
]


# Issue 18's anticipation study: each crowd's sweep (routes/study/<sweep>.sweep.toml, run into
# OUT_ROOT/<sweep>), its name in the table, and its manoeuvre window [s after the swarm starts], as the
# crowd's scenario or sweep file states it (routes/anticipation/*.toml, routes/study/anticipation-*.sweep.toml).
# The window is where a swarm that only reacts to where its users are now should fall behind; the
# converged window (each run's last run.converged_window_frac) comes after it and after the failure.
ANTICIPATION_CROWDS = [
    ("anticipation-fast-turn", "fast turn", (170.0, 380.0)),   # the front at the corner .. the last person round it
    ("anticipation-stop-go", "stop and go", (195.0, 330.0)),   # the halt at 200 s, standing, the restart 260-330 s
    ("anticipation-split", "split", (40.0, 200.0)),            # the first at the fork .. halves 290 m apart
    ("anticipation-braunschweig", "Braunschweig north", (60.0, 150.0)),  # formed .. the failure: the city's churn
]

# t(0.975, dof) for dof = 1 .. 30 (the sweeps' 5 seeds: dof 4), as collect's student_t_975 computes it.
T_975 = [12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139,
         2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963,
         2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272]


def mean_ci95(values):
    """Mean and half-width of its 95 % confidence interval (Student t; 0 for one value), as sweep.csv's."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, 0.0
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    z = 1.959964  # beyond the table: the Cornish-Fisher expansion of t around the normal quantile
    t = T_975[n - 2] if n - 1 <= len(T_975) else z + (z ** 3 + z) / (4 * (n - 1))
    return mean, t * sd / math.sqrt(n)


def window_satisfied(timeseries_path, swarm_start_s, window_s):
    """Each class's satisfied fraction averaged over the steps of window_s ([from, to] s after the swarm
    starts) in which the class has users, as summary.json averages its windows; None without such steps."""
    sums = {"premium": [0.0, 0], "regular": [0.0, 0]}
    with open(timeseries_path, newline="") as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"]) - swarm_start_s
            if not window_s[0] <= t <= window_s[1]:
                continue
            for cls, acc in sums.items():
                if int(row["users_" + cls]) > 0:
                    acc[0] += float(row["satisfied_frac_" + cls])
                    acc[1] += 1
    return {cls: (acc[0] / acc[1] if acc[1] else None) for cls, acc in sums.items()}


def read_runs(out_root, name):
    """Every complete run of the sweep OUT_ROOT/name: point -> [(summary, run folder)]."""
    folder = os.path.join(out_root, name)
    plan_path = os.path.join(folder, "plan.json")
    if not os.path.exists(plan_path):
        sys.exit(f"study-tables: {plan_path} not found: run the sweep first (scripts/study.sh)")
    with open(plan_path) as f:
        plan = json.load(f)
    runs = {}
    for r in plan["runs"]:
        run_dir = os.path.join(folder, "runs", r["id"])
        try:
            with open(os.path.join(run_dir, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            continue
        if summary.get("status") == "complete":
            runs.setdefault(r["point"], []).append((summary, run_dir))
    return runs


def window_cell(values, digits=2):
    """mean ± ci95 of the runs' window values, "–" when none has one, with the count when some have none."""
    have = [v for v in values if v is not None]
    if not have:
        return "–"
    mean, ci = mean_ci95(have)
    text = f"{mean:.{digits}f} ± {ci:.{digits}f}"
    return text if len(have) == len(values) else f"{text} ({len(have)} of {len(values)})"


def worst_recovery_cell(summaries, cls):
    """The longest recovery of the class over the runs and their failure events [s]. Runs whose class had
    nobody satisfied before an event have nothing to recover and are left out: "–" when no run has
    anything to recover, "(n of N)" when only n of the N runs have. Runs in which the class never got back
    within the run are counted among those n: "not back in k of n"."""
    recovered, never, considered = [], 0, 0
    for s in summaries:
        events = [e[cls] for e in s.get("recovery", []) if e[cls]["before_satisfied_frac"] is not None]
        if not events:
            continue
        considered += 1
        if any(e["recovery_s"] is None for e in events):
            never += 1
        else:
            recovered.append(max(e["recovery_s"] for e in events))
    if considered == 0:
        return "–"
    if never == 0:
        text = f"{max(recovered):.1f}"
        return text if considered == len(summaries) else f"{text} ({considered} of {len(summaries)})"
    text = f"not back in {never} of {considered}"
    return f"{max(recovered):.1f}; {text}" if recovered else text


ANTICIPATION_HEADER = ["crowd (manoeuvre)", "controller", "P satisfied, manoeuvre", "R satisfied, manoeuvre",
                       "P satisfied, converged", "R satisfied, converged", "worst P recovery [s]",
                       "worst R recovery [s]", "flown per UAV [m]", "seeds"]


def anticipation_table(out_root):
    body = []
    for name, label, window_s in ANTICIPATION_CROWDS:
        runs = read_runs(out_root, name)
        for r in read_sweep(out_root, name):
            point_runs = runs.get(r["point"], [])
            summaries = [s for s, _ in point_runs]
            windows = [window_satisfied(os.path.join(d, "timeseries.csv"), s["swarm_start_time_s"], window_s)
                       for s, d in point_runs]
            body.append([f"{label} ({window_s[0]:g}–{window_s[1]:g} s)", controller(r),
                         window_cell([w["premium"] for w in windows]), window_cell([w["regular"] for w in windows]),
                         cell(r, "converged_premium_satisfied_frac", 2), cell(r, "converged_regular_satisfied_frac", 2),
                         worst_recovery_cell(summaries, "premium"), worst_recovery_cell(summaries, "regular"),
                         cell(r, "mean_distance_flown_m", 0), f"{r['runs_complete']}/{r['runs_planned']}"])
    return table(ANTICIPATION_HEADER, body)


def read_sweep(out_root, name):
    path = os.path.join(out_root, name, "sweep.csv")
    if not os.path.exists(path):
        sys.exit(f"study-tables: {path} not found: run the sweep first (scripts/study.sh)")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cell(row, metric, digits):
    mean, ci, n = row[metric + "_mean"], row[metric + "_ci95"], int(row[metric + "_n"])
    if n == 0:
        return "–"
    text = f"{float(mean):.{digits}f} ± {float(ci):.{digits}f}"
    complete = int(row["runs_complete"])
    return text if n == complete else f"{text} ({n} of {complete})"


def controller(row):
    return CONTROLLERS.get((row["control.mode"], row["control.reading"]), f"{row['control.mode']}/{row['control.reading']}")


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def verdict_table(rows, first_label, first_value):
    header = [first_label, "controller"] + [c[0] for c in VERDICT_COLUMNS] + ["seeds"]
    body = []
    for r in rows:
        body.append([first_value(r), controller(r)] + [cell(r, m, d) for _, m, d in VERDICT_COLUMNS] +
                    [f"{r['runs_complete']}/{r['runs_planned']}"])
    return table(header, body)


def fig5_table(rows):
    header = ["noise [dBm]", "reading", "UAVs"] + [c[0] for c in FIG5_COLUMNS]
    ordered = sorted(rows, key=lambda r: (-float(r["radio.noise_dbm"]), r["control.reading"], int(r["uav.count"])))
    body = [[r["radio.noise_dbm"], r["control.reading"], r["uav.count"]] + [cell(r, m, d) for _, m, d in FIG5_COLUMNS]
            for r in ordered]
    return table(header, body)


def make_tables(out_root):
    def speed(r):
        return f"{float(r['crowd.vType.premium.maxSpeed']):g} m/s"

    def size(r):
        return str(int(r["crowd.personFlow.premium.number"]) + int(r["crowd.personFlow.regular.number"]))

    def share(r):
        p, q = int(r["crowd.personFlow.premium.number"]), int(r["crowd.personFlow.regular.number"])
        return f"{100 * p // (p + q)} %"

    tables = {}
    tables["speed"] = lambda: verdict_table(read_sweep(out_root, "speed"), "walking speed", speed)
    tables["size"] = lambda: verdict_table(read_sweep(out_root, "size"), "walkers", size)
    tables["share"] = lambda: verdict_table(read_sweep(out_root, "share"), "premium share", share)
    tables["routes"] = lambda: verdict_table(
        [dict(r, route="turn") for r in read_sweep(out_root, "turn")] +
        [dict(r, route="split") for r in read_sweep(out_root, "split")] +
        [dict(r, route="Braunschweig north") for r in read_sweep(out_root, "city")], "crowd", lambda r: r["route"])
    def layout(r):  # gathering-dense.users.csv / gathering-dense.sumocfg -> dense
        path = r.get("users.file") or r.get("sumo.config")
        return os.path.basename(path).split(".")[0].removeprefix("gathering-")

    tables["gathering"] = lambda: verdict_table(read_sweep(out_root, "gathering"), "layout", layout)
    tables["gathering-walking"] = lambda: verdict_table(read_sweep(out_root, "gathering-walking"), "layout", layout)
    def variant(r):  # the starve sweep's four variants
        if r["control.mode"] == "static":
            return "static"
        if r["radio.channels"] == "1":
            return "robust, K = 1 (no private channel)"
        if float(r["control.switch_interval_s"]) > 1e5:
            return "robust, K = 8, switching never fires"
        return "robust, K = 8"

    def starve_table():
        rows = read_sweep(out_root, "starve")
        header = ["walkers", "variant"] + [c[0] for c in STARVE_COLUMNS] + ["seeds"]
        body = [[size(r), variant(r)] + [cell(r, m, d) for _, m, d in STARVE_COLUMNS] +
                [f"{r['runs_complete']}/{r['runs_planned']}"] for r in rows]
        return table(header, body)

    tables["starve"] = starve_table
    tables["anticipation"] = lambda: anticipation_table(out_root)
    tables["fig5"] = lambda: fig5_table(read_sweep(out_root, "fig5"))
    tables["fig5-walking"] = lambda: fig5_table(read_sweep(out_root, "fig5-walking"))
    return tables


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-root", default=os.path.join(ROOT, "out/study"))
    parser.add_argument("--page", default=os.path.join(ROOT, "docs/reproduction.md"))
    parser.add_argument("--print", dest="print_name", help="print one table instead of updating the page")
    parser.add_argument("--only", help="update only this table's region of the page")
    args = parser.parse_args()
    tables = make_tables(args.out_root)
    for name in (args.print_name, args.only):
        if name is not None and name not in tables:
            sys.exit(f"study-tables: no table {name} (tables: {', '.join(sorted(tables))})")
    if args.print_name:
        print(tables[args.print_name]())
        return
    owns = (lambda name: name == args.only) if args.only else (lambda name: True)
    try:
        count = fill_regions(args.page, "study-table", tables, owns)
    except ValueError as e:
        sys.exit(f"study-tables: {e}")
    print(f"study-tables: {count} tables written into {os.path.relpath(args.page, ROOT)}")

if __name__ == "__main__":
    main()
