"""swarmtrack from Python: scenarios, a steppable simulation with numpy views
of its state, user algorithms, sweeps and a multi-agent environment.

Set-up (after ``make`` or ``cmake --build build/release``)::

    PYTHONPATH=build/release/python /usr/bin/python3 -c "import swarmtrack"

A run::

    import swarmtrack
    scenario = swarmtrack.load_scenario("scenarios/paper.yaml")
    sim = swarmtrack.Simulation(scenario, seed=1)
    sim.run()
    print(sim.summary()["completion_step"])

The reference is docs/python.md.
"""
from ._core import ConfigError, InternalError  # noqa: F401
from .scenario import Scenario, load_scenario  # noqa: F401
from .simulation import Simulation  # noqa: F401
from .results import read_run, sweep  # noqa: F401
from .variants import (Variants, register_clusterer, register_planner, register_power_policy,  # noqa: F401
                       registered_clusterers, registered_planners, registered_power_policies)
from .commandline import cli  # noqa: F401
from . import association, channel, env, planning, power, spaces  # noqa: F401

__all__ = [
    "ConfigError",
    "InternalError",
    "Scenario",
    "load_scenario",
    "Simulation",
    "read_run",
    "sweep",
    "Variants",
    "register_power_policy",
    "register_planner",
    "register_clusterer",
    "registered_power_policies",
    "registered_planners",
    "registered_clusterers",
    "cli",
    "association",
    "channel",
    "env",
    "planning",
    "power",
    "spaces",
]
