from typing import Any, Mapping

import numpy as np
import numpy.typing as npt

from .scenario import Scenario

class SolvedSlot:
    """The compiled _core.SolvedSlot."""
    @property
    def kappa(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def residual(self) -> float: ...
    @property
    def mass_error(self) -> float: ...
    @property
    def converged(self) -> bool: ...
    @property
    def note(self) -> str: ...
    def powers(self, subslot: int, energy: npt.ArrayLike, link_gain: npt.ArrayLike, interference_uav: npt.ArrayLike,
               jamming: npt.ArrayLike) -> npt.NDArray[np.float64]: ...

def solve_slot(geometry: Mapping[str, Any] | Any, energies: npt.ArrayLike,
               scenario: Scenario | None = ...) -> SolvedSlot: ...

__all__: list[str]
