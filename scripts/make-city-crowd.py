#!/usr/bin/env python3
"""Writes the city-scale crowds of issue 16 (docs/performance.md) as SUMO route files on networks/avenue.

    scripts/make-city-crowd.py            # rewrites the two files below (byte-identical on every run)

    routes/city/city-20k.rou.xml    20,000 walkers along the first 1 km of the avenue (edges av0, av1)
    routes/city/city-100k.rou.xml   100,000 walkers along the whole 2 km (av0 .. av3)

Each crowd is 30 % premium, as the parade. Every walker departs within the first 5 s of the run at a
random position along its edge (personFlow departPos="random": SUMO draws the position and spreads the
departures evenly over [0, 5) s, from the run's --seed), one personFlow per class and edge so that the
crowd is uniform along the street, and walks east to the avenue's end. The crowds are meant to run with
SUMO's nonInteracting pedestrian model (routes/city/*.sumocfg), whose walkers cost nothing per step
(/work/shared/notes/libsumo-1.15-facts.md): reading their positions is SUMO's whole cost. The files are
a few personFlows each, not one element per walker, so they stay small enough to commit.
"""

import argparse
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EDGES = ["av0", "av1", "av2", "av3"]  # 500 m each, x = 0 .. 2000 m along y = 0
PREMIUM_SHARE = 0.3
DEPART_WINDOW_S = 5.0

CROWDS = {  # file name: (walkers, edges they start on)
    "city-20k.rou.xml": (20000, 2),
    "city-100k.rou.xml": (100000, 4),
}


def crowd_xml(walkers, edges):
    premium = round(walkers * PREMIUM_SHARE)
    counts = {"premium": premium, "regular": walkers - premium}
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- Written by scripts/make-city-crowd.py: {walkers} walkers, {premium} premium, departing within "
        f"{DEPART_WINDOW_S:g} s at random positions along the first {edges * 500} m of networks/avenue. -->",
        "<routes>",
        '    <vType id="premium" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0.1" color="1,0.8,0">',
        '        <param key="qos.class" value="premium"/>',
        "    </vType>",
        '    <vType id="regular" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0.1" color="0,0.6,1">',
        '        <param key="qos.class" value="regular"/>',
        "    </vType>",
    ]
    for cls in ("premium", "regular"):
        for e in range(edges):
            # Spread the class evenly over the edges (the first edges take the remainder).
            number = counts[cls] // edges + (1 if e < counts[cls] % edges else 0)
            walk = " ".join(EDGES[e:])
            lines += [
                f'    <personFlow id="{cls}-{EDGES[e]}" type="{cls}" begin="0" end="{DEPART_WINDOW_S:g}" '
                f'number="{number}" departPos="random">',
                f'        <walk edges="{walk}" arrivalPos="-1"/>',
                "    </personFlow>",
            ]
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=ROOT)
    args = parser.parse_args()
    for name, (walkers, edges) in CROWDS.items():
        path = os.path.join(args.root, "routes", "city", name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(crowd_xml(walkers, edges))
        print(path)


if __name__ == "__main__":
    main()
