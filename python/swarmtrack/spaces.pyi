from typing import Any

import numpy as np
import numpy.typing as npt

GYMNASIUM: bool

class Space:
    shape: tuple[int, ...]
    dtype: np.dtype[Any]
    np_random: np.random.Generator
    def seed(self, seed: int | None = ...) -> list[int | None]: ...
    def sample(self) -> Any: ...
    def contains(self, x: Any) -> bool: ...

class Box(Space):
    low: npt.NDArray[Any]
    high: npt.NDArray[Any]
    def __init__(self, low: npt.ArrayLike, high: npt.ArrayLike, shape: tuple[int, ...] | None = ...,
                 dtype: Any = ..., seed: int | None = ...) -> None: ...
    def sample(self) -> npt.NDArray[Any]: ...
    def contains(self, x: Any) -> bool: ...

class Discrete(Space):
    n: int
    start: int
    def __init__(self, n: int, seed: int | None = ..., start: int = ...) -> None: ...
    def sample(self) -> np.int64: ...
    def contains(self, x: Any) -> bool: ...

__all__: list[str]
