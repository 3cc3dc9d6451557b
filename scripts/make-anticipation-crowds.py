#!/usr/bin/env python3
"""Writes the crowds of issue 18's anticipation study (routes/anticipation/), built to break a swarm that
only reacts to where its users are now: one that turns a corner fast, and one that stops and starts.

    scripts/make-anticipation-crowds.py     # rewrites the files below (byte-identical on every run)

Files (paths from the repository root, or from --root):
    routes/anticipation/fast-turn.rou.xml   on networks/turn
    routes/anticipation/stop-go.rou.xml     on networks/avenue

fast-turn: the turn crowd (routes/turn/turn.rou.xml: 600 persons, 180 premium in front over 0-45 s, 420
    regular behind over 45-165 s) walking at a desired 1.5-2.0 m/s (maxSpeed 2.0 times a speedFactor
    drawn from normc(0.875, 0.0625, 0.75, 1.0): SUMO's truncated normal, so nobody walks outside
    1.5-2.0 m/s) instead of the parade's 1.3 m/s, from 300 m before the corner (departPos 200 on e1), so
    that the swarm has formed over the straight crowd when the front reaches the corner.
stop-go: the parade crowd (the same 600 in the same order and departure times) walking east on the
    avenue at 1.3 m/s with no spread of the desired speed (speedDev 0, so that everyone arrives at the
    stop together), halting for STOP_S and walking on. SUMO has no stage that stops everyone at the same
    time wherever they are, so each person is written out with its own stop position: person i departs at
    t_i and stops at WALK_SPEED_EFFECTIVE_MPS * (STOP_AT_S - t_i) along the avenue, where it arrives at
    about STOP_AT_S, keeping the crowd's shape; every stop lasts GO_AT_S - STOP_AT_S (`duration`), so the
    crowd also starts again at about one time. The stops are in each person's SUMO plan: a controller that
    reads the plan can see them coming, and their end too, because SUMO 1.15 reports a stop's duration
    (Person.getStage's travelTime) but not its `until`, which would end every stop at exactly GO_AT_S.
Change the constants below and run the script; the scenarios (routes/anticipation/*.toml) state the
times these constants give, measured.
"""

import argparse
import os

PREMIUM = 180                          # persons of each class, as the parade and the turn
REGULAR = 420
PREMIUM_DEPART_S = (0.0, 45.0)         # departure windows [s], evenly spaced as a personFlow's begin/end
REGULAR_DEPART_S = (45.0, 165.0)

# fast-turn
FAST_MAX_SPEED_MPS = 2.0
FAST_SPEED_FACTOR = "normc(0.875,0.0625,0.75,1.0)"   # x 2.0 m/s: 1.5-2.0 m/s, mean 1.75
FAST_DEPART_POS_M = 200.0              # on e1 (x = 500 -> 1000): x = 700, 300 m before the corner

# stop-go
WALK_SPEED_MPS = 1.3                   # the parade's maxSpeed
WALK_SPEED_EFFECTIVE_MPS = 1.16        # what SUMO's striping model makes of it with speedDev 0 (dawdling,
                                       # start-up): measured on the avenue, persons at t = 100-250 s
STOP_AT_S = 200.0                      # when the persons reach their stops: all have departed by 165 s
GO_AT_S = 260.0                        # about when the stops end (each lasts GO_AT_S - STOP_AT_S = 60 s)
AVENUE_EDGES = ["av0", "av1", "av2", "av3"]
AVENUE_EDGE_M = 500.0                  # each edge's length (networks/avenue)

VTYPE_COLOURS = {"premium": "1,0.8,0", "regular": "0,0.6,1"}


def departures():
    """(id, class, depart time) in departure order, as SUMO spaces a personFlow's begin/end/number."""
    out = []
    for cls, number, (begin, end) in (("premium", PREMIUM, PREMIUM_DEPART_S), ("regular", REGULAR, REGULAR_DEPART_S)):
        period = (end - begin) / number
        out += [(f"{cls}.{i}", cls, begin + i * period) for i in range(number)]
    return sorted(out, key=lambda p: p[2])


def vtypes(attributes):
    lines = []
    for cls, colour in VTYPE_COLOURS.items():
        lines += [f'    <vType id="{cls}" vClass="pedestrian" {attributes} color="{colour}">',
                  f'        <param key="qos.class" value="{cls}"/>',
                  "    </vType>"]
    return lines


def fast_turn():
    speed_low, speed_high = FAST_MAX_SPEED_MPS * 0.75, FAST_MAX_SPEED_MPS * 1.0
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           "<!-- fast-turn (routes/anticipation/fast-turn.toml): the turn crowd of routes/turn/turn.rou.xml, 600",
           "     persons (180 premium in front over 0-45 s, 420 regular behind over 45-165 s), walking at a desired",
           f"     {speed_low:g}-{speed_high:g} m/s (maxSpeed {FAST_MAX_SPEED_MPS:g} times a speedFactor drawn from "
           f"{FAST_SPEED_FACTOR}) from",
           f"     (700,0), 300 m before the corner (departPos {FAST_DEPART_POS_M:g} on e1), round the corner "
           "(1000,0) and north.",
           "     Written by scripts/make-anticipation-crowds.py: edit the script, not this file. -->",
           "<routes>"]
    out += vtypes(f'maxSpeed="{FAST_MAX_SPEED_MPS:g}" speedFactor="{FAST_SPEED_FACTOR}"')
    out.append("")
    for cls, number, (begin, end) in (("premium", PREMIUM, PREMIUM_DEPART_S), ("regular", REGULAR, REGULAR_DEPART_S)):
        out += [f'    <personFlow id="{cls}" type="{cls}" begin="{begin:g}" end="{end:g}" number="{number}" '
                f'departPos="{FAST_DEPART_POS_M:g}">',
                '        <walk edges="e1 n0 n1" arrivalPos="-1"/>',
                "    </personFlow>"]
    out.append("</routes>")
    return "\n".join(out) + "\n"


def stop_go():
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           "<!-- stop-go (routes/anticipation/stop-go.toml): the parade's 600 persons (180 premium in front over",
           "     0-45 s, 420 regular behind over 45-165 s) walking east on networks/avenue from (0,0) at",
           f"     {WALK_SPEED_MPS:g} m/s (speedDev 0), each stopping where it arrives at about t = {STOP_AT_S:g} s "
           f"(its stop's endPos: {WALK_SPEED_EFFECTIVE_MPS:g} m/s",
           f"     times the time it has walked by then) and walking on {GO_AT_S - STOP_AT_S:g} s later (the stop's duration): "
           "the crowd halts",
           f"     and starts again together. Written by scripts/make-anticipation-crowds.py: edit the script, not "
           "this file. -->",
           "<routes>"]
    out += vtypes(f'maxSpeed="{WALK_SPEED_MPS:g}" speedFactor="1.0" speedDev="0"')
    out.append("")
    for pid, cls, depart in departures():
        stop_m = round(WALK_SPEED_EFFECTIVE_MPS * (STOP_AT_S - depart), 2)
        edge = int(stop_m // AVENUE_EDGE_M)
        pos_m = stop_m - edge * AVENUE_EDGE_M
        out += [f'    <person id="{pid}" type="{cls}" depart="{depart:.2f}" departPos="0">',
                f'        <walk edges="{" ".join(AVENUE_EDGES[:edge + 1])}" arrivalPos="{pos_m:.2f}"/>',
                f'        <stop lane="{AVENUE_EDGES[edge]}_0" endPos="{pos_m:.2f}" duration="{GO_AT_S - STOP_AT_S:g}"/>',
                f'        <walk edges="{" ".join(AVENUE_EDGES[edge:])}" arrivalPos="-1"/>',
                "    </person>"]
    out.append("</routes>")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = parser.parse_args()
    for name, text in (("fast-turn", fast_turn()), ("stop-go", stop_go())):
        relative = f"routes/anticipation/{name}.rou.xml"
        os.makedirs(os.path.dirname(os.path.join(args.root, relative)), exist_ok=True)
        with open(os.path.join(args.root, relative), "w", encoding="utf-8") as f:
            f.write(text)
        print(f"make-anticipation-crowds.py: {relative}")


if __name__ == "__main__":
    main()
