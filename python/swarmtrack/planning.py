"""Trajectory planning on its own (SPEC §4): one planner step."""

__all__ = ["PlanStep", "step"]
from dataclasses import dataclass

import numpy as np

from . import _core
from . import variants as _variants
from .scenario import Scenario


@dataclass
class PlanStep:
    """One step of a planner and the safety layer."""
    positions: np.ndarray  #: (N, 3) float64, the UAVs' positions after the step, m
    safety_changes: int    #: moves the safety layer changed (0 with ``planning.safety: none``)


def step(positions, goals, jammers, scenario=None, k_rep=None, k_jam=None, planner=None, seed=1, variants=None):
    """One planner step as the engine takes it: UAVs at ``positions`` (N, 3)
    flying to ``goals`` (N, 3) among ``jammers`` (M, 3) and the scenario's
    obstacles, with the gains ``k_rep``, ``k_jam`` (default: the scenario's
    ``planning.k_rep``, ``planning.k_jam``), then the safety layer when
    ``planning.safety: project``. ``planner``: a built-in or registered name
    (default: the scenario's ``planning.planner``); random draws come from the
    planner stream of ``seed`` (run 0), as at a run's first step. Goals are
    taken as still (``planning.hold: follow`` sees no goal velocity)."""
    chosen = scenario if scenario is not None else Scenario.default()
    config = chosen._config
    gains = (config.k_rep if k_rep is None else float(k_rep), config.k_jam if k_jam is None else float(k_jam))
    v = variants if variants is not None else _variants.DEFAULT
    moved, changed = _core.plan_step(np.asarray(positions, dtype=np.float64), np.asarray(goals, dtype=np.float64),
                                     np.asarray(jammers, dtype=np.float64), gains[0], gains[1],
                                     "" if planner is None else str(planner), int(seed), config, v._core)
    return PlanStep(moved, changed)
