"""Fig. 5: average total interference vs time for three clusterers.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig5.py OUT
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
from sweep_series import mean_series  # noqa: E402


def main(out):
    fig, ax = plt.subplots(figsize=(8, 5))
    for clusterer, label in [("ceta", "CETA"), ("kmeans", "k-means"), ("fcm", "FCM")]:
        t, interference, active = mean_series(f"{out}/dynamic-{clusterer}/seed-*/steps.csv", "mean_interference_w",
                                              linear_to_db=True)
        if len(t) == 0:
            continue
        keep = active >= max(1, active[0] // 2)
        ax.plot(t[keep], interference[keep], lw=1, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("average total interference of a UAV (dBm)")
    ax.set_title("Fig. 5: dynamic approach with three clusterers (mean over seeds)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/fig5.png", dpi=110)
    print(f"plot: wrote {out}/fig5.png")


if __name__ == "__main__":
    main(sys.argv[1])
