#!/usr/bin/env bash
# Regenerates the data, tables and figures of docs/reproduction.md's Fig. 5 and verdict sections: the
# shipped sweeps (uavcosim sweep: a rerun reuses the complete runs of the same parameters), their tables
# (scripts/study-tables.py writes them into the page between its markers) and figures (uavcosim plot,
# copied into docs/figures/study/), then the tables of the page's sections 2-5 (scripts/reading-study.py,
# whose Markdown it prints; skip with STUDY_SKIP_READING=1). From nothing, on 2 cores: about 36 minutes
# for the sweeps (measured with other work on the machine) and 20 for reading-study.py.
#   scripts/study.sh [OUT]        # default out/study; use a fresh OUT after a rebuild: a sweep folder
#                                 # reuses its complete runs whatever binary wrote them
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/study}
bin=${UAVCOSIM_BIN:-build/release/cosim/uavcosim}
[ -x "$bin" ] || scripts/build.sh release
start=$(date +%s)
sweeps=(routes/study/turn routes/study/split routes/study/share routes/study/speed routes/study/size
        routes/paper/fig5 routes/paper/fig5-walking routes/study/city)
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
  # Sections 2-5: the Markdown tables on stdout, to paste where the page names each command.
  python3 scripts/reading-study.py timeline --seeds 3 > "$out/reading-timeline.md"
  python3 scripts/reading-study.py verdict --seeds 5 > "$out/reading-verdict.md"
  python3 scripts/reading-study.py rescue --seeds 3 > "$out/reading-rescue.md"
  python3 scripts/reading-study.py ablation --seeds 3 --paper-plus > "$out/reading-ablation.md"
  echo "study: sections 2-5's tables in $out/reading-*.md"
fi
echo "study: everything in $(( $(date +%s) - start )) s"
