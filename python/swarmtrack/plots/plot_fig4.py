"""Fig. 4: 3-D trajectories of seven UAVs in the full scenario, and a zoom.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig4.py OUT UAV_ID...
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
from plot_run import load_yaml_obstacles, read_csv  # noqa: E402


def cuboid(ax, lo, hi):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    faces = [[(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)],
             [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
             [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],
             [(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)],
             [(x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1)],
             [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)]]
    ax.add_collection3d(Poly3DCollection(faces, facecolor="0.7", edgecolor="0.4", alpha=0.35))


def main(out, uavs):
    run = f"{out}/run"
    traj = read_csv(f"{run}/trajectories.csv")
    targets = read_csv(f"{run}/targets.csv")
    boxes = load_yaml_obstacles(f"{run}/config.yaml")
    fig = plt.figure(figsize=(14, 6.5))
    for panel, zoom in [(1, False), (2, True)]:
        ax = fig.add_subplot(1, 2, panel, projection="3d")
        if not zoom:
            for lo, hi in boxes:
                cuboid(ax, lo, hi)
        last_positions = []
        for uav in uavs:
            mask = traj["uav"] == uav
            ax.plot(traj["x"][mask], traj["y"][mask], traj["z"][mask], lw=1.2, label=f"UAV {uav}")
            last_positions.append((traj["x"][mask][-1], traj["y"][mask][-1], traj["z"][mask][-1]))
        for k in np.unique(targets["target"]).astype(int):
            mask = targets["target"] == k
            ax.plot(targets["x"][mask], targets["y"][mask], targets["z"][mask], "k-", lw=1)
            ax.scatter(targets["x"][mask][0], targets["y"][mask][0], targets["z"][mask][0], marker="o",
                       facecolors="none", edgecolors="k", s=40)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
        if zoom:
            centre = np.array(last_positions[0])
            ax.set_xlim(centre[0] - 40, centre[0] + 40)
            ax.set_ylim(centre[1] - 40, centre[1] + 40)
            ax.set_zlim(centre[2] - 20, centre[2] + 20)
            ax.set_title("(b) around the first UAV's final position")
        else:
            ax.set_title("(a) seven UAVs, targets (black, o = start), buildings")
            ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(f"{out}/fig4.png", dpi=110)
    print(f"plot: wrote {out}/fig4.png")


if __name__ == "__main__":
    main(sys.argv[1], [int(v) for v in sys.argv[2:]])
