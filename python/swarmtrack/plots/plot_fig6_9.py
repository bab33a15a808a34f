"""Plot F6-9 (paper Figs. 6-9) from the CSVs `swarmtrack repro fig6-9` writes.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_fig6_9.py DIR
DIR holds summary.json and one sub-directory per slot (mean_field.csv,
policy.csv, density_sections.csv, policy_sections.csv, geometry.csv). Writes
fig6_mean_field.png, fig7_density_sections.png, fig8_policy.png,
fig9a_policy_sections.png, fig9b_geometry.png and mean_power.png into DIR.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path) as handle:
        rows = list(csv.reader(handle))
    header = rows[0]
    data = np.array([[float(v) for v in row] for row in rows[1:]])
    return header, data


def grid(path, value_column):
    header, data = read_csv(path)
    t = np.unique(data[:, 0])
    e = np.unique(data[:, 1])
    values = data[:, header.index(value_column)].reshape(len(t), len(e))
    return t, e, values


def slot_title(slot):
    kappa = slot["equilibrium"]["kappa_mean"]
    return f"{slot['id']}: N_c = {slot['population']}, kappa = {kappa:.3g}"


def edges(centres):
    step = centres[1] - centres[0] if len(centres) > 1 else 1.0
    return np.concatenate(([centres[0] - step / 2], centres + step / 2))


def main(directory):
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    slots = summary["slots"]
    n = len(slots)
    suffix = f"(seed {summary['seed']}, selection of the static equilibrium: {slots[0]['selection']})"

    # Fig. 6: mean field m(t, e) as the probability of each energy node.
    fig, axes = plt.subplots(1, n, figsize=(6 * n, 4.6), squeeze=False)
    for ax, slot in zip(axes[0], slots):
        t, e, m = grid(os.path.join(directory, slot["id"], "mean_field.csv"), "m_per_j")
        probability = np.clip(m * (e[1] - e[0]), 1e-8, None)
        mesh = ax.pcolormesh(edges(t), edges(e), probability.T, norm=LogNorm(vmin=1e-6, vmax=1.0), shading="flat")
        fig.colorbar(mesh, ax=ax, label="probability of the energy node m(t, e) de")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("energy e (J)")
        ax.set_title(slot_title(slot))
    fig.suptitle("Fig. 6: mean field at the MFE " + suffix, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "fig6_mean_field.png"), dpi=130)
    plt.close(fig)

    # Fig. 8: policy p(t, e).
    fig, axes = plt.subplots(1, n, figsize=(6 * n, 4.6), squeeze=False)
    for ax, slot in zip(axes[0], slots):
        t, e, p = grid(os.path.join(directory, slot["id"], "policy.csv"), "p_w")
        mesh = ax.pcolormesh(edges(t), edges(e), p.T, vmin=0.0, vmax=max(p.max(), 1e-12), shading="flat", cmap="magma")
        fig.colorbar(mesh, ax=ax, label="p(t, e) (W)")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("energy e (J)")
        ax.set_title(slot_title(slot))
    fig.suptitle("Fig. 8: optimal transmit power at the MFE " + suffix, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "fig8_policy.png"), dpi=130)
    plt.close(fig)

    # Figs. 7 and 9a: cross-sections at fixed energy levels.
    for name, filename, ylabel, title, log in [
        ("density_sections.csv", "fig7_density_sections.png", "probability of the node", "Fig. 7: mean field at fixed energy levels", True),
        ("policy_sections.csv", "fig9a_policy_sections.png", "p (W)", "Fig. 9a: optimal power at fixed energy levels", False),
    ]:
        fig, axes = plt.subplots(1, n, figsize=(6 * n, 4.2), squeeze=False)
        for ax, slot in zip(axes[0], slots):
            header, data = read_csv(os.path.join(directory, slot["id"], name))
            for k in range(1, len(header)):
                level = header[k][2:]
                if name == "policy_sections.csv" and float(level) == 0.0:
                    continue  # p = 0 at e = 0
                ax.plot(data[:, 0], data[:, k], label=f"e = {float(level):.2f} J")
            if log:
                ax.set_yscale("log")
                ax.set_ylim(1e-8, 1.5)
            ax.set_xlabel("t (s)")
            ax.set_ylabel(ylabel)
            ax.set_title(slot_title(slot))
            ax.legend(fontsize=7)
        fig.suptitle(title + " " + suffix, fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(directory, filename), dpi=130)
        plt.close(fig)

    # Fig. 9b: distances and mean gains against time (the engine's predicted
    # geometry for a time-varying slot; flat for held and constructed slots),
    # their relative change, and the power at the Fig. 9a levels with the
    # geometry as predicted and frozen at t = 0.
    fig, axes = plt.subplots(3, n, figsize=(6 * n, 11.5), squeeze=False)
    for k, slot in enumerate(slots):
        header, data = read_csv(os.path.join(directory, slot["id"], "geometry.csv"))
        col = {h: i for i, h in enumerate(header)}
        t = data[:, 0]
        varying = slot.get("time_varying", False)
        ax = axes[0][k]
        ax.plot(t, data[:, col["d_link_m"]], "r-", label="d(X_i, X_i') of the representative link, g^(-1/alpha)")
        top = data[:, col["d_link_m"]].max()
        if "d_nearest_mean_m" in col:
            ax.plot(t, data[:, col["d_nearest_mean_m"]], "r--", label="mean nearest-neighbour distance")
            top = max(top, data[:, col["d_nearest_mean_m"]].max())
        ax.set_xlabel("t (s)")
        ax.set_ylabel("distance (m)", color="r")
        ax.set_ylim(0, 1.3 * top)
        twin = ax.twinx()
        twin.semilogy(t, data[:, col["g_bar_uav"]], "b-", label="g-bar^U")
        twin.semilogy(t, data[:, col["g_bar_jammer"]], "k-", label="g-bar^J")
        twin.set_ylabel("mean channel gain")
        lines = ax.get_legend_handles_labels()
        more = twin.get_legend_handles_labels()
        ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=7, loc="center left")
        ax.set_title(slot_title(slot) + ("" if varying else " (geometry held constant)"), fontsize=9)

        ax = axes[1][k]
        for name, style, label in [("d_link_m", "r-", "d_link"), ("g_bar_uav", "b-", "g-bar^U"),
                                   ("g_bar_jammer", "k-", "g-bar^J"), ("kappa", "g--", "kappa")]:
            series = data[:, col[name]]
            ax.plot(t, series / series[0], style, label=label)
        ax.axhline(1.0, color="0.7", lw=0.8)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("value / value at t = 0")
        ax.legend(fontsize=7)
        ax.set_title("relative change over the slot", fontsize=9)

        ax = axes[2][k]
        ax.plot(t, data[:, col["p_levels_w"]], "m-", label="p at the Fig. 9a levels (mean), geometry as predicted")
        ax.plot(t, data[:, col["p_levels_frozen_w"]], "c--", label="the same, geometry frozen at t = 0")
        ax.plot(t, data[:, col["p_bar_w"]], "m:", lw=0.9, label="p-bar, geometry as predicted")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("power (W)")
        test = slot.get("fig9b", {})
        series = {s["name"]: s for s in test.get("series", [])}
        if varying and series:
            def r(name):
                value = series[name]["r_increments"]
                return "n/a" if value is None else f"{value:.2f}"
            frozen = test["total_variation_p_levels_frozen_w"]
            total = test["total_variation_p_levels_w"]
            ax.set_title(f"r(increments of p, of d_link / g-bar^U / g-bar^J) = {r('d_link')} / {r('g-bar^U')} / "
                         f"{r('g-bar^J')}; TV frozen/predicted = {frozen / total if total > 0 else 0:.2f}", fontsize=8)
        else:
            ax.set_title("power at the Fig. 9a levels (constant geometry)", fontsize=9)
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 9b: nearest-neighbour distance and mean gains vs time " + suffix, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "fig9b_geometry.png"), dpi=130)
    plt.close(fig)

    # Mean power of the equilibria: default selection, the other selection, mfg_nojam.
    fig, axes = plt.subplots(1, n, figsize=(6 * n, 4.0), squeeze=False)
    for ax, slot in zip(axes[0], slots):
        header, data = read_csv(os.path.join(directory, slot["id"], "geometry.csv"))
        col = {h: i for i, h in enumerate(header)}
        ax.plot(data[:, 0], data[:, col["p_bar_w"]], label=f"jamfg, selection {slot['selection']}")
        ax.plot(data[:, 0], data[:, col["p_bar_alternative_w"]], "--", label=f"jamfg, selection {slot['alternative_selection']}")
        ax.plot(data[:, 0], data[:, col["p_bar_nojam_w"]], ":", label="mfg_nojam")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("mean power p-bar (W)")
        ax.set_title(slot_title(slot))
        ax.legend(fontsize=7)
    fig.suptitle("Mean power of the equilibria (kappa >= 1: the equilibrium is not unique)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "mean_power.png"), dpi=130)
    plt.close(fig)
    print("plot_fig6_9: wrote fig6_mean_field.png, fig7_density_sections.png, fig8_policy.png, "
          "fig9a_policy_sections.png, fig9b_geometry.png, mean_power.png to " + directory)


if __name__ == "__main__":
    main(sys.argv[1])
