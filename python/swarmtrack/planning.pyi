from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .scenario import Scenario
from .variants import Variants

@dataclass
class PlanStep:
    positions: npt.NDArray[np.float64]
    safety_changes: int

def step(positions: npt.ArrayLike, goals: npt.ArrayLike, jammers: npt.ArrayLike, scenario: Scenario | None = ...,
         k_rep: float | None = ..., k_jam: float | None = ..., planner: str | None = ..., seed: int = ...,
         variants: Variants | None = ...) -> PlanStep: ...

__all__: list[str]
