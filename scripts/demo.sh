#!/usr/bin/env bash
# The main job: the paper's scenario with defaults (dynamic collaboration,
# SPEC §6), then its plots and a one-page summary.
set -euo pipefail
cli=$1
out=$2
mkdir -p "$out"
"$cli" scenario scenarios/paper.yaml --out "$out/scenario" > /dev/null
/usr/bin/python3 python/swarmtrack/plots/plot_scenario.py "$out/scenario" "$out/scenario/world.png" > /dev/null
"$cli" run scenarios/paper.yaml --frames --out "$out/run"
"$cli" view "$out/run" --out "$out/run/view.html" > /dev/null
/usr/bin/python3 python/swarmtrack/plots/plot_run.py "$out/run"
echo "demo: results in $out/run/ (summary.md, summary.json, steps.csv, slots.csv, trajectories.csv,"
echo "      timeseries.png, trajectories.png); the initial world in $out/scenario/ (world.png)"
echo "demo: 3-D replay (open in a browser, no network needed): $(realpath "$out/run/view.html")"
