"""Power policies written in Python: selectable by name, called once per slot
per channel with the documented shapes, their powers applied."""
import numpy as np
import pytest

import swarmtrack
from conftest import SMALL


def test_a_python_power_policy_is_called_per_slot_and_its_powers_applied(tmp_path):
    calls = []

    def table(slot):
        calls.append(slot)
        y, n = slot.link_gain.shape[0], slot.energies.shape[0]
        # distinct per sub-slot and UAV, inside [0, p_max] and far below e/dt
        return 0.01 + 0.0001 * np.arange(y)[:, None] + 0.001 * np.arange(n)[None, :]

    variants = swarmtrack.Variants()
    variants.register_power_policy("py_table", table)
    scenario = swarmtrack.load_scenario(SMALL, {"power.policy": "py_table", "time.max_steps": 250},
                                        variants=variants)
    assert scenario.power_policy == "py_table"
    sim = swarmtrack.Simulation(scenario, seed=1, variants=variants)
    y_count, n = scenario.subslots, scenario.uavs
    checked = 0
    while True:
        cap = np.minimum(scenario.p_max, np.array(sim.energies) / scenario.step_duration)  # before the step
        if not sim.step():
            break
        y = (sim.step_index - 1) % y_count
        table_y = 0.01 + 0.0001 * y + 0.001 * np.arange(n)
        has_receiver = np.asarray(sim.receivers) >= 0
        powers = np.asarray(sim.powers)
        if y == 0:  # the slot start resets the energies (per_slot): the cap is not known here
            assert np.all(powers[has_receiver] <= table_y[has_receiver])
        else:
            np.testing.assert_array_equal(powers[has_receiver], np.minimum(table_y, cap)[has_receiver])
        assert np.all(np.asarray(sim.powers)[~has_receiver] == 0.0)
        checked += 1
    slots = -(-sim.step_index // y_count)
    assert checked == sim.step_index > y_count and len(calls) == slots  # shared channel: one channel
    for slot in calls:
        for name in ("link_gain", "mean_gain_uav", "mean_gain_jammer"):
            assert getattr(slot, name).shape == (y_count,) and getattr(slot, name).dtype == np.float64
        assert slot.energies.shape == (n,) and slot.population == n and slot.jammers == scenario.targets
        assert slot.p_max == scenario.p_max and slot.step_duration == scenario.step_duration
    assert sim.summary()["steps"] == checked


def test_a_policy_answering_a_wrong_shape_raises_with_the_expected_one():
    variants = swarmtrack.Variants()
    variants.register_power_policy("bad", lambda slot: np.zeros(3))
    scenario = swarmtrack.load_scenario(SMALL, {"power.policy": "bad"}, variants=variants)
    sim = swarmtrack.Simulation(scenario, seed=1, variants=variants)
    with pytest.raises(ValueError, match=r"expected powers of shape \(100,\) or \(100, 12\).*got \(3,\)"):
        sim.step()


def test_registered_names_and_built_ins():
    variants = swarmtrack.Variants()
    with pytest.raises(ValueError, match="built-in"):
        variants.register_power_policy("jamfg", lambda slot: None)
    with pytest.raises(ValueError, match="power.policy = mine: must be one of"):
        swarmtrack.load_scenario(SMALL, {"power.policy": "mine"}, variants=variants)
    variants.register_power_policy("mine", lambda slot: np.full(slot.link_gain.shape, 0.05))
    assert variants.power_policies() == ["mine"]
    assert swarmtrack.load_scenario(SMALL, {"power.policy": "mine"}, variants=variants).power_policy == "mine"


def test_the_package_registry_and_a_sweep():
    swarmtrack.register_power_policy("half_p_max", lambda slot: np.full(slot.link_gain.shape, slot.p_max / 2))
    assert "half_p_max" in swarmtrack.registered_power_policies()
    base = swarmtrack.load_scenario(SMALL, {"time.max_steps": 200})
    mine = base.with_overrides({"power.policy": "half_p_max", "name": "half"})
    frame = swarmtrack.sweep([base, mine], seeds=range(1, 4), threads=2)
    assert list(frame["scenario"]) == ["small"] * 3 + ["half"] * 3
    assert list(frame["seed"]) == [1, 2, 3] * 2
    serial = swarmtrack.sweep([base, mine], seeds=range(1, 4), threads=1)
    columns = [c for c in frame.columns if c != "wall_seconds"]
    assert frame[columns].equals(serial[columns])
