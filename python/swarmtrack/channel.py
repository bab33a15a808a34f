"""The channel on its own (SPEC §2): eq. (1) gains, fading, receivers, SINR."""

__all__ = ["Links", "evaluate"]
from dataclasses import dataclass

import numpy as np

from . import _core
from .scenario import Scenario


@dataclass
class Links:
    """Every link i -> i' (its receiver, the nearest UAV)."""
    receiver: np.ndarray          #: (N,) int32 (-1: none)
    distance: np.ndarray          #: (N,) m
    gain: np.ndarray              #: (N,) g_{i,i'} with this draw's fading
    signal: np.ndarray            #: (N,) p_i g, W
    interference_uav: np.ndarray  #: (N,) I^U at i' excluding i, W
    jamming: np.ndarray           #: (N,) I^J at i', W
    sinr: np.ndarray              #: (N,) linear (0: silent or no receiver)


def evaluate(positions, powers, jammers, scenario=None, seed=1):
    """Every link of UAVs at ``positions`` (N, 3) transmitting ``powers`` (N,)
    W under ``jammers`` (M, 3), with the scenario's channel (one shared
    channel) and fading drawn from the fading stream of ``seed``."""
    config = (scenario if scenario is not None else Scenario.default())._config
    d = _core.evaluate_channel(np.asarray(positions, dtype=np.float64), np.asarray(powers, dtype=np.float64),
                               np.asarray(jammers, dtype=np.float64), config, int(seed))
    return Links(**d)
