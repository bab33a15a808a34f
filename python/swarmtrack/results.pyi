from os import PathLike
from typing import Any, Iterable

import pandas

from .scenario import Scenario
from .variants import Variants

def sweep(scenarios: Iterable[Scenario | str | PathLike[str]], seeds: Iterable[int] = ..., threads: int = ...,
          variants: Variants | None = ...) -> pandas.DataFrame: ...
def read_run(directory: str | PathLike[str]) -> dict[str, Any]: ...

__all__: list[str]
