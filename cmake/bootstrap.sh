#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The two quick-start commands of the README, for a fresh Debian 12 machine (run as root, or
# with the packages already installed):
#   bash cmake/bootstrap.sh demo   install what is missing, build, run the main job on the
#                                  embedded default (cmake/demo.sh), say where the outputs are
#   bash cmake/bootstrap.sh test   install what is missing, build with warnings as errors, run
#                                  every test, build samples/ against the installed package
set -euo pipefail

mode="${1:-}"
if [[ "$mode" != demo && "$mode" != test ]]; then
  echo "usage: bash cmake/bootstrap.sh demo|test" >&2
  exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="$(nproc)"

packages=(g++ make cmake pkg-config ccache libpcl-dev libopencv-dev libyaml-cpp-dev libcli11-dev
          nlohmann-json3-dev libgdal-dev libusb-1.0-0-dev libgtest-dev libgmock-dev libbenchmark-dev
          xvfb xauth)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "== installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "error: packages missing and not root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build="$root/build"
# One build from scratch: the library and the tool compiled in unity batches (docs/performance.md,
# "Build and test time"); a developer's tree keeps PCL_TERRAIN_UNITY_LIBRARY's default, OFF.
if [[ "$mode" == demo ]]; then
  echo "== building (build/)"
  mkdir -p "$build"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPCL_TERRAIN_UNITY_LIBRARY=ON > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  cmake --build "$build" -j"$jobs" --target pcl_terrain_tool
  bash "$root/cmake/demo.sh" "$build/apps/pcl_terrain" "$root/out/demo"
  exit 0
fi

echo "== building with warnings as errors (build/)"
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPCL_TERRAIN_WERROR=ON -DPCL_TERRAIN_UNITY_LIBRARY=ON \
      -DCMAKE_INSTALL_PREFIX="$build/install" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$jobs"

echo "== installing to build/install and building samples/ as an outside project"
cmake --install "$build" > /dev/null
rm -rf "$build/samples-outside"
cmake -S samples -B "$build/samples-outside" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$build/install" > "$build/samples-configure.log" 2>&1 ||
  { cat "$build/samples-configure.log"; exit 1; }
cmake --build "$build/samples-outside" -j"$jobs"
"$build/samples-outside/synthetic_frame" --seed 1
"$build/samples-outside/train_and_classify" samples/drives/campus_default samples/config/fx6_dataset2.yaml

echo "== running the tests (under Xvfb for those that render)"
xvfb-run -a ctest --test-dir "$build" --output-on-failure -j"$jobs"
