"""Plots and a one-page summary of one `swarmtrack run` output directory.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_run.py RUN_DIR
Writes RUN_DIR/timeseries.png, RUN_DIR/trajectories.png and RUN_DIR/summary.md.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))  # the sibling module shapes, also when imported as a package
from shapes import boxes_as_shapes, draw_top, load_shapes  # noqa: E402


def read_csv(path):
    with open(path) as handle:
        rows = list(csv.DictReader(handle))
    # Empty cells (e.g. SINR at a step where no link transmits) read as NaN.
    return {key: np.array([float(row[key]) if row[key] != "" else np.nan for row in rows]) for key in rows[0]} if rows else {}


def load_yaml_obstacles(path):
    # The resolved config lists box obstacles as "min: [...]" / "max: [...]" lines
    # (folders written before shapes.json).
    boxes, current = [], None
    with open(path) as handle:
        for line in handle:
            text = line.strip().removeprefix("- ")
            if text.startswith("min:"):
                current = [float(v) for v in text.split("[")[1].split("]")[0].split(",")]
            elif text.startswith("max:") and current is not None:
                boxes.append((current, [float(v) for v in text.split("[")[1].split("]")[0].split(",")]))
                current = None
    return boxes


def plot_timeseries(directory, steps, threshold_db):
    t = steps["time_s"]
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), sharex=True)
    ax = axes[0, 0]
    ax.plot(t, steps["mean_interference_dbm"], lw=1)
    ax.set_ylabel("mean total interference (dBm)")
    ax.set_title("interference of a UAV (I^U + I^J)")
    ax = axes[0, 1]
    ax.plot(t, steps["mean_sinr_db"], lw=1, label="mean SINR over transmitting links")
    ax.axhline(threshold_db, color="r", ls="--", lw=1, label=f"threshold {threshold_db:g} dB")
    ax.set_ylabel("SINR (dB)")
    ax.legend(fontsize=8)
    ax = axes[1, 0]
    ax.plot(t, steps["outage_fraction"], lw=1, label="outage")
    ax.plot(t, steps["within_reach"], lw=1, label="within d_max of target")
    ax.set_ylabel("fraction of UAVs")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=8)
    ax = axes[1, 1]
    ax.plot(t, steps["k_rep"], lw=1, label="k_rep")
    ax.plot(t, steps["k_jam"], lw=1, label="k_jam")
    switches = t[steps["reassociated"] > 0]
    for x in switches:
        ax.axvline(x, color="0.7", lw=0.8)
    ax.set_ylabel("gain")
    ax.set_xlabel("time (s)")
    ax.set_title("repulsion gains (grey lines: re-associations)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{directory}/timeseries.png", dpi=110)
    plt.close(fig)


def plot_trajectories(directory, shapes):
    traj = read_csv(f"{directory}/trajectories.csv")
    targets = read_csv(f"{directory}/targets.csv")
    if not traj:
        return False
    fig = plt.figure(figsize=(13, 6))
    top = fig.add_subplot(1, 2, 1)
    draw_top(top, shapes)
    colours = plt.cm.tab10.colors
    uavs = np.unique(traj["uav"]).astype(int)
    for uav in uavs:
        mask = traj["uav"] == uav
        target = int(traj["target"][mask][-1])
        top.plot(traj["x"][mask], traj["y"][mask], lw=0.4, color=colours[target % 10], alpha=0.6)
    for k in np.unique(targets["target"]).astype(int):
        mask = targets["target"] == k
        top.plot(targets["x"][mask], targets["y"][mask], "k-", lw=1.5)
        top.plot(targets["x"][mask][0], targets["y"][mask][0], "ko", mfc="none")
        top.annotate(f"target {k}", (targets["x"][mask][-1], targets["y"][mask][-1]), fontsize=8)
    top.set_aspect("equal")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.set_title("all UAV trajectories (colour: final target), targets in black")
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    chosen = uavs[np.linspace(0, len(uavs) - 1, min(7, len(uavs))).astype(int)]
    for number, uav in enumerate(chosen):
        mask = traj["uav"] == uav
        ax3.plot(traj["x"][mask], traj["y"][mask], traj["z"][mask], lw=1.2, label=f"UAV {uav}")
    for k in np.unique(targets["target"]).astype(int):
        mask = targets["target"] == k
        ax3.plot(targets["x"][mask], targets["y"][mask], targets["z"][mask], "k-", lw=1)
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax3.set_title("seven UAVs in 3-D (Fig. 4 style)")
    ax3.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{directory}/trajectories.png", dpi=110)
    plt.close(fig)
    return True


def main(directory):
    with open(f"{directory}/summary.json") as handle:
        summary = json.load(handle)
    steps = read_csv(f"{directory}/steps.csv")
    threshold_db = 3.0
    with open(f"{directory}/config.yaml") as handle:
        for line in handle:
            if line.strip().startswith("sinr_threshold_db:"):
                threshold_db = float(line.split(":")[1].split("#")[0])
    shapes = load_shapes(directory)
    if shapes is None:
        shapes = boxes_as_shapes(load_yaml_obstacles(f"{directory}/config.yaml"))
    plot_timeseries(directory, steps, threshold_db)
    has_trajectories = plot_trajectories(directory, shapes)
    lines = [
        f"# Run summary: scenario `{summary['scenario']}`, seed {summary['seed']}",
        "",
        "| quantity | value |",
        "|---|---|",
        f"| completed | {'yes' if summary['completed'] else 'no'} |",
        f"| completion step | {summary['completion_step']} |",
        f"| target switches per UAV | {summary['average_switches']:.3f} |",
        f"| re-associations | {summary['reassociations']} |",
        f"| mean total interference | {summary['mean_interference_dbm']:.2f} dBm ({summary['mean_interference_w']:.3e} W) |",
        f"| mean SINR (transmitting links) | {summary['mean_sinr_db']:.2f} dB (threshold {threshold_db:g} dB) |",
        f"| mean outage fraction | {summary['mean_outage']:.3f} |",
        f"| collisions UAV-UAV / UAV-obstacle / UAV-jammer | {summary['collisions_uav_uav']} / "
        f"{summary['collisions_uav_obstacle']} / {summary['collisions_uav_jammer']} |",
        f"| final k_rep, k_jam | {summary['final_k_rep']:.2f}, {summary['final_k_jam']:.2f} |",
        "",
        "![time series](timeseries.png)",
    ]
    if has_trajectories:
        lines += ["", "![trajectories](trajectories.png)"]
    with open(f"{directory}/summary.md", "w") as handle:
        handle.write("\n".join(lines) + "\n")
    print(f"plot: wrote {directory}/timeseries.png, {directory}/trajectories.png, {directory}/summary.md")


if __name__ == "__main__":
    main(sys.argv[1])
