"""The algorithms on their own: association, channel, one slot of power control."""
import numpy as np
import pytest

import swarmtrack
from conftest import SMALL


def blobs(seed=0):
    rng = np.random.default_rng(seed)
    centres = np.array([[0.0, 0.0, 40.0], [200.0, 0.0, 40.0], [0.0, 200.0, 40.0]])
    return np.concatenate([c + rng.normal(0.0, 5.0, (20, 3)) for c in centres]), centres


@pytest.mark.parametrize("method", ["ceta", "kmeans", "fcm"])
def test_clusterers_find_three_blobs(method):
    points, _ = blobs()
    result = getattr(swarmtrack.association, method)(points, 3, seed=2)
    assert result.labels.shape == (60,) and result.centres.shape == (3, 3)
    for blob in range(3):  # each blob is one group
        assert len(set(result.labels[20 * blob: 20 * blob + 20])) == 1
    assert len(set(result.labels)) == 3
    again = getattr(swarmtrack.association, method)(points, 3, seed=2)
    np.testing.assert_array_equal(result.labels, again.labels)


def test_match_and_associate():
    cost = np.array([[5.0, 0.0, 9.0], [0.0, 4.0, 9.0], [9.0, 9.0, 1.0]])
    m = swarmtrack.association.match(cost)
    assert list(m.column_of_row) == [1, 0, 2] and m.cost == 1.0
    points, centres = blobs(1)
    targets = centres[[2, 0, 1]] + [0.0, 0.0, -10.0]
    a = swarmtrack.association.associate(points, targets, seed=3)
    np.testing.assert_array_equal(a.target_of_uav, a.target_of_subswarm[a.subswarm])
    assert list(a.target_of_uav[::20]) == [1, 2, 0]  # each blob tracks the target over it
    with pytest.raises(ValueError, match="not a clusterer"):
        swarmtrack.association.cluster(points, 3, "kmeens")


def test_channel_evaluate():
    rng = np.random.default_rng(4)
    positions = rng.uniform(0.0, 100.0, (30, 3))
    jammers = np.array([[50.0, 50.0, 60.0]])
    silent = swarmtrack.channel.evaluate(positions, np.zeros(30), jammers)
    assert np.all(silent.sinr == 0.0) and np.all(silent.jamming > 0.0)
    links = swarmtrack.channel.evaluate(positions, np.full(30, 0.05), jammers)
    d = np.linalg.norm(positions[:, None] - positions[None], axis=2) + np.diag(np.full(30, np.inf))
    np.testing.assert_array_equal(links.receiver, d.argmin(axis=1))
    np.testing.assert_allclose(links.distance, d.min(axis=1), rtol=1e-12)
    assert np.all(links.sinr > 0.0)
    with pytest.raises(ValueError, match=r"powers: expected shape \(30,\)"):
        swarmtrack.channel.evaluate(positions, np.zeros(29), jammers)


def test_solve_slot_is_the_engine_solve():
    # Slot 0's geometry does not depend on the powers: capture it with a
    # Python policy, solve it with jamfg, compare with the engine's report.
    seen = []
    variants = swarmtrack.Variants()
    variants.register_power_policy("spy", lambda slot: seen.append(slot) or np.zeros(slot.link_gain.shape))
    spy = swarmtrack.load_scenario(SMALL, {"power.policy": "spy"}, variants=variants)
    swarmtrack.Simulation(spy, seed=1, variants=variants).step()
    scenario = swarmtrack.load_scenario(SMALL)
    sim = swarmtrack.Simulation(scenario, seed=1)
    sim.step()
    solved = swarmtrack.power.solve_slot(seen[0], seen[0].energies, scenario)
    report = sim.slot_report[0]
    assert solved.kappa == report["kappa"] and solved.iterations == report["iterations"]
    assert solved.residual == report["residual"] and solved.converged == report["converged"]
    p = solved.powers(0, seen[0].energies, np.full(12, 1e-6), np.full(12, 1e-9), np.full(12, 1e-9))
    assert p.shape == (12,) and np.all((p >= 0.0) & (p <= scenario.p_max))
