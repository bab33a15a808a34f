from typing import Sequence

from .variants import Variants

def cli(argv: Sequence[str], variants: Variants | None = ...) -> int: ...

__all__: list[str]
