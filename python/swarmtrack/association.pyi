from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .scenario import Scenario

@dataclass
class Clustering:
    labels: npt.NDArray[np.int32]
    centres: npt.NDArray[np.float64]
    iterations: int

@dataclass
class Matching:
    column_of_row: npt.NDArray[np.int32]
    cost: float

@dataclass
class Association:
    subswarm: npt.NDArray[np.int32]
    target_of_subswarm: npt.NDArray[np.int32]
    target_of_uav: npt.NDArray[np.int32]
    centroids: npt.NDArray[np.float64]

def cluster(points: npt.ArrayLike, M: int, clusterer: str = ..., seed: int = ...,
            scenario: Scenario | None = ...) -> Clustering: ...
def ceta(points: npt.ArrayLike, M: int, seed: int = ..., scenario: Scenario | None = ...) -> Clustering: ...
def kmeans(points: npt.ArrayLike, M: int, seed: int = ..., scenario: Scenario | None = ...) -> Clustering: ...
def fcm(points: npt.ArrayLike, M: int, seed: int = ..., scenario: Scenario | None = ...) -> Clustering: ...
def match(cost: npt.ArrayLike, rule: str = ...) -> Matching: ...
def associate(uavs: npt.ArrayLike, targets: npt.ArrayLike, clusterer: str = ..., seed: int = ...,
              scenario: Scenario | None = ...) -> Association: ...

__all__: list[str]
