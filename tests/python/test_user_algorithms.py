"""Planners and clusterers written in Python (register_planner,
register_clusterer), the CLI inside the process (swarmtrack.cli) and one
planner step on its own (swarmtrack.planning.step)."""
import json

import numpy as np
import pytest

import swarmtrack
from conftest import SMALL


def small_with(variants, **sets):
    overrides = {"time.max_steps": 30}
    overrides.update({key.replace("__", "."): value for key, value in sets.items()})
    return swarmtrack.load_scenario(SMALL, overrides, variants=variants)


def test_a_python_planner_is_called_as_documented_and_a_still_answer_keeps_the_uavs_still():
    calls = []

    def still(step):
        calls.append(step)
        return step.positions

    variants = swarmtrack.Variants()
    variants.register_planner("py_still", still)
    scenario = small_with(variants, planning__planner="py_still")
    sim = swarmtrack.Simulation(scenario, seed=1, variants=variants)
    start = np.array(sim.positions)
    first_goals = np.asarray(sim.targets)[np.asarray(sim.association)]
    sim.run()
    assert sim.step_index == 30 and len(calls) >= 30
    np.testing.assert_array_equal(sim.positions, start)
    n, m = scenario.uavs, scenario.targets
    for step in calls:
        assert step.positions.shape == (n, 3) and step.positions.dtype == np.float64
        assert step.goals.shape == (n, 3) and step.jammers.shape == (m, 3) and step.obstacles.shape == (0, 6)
        assert step.step_length == 0.5 and step.hold_radius == 10.0 and step.k_rep > 0 and step.k_jam > 0
        np.testing.assert_array_equal(step.positions, start)
        assert len(np.unique(step.goals, axis=0)) <= m  # each UAV's goal is its target('s prediction)
    # the first call (the first slot's prediction, sub-slot 0): the targets after one step of motion
    np.testing.assert_allclose(calls[0].goals, first_goals, atol=0.2)


def test_the_planners_positions_are_the_ones_applied_and_long_moves_are_cut_to_L():
    variants = swarmtrack.Variants()
    variants.register_planner("py_east", lambda step: step.positions + np.array([0.3, 0.0, 0.0]))
    variants.register_planner("py_far", lambda step: step.positions + np.array([0.0, 40.0, 0.0]))
    sim = swarmtrack.Simulation(small_with(variants, planning__planner="py_east"), seed=2, variants=variants)
    for _ in range(12):
        before = np.array(sim.positions)
        sim.step()
        np.testing.assert_array_equal(sim.positions, before + np.array([0.3, 0.0, 0.0]))
    far = swarmtrack.Simulation(small_with(variants, planning__planner="py_far"), seed=2, variants=variants)
    before = np.array(far.positions)
    far.step()
    moved = np.asarray(far.positions) - before
    np.testing.assert_allclose(moved[:, 1], 0.5, rtol=1e-12)
    np.testing.assert_array_equal(moved[:, [0, 2]], 0.0)


def test_the_safety_layer_still_applies_to_a_python_planner():
    def pile_up(step):  # every UAV straight to the swarm's mean point
        centre = step.positions.mean(axis=0)
        return step.positions + np.clip(centre - step.positions, -0.25, 0.25)

    variants = swarmtrack.Variants()
    variants.register_planner("py_pile", pile_up)
    safe = swarmtrack.Simulation(small_with(variants, planning__planner="py_pile", time__max_steps=60), seed=1,
                                 variants=variants)
    safe.run()
    bare = swarmtrack.Simulation(small_with(variants, planning__planner="py_pile", planning__safety="none",
                                            time__max_steps=60), seed=1, variants=variants)
    bare.run()
    assert safe.summary()["safety_changes"] > 0 and safe.summary()["collisions_uav_uav"] == 0
    assert bare.summary()["collisions_uav_uav"] > 0


def test_a_planner_answering_a_wrong_shape_or_dtype_raises():
    variants = swarmtrack.Variants()
    variants.register_planner("py_flat", lambda step: step.positions[:, :2])
    variants.register_planner("py_text", lambda step: np.full(step.positions.shape, "x"))
    with pytest.raises(ValueError, match=r"planner 'py_flat': expected shape \(12, 3\), got \(12, 2\)"):
        swarmtrack.Simulation(small_with(variants, planning__planner="py_flat"), variants=variants).step()
    with pytest.raises(TypeError, match="planner 'py_text': expected a real-valued array"):
        swarmtrack.Simulation(small_with(variants, planning__planner="py_text"), variants=variants).step()
    with pytest.raises(ValueError, match="built-in planner"):
        variants.register_planner("jssct", lambda step: step.positions)
    with pytest.raises(ValueError, match="planning.planner = py_none: must be one of"):
        small_with(variants, planning__planner="py_none")


def test_a_fixed_labelling_from_a_python_clusterer_is_the_association():
    calls = []

    def alternate(points, groups):
        calls.append((np.array(points), groups))
        return np.arange(points.shape[0]) % groups

    variants = swarmtrack.Variants()
    variants.register_clusterer("py_alternate", alternate)
    scenario = small_with(variants, association__clusterer="py_alternate")
    sim = swarmtrack.Simulation(scenario, seed=1, variants=variants)
    points, groups = calls[0]
    assert points.shape == (12, 3) and points.dtype == np.float64 and groups == 2
    np.testing.assert_array_equal(points, sim.positions)
    labels = np.arange(12) % 2
    association = np.asarray(sim.association)
    target_of_label = [association[0], association[1]]
    assert sorted(target_of_label) == [0, 1]
    np.testing.assert_array_equal(association, np.take(target_of_label, labels))
    # the same labelling through the standalone matching: the Hungarian rule on the centroids' distances
    centroids = np.array([points[labels == g].mean(axis=0) for g in range(2)])
    cost = np.linalg.norm(centroids[:, None, :] - np.asarray(sim.targets)[None, :, :], axis=2)
    assert list(swarmtrack.association.match(cost).column_of_row) == target_of_label


def test_a_clusterer_may_answer_centres_and_bad_labels_raise():
    variants = swarmtrack.Variants()
    variants.register_clusterer("py_pair", lambda p, m: (np.zeros(len(p), dtype=np.int32), np.zeros((m, 3))))
    variants.register_clusterer("py_range", lambda p, m: np.full(len(p), m))
    variants.register_clusterer("py_float", lambda p, m: np.zeros(len(p)))
    variants.register_clusterer("py_short", lambda p, m: np.zeros(3, dtype=int))
    sim = swarmtrack.Simulation(small_with(variants, association__clusterer="py_pair"), variants=variants)
    assert len(set(np.asarray(sim.association))) == 1  # one group holds every UAV
    with pytest.raises(ValueError, match=r"label 2 of point 0 is not in \[0, 2\)"):
        swarmtrack.Simulation(small_with(variants, association__clusterer="py_range"), variants=variants)
    with pytest.raises(TypeError, match="expected an integer array"):
        swarmtrack.Simulation(small_with(variants, association__clusterer="py_float"), variants=variants)
    with pytest.raises(ValueError, match=r"expected shape \(12,\), got \(3,\)"):
        swarmtrack.Simulation(small_with(variants, association__clusterer="py_short"), variants=variants)
    assert variants.clusterers() == ["py_float", "py_pair", "py_range", "py_short"]


def half_power(slot):
    return np.full(slot.link_gain.shape, slot.p_max / 2)


def test_the_cli_in_process_runs_a_python_power_policy_like_simulation(tmp_path):
    variants = swarmtrack.Variants()
    variants.register_power_policy("py_half", half_power)
    out = tmp_path / "cli"
    code = swarmtrack.cli(["run", str(SMALL), "--seed", "2", "--set", "power.policy=py_half", "--set",
                           "time.max_steps=120", "--out", str(out), "--quiet"], variants=variants)
    assert code == 0
    sim = swarmtrack.Simulation(small_with(variants, power__policy="py_half", time__max_steps=120), seed=2,
                                variants=variants)
    sim.run()
    sim.write(tmp_path / "py")
    assert json.loads((out / "summary.json").read_text()) == sim.summary()
    for name in ("summary.json", "steps.csv", "slots.csv", "config.yaml"):
        assert (out / name).read_bytes() == (tmp_path / "py" / name).read_bytes(), name


def test_the_cli_in_process_sweeps_a_python_planner_and_reports_bad_input(tmp_path, capfd):
    variants = swarmtrack.Variants()
    variants.register_planner("py_east", lambda step: step.positions + np.array([0.3, 0.0, 0.0]))
    code = swarmtrack.cli(["sweep", str(SMALL), "--seeds", "1..2", "--threads", "2", "--set",
                           "planning.planner=py_east", "--set", "time.max_steps=40", "--out", str(tmp_path / "sw"),
                           "--quiet"], variants=variants)
    assert code == 0
    sim = swarmtrack.Simulation(small_with(variants, planning__planner="py_east", time__max_steps=40), seed=2,
                                variants=variants)
    sim.run()
    summary = json.loads((tmp_path / "sw" / "small" / "seed-2" / "summary.json").read_text())
    assert summary == sim.summary()
    capfd.readouterr()
    code = swarmtrack.cli(["run", str(SMALL), "--set", "planning.planner=py_west", "--out", str(tmp_path / "bad")],
                          variants=variants)
    assert code == 2
    assert "planning.planner = py_west: must be one of" in capfd.readouterr().err
    assert swarmtrack.cli(["run", str(SMALL)], variants=variants) == 2  # --out missing: the CLI's parse error
    # without the variants the name is unknown, as in the binary
    assert swarmtrack.cli(["config", str(SMALL), "--set", "planning.planner=py_east"]) == 2
    assert swarmtrack.cli(["config", str(SMALL), "--set", "planning.planner=py_east"], variants=variants) == 0
    assert "planner: py_east" in capfd.readouterr().out


def test_a_python_exception_in_a_variant_propagates_out_of_the_cli(tmp_path):
    def broken(step):
        raise RuntimeError("planner broke")

    variants = swarmtrack.Variants()
    variants.register_planner("py_broken", broken)
    with pytest.raises(RuntimeError, match="planner broke"):
        swarmtrack.cli(["run", str(SMALL), "--set", "planning.planner=py_broken", "--out", str(tmp_path / "x"),
                        "--quiet"], variants=variants)


@pytest.mark.parametrize("planner", ["jssct", "traditional"])
def test_planning_step_is_the_engines_first_move(planner):
    scenario = swarmtrack.load_scenario(SMALL, {"planning.planner": planner, "engine.info": "perfect"})
    sim = swarmtrack.Simulation(scenario, seed=4)
    start = np.array(sim.positions)
    sim.step()
    goals = np.asarray(sim.targets)[np.asarray(sim.association)]
    result = swarmtrack.planning.step(start, goals, np.array(sim.jammers), scenario, seed=4)
    np.testing.assert_array_equal(result.positions, sim.positions)
    assert result.positions.shape == (12, 3)
    assert result.safety_changes == sim.summary()["safety_changes"]  # the first step's
    moved = np.linalg.norm(result.positions - start, axis=1)
    assert np.all(moved <= 0.5 + 1e-12) and np.all(moved > 0)


def test_planning_step_applies_the_safety_layer_and_checks_shapes():
    variants = swarmtrack.Variants()
    variants.register_planner("py_same_point", lambda step: np.zeros_like(step.positions))
    positions = np.array([[0.2, 0.0, 30.0], [-0.2, 0.0, 30.0], [0.0, 0.3, 30.0]])
    result = swarmtrack.planning.step(positions, np.zeros((3, 3)), np.array([[100.0, 0, 30]]),
                                      planner="py_same_point", variants=variants)
    assert result.safety_changes > 0
    gaps = np.linalg.norm(result.positions[:, None] - result.positions[None, :], axis=2)[np.triu_indices(3, 1)]
    assert np.all(gaps >= 0.5)
    with pytest.raises(ValueError, match=r"goals: expected shape \(3, 3\)"):
        swarmtrack.planning.step(positions, np.zeros((2, 3)), np.zeros((1, 3)))
    with pytest.raises(ValueError, match="not a planner"):
        swarmtrack.planning.step(positions, positions, np.zeros((1, 3)), planner="nope")
