#!/usr/bin/env bash
# Installs, from Debian 12's archive only, every package uavcosim needs to build, run and test.
# Idempotent: packages already present are left alone; the ones it installs are named first.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  sumo sumo-tools xvfb xauth
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev libpugixml-dev zlib1g-dev
  python3 python3-matplotlib ffmpeg parallel
  pybind11-dev python3-dev python3-numpy
  slurm-wlm munge
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo: run as root to install ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp /tmp/uavcosim-setup.XXXXXX.log)
if ! { "${sudo_cmd[@]}" apt-get update -qq && \
       "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "setup: apt-get failed installing ${missing[*]} (full log: $log)" >&2
  exit 1
fi
rm -f "$log"
echo "setup: installed ${missing[*]}"
