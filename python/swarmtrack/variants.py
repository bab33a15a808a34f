"""User algorithms in Python, selectable by name in a scenario.

The package owns one :class:`Variants` value (``swarmtrack.variants.DEFAULT``);
:func:`register_power_policy`, :func:`register_planner` and
:func:`register_clusterer` add to it, and every scenario load, simulation and
:func:`swarmtrack.cli` call of the package passes it on, so ``power.policy:
mine`` (``planning.planner: mine``, ``association.clusterer: mine``) is
accepted and runs ``mine``. The C++ library keeps no global list.
"""

__all__ = ["Variants", "DEFAULT", "register_power_policy", "register_planner", "register_clusterer", "registered_power_policies", "registered_planners", "registered_clusterers"]
from . import _core


class Variants:
    """Power policies, planners and clusterers written in Python, by name.

    **Power policy** ``fn(slot)``: called once per slot per channel. ``slot``
    has the attributes ``link_gain``, ``mean_gain_uav``, ``mean_gain_jammer``
    (each a float64 array of shape (Y,), one per sub-slot: the predicted
    representative own-link gain and mean-field gains), ``energies`` (N_c,)
    (the channel's UAV energies at the slot start, J, in UAV index order),
    ``population`` (N_c), ``jammers`` (M), ``step_duration`` (dt, s) and
    ``p_max`` (W). It returns the slot's powers, W: shape (Y,) (one power per
    sub-slot for every UAV of the channel) or (Y, N_c); anything else raises
    ``ValueError`` with the expected shapes. Each power is clipped to [0,
    min(p_max, e/dt)] with the UAV's energy e at the step; a UAV without a
    receiver is silent.

    **Planner** ``fn(step)``: called once per planner step (the slot's
    prediction dry run, and live when the prediction no longer applies).
    ``step`` has ``positions`` (N, 3), ``goals`` (N, 3) (each UAV's target as
    it knows it), ``jammers`` (M, 3), ``obstacles`` (K, 6) (each obstacle's
    bounding box: min x, y, z, max x, y, z), all float64 copies, m, and the
    floats ``k_rep``, ``k_jam`` (the gains in force), ``step_length`` (L, m),
    ``hold_radius`` (d_max, m), ``step_duration`` (dt, s), ``max_speed`` (m/s).
    It returns the UAVs' positions after the step, (N, 3) real; another shape
    raises ``ValueError`` naming (N, 3), a non-real dtype ``TypeError``. A
    move longer than L is shortened to L along its direction; then the
    safety layer (``planning.safety: project``, the default) applies as to
    every planner.

    **Clusterer** ``fn(points, M)``: called at every (re-)association with
    ``points`` (K, 3) float64 (the UAV positions) and the group count M. It
    returns ``labels`` (K,) of an integer dtype with values in [0, M), or a
    pair ``(labels, centres)`` with centres (M, 3) (default: each group's
    mean). The engine then matches the groups to the targets
    (``association.match``) as for a built-in clusterer.
    """

    def __init__(self):
        self._core = _core.Variants()

    def register_power_policy(self, name, fn):
        """Makes ``fn`` the power policy ``name`` (``power.policy: name``).
        A built-in name raises ``ValueError``; registering a name again replaces it
        for simulations made afterwards."""
        self._core.register_power_policy(str(name), fn)

    def register_planner(self, name, fn):
        """Makes ``fn`` the planner ``name`` (``planning.planner: name``); see the class."""
        self._core.register_planner(str(name), fn)

    def register_clusterer(self, name, fn):
        """Makes ``fn`` the clusterer ``name`` (``association.clusterer: name``); see the class."""
        self._core.register_clusterer(str(name), fn)

    def power_policies(self):
        """The registered power policies' names, sorted."""
        return list(self._core.power_policies())

    def planners(self):
        """The registered planners' names, sorted."""
        return list(self._core.planners())

    def clusterers(self):
        """The registered clusterers' names, sorted."""
        return list(self._core.clusterers())


DEFAULT = Variants()


def register_power_policy(name, fn):
    """Registers ``fn`` as the power policy ``name`` in the package's variants
    (see :class:`Variants` for the call and the shapes)."""
    DEFAULT.register_power_policy(name, fn)


def register_planner(name, fn):
    """Registers ``fn(step) -> positions (N, 3)`` as the planner ``name`` in the
    package's variants (see :class:`Variants` for the call and the shapes)."""
    DEFAULT.register_planner(name, fn)


def register_clusterer(name, fn):
    """Registers ``fn(points, M) -> labels (K,)`` (or ``(labels, centres)``) as
    the clusterer ``name`` in the package's variants (see :class:`Variants`)."""
    DEFAULT.register_clusterer(name, fn)


def registered_power_policies():
    """The names registered with :func:`register_power_policy`."""
    return DEFAULT.power_policies()


def registered_planners():
    """The names registered with :func:`register_planner`."""
    return DEFAULT.planners()


def registered_clusterers():
    """The names registered with :func:`register_clusterer`."""
    return DEFAULT.clusterers()
