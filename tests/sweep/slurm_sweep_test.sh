#!/usr/bin/env bash
# Sweep.SlurmJobArrayGivesTheSameSweepCsv: the Slurm script that `uavcosim sweep --emit slurm` writes,
# submitted to a real single-node Slurm (slurm-cluster.sh starts its daemons in a temporary folder),
# gives byte for byte the sweep.csv of the same sweep run by `uavcosim sweep` itself.
# Usage: slurm_sweep_test.sh UAVCOSIM_BINARY SOURCE_DIR. Exit 0 pass, 1 fail, 77 skip (no Slurm here;
# 1 under UAVCOSIM_REQUIRE_ALL=1).
set -euo pipefail
binary=$1
source_dir=$2
here=$(cd "$(dirname "$0")" && pwd)
cluster=$here/slurm-cluster.sh
# shellcheck source=../skip.sh
. "$here/../skip.sh"
sweep=$source_dir/tests/fixtures/sweeps/walk.sweep.toml

if ! why=$("$cluster" available 2>&1); then
  skip "a real Slurm cannot run here: $why (scripts/setup.sh installs slurm-wlm and munge; it needs root)"
fi

dir=$(mktemp -d /tmp/uavcosim-slurm-sweep.XXXXXX)
cleanup() {
  local rc=$?
  "$cluster" stop "$dir/cluster" || rc=1
  if [ $rc -eq 0 ]; then rm -rf "$dir"; else echo "slurm_sweep_test: kept $dir (cluster logs in $dir/cluster/log)" >&2; fi
  exit $rc
}
trap cleanup EXIT

"$binary" sweep "$sweep" --out "$dir/reference" --quiet >/dev/null

eval "$("$cluster" start "$dir/cluster")"
script=$("$binary" sweep "$sweep" --out "$dir/slurm-sweep" --emit slurm 2>/dev/null)
[ "$script" = "$dir/slurm-sweep/slurm.sh" ] || { echo "FAIL: --emit slurm printed '$script'" >&2; exit 1; }
grep -q '^#SBATCH --array=0-7$' "$script" || { echo "FAIL: expected 8 array tasks in $script:" >&2; cat "$script" >&2; exit 1; }
[ ! -e "$dir/slurm-sweep/sweep.csv" ] || { echo "FAIL: --emit slurm ran the sweep" >&2; exit 1; }
# From another folder, so that a stray slurm-N.out would not land in the source tree.
jobid=$(cd "$dir" && sbatch --parsable "$script")
jobid=${jobid%%;*}
"$cluster" wait "$dir/cluster" "$jobid" 300

"$binary" collect "$dir/slurm-sweep"
if ! cmp "$dir/reference/sweep.csv" "$dir/slurm-sweep/sweep.csv"; then
  echo "FAIL: the Slurm sweep's sweep.csv differs from the reference" >&2
  diff <(tr ',' '\n' <"$dir/reference/sweep.csv") <(tr ',' '\n' <"$dir/slurm-sweep/sweep.csv") | head -20 >&2
  exit 1
fi
for i in 0 1 2 3 4 5 6 7; do
  [ -f "$dir/slurm-sweep/slurm/task-$i.out" ] ||
    { echo "FAIL: no output file of array task $i" >&2; exit 1; }
done
echo "PASS: 8 Slurm array tasks, sweep.csv identical to the local sweep's"
