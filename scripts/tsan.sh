#!/usr/bin/env bash
# Runs the ThreadSanitizer build of the threaded paths (tsan/tsan_threads.cpp):
#   scripts/tsan.sh BUILD_DIR      (make tsan)
# OpenMP is LLVM's libomp with its TSan tool Archer, which tells TSan about
# OpenMP's own synchronisation (no suppressions), and ignore_noninstrumented_modules=1,
# which Archer asks for: libomp itself is not instrumented, and without it TSan
# reports libomp's own mutex set-up in its worker threads as a race with the
# main thread (both sides inside libomp.so). Every file of ours is instrumented,
# so a race in our code is still reported. A data race is reported by
# TSan and makes the exit code 66; the log is BUILD_DIR/tsan.log.
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
archer=/usr/lib/llvm-14/lib/libarcher.so
[ -f "$archer" ] || { echo "tsan: $archer missing (scripts/install-deps.sh installs libomp-14-dev)"; exit 1; }
log="$build/tsan.log"
set +e
OMP_TOOL_LIBRARIES="$archer" ARCHER_OPTIONS=verbose=1 OMP_NUM_THREADS=2 \
  TSAN_OPTIONS="exitcode=66 halt_on_error=0 second_deadlock_stack=1 ignore_noninstrumented_modules=1" \
  "$build/tsan/tsan_threads" >"$log" 2>&1
rc=$?
set -e
cat "$log"
races=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
echo "tsan: exit $rc, $races ThreadSanitizer reports (log $log)"
exit $rc
