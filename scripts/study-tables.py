#!/usr/bin/env python3
"""Markdown tables of the study's sweeps, written into docs/reproduction.md between markers.

Reads only the sweeps' recorded aggregates (`DIR/sweep.csv` from `uavcosim collect`) and replaces every
region of the page of the form

    <!-- study-table NAME -->
    ...
    <!-- end study-table -->

with the table NAME (below), so the page says what the runs say. Cells are mean ± 95 % confidence
half-width over the seeds (Student t, sweep.csv's _ci95); "–" where no run has a value (e.g. no
failure recovered), with the number of runs behind a value where it is not all of them.

    scripts/study-tables.py [--out-root out/study] [--page docs/reproduction.md] [--print NAME]
"""
import argparse
import csv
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
    tables["fig5"] = lambda: fig5_table(read_sweep(out_root, "fig5"))
    tables["fig5-walking"] = lambda: fig5_table(read_sweep(out_root, "fig5-walking"))
    return tables


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-root", default=os.path.join(ROOT, "out/study"))
    parser.add_argument("--page", default=os.path.join(ROOT, "docs/reproduction.md"))
    parser.add_argument("--print", dest="print_name", help="print one table instead of updating the page")
    args = parser.parse_args()
    tables = make_tables(args.out_root)
    if args.print_name:
        print(tables[args.print_name]())
        return
    try:
        count = fill_regions(args.page, "study-table", tables)
    except ValueError as e:
        sys.exit(f"study-tables: {e}")
    print(f"study-tables: {count} tables written into {os.path.relpath(args.page, ROOT)}")

if __name__ == "__main__":
    main()
