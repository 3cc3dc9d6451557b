#!/usr/bin/env python3
"""Throughput of `uavcosim sweep` on N cores against running the same runs one by one, and the start-up
cost of one run.

For each run length (simulated seconds of the base scenario), plans a sweep of RUNS repetitions (one
point, RUNS seeds), runs it with `--jobs 1` and with `--jobs N` (N = the cores) into fresh folders,
REPEATS times alternately, and prints the medians, the speed-up and the speed-up per core. The start-up
cost is the wall time of `uavcosim keys` (loading the binary and its shared libraries, libsumo's ~220
among them, and doing nothing) and of a run of 0.1 simulated seconds. Prints Markdown.

    scripts/bench-sweep.py [--scenario routes/parade/parade.toml] [--runs 12] [--lengths 5,60] [--repeats 3]
"""
import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def wall(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(ROOT, "routes/parade/parade.toml"))
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/release/cosim/uavcosim"))
    parser.add_argument("--runs", type=int, default=12, help="runs per sweep")
    parser.add_argument("--lengths", default="5,60", help="simulated seconds per run, comma separated")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    args = parser.parse_args()
    binary = os.path.abspath(args.binary)
    if not os.path.exists(binary):
        sys.exit(f"bench-sweep: {binary} not found: build first (scripts/build.sh release)")

    work = tempfile.mkdtemp(prefix="uavcosim-bench-sweep-")
    try:
        libraries = subprocess.run(["ldd", binary], capture_output=True, text=True).stdout.count("=>")
        keys = statistics.median(wall([binary, "keys"]) for _ in range(5))
        tiny = statistics.median(
            wall([binary, "run", args.scenario, "--out", os.path.join(work, "tiny"), "--quiet",
                  "--set", "run.duration_s=0.1", "--set", "run.threads=1"]) for _ in range(5))
        # The machine's own ceiling: the same CPU-bound process, alone and `jobs` at once.
        burn = [sys.executable, "-c", "s = 0\nfor i in range(20_000_000): s += i"]
        def burn_wall(n):
            start = time.perf_counter()
            procs = [subprocess.Popen(burn) for _ in range(n)]
            for p in procs:
                p.wait()
            return time.perf_counter() - start
        alone = statistics.median(burn_wall(1) for _ in range(3))
        together = statistics.median(burn_wall(args.jobs) for _ in range(3))
        print(f"Machine: {platform.machine()}, {os.cpu_count()} cores; {platform.platform()}\n")
        print(f"The machine's own ceiling: {args.jobs} CPU-bound processes at once do "
              f"{args.jobs * alone / together:.2f}x the work of one in the same time "
              f"({alone:.2f} s alone, {together:.2f} s for {args.jobs}).\n")
        print(f"Start-up: `uavcosim keys` (load {libraries} shared libraries, do nothing) {keys * 1000:.0f} ms; "
              f"a run of 0.1 simulated s of {os.path.relpath(args.scenario, ROOT)} {tiny * 1000:.0f} ms.\n")
        print(f"| run length [simulated s] | runs | one run alone (`uavcosim run`, SUMO and the swarm overlapped) [s] | "
              f"one by one (`--jobs 1`) [s] | `--jobs {args.jobs}` [s] | speed-up over `--jobs 1` | per core | "
              f"throughput per core against one run alone |")
        print("|---|---|---|---|---|---|---|---|")
        for length in [float(x) for x in args.lengths.split(",")]:
            sweep = os.path.join(work, f"sweep-{length:g}.toml")
            with open(sweep, "w") as f:
                f.write(f"base = '{os.path.abspath(args.scenario)}'\nrepetitions = {args.runs}\n"
                        f"[set]\n\"run.duration_s\" = {length!r}\n\"run.record_users_every_s\" = 0.0\n")
            times = {1: [], args.jobs: []}
            alone_runs = []  # the same base and length as one plain run: what a user runs by hand
            for r in range(args.repeats):
                out = os.path.join(work, f"alone-{length:g}-{r}")
                alone_runs.append(wall([binary, "run", args.scenario, "--out", out, "--quiet",
                                        "--set", f"run.duration_s={length!r}", "--set", "run.record_users_every_s=0.0"]))
                shutil.rmtree(out)
                for jobs in (1, args.jobs):
                    out = os.path.join(work, f"out-{length:g}-{jobs}-{r}")
                    times[jobs].append(wall([binary, "sweep", sweep, "--out", out, "--jobs", str(jobs), "--quiet"]))
                    shutil.rmtree(out)
            one, many = statistics.median(times[1]), statistics.median(times[args.jobs])
            single = statistics.median(alone_runs)
            print(f"| {length:g} | {args.runs} | {single:.2f} | {one:.2f} | {many:.2f} | {one / many:.2f}x | "
                  f"{one / many / args.jobs:.2f} | {args.runs * single / many / args.jobs:.2f} |")
        print(f"\nMedians of {args.repeats} alternating repeats; wall time of the whole `uavcosim sweep` "
              f"(planning, runs, collect). "
              f"The last column is the sweep's runs per second per core over one plain run's (which overlaps "
              f"SUMO and the swarm on two threads; a sweep's runs take the loop's sequential order, "
              f"run.overlap_sumo = false).")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
