#!/usr/bin/env bash
# The main job: the paper's scenario with defaults. Grows with the engine
# (SPEC §6); today it writes the initial world, a channel snapshot and a plot.
set -euo pipefail
cli=$1
out=$2
mkdir -p "$out"
"$cli" scenario scenarios/paper.yaml --out "$out/scenario"
/usr/bin/python3 python/plot_scenario.py "$out/scenario" "$out/scenario/world.png"
echo "demo: results in $out/ (scenario/world.json, scenario/channel.json, scenario/world.png)"
