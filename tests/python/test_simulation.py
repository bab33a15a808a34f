"""Simulation: parity with the CLI, views, step overrides."""
import json
import subprocess

import numpy as np
import pytest

import swarmtrack
from conftest import PAPER, SMALL

RUN_FILES = ("summary.json", "steps.csv", "slots.csv", "associations.csv", "trajectories.csv", "targets.csv")


def cli_run(cli, scenario, seed, out):
    subprocess.run([cli, "run", str(scenario), "--seed", str(seed), "--out", str(out), "--quiet"], check=True,
                   capture_output=True)


@pytest.mark.parametrize("path,seed", [(SMALL, 3), (PAPER, 1)])
def test_same_seed_same_files_as_the_cli(cli, tmp_path, path, seed):
    cli_run(cli, path, seed, tmp_path / "cli")
    sim = swarmtrack.Simulation(swarmtrack.load_scenario(path), seed=seed)
    sim.run()
    sim.write(tmp_path / "py")
    for name in RUN_FILES:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert sim.summary() == json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert (tmp_path / "py" / "config.yaml").read_bytes() == (tmp_path / "cli" / "config.yaml").read_bytes()


def test_stepping_in_pieces_gives_the_same_run(cli, tmp_path, small):
    cli_run(cli, SMALL, 5, tmp_path / "cli")
    sim = swarmtrack.Simulation(small, seed=5)
    assert sim.step_index == 0 and not sim.done
    sim.step()
    sim.step()
    assert sim.step_index == 2
    assert sim.run_slot() == small.subslots - 2  # the rest of the first slot
    assert sim.slot_index == 1
    sim.run(max_steps=7)
    assert sim.step_index == small.subslots + 7
    while sim.step():
        pass
    assert sim.done and not sim.step()
    sim.write(tmp_path / "py")
    for name in ("summary.json", "steps.csv", "slots.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_views_are_zero_copy_and_read_only(small):
    sim = swarmtrack.Simulation(small, seed=1)
    sim.step()
    names = ("positions", "targets", "jammers", "association", "receivers", "powers", "sinr", "interference_uav",
             "jamming", "energies")
    n, m = small.uavs, small.targets
    shapes = {"positions": (n, 3), "targets": (m, 3), "jammers": (m, 3)}
    for name in names:
        view = getattr(sim, name)
        assert view.shape == shapes.get(name, (n,)), name
        assert not view.flags.writeable, name
        assert not view.flags.owndata and view.base is sim._sim, name
        with pytest.raises(ValueError):
            view[0] = 0
    before = sim.positions
    first = before.copy()
    sim.step()
    after = sim.positions
    assert np.shares_memory(before, after)  # the same engine memory, no copy
    assert not np.array_equal(first, after)  # and it moved
    assert sim.positions.dtype == np.float64 and sim.association.dtype == np.int32


def test_views_match_the_steps_csv(small, tmp_path):
    sim = swarmtrack.Simulation(small, seed=2)
    mean_power = []
    for _ in range(30):
        sim.step()
        mean_power.append(float(np.mean(sim.powers)))
    sim.write(tmp_path)
    steps = swarmtrack.read_run(tmp_path)["steps"]
    assert len(steps) == 30
    np.testing.assert_allclose(steps["mean_power_w"].to_numpy(), mean_power, rtol=1e-12)
    k_rep, k_jam = sim.gains
    assert k_rep == sim.k_rep and k_jam == sim.k_jam
    report = sim.slot_report
    assert len(report) >= 1 and {"kappa", "iterations", "residual", "mass_error", "converged"} <= set(report[0])


def test_step_overrides_are_applied(small):
    sim = swarmtrack.Simulation(small, seed=1)
    n = small.uavs
    sim.step(powers=np.zeros(n))
    assert np.all(sim.powers == 0.0)
    assert np.all(sim.sinr == 0.0)
    wanted = np.full(n, 0.02)
    sim.step(powers=wanted)
    np.testing.assert_array_equal(sim.powers, wanted)
    moves = np.asarray(sim.positions) + np.array([0.5, 0.0, 0.0])
    sim.step(moves=moves)
    np.testing.assert_array_equal(sim.positions, moves)


def test_step_override_shapes_and_dtypes_are_checked(small):
    sim = swarmtrack.Simulation(small, seed=1)
    n = small.uavs
    with pytest.raises(ValueError, match=rf"powers: expected shape \({n},\), got \({n - 1},\)"):
        sim.step(powers=np.zeros(n - 1))
    with pytest.raises(ValueError, match=rf"moves: expected shape \({n}, 3\), got \({n}, 2\)"):
        sim.step(moves=np.zeros((n, 2)))
    with pytest.raises(TypeError, match="real-valued"):
        sim.step(powers=np.array(["a"] * n))
    assert sim.step_index == 0  # nothing ran
