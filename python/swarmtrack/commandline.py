"""The ``swarmtrack`` CLI inside this process, with the registered variants."""

__all__ = ["cli"]
import sys

from . import _core
from . import variants as _variants


def cli(argv, variants=None):
    """Runs the CLI's command tree in this process: ``cli(["run",
    "scenario.yaml", "--out", "out/"])`` is ``swarmtrack run scenario.yaml
    --out out/``, except that the names registered in ``variants`` (default:
    the package's) are valid in the scenarios. Commands: ``config``,
    ``scenario``, ``list``, ``run``, ``sweep``, ``merge`` (``repro`` and
    ``view`` stay in the binary). Returns the exit code (0 ok, 1 failure, 2
    bad input with the CLI's message on stderr, 3 some sweep runs failed);
    never calls ``sys.exit``. The C++ side writes to the process's stdout
    and stderr (file descriptors 1 and 2). A Python exception raised by a
    user variant during ``run`` propagates; in a ``sweep`` it fails that run
    (its failure.json holds the error)."""
    if isinstance(argv, str):
        raise TypeError("cli(argv): argv is a list of words, e.g. ['run', 'scenario.yaml', '--out', 'out/']")
    sys.stdout.flush()
    sys.stderr.flush()
    chosen = variants if variants is not None else _variants.DEFAULT
    return _core.cli([str(word) for word in argv], chosen._core)
