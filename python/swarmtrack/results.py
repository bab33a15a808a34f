"""Sweeps into a pandas DataFrame, and run folders read back."""

__all__ = ["sweep", "read_run"]
import concurrent.futures
import json
import os

from .scenario import Scenario, load_scenario


def _run_one(scenario, seed, variants):
    from .simulation import Simulation

    sim = Simulation(scenario, seed=seed, record_trajectories=False, variants=variants)
    sim.run()
    row = {"scenario": scenario.name, "seed": seed}
    row.update({key: value for key, value in sim.summary().items() if key not in ("scenario", "seed", "slot_notes")})
    return row


def sweep(scenarios, seeds=range(1, 101), threads=2, variants=None):
    """Runs every (scenario, seed) pair and returns a pandas DataFrame, one
    row per run in (scenario, seed) order: ``scenario``, ``seed`` and every
    field of summary.json (but ``slot_notes``). ``scenarios``: Scenario values
    or paths. The runs go on ``threads`` threads (the engine releases the GIL;
    a Python power policy takes it back while it runs); rows do not depend on
    ``threads``. Wall time is in ``wall_seconds`` only."""
    import pandas

    chosen = [s if isinstance(s, Scenario) else load_scenario(s, variants=variants) for s in scenarios]
    pairs = [(s, int(seed)) for s in chosen for seed in seeds]
    if threads <= 1:
        rows = [_run_one(s, seed, variants) for s, seed in pairs]
    else:
        with concurrent.futures.ThreadPoolExecutor(max_workers=int(threads)) as pool:
            rows = list(pool.map(lambda pair: _run_one(pair[0], pair[1], variants), pairs))
    return pandas.DataFrame(rows)


def read_run(directory):
    """A run folder (``swarmtrack run`` or ``Simulation.write``) as a dict:
    ``summary`` (summary.json's dict) and one pandas DataFrame per CSV present
    (``steps``, ``slots``, ``associations``, ``trajectories``, ``targets``)."""
    import pandas

    out = {}
    with open(os.path.join(directory, "summary.json")) as handle:
        out["summary"] = json.load(handle)
    for name in ("steps", "slots", "associations", "trajectories", "targets"):
        path = os.path.join(directory, f"{name}.csv")
        if os.path.exists(path):
            out[name] = pandas.read_csv(path)
    return out
