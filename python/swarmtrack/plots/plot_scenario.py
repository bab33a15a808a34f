"""Plot a scenario's initial world (top view and side view).

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_scenario.py DIR OUT.png
DIR holds world.json and shapes.json as written by `swarmtrack scenario`.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))  # the sibling module shapes, also when imported as a package
from shapes import boxes_as_shapes, draw_side, draw_top, load_shapes  # noqa: E402


def main(directory: str, out: str) -> None:
    with open(f"{directory}/world.json") as handle:
        world = json.load(handle)
    uavs = np.array(world["uavs"])
    targets = np.array(world["targets"])
    velocities = np.array(world["target_velocities"])
    jammers = np.array(world["jammers"])
    fig, (top, side) = plt.subplots(1, 2, figsize=(13, 6), gridspec_kw={"width_ratios": [1.4, 1]})
    # Footprints from shapes.json; an older folder has only the bounding boxes.
    shapes = load_shapes(directory)
    if shapes is None:
        shapes = boxes_as_shapes([(box["min"], box["max"]) for box in world["obstacles"]])
    draw_top(top, shapes)
    draw_side(side, shapes)
    top.scatter(uavs[:, 0], uavs[:, 1], s=8, label="UAVs", zorder=3)
    top.scatter(targets[:, 0], targets[:, 1], marker="o", s=60, facecolors="none", edgecolors="k", label="targets", zorder=3)
    top.quiver(targets[:, 0], targets[:, 1], velocities[:, 0], velocities[:, 1], angles="xy", scale_units="xy", scale=0.1, width=0.004)
    top.scatter(jammers[:, 0], jammers[:, 1], marker="x", color="r", s=40, label="jammers", zorder=3)
    top.set_aspect("equal")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.set_title(f"{world['scenario']} seed {world['seed']}: top view (arrows: target headings)")
    top.legend(loc="upper right", fontsize=8)
    side.scatter(uavs[:, 0], uavs[:, 2], s=8)
    side.scatter(targets[:, 0], targets[:, 2], marker="o", s=60, facecolors="none", edgecolors="k")
    side.scatter(jammers[:, 0], jammers[:, 2], marker="x", color="r", s=40)
    side.set_xlabel("x (m)")
    side.set_ylabel("altitude z (m)")
    side.set_title("side view")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot: wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
