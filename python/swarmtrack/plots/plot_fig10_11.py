"""Figs. 10-11 (interference and SINR vs time, four approaches) and the jammer offset sweep.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig10_11.py OUT  (OUT as written by `swarmtrack repro fig10-11`)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
from sweep_series import mean_series  # noqa: E402

APPROACHES = ["dynamic", "coop06", "fpc", "uniform"]
LABELS = {"dynamic": "dynamic collaboration (ours)", "coop06": "cooperative control [06]",
          "fpc": "SCT-APF + fractional PC [05]", "uniform": "SCT-APF + uniform power"}


def plot_plan(out, plan):
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    for approach in APPROACHES:
        pattern = f"{out}/{plan}/{approach}-{plan}/seed-*/steps.csv"
        t, interference, active = mean_series(pattern, "mean_interference_w", linear_to_db=True)
        if len(t) == 0:
            continue
        keep = active >= max(1, active[0] // 2)  # drop the tail flown by fewer than half the runs
        left.plot(t[keep], interference[keep], lw=1, label=LABELS[approach])
        t, sinr, active = mean_series(pattern, "mean_sinr_db")
        right.plot(t[keep], sinr[keep], lw=1, label=LABELS[approach])
    right.axhline(3.0, color="r", ls="--", lw=1, label="threshold 3 dB")
    left.set_xlabel("time (s)")
    left.set_ylabel("average total interference of a UAV (dBm)")
    left.set_title(f"Fig. 10: interference, channel plan {plan}")
    right.set_xlabel("time (s)")
    right.set_ylabel("average SINR of a UAV (dB)")
    right.set_title(f"Fig. 11: SINR, channel plan {plan}")
    left.legend(fontsize=8)
    right.legend(fontsize=8)
    fig.text(0.5, 0.005, "mean over seeds of the runs still flying (tail with fewer than half the runs dropped)",
             ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(f"{out}/fig10_11_{plan}.png", dpi=110)
    plt.close(fig)


def plot_offsets(out):
    with open(f"{out}/fig10_11.json") as handle:
        data = json.load(handle)["jammer_offset"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    for approach in APPROACHES:
        rows = [r for r in data if r["approach"] == approach]
        offsets = [r["offset_m"] for r in rows]
        left.plot(offsets, [r["interference_dbm"] for r in rows], "o-", label=f"{approach}: total")
        left.plot(offsets, [r["jamming_dbm"] for r in rows], "x--", label=f"{approach}: jamming only")
        right.plot(offsets, [r["steps"] for r in rows], "o-", label=approach)
    left.set_xlabel("jammer distance from its target (m)")
    left.set_ylabel("run-mean interference (dBm)")
    left.legend(fontsize=7)
    right.set_xlabel("jammer distance from its target (m)")
    right.set_ylabel("steps to completion")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/jammer_offset.png", dpi=110)
    plt.close(fig)


def main(out):
    for plan in ["shared", "per_subswarm"]:
        plot_plan(out, plan)
    plot_offsets(out)
    print(f"plot: wrote {out}/fig10_11_shared.png, {out}/fig10_11_per_subswarm.png, {out}/jammer_offset.png")


if __name__ == "__main__":
    main(sys.argv[1])
