"""Scale: engine step time vs N, log-log, 1 and 2 threads.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_scale.py OUT
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    rows = list(csv.DictReader(open(f"{out}/scale_timings.csv")))
    fig, ax = plt.subplots(figsize=(7, 5))
    for threads in sorted({r["threads"] for r in rows}):
        sel = sorted((int(float(r["uavs"])), float(r["step_s"])) for r in rows if r["threads"] == threads)
        ax.loglog([n for n, _ in sel], [t * 1e3 for _, t in sel], "o-", label=f"{int(float(threads))} thread(s)")
    goals = [(1e4, 10), (1e5, 100), (1e6, 1500)]
    ax.loglog([g[0] for g in goals], [g[1] for g in goals], "k*", ms=10, label="goal (issue)")
    ax.set_xlabel("UAVs N")
    ax.set_ylabel("one engine step (ms)")
    ax.set_title("swarmtrack: step time vs swarm size")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/scale.png", dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])
