"""Reference results for the association tests (scikit-learn / SciPy).

Usage: /usr/bin/python3 oracle.py MODE IN.json OUT.json
  silhouette: {"cases": [{"points": [[x,y,z]...], "labels": [...]}]} -> {"scores": [...]}
  kmeans:     {"cases": [{"points": ..., "centres": [[...]...]}]}     -> {"results": [{"labels", "inertia", "n_iter"}]}
  hungarian:  {"cases": [[[c00, c01, ...], ...], ...]}                -> {"costs": [...], "columns": [[...]...]}
"""
import json
import sys

import numpy as np


def silhouette(data):
    from sklearn.metrics import silhouette_score

    return {"scores": [float(silhouette_score(np.array(c["points"]), np.array(c["labels"]))) for c in data["cases"]]}


def kmeans(data):
    from sklearn.cluster import KMeans

    results = []
    for case in data["cases"]:
        points = np.array(case["points"])
        centres = np.array(case["centres"])
        # tol=0: stop only at strict convergence (no label change), as swarmtrack does.
        km = KMeans(n_clusters=len(centres), init=centres, n_init=1, algorithm="lloyd", tol=0.0, max_iter=1000)
        km.fit(points)
        results.append({"labels": km.labels_.tolist(), "inertia": float(km.inertia_), "n_iter": int(km.n_iter_)})
    return {"results": results}


def hungarian(data):
    from scipy.optimize import linear_sum_assignment

    costs, columns = [], []
    for case in data["cases"]:
        cost = np.array(case, dtype=float)
        rows, cols = linear_sum_assignment(cost)
        costs.append(float(cost[rows, cols].sum()))
        order = np.argsort(rows)
        columns.append(cols[order].tolist())
    return {"costs": costs, "columns": columns}


def main():
    mode, source, target = sys.argv[1:4]
    with open(source) as handle:
        data = json.load(handle)
    result = {"silhouette": silhouette, "kmeans": kmeans, "hungarian": hungarian}[mode](data)
    with open(target, "w") as handle:
        json.dump(result, handle)


if __name__ == "__main__":
    main()
