#!/usr/bin/env bash
# The cost per step of the control stage of the greedy example in C++ (mode "greedy") and in Python
# (mode "python", examples/controllers/greedy.py), from summary.json's wall_time_s.swarm_stages.control,
# at the paper's scale (the rectangle's 600 fixed users, 15 UAVs) and at 20,000 fixed users / 300 UAVs
# (made here, seeded). Usage: scripts/bench-controllers.sh [build/release/cosim/uavcosim] [steps]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/release/cosim/uavcosim}
steps=${2:-300}
work=$(mktemp -d /tmp/uavcosim-bench-controllers.XXXXXX)
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$work" <<'PY'
import random, sys
work = sys.argv[1]
rng = random.Random(1)
with open(f"{work}/big.users.csv", "w") as f:
    f.write("person_id,class,x_m,y_m\n")
    for j in range(20000):  # a 6 km x 3 km district, 10 % premium
        f.write(f"p{j},{'premium' if rng.random() < 0.1 else 'regular'},{rng.uniform(0, 6000):.2f},{rng.uniform(0, 3000):.2f}\n")
PY

scenario() {  # users file, UAVs, box, mode
  cat <<EOT
[users]
source = "static"
file = "$1"
[sumo]
step_length_s = 0.1
[run]
duration_s = $(awk "BEGIN{print $steps/10}")
record_users_every_s = 0.0
[uav]
count = $2
initial = "random"
initial_box_m = $3
initial_seed = 7
[qos]
premium_target_mbps = 60.0
regular_target_mbps = 4.0
[control]
mode = "$4"
[control.python]
module = "$root/examples/controllers/greedy.py"
EOT
}
printf "| scale | mode | control per step [ms] | whole swarm step [ms] | run wall time [s] |\n|---|---|---|---|---|\n"
for scale in paper big; do
  if [ $scale = paper ]; then users=$root/routes/paper/rectangle.users.csv; m=15; box="[0.0, -100.0, 500.0, 100.0]"; label="600 users, 15 UAVs"
  else users=$work/big.users.csv; m=300; box="[0.0, 0.0, 6000.0, 3000.0]"; label="20,000 users, 300 UAVs"; fi
  for mode in greedy python; do
    scenario "$users" $m "$box" $mode > "$work/$scale-$mode.toml"
    "$bin" run "$work/$scale-$mode.toml" --out "$work/out-$scale-$mode" --quiet --set run.threads=1
    /usr/bin/python3 - "$work/out-$scale-$mode/summary.json" "$steps" "$label" "$mode" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); steps = int(sys.argv[2]); w = s["wall_time_s"]
print(f"| {sys.argv[3]} | {sys.argv[4]} | {1e3 * w['swarm_stages']['control'] / steps:.3f} | {1e3 * w['swarm'] / steps:.3f} | {w['total']:.2f} |")
PY
  done
done
