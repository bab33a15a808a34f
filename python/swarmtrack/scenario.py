"""Scenarios: read from a YAML file or a dict, overridden, written back.

Every check is the CLI's: a bad field raises ``ValueError`` (precisely
``swarmtrack.ConfigError``, a subclass) whose message ends with the CLI's
``field.path = value: reason``.
"""

__all__ = ["Scenario", "load_scenario"]
import json

from . import _core
from . import variants as _variants


def _yaml_text(value):
    """A Python value as the YAML text of one ``--set`` value."""
    if value is None:
        return "none"
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        value = value.tolist()
    return json.dumps(value)


class Scenario:
    """A fully resolved scenario (every default filled in), immutable.

    Make one with :func:`load_scenario`, :meth:`Scenario.from_dict`,
    :meth:`Scenario.from_yaml` or :meth:`Scenario.default`; derive others with
    :meth:`with_overrides`. ``scenario.to_yaml()`` is what ``swarmtrack config``
    prints, and reads back to an equal scenario.
    """

    __slots__ = ("_config",)

    def __init__(self, config):
        if not isinstance(config, _core.ScenarioConfig):
            raise TypeError("Scenario(config): use load_scenario(path), Scenario.from_dict(d) or Scenario.default()")
        self._config = config

    @classmethod
    def default(cls):
        """The built-in defaults (``swarmtrack config --defaults``)."""
        return cls(_core.default_scenario())

    @classmethod
    def from_yaml(cls, text, name="<yaml>", variants=None):
        """A scenario from YAML text (no ``base:``); errors cite ``name:LINE``."""
        return cls(_core.scenario_from_yaml(text, name, _chosen(variants)))

    @classmethod
    def from_dict(cls, d, variants=None):
        """A scenario from a nested dict shaped like the YAML file
        (``{"world": {"uavs": 40}, "power": {"policy": "fractional"}}``); missing
        fields keep their defaults."""
        if not isinstance(d, dict):
            raise TypeError("Scenario.from_dict: expected a dict")
        return cls(_core.scenario_from_yaml(json.dumps(d, default=_json_default), "<dict>", _chosen(variants)))

    def with_overrides(self, overrides, variants=None):
        """A copy with fields replaced, by dotted path:
        ``scenario.with_overrides({"power.policy": "fractional", "world.uavs": 400})``.
        Checked like ``--set``; a bad field raises ``ValueError`` naming it."""
        texts = [f"{key}={_yaml_text(value)}" for key, value in dict(overrides).items()]
        return Scenario(self._config.with_overrides(texts, _chosen(variants)))

    def to_yaml(self):
        """The resolved scenario as YAML text (reads back to an equal scenario)."""
        return self._config.to_yaml()

    def to_dict(self):
        """The resolved scenario as a nested dict (needs Debian's python3-yaml)."""
        import yaml

        return yaml.safe_load(self.to_yaml())

    @property
    def name(self):
        """The scenario's label, written into every output."""
        return self._config.name

    @property
    def uavs(self):
        """N, the number of UAVs."""
        return self._config.uavs

    @property
    def targets(self):
        """M, the number of targets (and jammers)."""
        return self._config.targets

    @property
    def seed(self):
        """The file's default seed."""
        return self._config.seed

    @property
    def subslots(self):
        """Y, steps per slot."""
        return self._config.subslots

    @property
    def max_steps(self):
        """The run stops here if not complete."""
        return self._config.max_steps

    @property
    def step_duration(self):
        """dt, s."""
        return self._config.step_duration

    @property
    def p_max(self):
        """The maximum transmit power, W."""
        return self._config.p_max

    @property
    def power_policy(self):
        """The name ``power.policy`` selects."""
        return self._config.power_policy

    def __eq__(self, other):
        return isinstance(other, Scenario) and self._config == other._config

    def __hash__(self):
        return hash(self.to_yaml())

    def __repr__(self):
        return f"<swarmtrack.Scenario '{self.name}': {self.uavs} UAVs, {self.targets} targets, {self.power_policy}>"


def _json_default(value):
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"Scenario.from_dict: cannot write {type(value).__name__} as YAML")


def _chosen(variants):
    return (variants if variants is not None else _variants.DEFAULT)._core


def load_scenario(path, overrides=None, variants=None):
    """Reads a scenario file (with its ``base:`` chain), as ``swarmtrack run``
    does; ``overrides`` (a dict of dotted paths) apply like ``--set``."""
    sets = [f"{key}={_yaml_text(value)}" for key, value in dict(overrides or {}).items()]
    return Scenario(_core.load_scenario(str(path), sets, _chosen(variants)))
