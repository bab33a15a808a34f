"""Plot Fig. 13a/13b: every run's trajectory, the obstacles and their influence circles.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig13.py DIR
DIR holds fig13_scene.json and fig13{a,b}_trajectories.csv as written by
`swarmtrack repro fig13`; writes DIR/fig13a.png and DIR/fig13b.png.
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {
    "traditional": dict(color="tab:red", lw=1.6, ls="-"),
    "jssct_tangent": dict(color="tab:blue", lw=2.2, ls="-"),
    "jssct_paper": dict(color="tab:cyan", lw=1.6, ls="--"),
    "jssct_tangent_nojitter": dict(color="tab:purple", lw=1.2, ls=":"),
    "jssct_paper_nojitter": dict(color="tab:pink", lw=1.2, ls="-."),
    "jssct_tangent_goalprogress": dict(color="navy", lw=1.4, ls=(0, (5, 1))),
    "rrt": dict(color="tab:green", lw=1.4, ls="-"),
    "rrt_connect": dict(color="tab:olive", lw=1.4, ls="--"),
}


def read_trajectories(path):
    runs = {}
    with open(path) as handle:
        for row in csv.DictReader(handle):
            runs.setdefault(row["run"], []).append((float(row["x"]), float(row["y"])))
    return {name: np.array(points) for name, points in runs.items()}


def influence_outline(ax, lo, hi, d0):
    """The set within d0 of a box: a rounded rectangle (a circle for a point)."""
    width, height = hi[0] - lo[0], hi[1] - lo[1]
    if width == 0 and height == 0:
        ax.add_patch(Circle(lo, d0, fill=False, ls="--", lw=0.8, color="0.5", zorder=1))
        return
    ax.add_patch(FancyBboxPatch((lo[0], lo[1]), width, height, boxstyle=f"round,pad={d0}", fill=False, ls="--",
                                lw=0.8, color="0.5", zorder=1))


def plot_case(directory, scene, case):
    runs = read_trajectories(f"{directory}/fig13{case['id']}_trajectories.csv")
    reached = {run["id"]: run["reached"] for run in case["runs"]}
    labels = {run["id"]: run["label"] for run in case["runs"]}
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(15, 7), gridspec_kw={"width_ratios": [1.15, 1]})
    for axis in (ax, zoom):
        for box in case["obstacles"]:
            lo, hi = box["min"], box["max"]
            if lo == hi:
                axis.plot(*lo, marker="X", color="k", ms=10, zorder=5)
                axis.add_patch(Circle(lo, scene["rrt_margin"], fill=False, lw=0.6, color="k", zorder=1))
            else:
                axis.add_patch(Rectangle(lo, hi[0] - lo[0], hi[1] - lo[1], color="0.55", zorder=2))
            influence_outline(axis, lo, hi, scene["d0"])
        for name, points in runs.items():
            style = STYLE.get(name, dict(color="k", lw=1.0, ls="-"))
            label = f"{labels.get(name, name)}" + ("" if reached.get(name) else " (not reached)")
            axis.plot(points[:, 0], points[:, 1], label=label, zorder=3, **style)
            axis.plot(points[-1, 0], points[-1, 1], marker="o", ms=4, color=style["color"], zorder=4)
        axis.plot(*case["start"], marker="s", color="k", ms=8, zorder=5)
        axis.add_patch(Circle(case["goal"], scene["reach_radius"], color="gold", zorder=4))
        axis.plot(*case["goal"], marker="*", color="darkorange", ms=14, zorder=5)
        axis.set_aspect("equal")
        axis.set_xlabel("x (m)")
        axis.set_ylabel("y (m)")
        axis.grid(True, lw=0.3)
    goal = np.array(case["goal"])
    ax.set_xlim(-6, goal[0] + 6)
    ax.set_ylim(-6, goal[1] + 6)
    ax.set_title(case["title"], fontsize=10)
    ax.legend(loc="upper left", fontsize=7.5, framealpha=0.9)
    # Zoom on the obstacles, where the planners differ.
    lows = np.array([b["min"] for b in case["obstacles"]])
    highs = np.array([b["max"] for b in case["obstacles"]])
    centre = 0.5 * (lows.min(axis=0) + highs.max(axis=0))
    half = max(2.5, 0.5 * (highs.max(axis=0) - lows.min(axis=0)).max() + 1.0)
    zoom.set_xlim(centre[0] - half, centre[0] + half)
    zoom.set_ylim(centre[1] - half, centre[1] + half)
    zoom.set_title("zoom on the obstacle(s); dashed: influence range d0; thin circle: RRT margin", fontsize=9)
    fig.tight_layout()
    out = f"{directory}/fig13{case['id']}.png"
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main(directory):
    with open(f"{directory}/fig13_scene.json") as handle:
        scene = json.load(handle)
    for case in scene["cases"]:
        plot_case(directory, scene, case)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
