"""Fig. 3: trajectories of CETA + JSSCT-APF in two cases, target switches marked.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig3.py OUT   (OUT/fig3a, OUT/fig3b as written by `swarmtrack repro fig3`)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
from plot_run import load_yaml_obstacles, read_csv  # noqa: E402


def plot_case(directory, out_png, title):
    traj = read_csv(f"{directory}/trajectories.csv")
    targets = read_csv(f"{directory}/targets.csv")
    boxes = load_yaml_obstacles(f"{directory}/config.yaml")
    colours = plt.cm.tab10.colors
    fig, ax = plt.subplots(figsize=(8, 7))
    for lo, hi in boxes:
        ax.add_patch(Rectangle((lo[0], lo[1]), hi[0] - lo[0], hi[1] - lo[1], color="tab:blue", alpha=0.5))
    switches = 0
    for uav in np.unique(traj["uav"]).astype(int):
        mask = traj["uav"] == uav
        x, y, tgt = traj["x"][mask], traj["y"][mask], traj["target"][mask].astype(int)
        start = 0
        for k in range(1, len(tgt) + 1):
            if k == len(tgt) or tgt[k] != tgt[start]:
                ax.plot(x[start:k + 1], y[start:k + 1], lw=0.8, color=colours[tgt[start] % 10],
                        ls="-" if start == 0 else "--")
                if k < len(tgt):
                    switches += 1
                    ax.plot(x[k], y[k], "k.", ms=4)
                    if switches <= 12:
                        ax.annotate(f"{tgt[start] + 1}→{tgt[k] + 1}", (x[k], y[k]), fontsize=7)
                start = k
    for k in np.unique(targets["target"]).astype(int):
        mask = targets["target"] == k
        tx, ty = targets["x"][mask], targets["y"][mask]
        ax.annotate("", xy=(tx[-1], ty[-1]), xytext=(tx[0], ty[0]),
                    arrowprops=dict(arrowstyle="->", color="k", lw=1.5))
        ax.text(tx[0], ty[0], f" target {k + 1}", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{title}: colour = target, dashed after a switch, dots mark switches ({switches})")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def main(out):
    plot_case(f"{out}/fig3a", f"{out}/fig3a.png", "Fig. 3a: three diverging targets")
    plot_case(f"{out}/fig3b", f"{out}/fig3b.png", "Fig. 3b: two targets flying at each other")
    print(f"plot: wrote {out}/fig3a.png, {out}/fig3b.png")


if __name__ == "__main__":
    main(sys.argv[1])
