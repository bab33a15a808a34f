"""Target association on its own (SPEC §3): the clusterers and the matching.

Each call takes numpy arrays and returns numpy arrays in dataclasses; the
tunables come from a scenario (default: the built-in defaults).
"""

__all__ = ["Clustering", "Matching", "Association", "cluster", "ceta", "kmeans", "fcm", "match", "associate"]
from dataclasses import dataclass

import numpy as np

from . import _core
from .scenario import Scenario


@dataclass
class Clustering:
    """A partition of n points into M groups."""
    labels: np.ndarray   #: (n,) int32, group of every point
    centres: np.ndarray  #: (M, 3) float64 (CETA: the centre points; k-means, FCM: their centres)
    iterations: int      #: iterations the method took (CETA: 1)


@dataclass
class Matching:
    """Rows matched to columns."""
    column_of_row: np.ndarray  #: (rows,) int32
    cost: float                #: summed cost of the chosen entries


@dataclass
class Association:
    """Sub-swarms matched to targets (what the engine's association holds)."""
    subswarm: np.ndarray            #: (N,) int32
    target_of_subswarm: np.ndarray  #: (M,) int32 (-1: none, `nearest` rule only)
    target_of_uav: np.ndarray       #: (N,) int32
    centroids: np.ndarray           #: (M, 3) float64, eq. (5)


def _config(scenario):
    return (scenario if scenario is not None else Scenario.default())._config


def cluster(points, M, clusterer="ceta", seed=1, scenario=None):
    """Divides ``points`` (n, 3) into ``M`` groups with a registered clusterer
    (``ceta``, ``kmeans``, ``fcm``, ...), seeded like a run's association stream."""
    d = _core.cluster(np.asarray(points, dtype=np.float64), int(M), str(clusterer), int(seed), _config(scenario))
    return Clustering(d["labels"], d["centres"], d["iterations"])


def ceta(points, M, seed=1, scenario=None):
    """CETA (Algorithm 1): M centre points and the groups around them."""
    return cluster(points, M, "ceta", seed, scenario)


def kmeans(points, M, seed=1, scenario=None):
    """k-means (the paper's baseline)."""
    return cluster(points, M, "kmeans", seed, scenario)


def fcm(points, M, seed=1, scenario=None):
    """Fuzzy c-means, hardened to its largest membership (the paper's baseline)."""
    return cluster(points, M, "fcm", seed, scenario)


def match(cost, rule="hungarian"):
    """Rows to columns of a cost matrix: ``hungarian`` (one-to-one, minimum
    total cost; rows <= columns) or ``nearest`` (each row its cheapest column)."""
    if rule not in ("hungarian", "nearest"):
        raise ValueError(f"rule = {rule}: must be one of: hungarian | nearest")
    columns, total = _core.match(np.asarray(cost, dtype=np.float64), rule == "nearest")
    return Matching(columns, total)


def associate(uavs, targets, clusterer="ceta", seed=1, scenario=None):
    """The engine's association: cluster the UAVs into M = len(targets)
    sub-swarms, centroids (eq. 5), match them to the targets
    (``association.match`` of the scenario)."""
    d = _core.associate(np.asarray(uavs, dtype=np.float64), np.asarray(targets, dtype=np.float64), str(clusterer),
                        int(seed), _config(scenario))
    return Association(d["subswarm"], d["target_of_subswarm"], d["target_of_uav"], d["centroids"])
