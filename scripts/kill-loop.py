#!/usr/bin/python3
"""Kill loop: SIGKILL `run`, `sweep` and `repro` at random moments
and check that every output file left is complete (or absent).

  scripts/kill-loop.py SWARMTRACK [--kills 50] [--seed 1] [--work DIR]

Each round starts one command with a fresh --out (a sweep keeps its folder
across rounds, so kills also land in resumed sweeps), kills it after a
random delay in [0, the command's uninterrupted time], and checks every file
under --out that is not in a hidden folder (a sweep's run in progress, which
the next sweep clears): each must be byte-identical to the same file of an
uninterrupted reference run (the outputs are a function of scenario and
seed), except timing.json and the sweep's progress files, which must parse
as complete JSON / CSV. No `*.tmp-*` file may be visible. Prints one line per
round and a total; exit 1 on any partial file.
"""
import argparse
import csv
import json
import os
import pathlib
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAPER = str(ROOT / "scenarios" / "paper.yaml")
FPC = str(ROOT / "scenarios" / "fpc.yaml")


def commands(cli, out):
    return {
        "run": [cli, "run", PAPER, "--seed", "3", "--quiet", "--out", str(out)],
        "sweep": [cli, "sweep", PAPER, FPC, "--seeds", "1..4", "--threads", "2", "--quiet", "--out", str(out)],
        "repro": [cli, "repro", "table3", "--runs", "200", "--no-plot", "--out", str(out)],
    }


# Files whose bytes may differ between two complete runs (wall time, the
# order in which threads finished): they must only be complete.
VARYING = {"timing.json", "sweep.json", "aggregate.md", "aggregate.json", "runs.csv", "progress.csv", "report.md"}


def complete(path):
    """A file that differs from the reference must still be whole."""
    data = path.read_bytes()
    if path.suffix == ".json":
        json.loads(data)
        return True
    if not data.endswith(b"\n"):
        return False
    if path.suffix == ".csv":
        rows = list(csv.reader(data.decode().splitlines()))
        return all(len(r) == len(rows[0]) for r in rows)
    return True


def check(out, reference):
    problems = []
    for path in sorted(out.rglob("*")):
        relative = path.relative_to(out)
        if any(part.startswith(".") for part in relative.parts[:-1]) or not path.is_file():
            continue  # a sweep's hidden in-progress folder: cleared by the next sweep
        if ".tmp-" in path.name:
            problems.append(f"temporary file {relative}")
            continue
        expected = reference / relative
        if path.name in VARYING or not expected.exists():
            try:
                if not complete(path):
                    problems.append(f"partial {relative}")
            except (ValueError, UnicodeDecodeError) as error:
                problems.append(f"partial {relative}: {error}")
        elif path.read_bytes() != expected.read_bytes():
            problems.append(f"differs from the reference: {relative}")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("--kills", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--work", default=None)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="swarmtrack-kill-"))
    work.mkdir(parents=True, exist_ok=True)
    references, durations = {}, {}
    for name, argv in commands(args.cli, work / "reference-X").items():
        out = work / f"reference-{name}"
        argv = [a if a != str(work / "reference-X") else str(out) for a in argv]
        start = time.monotonic()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        durations[name] = time.monotonic() - start
        references[name] = out
        print(f"reference {name}: {durations[name]:.2f} s")
    failures, killed, finished = 0, 0, 0
    sweep_out = work / "sweep"
    for round_ in range(args.kills):
        name = ["run", "sweep", "repro"][round_ % 3]
        out = sweep_out if name == "sweep" else work / f"{name}-{round_}"
        if name == "sweep" and (out / "aggregate.json").exists():
            shutil.rmtree(out)  # finished: start the next sweep afresh
        delay = rng.uniform(0.0, durations[name])
        process = subprocess.Popen(commands(args.cli, out)[name], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        if process.poll() is None:
            process.send_signal(signal.SIGKILL)
            killed += 1
        else:
            finished += 1
        process.wait()
        problems = check(out, references[name]) if out.exists() else []
        files = sum(1 for p in out.rglob("*") if p.is_file()) if out.exists() else 0
        print(f"round {round_ + 1:3d} {name:5s} kill at {delay:5.2f} s: {files:4d} files, "
              f"{'OK' if not problems else 'FAIL ' + '; '.join(problems[:3])}")
        failures += bool(problems)
        if name != "sweep" and not problems:
            shutil.rmtree(out, ignore_errors=True)
    print(f"{args.kills} rounds: {killed} killed mid-command, {finished} finished first, {failures} with a partial file")
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
