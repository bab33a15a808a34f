#!/usr/bin/python3
"""Soak benchmark: one long run of the paper scenario, RSS and
time per step sampled as it goes.

  bench/soak.py SWARMTRACK [--steps 1000000] [--every 5] [--csv bench/results/soak.csv]

The run is scenarios/paper.yaml with time.max_steps raised to --steps and a
completion radius no UAV reaches (world.d_max = 1e-9 m), so the targets keep
moving and the swarm keeps tracking for every step; trajectories are not
recorded (--no-trajectories). Every --every seconds it reads the step from
the progress line (written after each slot) and VmRSS from /proc; the CSV has
wall seconds, step, RSS (kB) and the wall and CPU time per step since the
last sample (CPU time, user + system, does not depend on the machine's load).
At the end it prints the RSS growth after warm-up (from the sample at 10 %
of the steps to the last) and the time per step of the first and last tenth.
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import threading
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def process_cpu_seconds(pid, ticks):
    """User + system CPU time of a process (/proc/PID/stat fields 14 and 15)."""
    try:
        fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return float("nan")
    return (int(fields[11]) + int(fields[12])) / ticks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("--steps", type=int, default=1000000)
    parser.add_argument("--every", type=float, default=5.0)
    parser.add_argument("--csv", default=str(ROOT / "bench" / "results" / "soak.csv"))
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix="swarmtrack-soak-")
    argv = [args.cli, "run", str(ROOT / "scenarios" / "paper.yaml"), "--set", f"time.max_steps={args.steps}",
            "--set", "world.d_max=1e-9", "--no-trajectories", "--out", out]
    process = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    step = [0]

    def read_progress():
        buffer = b""
        while True:
            chunk = process.stderr.read(256)
            if not chunk:
                return
            buffer = (buffer + chunk)[-512:]
            found = re.findall(rb"step (\d+) \(max", buffer)
            if found:
                step[0] = int(found[-1])

    reader = threading.Thread(target=read_progress, daemon=True)
    reader.start()
    start = time.monotonic()
    samples = []
    last = (start, 0, 0.0)
    ticks = os.sysconf("SC_CLK_TCK")
    while process.poll() is None:
        time.sleep(args.every)
        try:
            status = pathlib.Path(f"/proc/{process.pid}/status").read_text()
        except OSError:
            break
        found = re.search(r"VmRSS:\s+(\d+)", status)
        if found is None:  # exiting: no memory left to read
            break
        rss = int(found.group(1))
        now = time.monotonic()
        cpu = process_cpu_seconds(process.pid, ticks)
        steps = step[0] - last[1]
        per_step = (now - last[0]) / steps if steps > 0 else float("nan")
        cpu_per_step = (cpu - last[2]) / steps if steps > 0 else float("nan")
        samples.append((now - start, step[0], rss, per_step, cpu_per_step))
        last = (now, step[0], cpu)
        print(f"{now - start:8.1f} s  step {step[0]:8d}  RSS {rss / 1024:8.1f} MB  {per_step * 1e6:8.1f} us/step"
              f"  {cpu_per_step * 1e6:8.1f} us CPU/step", flush=True)
    process.wait()
    reader.join(timeout=5)
    os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    with open(args.csv, "w") as f:
        f.write("wall_s,step,rss_kb,seconds_per_step,cpu_seconds_per_step\n")
        for s in samples:
            f.write(f"{s[0]:.1f},{s[1]},{s[2]},{s[3]:.3g},{s[4]:.3g}\n")
    print(f"exit {process.returncode}; {len(samples)} samples in {args.csv}; outputs in {out}")
    if len(samples) >= 10:
        warm = next(s for s in samples if s[1] >= samples[-1][1] // 10)
        growth = (samples[-1][2] - warm[2]) / warm[2] * 100
        tenth = max(1, len(samples) // 10)
        first = [s[3] for s in samples[1 : tenth + 1] if s[3] == s[3]]
        lastt = [s[3] for s in samples[-tenth:] if s[3] == s[3]]
        first_cpu = [s[4] for s in samples[1 : tenth + 1] if s[4] == s[4]]
        last_cpu = [s[4] for s in samples[-tenth:] if s[4] == s[4]]
        print(f"RSS after warm-up (step {warm[1]}): {warm[2] / 1024:.1f} MB -> {samples[-1][2] / 1024:.1f} MB "
              f"({growth:+.1f} %)")
        if first and lastt:
            print(f"time per step: first tenth {sum(first) / len(first) * 1e6:.1f} us, "
                  f"last tenth {sum(lastt) / len(lastt) * 1e6:.1f} us (wall; the machine's load shows here)")
        if first_cpu and last_cpu:
            print(f"CPU time per step: first tenth {sum(first_cpu) / len(first_cpu) * 1e6:.1f} us, "
                  f"last tenth {sum(last_cpu) / len(last_cpu) * 1e6:.1f} us")
    return process.returncode


if __name__ == "__main__":
    sys.exit(main())
