"""Table III figure: one deployment partitioned by every method, side by side.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_table3.py DIR OUT.png
DIR holds partitions.json as written by `swarmtrack repro table3`.
Top view (x, y); colour = sub-swarm; black crosses = the method's centres
(CETA: the centre UAVs; k-means, FCM: their centres).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(directory: str, out: str) -> None:
    with open(f"{directory}/partitions.json") as handle:
        data = json.load(handle)
    uavs = np.array(data["uavs"])
    methods = list(data["methods"])
    if data.get("launch_groups"):
        # First panel: the deployment's launch groups (what a perfect division would find).
        groups = np.array(data["launch_groups"])
        centres = np.array([uavs[groups == g].mean(axis=0) for g in range(groups.max() + 1)])
        methods.insert(0, {"label": "launch groups (truth)", "labels": groups.tolist(), "centres": centres.tolist()})
    columns = min(3, len(methods))
    rows = (len(methods) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(4.6 * columns, 4.4 * rows), sharex=True, sharey=True, squeeze=False)
    colours = plt.get_cmap("tab10")
    for ax in axes.flat[len(methods):]:
        ax.set_visible(False)
    for ax, method in zip(axes.flat, methods):
        labels = np.array(method["labels"])
        centres = np.array(method["centres"])
        for k in range(len(centres)):
            members = uavs[labels == k]
            ax.scatter(members[:, 0], members[:, 1], s=12, color=colours(k % 10), label=f"sub-swarm {k}")
        ax.scatter(centres[:, 0], centres[:, 1], marker="x", s=90, linewidths=2.2, color="k", zorder=4)
        title = method["label"]
        if "sse" in method:
            title += f"\nSSE {method['sse']:.4g}, SC {method['silhouette']:.3f}, iterations {method['iterations']}"
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal", adjustable="box")
    # One square window around the swarm for every panel.
    middle = (uavs[:, :2].max(axis=0) + uavs[:, :2].min(axis=0)) / 2
    half = 0.55 * (uavs[:, :2].max(axis=0) - uavs[:, :2].min(axis=0)).max()
    axes.flat[0].set_xlim(middle[0] - half, middle[0] + half)
    axes.flat[0].set_ylim(middle[1] - half, middle[1] + half)
    for ax in axes[-1]:
        ax.set_xlabel("x (m)")
    for ax in axes[:, 0]:
        ax.set_ylabel("y (m)")
    fig.suptitle(f"Table III: one deployment (seed {data['seed']}, run {data['run']}), top view; colour = sub-swarm, x = centres", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
