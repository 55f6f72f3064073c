#!/usr/bin/env bash
# Installs what the build needs from Debian's packages (only what is missing) and builds.
# BUILD_DIR (default build) and BUILD_TYPE (default Release) may be set in the environment.
set -euo pipefail
cd "$(dirname "$0")"
pkgs=(cmake g++ make pkg-config git libcli11-dev libeigen3-dev libfftw3-dev libsqlite3-dev nlohmann-json3-dev
      libhdf5-dev libgtest-dev libbenchmark-dev libcpp-httplib-dev python3 python3-jsonschema python3-matplotlib
      python3-numpy python3-h5py python3-pil python3-pandas ffmpeg chromium paraview clang-format)
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
