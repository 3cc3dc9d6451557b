#!/usr/bin/env bash
# The controller regression: every shipped scenario (routes/**/*.toml) under every built-in controller
# (qos with the paper's, the robust, the proactive and the constrained reading, flocking, flocking_switching, static,
# kmeans), 40 simulated seconds each
# (past the parade's failures at 15 s and several k-means re-plans), and the SHA-256 of each CSV output.
#
#   tests/regression/controller_hashes.sh BINARY SOURCE_DIR record   # writes tests/fixtures/regression/controller-hashes.txt
#   tests/regression/controller_hashes.sh BINARY SOURCE_DIR check    # compares against it (exit 1, naming each difference)
#
# routes/city/ is left out: its scenarios are issue 16's city-scale benchmarks (20,000 and 100,000
# walkers, scripts/bench-cosim.py --city), minutes per controller here.
#
# The recorded file was made from the main branch before the controllers moved behind one interface;
# a change that alters outputs on purpose re-records it (`record`) and says why in its commit.
set -euo pipefail
binary=$1
source_dir=$(cd "$2" && pwd)
action=${3:-check}
expected="$source_dir/tests/fixtures/regression/controller-hashes.txt"
work=$(mktemp -d "${TMPDIR:-/tmp}/uavcosim-regression.XXXXXX")
trap 'rm -rf "$work"' EXIT

controllers=("qos-paper:--set control.mode=qos --set control.reading=paper"
             "qos-robust:--set control.mode=qos --set control.reading=robust"
             "qos-proactive:--set control.mode=qos --set control.reading=proactive"
             "qos-constrained:--set control.mode=qos --set control.reading=constrained"
             "flocking:--set control.mode=flocking"
             "flocking_switching:--set control.mode=flocking_switching"
             "static:--set control.mode=static"
             "kmeans:--set control.mode=kmeans")
actual="$work/hashes.txt"
: >"$actual"
cd "$source_dir"
for scenario in $(find routes -name '*.toml' ! -name '*.sweep.toml' ! -path 'routes/city/*' | LC_ALL=C sort); do
  for entry in "${controllers[@]}"; do
    name=${entry%%:*}
    # shellcheck disable=SC2206
    sets=(${entry#*:})
    out="$work/$(echo "$scenario" | tr '/' '_')-$name"
    if ! "$binary" run "$scenario" --out "$out" --quiet "${sets[@]}" --set run.duration_s=40 >"$out.log" 2>&1; then
      echo "FAILED: $scenario under $name:" >&2
      cat "$out.log" >&2
      exit 1
    fi
    for csv in timeseries.csv uavs.csv users.csv; do
      echo "$scenario $name $csv $(sha256sum "$out/$csv" | cut -d' ' -f1)" >>"$actual"
    done
    rm -rf "$out"
  done
done

if [ "$action" = record ]; then
  mkdir -p "$(dirname "$expected")"
  cp "$actual" "$expected"
  echo "recorded $(wc -l <"$expected") hashes in $expected"
  exit 0
fi
if ! diff -u "$expected" "$actual" >"$work/diff"; then
  echo "controller regression: outputs differ from the recorded hashes ($expected):" >&2
  grep '^[-+][^-+]' "$work/diff" >&2
  exit 1
fi
echo "controller regression: all $(wc -l <"$actual") CSV hashes as recorded"
