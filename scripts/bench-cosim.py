#!/usr/bin/env python3
"""Cost of the co-simulation against SUMO alone, on the same scenario.

Runs the scenario's SUMO configuration through the plain `sumo` binary (same step length, seed, extra
arguments and simulated time, no outputs) and through `uavcosim run` (which also steps the swarm and
writes every output), each REPEATS times alternately, and prints the medians and their ratio. Wall times
of whole processes, start-up included.

    scripts/bench-cosim.py [SCENARIO.toml] [--repeats N] [--set section.key=value ...]

City scale (issue 16, docs/performance.md): the baseline is the libsumo floor, build/release/bench/
sumo_floor (a bare C++ loop that loads the same .sumocfg through libsumo, steps it and reads every
person's position: getIDList + getPosition), and uavcosim runs once per built-in controller (qos with the
paper's and the robust reading, flocking, static, kmeans), the floor and each controller alternating in
every repeat. Also prints each process's peak RSS.

    scripts/bench-cosim.py --city [--repeats N]        # routes/city/city-20k.toml: 20,000 walkers, 300 UAVs
    scripts/bench-cosim.py --city-100k [--repeats N]   # routes/city/city-100k.toml: 100,000 walkers, 1,000 UAVs
    scripts/bench-cosim.py --city --controllers robust,static   # a subset of the controllers
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# The sumo binary looks for the XML schemas a file declares under SUMO_HOME (else it tries the web).
os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")


def wall(cmd):
    return timed(cmd)[0]


def timed(cmd):
    """Wall time [s] and peak RSS [MiB] of one process (its own rusage, from wait4)."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    elapsed = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise subprocess.CalledProcessError(proc.returncode, cmd)
    return elapsed, usage.ru_maxrss / 1024.0


# The built-in controllers at city scale: (label, --set overrides).
CONTROLLERS = {
    "paper": ["control.mode=qos", "control.reading=paper"],
    "robust": ["control.mode=qos", "control.reading=robust"],
    "proactive": ["control.mode=qos", "control.reading=proactive"],
    "constrained": ["control.mode=qos", "control.reading=constrained"],
    "flocking": ["control.mode=flocking"],
    "flocking_switching": ["control.mode=flocking_switching"],
    "static": ["control.mode=static"],
    "kmeans": ["control.mode=kmeans"],
}


def city(args):
    scenario = os.path.join(ROOT, "routes/city/city-100k.toml" if args.city_100k else "routes/city/city-20k.toml")
    labels = [c for c in args.controllers.split(",") if c]
    for c in labels:
        if c not in CONTROLLERS:
            sys.exit(f"--controllers: unknown {c!r} (known: {', '.join(CONTROLLERS)})")
    out = tempfile.mkdtemp(prefix="uavcosim-bench-city-")
    try:
        extra = [a for o in args.overrides for a in ("--set", o)]
        cmds = {}
        for c in labels:
            sets = [a for o in CONTROLLERS[c] for a in ("--set", o)] + extra
            cmds[c] = [args.binary, "run", scenario, "--out", os.path.join(out, c), "--quiet"] + sets
        first = cmds[labels[0]]
        subprocess.run(first, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # warm caches
        summary = json.load(open(os.path.join(out, labels[0], "summary.json")))
        config = summary["config"]
        sumo = config["sumo"]
        end = summary["end_time_s"]
        floor_cmd = [args.floor, sumo["config"], "--step-length", str(sumo["step_length_s"]), "--seed",
                     str(sumo["seed"]), "--end", f"{end:g}", "--"] + sumo["extra_args"]
        floor, runs, rss, inside = [], {c: [] for c in labels}, {"floor": 0.0}, {}
        for _ in range(args.repeats):
            for c in labels:  # the floor before every controller: each ratio pairs neighbours in time
                t, m = timed(floor_cmd)
                floor.append(t)
                rss["floor"] = max(rss["floor"], m)
                t, m = timed(cmds[c])
                runs[c].append((t, floor[-1]))
                rss[c] = max(rss.get(c, 0.0), m)
                inside[c] = json.load(open(os.path.join(out, c, "summary.json")))
        f = statistics.median(floor)
        simulated = summary["steps"] * sumo["step_length_s"]
        print(f"scenario        {os.path.relpath(scenario, ROOT)} {' '.join(args.overrides)}")
        print(f"simulated       0 -> {end:g} s, {summary['steps']} steps of {sumo['step_length_s']} s, "
              f"{summary['peak_users']} walkers at peak, {config['uav']['count']} UAVs")
        print(f"machine         {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
              f"load average at the end {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}")
        print(f"floor           median {f:.3f} s of {len(floor)} (sumo_floor: libsumo load + step + getIDList + "
              f"getPosition each), peak RSS {rss['floor']:.0f} MiB: {' '.join(f'{t:.2f}' for t in floor)}")
        for c in labels:
            ts = [t for t, _ in runs[c]]
            ratios = [t / fl for t, fl in runs[c]]
            w = inside[c]["wall_time_s"]
            st = w.get("swarm_stages", {})
            steps = max(1, inside[c]["steps"])
            stages = " ".join(f"{k} {1e3 * v / steps:.1f}" for k, v in st.items()) if st else ""
            print(f"{c:<15} median {statistics.median(ts):.3f} s, ratio to the floor {statistics.median(ts) / f:.3f} "
                  f"(pairwise median {statistics.median(ratios):.3f}, range {min(ratios):.3f}-{max(ratios):.3f}), "
                  f"{simulated / statistics.median(ts):.2f}x real time, peak RSS {rss[c]:.0f} MiB")
            print(f"{'':<15} inside (last run): SUMO {w['sumo']:.2f} s, swarm {w['swarm']:.2f} s "
                  f"({1e3 * w['swarm'] / steps:.1f} ms a step: {stages} ms), recording {w['recording']:.2f} s, "
                  f"total {w['total']:.2f} s")
    finally:
        shutil.rmtree(out, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=os.path.join(ROOT, "routes/parade/parade.toml"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/release/cosim/uavcosim"))
    parser.add_argument("--set", action="append", default=[], dest="overrides")
    parser.add_argument("--city", action="store_true", help="routes/city/city-20k.toml against the libsumo floor")
    parser.add_argument("--city-100k", action="store_true", help="routes/city/city-100k.toml against the floor")
    parser.add_argument("--controllers", default=",".join(CONTROLLERS), help="with --city: which, comma-separated")
    parser.add_argument("--floor", default=os.path.join(ROOT, "build/release/bench/sumo_floor"))
    args = parser.parse_args()
    if args.city or args.city_100k:
        return city(args)

    out = tempfile.mkdtemp(prefix="uavcosim-bench-")
    try:
        sets = [a for o in args.overrides for a in ("--set", o)]
        cosim_cmd = [args.binary, "run", args.scenario, "--out", out, "--quiet"] + sets
        subprocess.run(cosim_cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # warm caches
        summary = json.load(open(os.path.join(out, "summary.json")))
        config = summary["config"]
        sumo = config["sumo"]
        run = config["run"]
        cfg = sumo["config"]  # the loader resolves it to an absolute path
        begin = summary["swarm_start_time_s"] - run["warmup_s"]
        end = summary["end_time_s"]
        sumo_cmd = ["sumo", "-c", cfg, "--step-length", str(sumo["step_length_s"]), "--seed", str(sumo["seed"]),
                    "--no-step-log", "true", "--duration-log.disable", "true", "--end", f"{end:g}"] + sumo["extra_args"]

        sumo_times, cosim_times = [], []
        for _ in range(args.repeats):
            sumo_times.append(wall(sumo_cmd))
            cosim_times.append(wall(cosim_cmd))
        s, c = statistics.median(sumo_times), statistics.median(cosim_times)
        w = summary["wall_time_s"]
        print(f"scenario        {os.path.relpath(args.scenario, ROOT)} {' '.join(args.overrides)}")
        print(f"simulated       {begin:g} -> {end:g} s, {summary['steps']} steps of {sumo['step_length_s']} s, "
              f"{summary['peak_users']} walkers at peak, {config['uav']['count']} UAVs")
        print(f"machine         {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
              f"{subprocess.run(['sumo', '--version'], capture_output=True, text=True).stdout.splitlines()[0]}")
        print(f"sumo alone      median {s:.3f} s of {args.repeats}: {' '.join(f'{t:.3f}' for t in sumo_times)}")
        print(f"uavcosim run    median {c:.3f} s of {args.repeats}: {' '.join(f'{t:.3f}' for t in cosim_times)}")
        print(f"  inside (last run): SUMO {w['sumo']:.3f} s, swarm {w['swarm']:.3f} s, recording {w['recording']:.3f} s, "
              f"total {w['total']:.3f} s")
        print(f"ratio           {c / s:.3f}  (uavcosim / sumo alone)")
    finally:
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
