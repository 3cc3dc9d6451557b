#!/usr/bin/env bash
# Fuzzes one file parser with libFuzzer for SECONDS: scenario (load_scenario), sweep (load_sweep,
# plan_sweep) or users (read_static_users). Builds the fuzz preset's target first (build/fuzz), keeps
# the corpus in build/fuzz/corpus/TARGET (seeded from the shipped files) across runs, and writes a
# crashing, hanging or leaking input to build/fuzz/findings/TARGET/. Exit status 0: no finding.
# Usage: scripts/fuzz.sh [--binary FUZZER] TARGET SECONDS
#   --binary: run that fuzzer as it is (no build) on a fresh corpus of the seeds: the test suite's short run.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=
if [ "${1:-}" = --binary ]; then
  binary=$2
  shift 2
fi
target=${1:?usage: scripts/fuzz.sh [--binary FUZZER] scenario|sweep|users SECONDS}
seconds=${2:?usage: scripts/fuzz.sh [--binary FUZZER] scenario|sweep|users SECONDS}
case $target in scenario | sweep | users) ;; *) echo "fuzz.sh: no fuzz target '$target' (scenario, sweep, users)" >&2; exit 2 ;; esac
seeds=build/fuzz/fuzz/seeds/$target
if [ -z "$binary" ]; then
  scripts/build.sh fuzz "${target}_fuzz"
  binary=build/fuzz/fuzz/${target}_fuzz
  corpus=build/fuzz/corpus/$target
  mkdir -p "$corpus"
else
  seeds=$(dirname "$binary")/seeds/$target
  corpus=$(mktemp -d /tmp/uavcosim-fuzz-corpus.XXXXXX)
  trap 'rm -rf "$corpus"' EXIT
fi
findings=$PWD/build/fuzz/findings/$target
mkdir -p "$findings"
# -timeout: one input taking 10 s is a hang; -rss_limit_mb: more than 2 GB is a finding too (a huge
# sweep). The fuzzer's own scratch files go to its own folder under /tmp (fuzz_support.h).
"$binary" "$corpus" "$seeds" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$findings/" -print_final_stats=1 2>&1 |
  sed '/Recommended dictionary/,/End of recommended dictionary/d' | tail -n 40
status=${PIPESTATUS[0]}
rm -rf "/tmp/uavcosim-fuzz-"[0-9]*
exit "$status"
