"""Power control on its own (SPEC §5): one slot of a power policy."""

__all__ = ["SolvedSlot", "solve_slot"]
import numpy as np

from . import _core
from .scenario import Scenario


SolvedSlot = _core.SolvedSlot


def solve_slot(geometry, energies, scenario=None):
    """Solves one slot with the scenario's ``power.policy`` (default jamfg,
    the JA-MFG solver) and returns a ``SolvedSlot``: its report (``kappa``,
    ``iterations``, ``residual``, ``mass_error``, ``converged``, ``note``) and
    ``powers(subslot, energy, link_gain, interference_uav, jamming)`` (arrays
    of one length, W).

    ``geometry``: a mapping or object with ``link_gain``, ``mean_gain_uav``,
    ``mean_gain_jammer`` ((Y,) each) and ``jammers`` (M); the shape a Python
    power policy receives. ``energies``: the UAVs' energies at the slot start, J.
    """
    get = geometry.get if isinstance(geometry, dict) else (lambda k: getattr(geometry, k))
    config = (scenario if scenario is not None else Scenario.default())._config
    return _core.solve_slot([float(v) for v in np.ravel(get("link_gain"))],
                            [float(v) for v in np.ravel(get("mean_gain_uav"))],
                            [float(v) for v in np.ravel(get("mean_gain_jammer"))],
                            [float(v) for v in np.ravel(energies)], int(get("jammers")), config)
