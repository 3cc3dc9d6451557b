#!/usr/bin/env python3
"""Writes the repository's copy of the Braunschweig-north walk cut from its source folder.

The source is the walk-only cut of DLR-TS/sumo-scenarios' port_tutorials/port_brunswick (EPL-2.0; the
network from OpenStreetMap data, (c) OpenStreetMap contributors, ODbL) as prepared in
shared/scenarios/braunschweig-nord/ (its README.md says how it was cut). This script:

- copies the network as it is: networks/braunschweig-nord/bs_nord_cut.net.xml.gz;
- writes the persons to routes/braunschweig-nord/bs_nord_walkcut.rou.xml.gz, with one change: a
  premium class. A second vType `ped_premium` (the same pedestrian, with `qos.class = premium`) is added,
  and a fixed 30 % share of the persons (the paper's premium share) walks with it: person p is premium
  exactly when FNV-1a-32(p's id) mod 100 < 30, a rule that does not depend on the file's order. The
  original vType gets `qos.class = regular` spelled out. Nothing else changes: ids, departures, walks;
- writes routes/braunschweig-nord/bs_nord_walkcut.sumocfg pointing at both;
- copies the source README (source, licence, attribution) beside both, as README.md in
  networks/braunschweig-nord/ and routes/braunschweig-nord/, with a note on this change.
Compressed files are written with gzip's mtime 0 and no file name, so the same input gives the same bytes.

    scripts/import-braunschweig.py [SOURCE_DIR] [--out REPO_DIR]
"""
import argparse
import gzip
import os
import re
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PREMIUM_PERCENT = 30


def fnv1a32(text):
    h = 0x811C9DC5
    for byte in text.encode("utf-8"):
        h ^= byte
        h = (h * 0x01000193) & 0xFFFFFFFF
    return h


def write_gz(path, data):
    # mtime 0 and no name in the header: byte-identical output for the same input.
    with open(path, "wb") as raw:
        with gzip.GzipFile(filename="", mode="wb", fileobj=raw, compresslevel=9, mtime=0) as f:
            f.write(data)


def with_premium_class(text):
    vtype = '<vType id="ped_pedestrian" vClass="pedestrian"/>'
    if text.count(vtype) != 1:
        sys.exit("import-braunschweig: the route file's vType is not the one expected: " + vtype)
    text = text.replace(
        vtype,
        '<vType id="ped_pedestrian" vClass="pedestrian">\n'
        '        <param key="qos.class" value="regular"/>\n'
        '    </vType>\n'
        '    <!-- Added by uavcosim (scripts/import-braunschweig.py): the premium class, 30 % of the persons -->\n'
        '    <vType id="ped_premium" vClass="pedestrian">\n'
        '        <param key="qos.class" value="premium"/>\n'
        '    </vType>')
    premium = 0

    def retype(match):
        nonlocal premium
        if fnv1a32(match.group(1)) % 100 < PREMIUM_PERCENT:
            premium += 1
            return f'<person id="{match.group(1)}" type="ped_premium"'
        return match.group(0)

    text, persons = re.subn(r'<person id="([^"]+)" type="ped_pedestrian"', retype, text)
    return text, persons, premium


SUMOCFG = """<?xml version="1.0" encoding="UTF-8"?>
<!-- Walk-only cut of DLR-TS/sumo-scenarios port_tutorials/port_brunswick (Braunschweig north), with a
     premium class on 30 % of its persons: see networks/braunschweig-nord/README.md. Written by
     scripts/import-braunschweig.py. -->
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="../../networks/braunschweig-nord/bs_nord_cut.net.xml.gz"/>
        <route-files value="bs_nord_walkcut.rou.xml.gz"/>
    </input>
    <report>
        <no-step-log value="true"/>
    </report>
</sumoConfiguration>
"""

NOTE = """
## In this repository

Imported by `scripts/import-braunschweig.py` (which states every change): the network is copied as it
is (`networks/braunschweig-nord/bs_nord_cut.net.xml.gz`); the persons are in
`routes/braunschweig-nord/bs_nord_walkcut.rou.xml.gz` with one change, a premium class: a vType
`ped_premium` (`qos.class = premium`) for a fixed 30 % share of the persons (person p is premium when
FNV-1a-32(id) mod 100 < 30), the original vType spelling out `qos.class = regular`. The scenario is
`routes/braunschweig-nord/braunschweig-nord.toml`. The licences above apply to these files.
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", nargs="?", default=os.path.join(ROOT, "../shared/scenarios/braunschweig-nord"))
    parser.add_argument("--out", default=ROOT, help="repository folder to write into (default: this one)")
    args = parser.parse_args()
    src = os.path.abspath(args.source)
    if not os.path.isdir(src):
        sys.exit(f"import-braunschweig: source folder {src} not found")
    networks = os.path.join(args.out, "networks/braunschweig-nord")
    routes = os.path.join(args.out, "routes/braunschweig-nord")
    os.makedirs(networks, exist_ok=True)
    os.makedirs(routes, exist_ok=True)

    shutil.copyfile(os.path.join(src, "bs_nord_cut.net.xml.gz"), os.path.join(networks, "bs_nord_cut.net.xml.gz"))
    with open(os.path.join(src, "bs_nord_walkcut.rou.xml"), encoding="utf-8") as f:
        text, persons, premium = with_premium_class(f.read())
    write_gz(os.path.join(routes, "bs_nord_walkcut.rou.xml.gz"), text.encode("utf-8"))
    with open(os.path.join(routes, "bs_nord_walkcut.sumocfg"), "w", encoding="utf-8") as f:
        f.write(SUMOCFG)
    with open(os.path.join(src, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    # Beside both halves of the data: its source, licence and attribution go with it.
    for folder in (networks, routes):
        with open(os.path.join(folder, "README.md"), "w", encoding="utf-8") as f:
            f.write(readme.rstrip("\n") + "\n" + NOTE)
    print(f"import-braunschweig: {persons} persons, {premium} premium ({100.0 * premium / persons:.1f} %) -> "
          f"{os.path.relpath(routes, args.out)}, {os.path.relpath(networks, args.out)}")


if __name__ == "__main__":
    main()
