#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: installs what is missing, builds, and runs every
# test twice, in the release build and in the AddressSanitizer + UndefinedBehaviorSanitizer build.
# Unit tests of the swarm need no SUMO; the co-simulation's integration tests run real SUMO. Then the
# fuzz build (clang++-14, libFuzzer) and a short fuzz run of each file parser (docs/testing.md).
# UAVCOSIM_REQUIRE_ALL=1 (CI sets it) makes every test that cannot run here a failure, not a skip.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase says how long it took, so that a slow CI points at its part.
phase_start=$SECONDS
phase_done() { echo "== $1 took $((SECONDS - phase_start)) s"; phase_start=$SECONDS; }
scripts/setup.sh
phase_done setup
for preset in release asan fuzz; do
  echo "== $preset build"
  scripts/build.sh "$preset"
  phase_done "$preset build"
  echo "== $preset tests"
  ctest --preset "$preset"
  phase_done "$preset tests"
done
