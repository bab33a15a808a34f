"""User algorithms in Python, selectable by name in a scenario.

The package owns one :class:`Variants` value (``swarmtrack.variants.DEFAULT``);
:func:`register_power_policy` adds to it, and every scenario load and
simulation of the package passes it on, so ``power.policy: mine`` is accepted
and runs ``mine``. The C++ library keeps no global list.
"""
from . import _core


class Variants:
    """Power policies written in Python, by name.

    ``fn(slot)`` is called once per slot per channel. ``slot`` has the
    attributes ``link_gain``, ``mean_gain_uav``, ``mean_gain_jammer`` (each a
    float64 array of shape (Y,), one per sub-slot: the predicted representative
    own-link gain and mean-field gains), ``energies`` (N_c,) (the channel's UAV
    energies at the slot start, J, in UAV index order), ``population`` (N_c),
    ``jammers`` (M), ``step_duration`` (dt, s) and ``p_max`` (W). It returns the
    slot's powers, W: shape (Y,) (one power per sub-slot for every UAV of the
    channel) or (Y, N_c); anything else raises ``ValueError`` with the expected
    shapes. Each power is clipped to [0, min(p_max, e/dt)] with the UAV's energy
    e at the step; a UAV without a receiver is silent.
    """

    def __init__(self):
        self._core = _core.Variants()

    def register_power_policy(self, name, fn):
        """Makes ``fn`` the power policy ``name`` (``power.policy: name``).
        A built-in name raises ``ValueError``; registering a name again replaces it
        for simulations made afterwards."""
        self._core.register_power_policy(str(name), fn)

    def power_policies(self):
        """The registered names, sorted."""
        return list(self._core.power_policies())


DEFAULT = Variants()


def register_power_policy(name, fn):
    """Registers ``fn`` as the power policy ``name`` in the package's variants
    (see :class:`Variants` for the call and the shapes)."""
    DEFAULT.register_power_policy(name, fn)


def registered_power_policies():
    """The names registered with :func:`register_power_policy`."""
    return DEFAULT.power_policies()
