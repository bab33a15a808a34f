#!/usr/bin/python3
"""A sweep killed by SIGKILL mid-run, then rerun, has every run exactly once
and no partial or temporary file, and equals a sweep that was never killed.

  kill_resume.py SWARMTRACK [--mpirun MPIRUN]

A kill while a run is being written leaves a hidden temporary folder; the
test also plants such leftovers before the rerun, which must clear them.
With --mpirun the sweep runs on 2 MPI ranks and the worker rank (rank 1) is
the process killed; without, the sweep runs on 2 threads and is killed whole.
"""
import argparse
import csv
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
# Paper-scale runs (about 0.1-0.5 s each), so that the kill lands mid-run.
FILES = [str(ROOT / "scenarios" / "fpc.yaml"), str(ROOT / "scenarios" / "uniform.yaml")]
SEEDS = "1..16"
RUNS = 2 * 16
ROOT_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def command(cli, out, mpirun):
    sweep = [cli, "sweep", *FILES, "--seeds", SEEDS, "--threads", "1" if mpirun else "2", "--quiet", "--out", str(out)]
    return [mpirun, "-n", "2", "--oversubscribe", *sweep] if mpirun else sweep


def finished_runs(out):
    return sorted(str(p.parent.relative_to(out)) for p in out.glob("*/seed-*/summary.json"))


def parent(pid):
    try:
        stat = pathlib.Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return 0
    return int(stat.rsplit(")", 1)[1].split()[1])


def rank_one(mpirun_pid):
    """The pid of MPI rank 1 among the descendants of mpirun_pid (from /proc)."""
    for proc in pathlib.Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            environ = (proc / "environ").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"OMPI_COMM_WORLD_RANK=1" not in environ:
            continue
        pid = int(proc.name)
        while pid > 1 and pid != mpirun_pid:
            pid = parent(pid)
        if pid == mpirun_pid:
            return int(proc.name)
    return None


def kill_mid_run(cli, out, mpirun):
    env = dict(os.environ, **ROOT_ENV)
    process = subprocess.Popen(command(cli, out, mpirun), env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    # Wait until some runs are finished but not all, then kill.
    while len(finished_runs(out)) < 4:
        if process.poll() is not None or time.monotonic() > deadline:
            sys.exit(f"kill_resume: the sweep ended before it could be killed: {process.stderr.read().decode()}")
        time.sleep(0.02)
    victim = rank_one(process.pid) if mpirun else process.pid
    if victim is None:
        sys.exit("kill_resume: rank 1 not found")
    os.kill(victim, signal.SIGKILL)
    process.wait(timeout=120)
    before = finished_runs(out)
    temporaries = len([p for p in out.rglob("*") if ".tmp-" in p.name])
    print(f"kill_resume: killed pid {victim} with {len(before)} of {RUNS} runs finished, "
          f"{temporaries} temporary files and folders left by it")
    if len(before) >= RUNS:
        sys.exit("kill_resume: every run had finished before the kill; nothing was tested")
    # Writing a run takes a small part of its time, so a kill seldom lands in
    # it: leave what such a kill leaves (a half-written run folder and a
    # half-written aggregate, under another host's name) for the rerun to clear.
    partial = out / "fpc" / ".seed-16.tmp-otherhost-4242"
    partial.mkdir(parents=True, exist_ok=True)
    (partial / "steps.csv").write_text("step,time_s\n1,")
    (out / "runs.csv.tmp-4242").write_text("scenario,seed\nfpc,")
    return before


def check(cli, out, mpirun, reference):
    failures = []
    before = kill_mid_run(cli, out, mpirun)
    rerun = subprocess.run(command(cli, out, mpirun), env=dict(os.environ, **ROOT_ENV), capture_output=True, text=True)
    if rerun.returncode != 0:
        sys.exit(f"kill_resume: the rerun exited {rerun.returncode}:\n{rerun.stderr}")
    if f"{len(before)} resumed" not in rerun.stdout:
        failures.append(f"expected {len(before)} runs resumed: {rerun.stdout}")
    with open(out / "runs.csv", newline="") as f:
        rows = [(row["scenario"], row["seed"]) for row in csv.DictReader(f)]
    if len(rows) != RUNS or len(set(rows)) != RUNS:
        failures.append(f"runs.csv has {len(rows)} rows, {len(set(rows))} distinct; expected {RUNS} once each")
    leftovers = [str(p) for p in out.rglob("*") if ".tmp-" in p.name]
    if leftovers:
        failures.append(f"temporary files left: {leftovers}")
    for folder in out.glob("*/seed-*"):
        if not (folder / "summary.json").exists():
            failures.append(f"{folder} holds no summary.json")
    failures += compare(reference, out)
    return failures


def tree(folder):
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file() and p.name != "timing.json"}


def compare(reference, out):
    a, b = tree(reference), tree(out)
    if a.keys() != b.keys():
        return [f"files differ from an unkilled sweep: {sorted(a.keys() ^ b.keys())}"]
    return [f"{name} differs from an unkilled sweep" for name in a if a[name] != b[name]]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cli")
    parser.add_argument("--mpirun")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        reference = pathlib.Path(tmp) / "reference"
        done = subprocess.run(command(args.cli, reference, None), capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"kill_resume: the reference sweep exited {done.returncode}:\n{done.stderr}")
        failures = check(args.cli, pathlib.Path(tmp) / "killed", args.mpirun, reference)
    for failure in failures:
        print(f"kill_resume: FAIL: {failure}")
    print("kill_resume: " + ("FAILED" if failures else f"every one of {RUNS} runs exactly once, no temporary file, "
                             "same files as a sweep never killed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
