#!/usr/bin/env bash
# Browser test of `swarmtrack view`: a small demo run and a second
# run of the same scenario with another power policy, their pages, then
# headless chromium through playwright-core (viewer/test/browser_test.cjs).
# Usage: viewer_test.sh SWARMTRACK SOURCE_DIR WORK_DIR NODE_MODULES
set -euo pipefail
cli=$1
src=$2
work=$3
export NODE_PATH=$4
rm -rf "$work"
mkdir -p "$work"
# 40 UAVs, 2 targets, at most 300 steps: a few seconds for both runs.
small=(--set world.uavs=40 --set world.targets=2 --set world.deployment.groups=2 --set time.max_steps=300)
"$cli" run "$src/scenarios/dynamic.yaml" "${small[@]}" --seed 3 --quiet --frames --out "$work/dynamic" > /dev/null
"$cli" run "$src/scenarios/fpc.yaml" "${small[@]}" --seed 3 --quiet --frames --frame-every 2 --out "$work/fpc" > /dev/null
"$cli" view "$work/dynamic" --out "$work/view.html"
"$cli" view "$work/dynamic" --compare "$work/fpc" --out "$work/compare.html"
node "$src/viewer/test/browser_test.cjs" "$work/view.html" "$work/compare.html" "$work/screenshots" \
  "$work/dynamic/associations.csv"
