"""Scenarios: overrides checked like --set, YAML round trip, dicts."""
import pytest

import swarmtrack
from conftest import PAPER


def test_overrides_apply():
    base = swarmtrack.load_scenario(PAPER)
    changed = base.with_overrides({"power.policy": "fractional", "world.uavs": 40})
    assert changed.power_policy == "fractional" and changed.uavs == 40
    assert base.power_policy == "jamfg" and base.uavs == 100


@pytest.mark.parametrize("overrides,message", [
    ({"world.uavs": "abc"}, "world.uavs = abc: expected"),
    ({"planning.k_att": "abc"}, "planning.k_att = abc: expected a number"),
    ({"power.policy": "fcp"}, "power.policy = fcp: must be one of"),
    ({"world.uavs": 1}, "world.uavs = 1:"),
    ({"world.no_such_field": 1}, "world.no_such_field"),
])
def test_a_bad_override_raises_value_error_naming_the_field(overrides, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        swarmtrack.load_scenario(PAPER).with_overrides(overrides)


def test_the_message_is_the_cli_one(cli):
    import subprocess

    run = subprocess.run([cli, "config", str(PAPER), "--set", "planning.k_att=abc"], capture_output=True, text=True)
    assert run.returncode == 2
    cli_reason = run.stderr.strip().split(": ", 2)[-1]  # after "swarmtrack: --set planning.k_att=abc"
    with pytest.raises(swarmtrack.ConfigError) as error:
        swarmtrack.load_scenario(PAPER).with_overrides({"planning.k_att": "abc"})
    assert str(error.value).endswith(cli_reason), (str(error.value), run.stderr)


def test_to_yaml_round_trips():
    scenario = swarmtrack.load_scenario(PAPER).with_overrides({"world.uavs": 30, "engine.k_max": None})
    again = swarmtrack.Scenario.from_yaml(scenario.to_yaml())
    assert again == scenario and again.to_yaml() == scenario.to_yaml()


def test_from_dict():
    scenario = swarmtrack.Scenario.from_dict({"name": "d", "world": {"uavs": 20, "targets": 2},
                                              "power": {"policy": "uniform"}})
    assert (scenario.name, scenario.uavs, scenario.targets, scenario.power_policy) == ("d", 20, 2, "uniform")
    assert swarmtrack.Scenario.from_dict(scenario.to_dict()) == scenario
    with pytest.raises(ValueError, match="world.uavs = -3"):
        swarmtrack.Scenario.from_dict({"world": {"uavs": -3}})
