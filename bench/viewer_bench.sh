#!/usr/bin/env bash
# Viewer benchmark (reported in docs/viewer.md, never asserted):
# view pages of 100, 10^4 and 10^5 UAVs, then load time, size and fps in
# headless chromium. Usage: bench/viewer_bench.sh BUILD_DIR [OUT_DIR]
set -euo pipefail
build=$1
out=${2:-$build/viewer-bench}
cli=$build/swarmtrack
export NODE_PATH=$build/viewer-npm/node_modules
mkdir -p "$out" bench/results
# Few steps: one slot of 10 steps at dt = 0.1 s for the large swarms.
short=(--set time.slot_duration=1 --set time.subslots=10)
"$cli" run scenarios/paper.yaml --quiet --frames --out "$out/n100" > /dev/null
"$cli" run scenarios/large-1e4.yaml "${short[@]}" --set time.max_steps=40 --quiet --frames --frame-every 2 --out "$out/n1e4" > /dev/null
"$cli" run scenarios/large-1e5.yaml "${short[@]}" --set time.max_steps=20 --quiet --frames --frame-every 4 --out "$out/n1e5" > /dev/null
for n in n100 n1e4 n1e5; do "$cli" view "$out/$n" --out "$out/$n.html" > /dev/null; done
machine=$(hostname -s 2>/dev/null || echo machine)
node viewer/test/bench.cjs "$out/n100.html" "$out/n1e4.html" "$out/n1e5.html" | tee "bench/results/viewer-$machine.csv"
