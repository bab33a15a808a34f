from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .scenario import Scenario

@dataclass
class Links:
    receiver: npt.NDArray[np.int32]
    distance: npt.NDArray[np.float64]
    gain: npt.NDArray[np.float64]
    signal: npt.NDArray[np.float64]
    interference_uav: npt.NDArray[np.float64]
    jamming: npt.NDArray[np.float64]
    sinr: npt.NDArray[np.float64]

def evaluate(positions: npt.ArrayLike, powers: npt.ArrayLike, jammers: npt.ArrayLike,
             scenario: Scenario | None = ..., seed: int = ...) -> Links: ...

__all__: list[str]
