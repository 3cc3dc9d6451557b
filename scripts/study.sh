#!/usr/bin/env bash
# Regenerates every table and figure of docs/reproduction.md from nothing: the shipped sweeps of sections
# 6-7 (uavcosim sweep: a rerun reuses the complete runs of the same parameters), their tables
# (scripts/study-tables.py writes them into the page between its markers) and figures (uavcosim plot,
# copied into docs/figures/study/), the single runs behind the maps and timelines of sections 2-3, and the
# tables of sections 2-5 (scripts/reading-study.py --fill, into the page's own markers; skip them with
# STUDY_SKIP_READING=1). Only the prose is written by hand: check it against the new tables.
# From nothing, on the 2-core machine of docs/performance.md: 78 minutes (4,693 s) measured 2026-12-16 with
# other builds and tests running beside it (34 minutes on an idle machine before this version's six
# controllers, gatherings and 19-start first experiment); sections 2-5's tables (reading-study.py) are
# 31 minutes of it. The four anticipation sweeps (issue 18) add about 19 minutes one run at a time
# (measured 2026-12-19 with --jobs 1 and a build beside them).
#   scripts/study.sh [OUT]        # default out/study; rerun to resume: a sweep folder and reading-study.py
#                                 # reuse a complete run only of the same build (summary.json build_id) and
#                                 # redo the others (after a rebuild: all of them, into the same OUT)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/study}
bin=${UAVCOSIM_BIN:-build/release/cosim/uavcosim}
[ -x "$bin" ] || scripts/build.sh release
start=$(date +%s)
sweeps=(routes/study/turn routes/study/split routes/study/share routes/study/speed routes/study/size
        routes/study/gathering routes/study/gathering-walking routes/paper/fig5 routes/paper/fig5-walking
        routes/study/starve routes/study/city
        # Issue 18's anticipation study: four crowds built to break a reactive swarm, the robust and
        # proactive readings against kmeans and flocking + switching (study-tables.py's "anticipation").
        routes/study/anticipation-fast-turn routes/study/anticipation-stop-go routes/study/anticipation-split
        routes/study/anticipation-braunschweig)
for s in "${sweeps[@]}"; do
  name=$(basename "$s")
  t0=$(date +%s)
  "$bin" sweep "$s.sweep.toml" --out "$out/$name" --quiet
  echo "study: $name done in $(( $(date +%s) - t0 )) s"
done
mkdir -p docs/figures/study
plot() {  # plot DIR NAME ARGS...: the sweep figure(s) of DIR, copied as docs/figures/study/NAME*.png
  local dir=$1 name=$2
  shift 2
  "$bin" plot "$out/$dir" "$@" > /dev/null
  for f in "$out/$dir"/figures/sweep*.png; do
    local suffix
    suffix=$(basename "$f" .png)
    suffix=${suffix#sweep}
    cp "$f" "docs/figures/study/$name$suffix.png"
  done
}
rm -f docs/figures/study/*.png
# Single runs for the trajectory maps and the timeline: the first experiment (Fig. 1, Fig. 3) under the
# printed controller, the robust reading and flocking, and the rectangle (Fig. 2) with thermal noise and
# the paper's targets under the robust reading.
run_and_plot() {  # NAME SCENARIO FIGURE ARGS...: run SCENARIO with ARGS into $out/runs/NAME, keep FIGURE
  local name=$1 scenario=$2 figure=$3
  shift 3
  "$bin" run "$scenario" --out "$out/runs/$name" --quiet "$@"
  "$bin" plot "$out/runs/$name" > /dev/null
  cp "$out/runs/$name/figures/$figure.png" "docs/figures/study/$name-$figure.png"
}
run_and_plot first-experiment-paper routes/paper/first-experiment.toml map
run_and_plot first-experiment-robust routes/paper/first-experiment.toml map --set control.reading=robust
run_and_plot first-experiment-flocking routes/paper/first-experiment.toml map --mode flocking
run_and_plot fig2-robust-thermal routes/paper/rectangle.toml timeline --set control.reading=robust \
  --set radio.noise_dbm=-102.2 --set qos.premium_target_mbps=300 --set qos.regular_target_mbps=100
run_and_plot fig2-paper-thermal routes/paper/rectangle.toml timeline \
  --set radio.noise_dbm=-102.2 --set qos.premium_target_mbps=300 --set qos.regular_target_mbps=100
plot fig5 fig5 --x uav.count --by control.reading
plot fig5-walking fig5-walking --x uav.count --by control.reading
for s in speed size share; do plot "$s" "$s" --by control.mode+control.reading; done
python3 scripts/study-tables.py --out-root "$out"
if [ "${STUDY_SKIP_READING:-0}" != 1 ]; then
  # Sections 2-5: each study's tables into the page's <!-- reading-study NAME --> regions, and the whole
  # Markdown beside the runs.
  t0=$(date +%s)
  reading() {  # STUDY ARGS...
    local study=$1
    shift
    python3 scripts/reading-study.py "$study" "$@" --binary "$bin" --out "$out/reading-study" \
      --fill docs/reproduction.md > "$out/reading-$study.md"
  }
  reading first --seeds 19
  reading timeline --seeds 3
  reading verdict --seeds 5
  reading rescue --seeds 3
  reading ablation --seeds 3 --paper-plus
  echo "study: sections 2-5's tables (reading-study.py) in $(( $(date +%s) - t0 )) s"
fi
echo "study: everything in $(( $(date +%s) - start )) s"
