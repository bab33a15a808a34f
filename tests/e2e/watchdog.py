#!/usr/bin/python3
"""The numerical watchdog: a NaN stops the run naming the step,
the quantity and the UAV; the files written are complete and summary.json
says "status": "failed"; a sweep records the failure per run.

  watchdog.py SWARMTRACK

The NaN is injected with SWARMTRACK_INJECT_NAN=S (the power of UAV 0 at
step S, src/engine/watchdog.hpp); without it the same run succeeds and its
summary has no "status" field (the golden digests check the bytes).
"""
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
SMALL = str(ROOT / "tests" / "e2e" / "data" / "small.yaml")
STEP = 40


def main():
    cli = sys.argv[1]
    problems = []
    env = dict(os.environ, SWARMTRACK_INJECT_NAN=str(STEP))
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        out = scratch / "run"
        result = subprocess.run([cli, "run", SMALL, "--quiet", "--out", str(out)], capture_output=True, text=True,
                                env=env)
        expected = f"numerical watchdog: step {STEP}: power of UAV 0 is NaN"
        if result.returncode != 1:
            problems.append(f"run: exit {result.returncode}, expected 1")
        if expected not in result.stderr:
            problems.append(f"run: message lacks {expected!r}: {result.stderr.strip()[:300]}")
        summary = json.loads((out / "summary.json").read_text())
        if summary.get("status") != "failed" or expected not in summary.get("error", ""):
            problems.append(f"summary.json: status {summary.get('status')!r}, error {summary.get('error')!r}")
        rows = list(csv.reader((out / "steps.csv").read_text().splitlines()))
        if len(rows) - 1 != STEP - 1 or any(len(r) != len(rows[0]) for r in rows):
            problems.append(f"steps.csv: {len(rows) - 1} complete rows, expected the {STEP - 1} steps before")
        for name in ("slots.csv", "associations.csv", "trajectories.csv", "targets.csv", "timing.json", "config.yaml"):
            if not (out / name).exists():
                problems.append(f"{name} missing")

        good = scratch / "good"
        subprocess.run([cli, "run", SMALL, "--quiet", "--out", str(good)], check=True, stdout=subprocess.DEVNULL)
        if "status" in json.loads((good / "summary.json").read_text()):
            problems.append("a finished run's summary has a status field")

        sweep = scratch / "sweep"
        result = subprocess.run([cli, "sweep", SMALL, "--seeds", "1..2", "--quiet", "--out", str(sweep)],
                                capture_output=True, text=True, env=env)
        failures = sorted(sweep.glob("small/seed-*/failure.json"))
        if result.returncode != 3 or len(failures) != 2:
            problems.append(f"sweep: exit {result.returncode} (expected 3), {len(failures)} failure.json (expected 2)")
        for path in failures:
            if expected not in json.loads(path.read_text()).get("error", ""):
                problems.append(f"{path}: no watchdog error")
    for problem in problems:
        print("FAIL:", problem)
    print("watchdog:", "OK" if not problems else f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
