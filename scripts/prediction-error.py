#!/usr/bin/env python3
"""How far the anticipation's predictions land from the truth, per crowd and horizon T.

    scripts/prediction-error.py [--bin build/release/bench/prediction_error] [--fill docs/model.md]

Runs bench/prediction_error (prediction_error.cpp) on the parade, the turn, the split, Braunschweig, the
fast turn and the stop and go (routes/anticipation):
every second of each scenario's run it predicts every walking person T = 2, 5, 10, 20 and 30 s ahead
from SUMO's plan ("plan": the rest of the walk along the lanes at the person's present speed), from its
smoothed velocity ("velocity") and, for reference, where it stands ("present": what a reactive controller
assumes), and compares with where the person is T later. Prints a Markdown table of the mean and 90th
percentile error [m]; with --fill, writes it into the page's region <!-- prediction errors --> (page_regions.py).
One SUMO run per crowd, no swarm: about two minutes in all.
"""
import argparse
import csv
import io
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from page_regions import fill_regions  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CROWDS = [
    ("parade", "routes/parade/parade.toml"),
    ("turn", "routes/turn/turn.toml"),
    ("split", "routes/split/split.toml"),
    ("Braunschweig", "routes/braunschweig-nord/braunschweig-nord.toml"),
    ("fast turn", "routes/anticipation/fast-turn.toml"),
    ("stop and go", "routes/anticipation/stop-go.toml"),
]
HORIZONS = [2, 5, 10, 20, 30]


def measure(binary, scenario):
    out = subprocess.run([binary, os.path.join(ROOT, scenario), "--horizons", ",".join(map(str, HORIZONS))],
                         check=True, capture_output=True, text=True).stdout
    rows = {}
    for r in csv.DictReader(io.StringIO(out)):
        rows[(r["predictor"], float(r["horizon_s"]))] = r
    return rows


def table(results):
    head = "| crowd | predictor | " + " | ".join(f"T = {h} s" for h in HORIZONS) + " |"
    lines = [head, "|---|---|" + "---|" * len(HORIZONS)]
    for crowd, rows in results:
        for predictor in ("plan", "velocity", "present"):
            cells = []
            for h in HORIZONS:
                r = rows.get((predictor, float(h)))
                cells.append("–" if r is None else f"{float(r['mean_m']):.1f} / {float(r['p90_m']):.1f}")
            lines.append(f"| {crowd} | {predictor} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Mean / 90th percentile of the distance between the prediction and where the person is T later [m], "
                 "over every walking person every second of the scenario's run (persons that arrive within T have "
                 "no truth and are left out). Made by `scripts/prediction-error.py --fill docs/model.md`.")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/release/bench/prediction_error"))
    ap.add_argument("--fill", help="a Markdown page with a <!-- prediction errors --> region")
    args = ap.parse_args()
    results = [(name, measure(args.bin, scenario)) for name, scenario in CROWDS]
    text = table(results)
    print(text)
    if args.fill:
        fill_regions(args.fill, "prediction", {"errors": text})


if __name__ == "__main__":
    main()
