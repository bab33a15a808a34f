"""``Box`` and ``Discrete`` spaces: gymnasium's when ``import gymnasium``
works, else these small ones with the same constructor, ``sample``,
``contains``, ``seed``, ``shape``, ``dtype`` (and ``low``/``high``, ``n``)."""

__all__ = ["Box", "Discrete", "GYMNASIUM"]
import numpy as np

try:  # pragma: no cover - gymnasium is not installable on the project's machines
    from gymnasium.spaces import Box, Discrete  # noqa: F401

    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Space:
        """The part of gymnasium.spaces.Space the environments use."""

        def __init__(self, shape, dtype, seed=None):
            self.shape = tuple(shape)
            self.dtype = np.dtype(dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            """Reseeds ``sample``; returns ``[seed]`` like gymnasium."""
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def __contains__(self, x):
            return self.contains(x)

    class Box(Space):
        """A box [low, high] of ``shape`` (bounds broadcast like gymnasium's)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            if shape is None:
                shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
            super().__init__(shape, dtype, seed)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

        def sample(self):
            """A uniform point of the box (bounds must be finite)."""
            return self.np_random.uniform(self.low, self.high, size=self.shape).astype(self.dtype)

        def contains(self, x):
            """True when ``x`` has the shape, a castable dtype and lies within the bounds."""
            x = np.asarray(x)
            return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype, casting="same_kind")
                        and np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape and np.array_equal(self.low, other.low)
                    and np.array_equal(self.high, other.high))

    class Discrete(Space):
        """The integers 0 .. n-1 (from ``start``)."""

        def __init__(self, n, seed=None, start=0):
            super().__init__((), np.int64, seed)
            self.n = int(n)
            self.start = int(start)

        def sample(self):
            """A uniform integer of the space."""
            return np.int64(self.start + self.np_random.integers(self.n))

        def contains(self, x):
            """True for an integer (or 0-d integer array) in [start, start + n)."""
            if isinstance(x, (int, np.integer)) or (isinstance(x, np.ndarray) and x.shape == () and
                                                   np.issubdtype(x.dtype, np.integer)):
                return self.start <= int(x) < self.start + self.n
            return False

        def __repr__(self):
            return f"Discrete({self.n})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start
