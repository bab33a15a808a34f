"""A run of the engine, one step at a time, with its state as numpy arrays."""

__all__ = ["Simulation"]
import os
import sys

from . import _core
from . import variants as _variants
from .scenario import Scenario


class Simulation:
    """One run of the dynamic collaboration engine (SPEC §6), stepped from Python.

    ``Simulation(scenario, seed=1)`` starts the run: the initial association,
    energies and jamming (step 0). ``step()`` runs one step (opening a slot
    first when none is open: the prediction and the power plan), ``run_slot()``
    the rest of the open slot, ``run()`` to the end. Stepped to the end it
    gives the same outputs as ``swarmtrack run`` with the same seed (the CLI
    runs the same C++ Simulation): ``summary()`` is summary.json's dict and
    ``write(dir)`` writes the files ``swarmtrack run`` writes.

    State views (``positions``, ``targets``, ``jammers``, ``association``,
    ``receivers``, ``powers``, ``sinr``, ``interference_uav``, ``jamming``,
    ``energies``) are read-only numpy arrays over the engine's own memory (no
    copy). **A view is valid until the next step** (``step``, ``run_slot``,
    ``run``): read or copy it before stepping again.

    Args:
        scenario: a :class:`Scenario` (or a path to a scenario file).
        seed: the run's seed (``--seed``); default the scenario's.
        run: the run index within the seed (sweeps use 0).
        record_trajectories: record trajectories.csv / targets.csv.
        variants: user algorithms (default: the package's registered ones).
    """

    def __init__(self, scenario, seed=None, run=0, record_trajectories=True, variants=None):
        if not isinstance(scenario, Scenario):
            from .scenario import load_scenario

            scenario = load_scenario(scenario)
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else int(seed)
        chosen = variants if variants is not None else _variants.DEFAULT
        self._sim = _core.Simulation(scenario._config, self.seed, int(run), bool(record_trajectories), True,
                                     chosen._core)

    # --- stepping -------------------------------------------------------
    def step(self, powers=None, moves=None):
        """Runs one step; False (nothing done) when the run is done.

        ``powers`` (shape (N,), W) replaces the power policy's powers for this
        step, used as given; ``moves`` (shape (N, 3), m) are the UAVs'
        positions after the step's move in place of the planner's (the rest
        of the slot is then planned live). A wrong shape raises ``ValueError``
        with the expected shape, a non-real dtype ``TypeError``.
        """
        return self._sim.step(powers, moves)

    def run_slot(self):
        """Steps until the open slot ends (a whole slot when none is open); returns the steps run."""
        return self._sim.run_slot()

    def run(self, max_steps=None, progress=False):
        """Steps until the run is done, or ``max_steps`` steps; returns the steps run.
        ``progress=True`` prints a progress line to stderr after each slot."""
        limit = -1 if max_steps is None else int(max_steps)
        if not progress:
            return self._sim.run(limit)
        steps = 0
        while not self.done and (limit < 0 or steps < limit):
            steps += self._sim.run_slot() if limit < 0 else self._sim.run(min(self.scenario.subslots, limit - steps))
            sys.stderr.write(f"\rrun: step {self.step_index} (max {self.scenario.max_steps})")
            sys.stderr.flush()
        sys.stderr.write("\n")
        return steps

    @property
    def done(self):
        """Every UAV reached its target, or max_steps is reached."""
        return self._sim.done

    @property
    def step_index(self):
        """Steps done (0 before the first)."""
        return self._sim.step_index

    @property
    def slot_index(self):
        """The open slot (between slots: the next one)."""
        return self._sim.slot_index

    # --- views (read-only, zero-copy, valid until the next step) ---------
    @property
    def positions(self):
        """UAV positions, (N, 3) float64, m."""
        return self._sim.positions

    @property
    def targets(self):
        """Target positions, (M, 3) float64, m."""
        return self._sim.targets

    @property
    def jammers(self):
        """Jammer positions, (M, 3) float64, m."""
        return self._sim.jammers

    @property
    def association(self):
        """Each UAV's target index, (N,) int32."""
        return self._sim.association

    @property
    def receivers(self):
        """Each UAV's receiver (nearest UAV on its channel), (N,) int32; -1: none."""
        return self._sim.receivers

    @property
    def powers(self):
        """Transmit power of each UAV at the last step, (N,) float64, W."""
        return self._sim.powers

    @property
    def sinr(self):
        """Linear SINR of each UAV's link at the last step, (N,) float64 (0: silent)."""
        return self._sim.sinr

    @property
    def interference_uav(self):
        """Inter-UAV interference I^U each link measured, (N,) float64, W."""
        return self._sim.interference_uav

    @property
    def jamming(self):
        """Jamming I^J each link measured, (N,) float64, W."""
        return self._sim.jamming

    @property
    def energies(self):
        """Each UAV's energy, (N,) float64, J."""
        return self._sim.energies

    @property
    def gains(self):
        """(k_rep, k_jam) in force."""
        return self._sim.gains

    @property
    def k_rep(self):
        """The repulsion gain k_rep in force."""
        return self._sim.gains[0]

    @property
    def k_jam(self):
        """The jammer-repulsion gain k_jam in force."""
        return self._sim.gains[1]

    @property
    def slot_report(self):
        """The open slot's power reports, one dict per channel (kappa,
        iterations, residual, mass_error, converged, note); between slots, the last slot's."""
        return self._sim.slot_reports

    # --- results ----------------------------------------------------------
    def summary(self):
        """summary.json's dict for the steps so far (at the end: the run's)."""
        return self._sim.summary()

    def write(self, directory):
        """Writes what ``swarmtrack run`` writes (summary.json, steps.csv,
        slots.csv, associations.csv, trajectories.csv, targets.csv,
        timing.json, config.yaml) into ``directory`` (made if missing)."""
        os.makedirs(directory, exist_ok=True)
        self._sim.write(str(directory))

    def __repr__(self):
        return (f"<swarmtrack.Simulation '{self.scenario.name}' seed {self.seed}: step {self.step_index}"
                f"{' (done)' if self.done else ''}>")
