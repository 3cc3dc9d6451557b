#!/usr/bin/env bash
# Regenerates the README's two figures, docs/figures/parade-map.png and docs/figures/parade-timeline.png:
# runs the default parade as shipped (routes/parade/parade.toml: seed 42, the paper's reading) into
# out/readme-parade/ and plots it (docs/figures.md). The same binary and Debian packages give the same
# bytes. With UAVCOSIM=path/to/uavcosim it uses that binary instead of installing and building.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${UAVCOSIM:-}" ]; then
  scripts/setup.sh
  scripts/build.sh release uavcosim
  UAVCOSIM=build/release/cosim/uavcosim
fi
out=out/readme-parade
"$UAVCOSIM" run routes/parade/parade.toml --out "$out" --quiet
"$UAVCOSIM" plot "$out"
mkdir -p docs/figures
cp "$out/figures/map.png" docs/figures/parade-map.png
cp "$out/figures/timeline.png" docs/figures/parade-timeline.png
ls -l docs/figures/parade-map.png docs/figures/parade-timeline.png
