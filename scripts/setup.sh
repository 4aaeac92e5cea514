#!/usr/bin/env bash
# Installs the Debian packages swarmsense needs (only those missing), with apt-get, through
# sudo when not root. Fetches nothing else from outside.
set -euo pipefail

packages=(
  cmake g++ make pkg-config clang-format
  libmujoco-dev libqhull-dev libeigen3-dev libyaml-cpp-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libassimp-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libopenmpi-dev openmpi-bin
  slurm-wlm munge
  libhdf5-dev zlib1g-dev
  python3 python3-matplotlib python3-scipy python3-h5py chromium nodejs
  pybind11-dev python3-dev python3-numpy python3-deap python3-torch
)
# python3-torch is for examples/python/torch_policy.py alone (issue 33 wants all three examples
# run in CI): about 110 packages and 470 MB, Qt, OpenCV and GDAL among them, some 5 minutes on
# a fresh machine; without it that example is skipped (docs/python.md).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# try with the current package lists first; refresh them if that fails
if ! "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; then
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
