#!/usr/bin/env python3
"""Writes the study's gatherings: a block of premium users beside a larger regular crowd, served by fewer
UAVs than the rectangle's, with a premium target (150 Mbps) that is reachable but only close to a UAV
(up to 239.5 m horizontally with Table 1's radio and no interference: `uavcosim linkbudget`). Built to
break a switch trigger that waits for a premium user's rate to stop improving: the damped UAVs converge
slowly, the premium users' rates creep up at every step, and C_m <= mu_m never holds (issue 17).

    scripts/make-gathering.py          # rewrites the files below (byte-identical on every run)

Files (paths from the repository root, or from --root), one CSV of fixed users per case and one SUMO route
file per case for the same persons walking east on networks/paper-rect (the rectangle's 17 rows,
y_k = -96 + 12 k m, built by scripts/make-paper-crowd.py) at 0.5 m/s:
    routes/study/gathering-<case>.users.csv
    routes/study/gathering-<case>.rou.xml

The cases (x, y in metres; the premium block is 72 users, as the crowd that showed the stall):
    left     premium block x 0..90, regular 178 users x 90..400, both y -45..45 (the reported layout)
    dense    premium block of 72 users in x 0..40, y -20..20 (a 40 m square), regular 178 in x 40..400
    dense-centre  the dense block at x 180..220 between two regular halves of 89 users (x 0..180, 220..400)
    tight    premium block of 72 users in a 20 m square (x 0..20, y -10..10), regular 178 in x 20..400
The scenarios (routes/study/gathering.toml, gathering-walking.toml) choose the fleet and where it starts;
the sweeps (gathering*.sweep.toml) run every case. Positions are rounded to the centimetre; the walking
persons' y is snapped to the nearest row, as make-paper-crowd.py does.
"""

import argparse
import os
import random

SEED = 20261216                # fixed: the files are the same on every run and machine
ROW_FIRST_Y_M = -96.0          # networks/paper-rect's rows
ROW_SPACING_M = 12.0
ROWS = 17
WALK_SPEED_MPS = 0.5           # the walking gatherings' vType maxSpeed (a slow procession)

# case: list of (class, count, x_min, x_max, y_min, y_max)
CASES = {
    "left": [("premium", 72, 0.0, 90.0, -45.0, 45.0), ("regular", 178, 90.0, 400.0, -45.0, 45.0)],
    "dense": [("premium", 72, 0.0, 40.0, -20.0, 20.0), ("regular", 178, 40.0, 400.0, -45.0, 45.0)],
    "dense-centre": [("regular", 89, 0.0, 180.0, -45.0, 45.0), ("premium", 72, 180.0, 220.0, -20.0, 20.0),
                     ("regular", 89, 220.0, 400.0, -45.0, 45.0)],
    "tight": [("premium", 72, 0.0, 20.0, -10.0, 10.0), ("regular", 178, 20.0, 400.0, -45.0, 45.0)],
}


def draw(case, rng):
    users = []
    counters = {"premium": 0, "regular": 0}
    for cls, count, x0, x1, y0, y1 in CASES[case]:
        for _ in range(count):
            pid = f"{cls[0].upper()}{counters[cls]:03d}"
            counters[cls] += 1
            users.append((pid, cls, round(rng.uniform(x0, x1), 2), round(rng.uniform(y0, y1), 2)))
    return users


def row_of(y):
    return min(ROWS - 1, max(0, round((y - ROW_FIRST_Y_M) / ROW_SPACING_M)))


def users_csv(case, users):
    lines = [f"# The gathering '{case}' of scripts/make-gathering.py (seed {SEED}): edit the script, not this file.",
             "person_id,class,x_m,y_m"]
    lines += [f"{pid},{cls},{x:.2f},{y:.2f}" for pid, cls, x, y in users]
    return "\n".join(lines) + "\n"


def routes_xml(case, users):
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f"<!-- The gathering '{case}' (gathering-{case}.users.csv) walking east on networks/paper-rect at",
           f"     {WALK_SPEED_MPS} m/s (the vTypes' maxSpeed times each person's speed factor). Written by",
           f"     scripts/make-gathering.py (seed {SEED}): edit the script, not this file. Each person departs at",
           "     t = 0 at its own x on the row nearest its y (the comment gives its exact y). -->",
           "<routes>"]
    for cls, color in (("premium", "1,0.8,0"), ("regular", "0,0.6,1")):
        out += [f'    <vType id="{cls}" vClass="pedestrian" maxSpeed="{WALK_SPEED_MPS}" color="{color}">',
                f'        <param key="qos.class" value="{cls}"/>',
                "    </vType>"]
    # SUMO wants persons sorted by depart time; all depart at 0, in file order.
    for pid, cls, x, y in users:
        out.append(f'    <person id="{pid}" type="{cls}" depart="0" departPos="{x:.2f}">'
                   f'<walk edges="r{row_of(y):02d}" arrivalPos="-1"/></person> <!-- y = {y:.2f} -->')
    out.append("</routes>")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = parser.parse_args()
    for case in CASES:
        users = draw(case, random.Random(f"{SEED}-{case}"))
        for suffix, text in ((".users.csv", users_csv(case, users)), (".rou.xml", routes_xml(case, users))):
            relative = f"routes/study/gathering-{case}{suffix}"
            with open(os.path.join(args.root, relative), "w", encoding="utf-8") as f:
                f.write(text)
            print(f"make-gathering.py: {relative}")


if __name__ == "__main__":
    main()
