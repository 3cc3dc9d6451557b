#!/usr/bin/env python3
"""The paper's reading against the robust one, on crowds built to break them.

Four studies of (case, variant, seed) runs of `uavcosim run`, two at a time, one swarm thread per run.
Every figure of the tables in docs/model.md ("The robust reading") and docs/reproduction.md sections 3-5
comes from this script. It prints Markdown, each table in a region

    <!-- reading-study NAME -->
    ...
    <!-- end reading-study -->

and with --fill PAGE replaces the regions of PAGE that this study makes (scripts/page_regions.py), so
scripts/study.sh regenerates the page without copying by hand. A run is reused when its folder holds a
complete run of the same build with the same overrides: the rule of `uavcosim sweep` (docs/sweeps.md),
its summary.json's build_id equal to the binary's (`uavcosim --build-id`).

    scripts/reading-study.py ablation [--seeds N]   # robust minus each departure (--paper-plus: paper plus each)
    scripts/reading-study.py verdict  [--seeds N]   # both readings x K = 4, 8, 16 on the paper's settings
    scripts/reading-study.py rescue   [--seeds N]   # the fewest departures that make the paper's reading work
    scripts/reading-study.py timeline [--seeds N]   # the paper's Fig. 2 over time: switches, failure, recovery
    scripts/reading-study.py first    [--seeds N]   # the first experiment from random starts, fixed and walking
    ... --fill docs/reproduction.md                 # and write its tables into the page

Seed r sets sumo.seed = r and uav.initial_seed = r. Metrics come from each run's summary.json:
`converged` (the last third of the run, after formation) and `time_averaged` (the whole run), per class;
cells are mean ± standard deviation over the seeds. Runs already complete in --out are reused.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import statistics
import subprocess
import sys

from page_regions import fill_regions, slug

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PARADE = "routes/parade/parade.toml"

# A case: a scenario and the overrides that make it; each is a crowd a user will meet.
CASES = {
    "parade": (PARADE, []),
    "parade 150/50 Mbps": (PARADE, ["qos.premium_target_mbps=150", "qos.regular_target_mbps=50"]),
    "parade, swarm 0.7-1.3 km east": (PARADE, ["uav.initial_box_m=[700.0,-100.0,1300.0,100.0]"]),
    "parade, capacity 40 (full UAVs)": (PARADE, ["uav.capacity=40"]),
    "split (T, 200 walkers)": ("routes/split/split.toml", ["run.duration_s=450"]),
    "turn (L corner)": ("routes/turn/turn.toml", []),
    "rectangle, fixed users": ("routes/paper/rectangle.toml", []),
    "rectangle, walking": ("routes/paper/rectangle-walking.toml", []),
    # A premium block beside a regular crowd, fewer UAVs, slow convergence: the class where a trigger
    # that waits for a stalled rate never fires (routes/study/gathering*.toml; issue 17).
    "gathering, dense block, fixed": ("routes/study/gathering.toml", ["users.file=gathering-dense.users.csv"]),
    "gathering, tight block, walking": ("routes/study/gathering-walking.toml", ["sumo.config=gathering-tight.sumocfg"]),
}

# The robust reading's departures from the paper, as (key, paper value, robust value).
DEPARTURES = [
    ("control.attraction", "constant", "qos"),
    ("control.repulsion_set", "co_channel", "unconnected"),
    ("control.over_capacity_reading", "text", "equation"),
    ("control.user_terms", "mean", "sum"),
    ("control.velocity_damping_per_s", "1.0", "0.0"),
    ("control.separation_barrier_mps2", "5.0", "0.0"),
    ("control.lattice_range_m", "120.0", "0.0"),
    ("control.seek_speed_mps", "12.0", "0.0"),
    ("control.release_idle_channels", "true", "false"),
    ("control.switch_reach_horizon_s", "30.0", "0.0"),
    ("control.switch_keeps_regular_coverage", "true", "false"),
    ("uav.overflow_to_next_uav", "true", "false"),
]

# Departures measured and left out of the robust reading (they did not help across the cases).
ALTERNATIVES = [
    ("control.attract_unserved", "true"),
    ("control.repulsion", "constant"),
    ("control.user_gradient", "sigma1"),
    ("control.switch_clock", "per_uav"),
]


def ablation_variants(paper_plus):
    out = [("paper", ["control.reading=paper"]), ("robust", ["control.reading=robust"])]
    for key, robust_value, paper_value in DEPARTURES:
        out.append((f"robust, {key.split('.')[1]} = {paper_value}", ["control.reading=robust", f"{key}={paper_value}"]))
    for key, value in ALTERNATIVES:
        out.append((f"robust, {key.split('.')[1]} = {value}", ["control.reading=robust", f"{key}={value}"]))
    if paper_plus:
        for key, robust_value, _ in DEPARTURES:
            out.append((f"paper, {key.split('.')[1]} = {robust_value}", ["control.reading=paper", f"{key}={robust_value}"]))
    return out


def verdict_variants():
    out = []
    for reading in ("paper", "robust"):
        for k in (4, 8, 16):
            out.append((f"{reading}, K = {k}", [f"control.reading={reading}", f"radio.channels={k}"]))
    out.append(("flocking, K = 8", ["control.mode=flocking"]))
    out.append(("flocking + switching, K = 8", ["control.mode=flocking_switching"]))
    out.append(("static, K = 8", ["control.mode=static"]))
    return out


def score(summary):
    """What `rescue` maximises: converged premium plus regular satisfaction."""
    c = summary["converged"]
    return c["premium"]["satisfied_frac"] + c["regular"]["satisfied_frac"]


def rescue(a):
    """Greedy forward selection from the paper's reading: each round adds the one departure that raises the
    mean converged satisfaction (premium + regular) over the seeds most, until none raises it by 0.02."""
    scenario, case_sets = CASES[a.cases[0] if a.cases else "rectangle, fixed users"]
    chosen = []
    seeds = range(1, a.seeds + 1)

    def mean_score(extra, pool):
        sets = ["control.reading=paper"] + [f"{k}={v}" for k, v in extra]
        tag = "paper" + "".join(f"+{k.split('.')[1]}" for k, _ in extra)
        futures = [pool.submit(run, a.binary, scenario, os.path.join(a.out, "rescue", tag, f"seed{seed}"),
                               case_sets + sets + [f"sumo.seed={seed}", f"uav.initial_seed={seed}"]) for seed in seeds]
        return statistics.mean(score(f.result()) for f in futures)

    lines = [f"From `scripts/reading-study.py rescue --seeds {a.seeds}` on `{scenario}`"
             + (f" with `{' '.join(case_sets)}`" if case_sets else "") +
             " (converged premium + regular satisfaction, 2 = everyone satisfied; mean over seeds 1.."
             f"{a.seeds}):", "", "| round | departure added | score |", "|---|---|---|"]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        best = mean_score([], pool)
        lines.append(f"| 0 | (the paper's reading) | {best:.2f} |")
        for round_ in range(1, len(DEPARTURES) + len(ALTERNATIVES) + 1):
            options = [(k, v) for k, v in [(k, v) for k, v, _ in DEPARTURES] + ALTERNATIVES if k not in {c for c, _ in chosen}]
            scored = [(mean_score(chosen + [o], pool), o) for o in options]
            value, option = max(scored, key=lambda x: x[0])
            if value < best + 0.02:
                lines.append(f"| {round_} | none raises it by 0.02 (best: `{option[0]} = {option[1]}`, {value:.2f}) | |")
                break
            chosen.append(option)
            best = value
            lines.append(f"| {round_} | `{option[0]} = {option[1]}` | {value:.2f} |")
    return {"rescue": "\n".join(lines)}

FIRST_CASES = [
    ("fixed users", "routes/paper/first-experiment.toml", []),
    ("walking", "routes/paper/first-experiment-walking.toml", []),
    ("fixed users, thermal noise, 300/100 Mbps", "routes/paper/first-experiment.toml",
     ["radio.noise_dbm=-102.2", "qos.premium_target_mbps=300", "qos.regular_target_mbps=100"]),
    ("walking, thermal noise, 300/100 Mbps", "routes/paper/first-experiment-walking.toml",
     ["radio.noise_dbm=-102.2", "qos.premium_target_mbps=300", "qos.regular_target_mbps=100"]),
]
FIRST_VARIANTS = [("paper", ["control.reading=paper"]), ("robust", ["control.reading=robust"]),
                  ("flocking", ["control.mode=flocking"]),
                  ("flocking + switching", ["control.mode=flocking_switching"])]


def final_uavs(out):
    """The UAVs' rows of the last instant of uavs.csv: [(x_m, y_m, channel), ...] of the alive ones."""
    rows = list(csv.DictReader(open(os.path.join(out, "uavs.csv"))))
    last = rows[-1]["time_s"]
    return [(float(r["x_m"]), float(r["y_m"]), int(r["channel"])) for r in rows
            if r["time_s"] == last and r["alive"] == "1"]


def mean_speed_mps(out, from_time_s):
    """The alive UAVs' mean horizontal speed over uavs.csv's rows from `from_time_s` on [m/s]."""
    speeds = [(float(r["vx_mps"]) ** 2 + float(r["vy_mps"]) ** 2) ** 0.5
              for r in csv.DictReader(open(os.path.join(out, "uavs.csv")))
              if float(r["time_s"]) >= from_time_s and r["alive"] == "1"]
    return statistics.mean(speeds) if speeds else 0.0


# The first experiment's "near target": both classes' converged fulfilment, the mean of min(C/ρ, 1) over
# the class's users and the last 50 s, at least this; "settled": the UAVs' mean speed in that window below
# SETTLED_MPS (a formation that holds still, not one that oscillates through the targets).
NEAR_TARGET_FULFILMENT = 0.9
SETTLED_MPS = 0.5


def first(a):
    """The first experiment (2 premium users 40 m apart, 1 regular 250 m away, 2 UAVs, 150 s) from random
    starts in the scenario's box, fixed and walking, under Table 1 and the thermal-noise reading."""
    seeds = range(1, a.seeds + 1)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        jobs = {}
        for name, scenario, sets in FIRST_CASES:
            for variant, variant_sets in FIRST_VARIANTS:
                for seed in seeds:
                    out = os.path.join(a.out, "first", slug(name), f"{variant}-seed{seed}")
                    jobs[(name, variant, seed)] = (out, pool.submit(
                        run, a.binary, scenario, out, sets + variant_sets +
                        ["uav.initial=random", f"sumo.seed={seed}", f"uav.initial_seed={seed}"]))
        lines = [f"From `scripts/reading-study.py first --seeds {a.seeds}` (mean ± sd over seeds 1..{a.seeds}: "
                 "seed r draws both UAV starts uniformly in the scenario's `initial_box_m`, 500 m × 250 m around "
                 "the users, and the walking speeds; P = the two premium users, R = the regular one; converged "
                 "= the last 50 s; separation and channels at t = 150 s; near target = both classes' converged "
                 f"fulfilment, the mean of min(C/ρ, 1), at least {NEAR_TARGET_FULFILMENT}; settled = the UAVs' mean "
                 f"speed over the last 50 s below {SETTLED_MPS} m/s, fixed users only: walking UAVs follow their crowd):", "",
                 "| case | controller | P satisfied | R satisfied | P mean rate [Mbps] | R mean rate [Mbps] "
                 "| separation at the end [m] | seeds ending on two channels | flown per UAV [m] "
                 "| seeds near target | of them settled |",
                 "|---|---|---|---|---|---|---|---|---|---|---|"]
        for name, scenario, sets in FIRST_CASES:
            for variant, _ in FIRST_VARIANTS:
                runs = [jobs[(name, variant, seed)] for seed in seeds]
                summaries = [future.result() for _, future in runs]
                ends = [final_uavs(out) for out, _ in runs]
                separation = [((u[0][0] - u[1][0]) ** 2 + (u[0][1] - u[1][1]) ** 2) ** 0.5 for u in ends]
                two_channels = sum(1 for u in ends if len({c for _, _, c in u}) == 2)
                near = [(out, r) for (out, _), r in zip(runs, summaries)
                        if min(r["converged"][c]["fulfilment"] for c in ("premium", "regular")) >= NEAR_TARGET_FULFILMENT]
                settled = sum(1 for out, r in near if mean_speed_mps(out, r["converged"]["from_time_s"]) < SETTLED_MPS)
                conv = lambda cls, key: [r["converged"][cls][key] for r in summaries]
                lines.append(
                    f"| {name} | {variant} | {cell(conv('premium', 'satisfied_frac'), '{:.2f}')} "
                    f"| {cell(conv('regular', 'satisfied_frac'), '{:.2f}')} "
                    f"| {cell(conv('premium', 'mean_rate_mbps'), '{:.0f}')} "
                    f"| {cell(conv('regular', 'mean_rate_mbps'), '{:.0f}')} | {cell(separation, '{:.0f}')} "
                    f"| {two_channels} of {len(ends)} | {cell([r['mean_distance_flown_m'] for r in summaries], '{:.0f}')} "
                    f"| {len(near)} of {len(ends)} | {'–' if 'walking' in scenario else f'{settled} of {len(near)}'} |")
    return {"first": "\n".join(lines)}

TIMELINE_CASES = [
    ("rectangle, fixed users", "routes/paper/rectangle.toml", []),
    ("rectangle, walking", "routes/paper/rectangle-walking.toml", []),
    ("rectangle, fixed users, thermal noise, 300/100 Mbps", "routes/paper/rectangle-paper-targets.toml",
     ["radio.noise_dbm=-102.2"]),
    ("rectangle, walking, thermal noise, 300/100 Mbps", "routes/paper/rectangle-walking.toml",
     ["radio.noise_dbm=-102.2", "qos.premium_target_mbps=300", "qos.regular_target_mbps=100"]),
]
TIMELINE_TIMES_S = [5, 10, 15, 20, 30, 60, 100, 300]


def timeline(a):
    """Premium and regular mean rate and satisfied fraction at fixed times (from the swarm's start), the
    first channel switch, and how long after the failure premium satisfaction is back at its level of just
    before it (0 when it never drops; "never" counts the seeds where it does not come back)."""
    seeds = range(1, a.seeds + 1)
    lines = [f"From `scripts/reading-study.py timeline --seeds {a.seeds}` (mean over seeds 1..{a.seeds}; each cell "
             "is premium / regular; 30 % of the UAVs fail at t = 15 s; rates in Mbps, unserved users count as 0):", ""]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        jobs = {}
        for name, scenario, sets in TIMELINE_CASES:
            for reading in ("paper", "robust"):
                for seed in seeds:
                    out = os.path.join(a.out, "timeline", name.replace(" ", "_").replace(",", "").replace("/", "-"),
                                       f"{reading}-seed{seed}")
                    jobs[(name, reading, seed)] = (out, pool.submit(
                        run, a.binary, scenario, out,
                        sets + [f"control.reading={reading}", f"sumo.seed={seed}", f"uav.initial_seed={seed}"]))
        for name, scenario, sets in TIMELINE_CASES:
            lines += [f"*{name}*: `{scenario}`" + (f" with `{' '.join(sets)}`" if sets else ""), ""]
            lines.append("| reading | | " + " | ".join(f"t = {t} s" for t in TIMELINE_TIMES_S) +
                         " | first switch [s] | premium back to its pre-failure level, after the failure [s] |")
            lines.append("|---|---|" + "---|" * (len(TIMELINE_TIMES_S) + 2))
            for reading in ("paper", "robust"):
                rates, sats, first_switch, recovered = [], [], [], []
                for seed in seeds:
                    out, future = jobs[(name, reading, seed)]
                    summary = future.result()
                    begin = summary["swarm_start_time_s"]
                    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
                    at = lambda t: min(rows, key=lambda r: abs(float(r["time_s"]) - begin - t))
                    rates.append([(float(at(t)["mean_rate_premium_mbps"]), float(at(t)["mean_rate_regular_mbps"]))
                                  for t in TIMELINE_TIMES_S])
                    sats.append([(float(at(t)["satisfied_frac_premium"]), float(at(t)["satisfied_frac_regular"]))
                                 for t in TIMELINE_TIMES_S])
                    switches = summary["channel_switches"]
                    first_switch.append(switches[0]["time_s"] - begin if switches else float("nan"))
                    # Recovery: after the failure, the first step back at the level of just before it,
                    # once it has dropped below (no drop: 0 s).
                    before = float(at(14.9)["satisfied_frac_premium"])
                    after = [(float(r["time_s"]) - begin, float(r["satisfied_frac_premium"])) for r in rows
                             if float(r["time_s"]) - begin > 15.0]
                    drop = next((i for i, (_, v) in enumerate(after) if v < before - 1e-9), None)
                    if drop is None:
                        recovered.append(0.0)
                    else:
                        back = next((t for t, v in after[drop:] if v >= before - 1e-9), None)
                        recovered.append(back - 15.0 if back is not None else float("nan"))
                mean = lambda xs: statistics.mean(xs)
                rate_cells = [f"{mean([r[i][0] for r in rates]):.0f} / {mean([r[i][1] for r in rates]):.1f} Mbps"
                              for i in range(len(TIMELINE_TIMES_S))]
                sat_cells = [f"{mean([r[i][0] for r in sats]):.2f} / {mean([r[i][1] for r in sats]):.2f}"
                             for i in range(len(TIMELINE_TIMES_S))]
                def maybe(xs):
                    found = [x for x in xs if x == x]
                    if len(found) == len(xs):
                        return f"{mean(found):.1f}"
                    return (f"{mean(found):.1f} ({len(found)} of {len(xs)} seeds; never in the others)" if found
                            else "never")
                lines.append(f"| {reading} | mean rate | " + " | ".join(rate_cells) +
                             f" | {maybe(first_switch)} | {maybe(recovered)} |")
                lines.append(f"| {reading} | satisfied | " + " | ".join(sat_cells) + " | | |")
            lines.append("")
    return {"timeline": "\n".join(lines)}


_BUILD_ID = {}


def build_id(binary):
    """The build_id that `binary` writes into its summaries (`uavcosim --build-id`)."""
    if binary not in _BUILD_ID:
        _BUILD_ID[binary] = json.loads(subprocess.run([binary, "--build-id"], check=True, stdout=subprocess.PIPE,
                                                      text=True).stdout)
    return _BUILD_ID[binary]


def is_done(summary_file, binary):
    """uavcosim's own rule (docs/sweeps.md): complete, and written by this very build."""
    try:
        summary = json.load(open(summary_file))
    except (OSError, ValueError):
        return False
    return summary.get("status") == "complete" and summary.get("build_id") == build_id(binary)


def run(binary, scenario, out, sets):
    """One run, reused when `out` holds a complete run of the same build with the same overrides."""
    summary = os.path.join(out, "summary.json")
    stamp = os.path.join(out, "study-run.json")
    key = {"scenario": scenario, "sets": sets}
    fresh = not (is_done(summary, binary) and os.path.exists(stamp) and json.load(open(stamp)) == key)
    if fresh:
        cmd = [binary, "run", os.path.join(ROOT, scenario), "--out", out, "--quiet", "--set", "run.threads=1", "--set", "run.overlap_sumo=false",
               "--set", "run.record_users_every_s=0"]
        for s in sets:
            cmd += ["--set", s]
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"reading-study: {' '.join(cmd)} failed:\n{done.stderr}")
        json.dump(key, open(stamp, "w"))
    return json.load(open(summary))


def cell(values, fmt):
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{fmt.format(statistics.mean(values))} ± {fmt.format(sd)}"


VERDICT_CASES = ["rectangle, fixed users", "rectangle, walking", "parade", "parade 150/50 Mbps"]


def region_names(study):
    """The names of the tables `study` makes (with its default cases), as the page's regions name them."""
    if study in ("first", "timeline", "rescue"):
        return [study]
    cases = list(CASES) if study == "ablation" else VERDICT_CASES
    return ([f"{study}/{slug(c)}" for c in cases] + [f"{study}/across"] +
            (["ablation/paper-robust"] if study == "ablation" else []))


def grid(a):
    """ablation and verdict: every (case, variant, seed) run; one table per case, one across the cases and,
    for ablation, the paper's and the robust reading's rows of every case side by side."""
    variants = ablation_variants(a.paper_plus) if a.study == "ablation" else verdict_variants()
    cases = a.cases or (list(CASES) if a.study == "ablation" else VERDICT_CASES)
    seeds = range(1, a.seeds + 1)
    command = f"scripts/reading-study.py {a.study} --seeds {a.seeds}" + (" --paper-plus" if a.paper_plus else "")
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for c in cases:
            scenario, case_sets = CASES[c]
            for v, (name, sets) in enumerate(variants):
                for seed in seeds:
                    out = os.path.join(a.out, a.study, c.replace(" ", "_").replace("/", "-").replace(",", ""), f"v{v}-seed{seed}")
                    jobs[(c, v, seed)] = pool.submit(run, a.binary, scenario, out,
                                                     case_sets + sets + [f"sumo.seed={seed}", f"uav.initial_seed={seed}"])
    results = {key: future.result() for key, future in jobs.items()}
    blocks = {}
    for c in cases:
        scenario, case_sets = CASES[c]
        lines = [f"*{c}*: `{scenario}`" + (f" with `{' '.join(case_sets)}`" if case_sets else "") +
                 f", from `{command}` (mean ± sd over seeds 1..{a.seeds}; P = premium, R = regular; converged = "
                 "the last third of the run, whole = the whole run):", "",
                 "| variant | P satisfied (converged) | P served (converged) | R satisfied (converged) | R served (converged) "
                 "| P satisfied (whole) | R satisfied (whole) | switches | min separation, converged [m] | backhaul connected, converged "
                 "| flown per UAV [m] |",
                 "|---|---|---|---|---|---|---|---|---|---|---|"]
        for v, (name, _) in enumerate(variants):
            runs = [results[(c, v, s)] for s in seeds]
            cells = [cell([r["converged"]["premium"]["satisfied_frac"] for r in runs], "{:.2f}"),
                     cell([r["converged"]["premium"]["served_frac"] for r in runs], "{:.2f}"),
                     cell([r["converged"]["regular"]["satisfied_frac"] for r in runs], "{:.2f}"),
                     cell([r["converged"]["regular"]["served_frac"] for r in runs], "{:.2f}"),
                     cell([r["time_averaged"]["premium"]["satisfied_frac"] for r in runs], "{:.2f}"),
                     cell([r["time_averaged"]["regular"]["satisfied_frac"] for r in runs], "{:.2f}"),
                     cell([len(r["channel_switches"]) for r in runs], "{:.0f}"),
                     cell([r["converged"]["min_uav_separation_m"] or 0.0 for r in runs], "{:.0f}"),
                     cell([r["converged"]["backhaul_connected_frac"] for r in runs], "{:.2f}"),
                     cell([r["mean_distance_flown_m"] for r in runs], "{:.0f}")]
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
        blocks[f"{a.study}/{slug(c)}"] = "\n".join(lines)

    # One line per variant over every case: what a departure is worth across crowds, not in one.
    def case_mean(c, v, metric):
        return statistics.mean(metric(results[(c, v, s)]) for s in seeds)
    p_sat = lambda r: r["converged"]["premium"]["satisfied_frac"]
    r_sat = lambda r: r["converged"]["regular"]["satisfied_frac"]
    sep = lambda r: r["converged"]["min_uav_separation_m"] or 0.0
    reference = 1 if a.study == "ablation" else 0
    lines = [f"From `{command}`: the mean over the {len(cases)} cases of each case's mean over seeds (converged "
             "window); `worse in` lists the cases where premium or regular satisfaction is at least 0.05 below "
             f"the `{variants[reference][0]}` row.", "",
             "| variant | P satisfied | R satisfied | min separation [m] | worse in |", "|---|---|---|---|---|"]
    for v, (name, _) in enumerate(variants):
        worse = [c for c in cases if v != reference and (
            case_mean(c, v, p_sat) < case_mean(c, reference, p_sat) - 0.05 or
            case_mean(c, v, r_sat) < case_mean(c, reference, r_sat) - 0.05)]
        lines.append(f"| {name} | {statistics.mean(case_mean(c, v, p_sat) for c in cases):.2f} "
                     f"| {statistics.mean(case_mean(c, v, r_sat) for c in cases):.2f} "
                     f"| {statistics.mean(case_mean(c, v, sep) for c in cases):.0f} | {'; '.join(worse) or '-'} |")
    blocks[f"{a.study}/across"] = "\n".join(lines)

    if a.study == "ablation":
        paper, robust = 0, 1
        lines = [f"The `paper` and `robust` rows of each case's table of `{command}` (mean ± sd over seeds "
                 f"1..{a.seeds}, converged window):", "",
                 "| case | paper: P / R satisfied | robust: P / R satisfied | robust: R served | robust: min separation [m] "
                 "| robust: backhaul connected | robust: flown per UAV [m] |", "|---|---|---|---|---|---|---|"]
        for c in cases:
            def of(v, metric, fmt):
                return cell([metric(results[(c, v, s)]) for s in seeds], fmt)
            lines.append(
                f"| {c} | {of(paper, p_sat, '{:.2f}')} / {of(paper, r_sat, '{:.2f}')} "
                f"| {of(robust, p_sat, '{:.2f}')} / {of(robust, r_sat, '{:.2f}')} "
                f"| {of(robust, lambda r: r['converged']['regular']['served_frac'], '{:.2f}')} "
                f"| {of(robust, sep, '{:.0f}')} "
                f"| {of(robust, lambda r: r['converged']['backhaul_connected_frac'], '{:.2f}')} "
                f"| {of(robust, lambda r: r['mean_distance_flown_m'], '{:.0f}')} |")
        blocks["ablation/paper-robust"] = "\n".join(lines)
    return blocks


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("study", choices=["ablation", "verdict", "rescue", "timeline", "first"])
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--cases", nargs="*", default=None, help="case names (default: all of the study)")
    p.add_argument("--paper-plus", action="store_true", help="ablation: also the paper with each departure alone")
    p.add_argument("--out", default=os.path.join(ROOT, "out/reading-study"))
    p.add_argument("--binary", default=os.path.join(ROOT, "build/release/cosim/uavcosim"))
    p.add_argument("--fill", nargs="+", metavar="PAGE", default=[],
                   help="write the tables into PAGE's regions <!-- reading-study NAME --> of this study "
                        "(NAME: first, rescue, timeline, STUDY/across, STUDY/<case>, ablation/paper-robust)")
    a = p.parse_args()
    blocks = {"rescue": rescue, "timeline": timeline, "first": first}.get(a.study, grid)(a)
    for name, text in blocks.items():
        print(f"<!-- reading-study {name} -->\n{text.rstrip()}\n<!-- end reading-study -->\n")
    for page in a.fill:
        try:
            count = fill_regions(page, "reading-study", blocks,
                                 owns=lambda name: name == a.study or name.startswith(a.study + "/"))
        except ValueError as e:
            sys.exit(f"reading-study: {e}")
        print(f"reading-study: {count} {a.study} tables written into {os.path.relpath(page, ROOT)}", file=sys.stderr)

if __name__ == "__main__":
    main()
