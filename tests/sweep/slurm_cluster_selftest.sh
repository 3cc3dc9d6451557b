#!/usr/bin/env bash
# Self-test of slurm-cluster.sh: start a private single-node Slurm in a temporary folder, run a 4-task
# job array on it, check each task's output, stop the cluster. Exit 0 on success, 77 (skip) when Slurm or
# munge cannot run here (1 under UAVCOSIM_REQUIRE_ALL=1), 1 on failure. The cluster is stopped on every exit path.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cluster=$here/slurm-cluster.sh
# shellcheck source=../skip.sh
. "$here/../skip.sh"
tasks=4

if ! why=$("$cluster" available 2>&1); then
  skip "slurm_cluster_selftest: $why"
fi

dir=$(mktemp -d /tmp/uavcosim-slurm.XXXXXX)
cleanup() {
  local rc=$?
  "$cluster" stop "$dir" || rc=1
  if [ $rc -eq 0 ]; then
    rm -rf "$dir"
  else
    echo "slurm_cluster_selftest: kept $dir for inspection (logs in $dir/log)" >&2
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

t0=$(date +%s%N)
eval "$("$cluster" start "$dir")"
t1=$(date +%s%N)

out=$dir/out
mkdir -p "$out"
cat >"$dir/array.sh" <<EOF
#!/bin/bash
#SBATCH --job-name=selftest
#SBATCH --array=0-$((tasks - 1))
#SBATCH --cpus-per-task=1
#SBATCH --output=$out/task-%a.txt
printf '%s\n' "\$SLURM_ARRAY_TASK_ID"
EOF
jobid=$(sbatch --parsable "$dir/array.sh")
jobid=${jobid%%;*}
"$cluster" wait "$dir" "$jobid" 60
t2=$(date +%s%N)

fail=0
for ((i = 0; i < tasks; i++)); do
  f=$out/task-$i.txt
  if [ ! -f "$f" ]; then
    echo "FAIL: $f missing" >&2
    fail=1
  elif [ "$(cat "$f")" != "$i" ]; then
    echo "FAIL: $f holds '$(head -c 200 "$f")', expected '$i'" >&2
    fail=1
  fi
done
[ $fail -eq 0 ] || exit 1

"$cluster" stop "$dir"
t3=$(date +%s%N)
ms() { echo $((($2 - $1) / 1000000)); }
echo "slurm_cluster_selftest: OK: $tasks array tasks ran; start $(ms "$t0" "$t1") ms, submit+run $(ms "$t1" "$t2") ms, stop $(ms "$t2" "$t3") ms"
