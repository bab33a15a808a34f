#!/usr/bin/env bash
# Installs the Debian packages swarmtrack needs, and only those that are missing.
# Idempotent: a second run finds nothing to do and touches nothing.
set -euo pipefail

packages=(
  build-essential cmake make clang-format
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnanoflann-dev
  # OMPL; its CMake config links Boost libraries that libompl-dev does not pull in.
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  python3 python3-numpy python3-scipy python3-sklearn python3-matplotlib
  # The Python package (python/, docs/python.md): bindings, its tests, sweeps as DataFrames, Scenario.to_dict.
  pybind11-dev python3-dev python3-pytest python3-pandas python3-yaml
  # MPI for `mpirun -n K swarmtrack sweep` (docs/cluster.md); the tests run mpirun.
  libopenmpi-dev openmpi-bin
  # `make fuzz` / `make fuzz-smoke` (fuzz/, docs/reliability.md): clang 14's libFuzzer and
  # sanitizer runtimes, and its OpenMP (the fuzz tree builds the library with clang).
  clang libclang-rt-14-dev libomp-14-dev
  # The fuzz and TSan trees (make build-fuzz, make tsan) compile through ccache when present.
  ccache
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
# The browser viewer (`swarmtrack view`, docs/viewer.md): node and npm build it,
# chromium runs its test. Checked by command, not by package: a machine with
# another nodejs (e.g. one that ships its own npm) must not get Debian's npm,
# which would conflict with it.
for tool in node:nodejs npm:npm chromium:chromium; do
  if ! command -v "${tool%%:*}" >/dev/null 2>&1; then
    missing+=("${tool#*:}")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages and node, npm, chromium present"
  exit 0
fi

echo "install-deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    runner=(sudo)
  else
    echo "install-deps: not root; run:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
else
  runner=()
fi

echo "install-deps: apt-get update"
"${runner[@]}" apt-get update -qq
echo "install-deps: apt-get install ${missing[*]}"
DEBIAN_FRONTEND=noninteractive "${runner[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
