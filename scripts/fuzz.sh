#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for SECONDS (make fuzz: 600, make fuzz-smoke: 60),
# or, with RUNS set, for a fixed number of inputs (the ctest smoke).
#   scripts/fuzz.sh BUILD_DIR SECONDS [TARGET...]
# Seed corpus: scenarios/ and the bad-input catalogue (tests/bad_inputs/); the CLI
# target's seeds are the catalogue's command lines, one argument per line. The
# corpus that grows while fuzzing stays in BUILD_DIR (never committed); findings
# go to BUILD_DIR/fuzz-artifacts/ and should become catalogue cases.
# Each input must finish within 1 s (-timeout=1): a slower one is a finding.
# TIMEOUT=N relaxes that on a machine too loaded for wall time to mean
# anything (the slowest input is still reported: stat::slowest_unit_time_sec).
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
seconds=${2:?seconds per target}
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario fuzz_cli)
root=$(cd "$(dirname "$0")/.." && pwd)
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"

seed_corpus() {  # target -> seed folder
  local target=$1 dir="$build/fuzz-seeds/$1"
  rm -rf "$dir" && mkdir -p "$dir"
  if [ "$target" = fuzz_scenario ]; then
    cp "$root"/scenarios/*.yaml "$dir"/
    for f in "$root"/tests/bad_inputs/files/*; do cp "$f" "$dir/bad-$(basename "$f")"; done
  else
    /usr/bin/python3 - "$root/tests/bad_inputs/cases.txt" "$dir" <<'PY'
import shlex, sys
cases, out = sys.argv[1], sys.argv[2]
n = 0
for line in open(cases, encoding="utf-8"):
    parts = line.rstrip("\n").split(" :: ")
    if line.startswith("#") or len(parts) < 4:
        continue
    args = shlex.split(parts[3].replace("{paper}", "scenarios/paper.yaml").replace("{files}", "tests/bad_inputs/files"))
    open(f"{out}/case-{n:03d}", "w").write("\n".join(args))
    n += 1
PY
  fi
  echo "$dir"
}

# fuzz_scenario writes each input to a file under TMPDIR: in memory (/dev/shm)
# where there is one, since on a disk the writes and truncations take a
# quarter of the target's time.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then
  TMPDIR=$(mktemp -d /dev/shm/swarmtrack-fuzz.XXXXXX)
  export TMPDIR
  trap 'rm -rf "$TMPDIR"' EXIT
fi

status=0
for target in "${targets[@]}"; do
  seeds=$(seed_corpus "$target")
  corpus="$build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  dict="$root/fuzz/scenario.dict"
  [ "$target" = fuzz_cli ] && dict="$root/fuzz/cli.dict"
  limit=(-max_total_time="$seconds")
  [ -n "${RUNS:-}" ] && limit=(-runs="$RUNS")
  log="$build/$target.log"
  what="$seconds s"
  [ -n "${RUNS:-}" ] && what="$RUNS runs"
  echo "== $target: $what (log $log)"
  set +e
  (cd "$build" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
     UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "./fuzz/$target" "$corpus" "$seeds" -dict="$dict" "${limit[@]}" -timeout="${TIMEOUT:-1}" -rss_limit_mb=2048 \
     -max_len=16384 -print_final_stats=1 -artifact_prefix="$artifacts/$target-") >"$log" 2>&1
  rc=$?
  set -e
  grep -E "stat::number_of_executed_units|stat::slowest_unit_time_sec|stat::peak_rss_mb|Done [0-9]+ runs" "$log" || true
  if [ $rc -ne 0 ]; then
    echo "$target: FAILED (exit $rc); the last lines of $log:"; tail -30 "$log"; status=1
  fi
done
exit $status
