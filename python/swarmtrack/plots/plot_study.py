"""Heat maps of `swarmtrack repro study`: per claim, holds / fails / not significant
over the one-factor cells (a row per factor, its levels left to right) and over
the two-factor grid, each cell annotated with its effect.

Usage: /usr/bin/python3 python/swarmtrack/plots/plot_study.py OUT  (OUT as written by `swarmtrack repro study`)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

CODES = {"fails": 0, "not significant": 1, "holds": 2}
COLOURS = ["#d7301f", "#d9d9d9", "#31a354"]
MISSING = -1


def one_factor_matrix(study, claim):
    """Rows: factors; columns: levels. The paper's level of every factor is the paper cell."""
    cells = {c["name"]: c for c in study["one_factor"]}
    rows, labels = [], []
    width = max(len(f["levels"]) for f in study["factors"])
    for factor in study["factors"]:
        row, names = [], []
        for level in factor["levels"]:
            name = "paper" if level == factor["paper"] else f"{factor['name']}={level}"
            cell = cells.get(name)
            row.append(cell["claims"][claim] if cell else None)
            names.append(level)
        row += [None] * (width - len(row))
        names += [""] * (width - len(names))
        rows.append(row)
        labels.append((factor["name"], names))
    return rows, labels


def draw(ax, rows, row_labels, col_labels=None, cell_labels=None):
    import numpy as np

    codes = np.array([[CODES[c["verdict"]] if c else MISSING for c in row] for row in rows], dtype=float)
    masked = np.ma.masked_where(codes == MISSING, codes)
    ax.imshow(masked, cmap=ListedColormap(COLOURS), vmin=0, vmax=2, aspect="auto")
    for i, row in enumerate(rows):
        for j, c in enumerate(row):
            text = cell_labels[i][j] if cell_labels else ""
            if c:
                text = (text + "\n" if text else "") + f"{c['effect']:.3g}"
            if text:
                ax.text(j, i, text, ha="center", va="center", fontsize=6)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(row_labels, fontsize=7)
    if col_labels:
        ax.set_xticks(range(len(col_labels)))
        ax.set_xticklabels(col_labels, fontsize=7, rotation=30, ha="right")
    else:
        ax.set_xticks([])


def main():
    out = sys.argv[1]
    with open(f"{out}/study.json") as f:
        study = json.load(f)
    grid = study["grid"]
    columns = study["grid_columns"]
    for k, claim in enumerate(study["claims"]):
        panels = 2 if grid else 1
        fig, axes = plt.subplots(1, panels, figsize=(7 * panels, 5), squeeze=False)
        rows, labels = one_factor_matrix(study, k)
        draw(axes[0][0], rows, [name for name, _ in labels], cell_labels=[levels for _, levels in labels])
        axes[0][0].set_title("one factor at a time (effect in each cell)", fontsize=9)
        if grid:
            grid_rows = [[c["claims"][k] for c in grid[r:r + columns]] for r in range(0, len(grid), columns)]
            factor_a, factor_b = study["grid_factors"]
            levels_a = [c["set"][factor_a] for c in grid[::columns]]
            levels_b = [c["set"][factor_b] for c in grid[:columns]]
            draw(axes[0][1], grid_rows, levels_a, levels_b)
            axes[0][1].set_ylabel(factor_a, fontsize=8)
            axes[0][1].set_xlabel(factor_b, fontsize=8)
            axes[0][1].set_title("two-factor grid", fontsize=9)
        fig.legend(handles=[Patch(color=COLOURS[v], label=name) for name, v in CODES.items()], loc="lower center",
                   ncol=3, fontsize=8)
        fig.suptitle(f"Claim {k + 1}: {claim}\n({study['effects'][k]}; {study['seeds']} seeds, commit "
                     f"{study['commit']})", fontsize=9)
        fig.tight_layout(rect=(0, 0.06, 1, 0.93))
        fig.savefig(f"{out}/study_claim{k + 1}.png", dpi=90)
        plt.close(fig)
    print(f"plot_study: wrote {len(study['claims'])} heat maps under {out}")


if __name__ == "__main__":
    main()
