"""Observation and action spaces: gymnasium.spaces.Box when Gymnasium is importable, else a Box
with the same attributes (shape, low, high, dtype) and methods (sample, contains, seed)."""
import numpy as np

from ._gym import gymnasium


class _Box:
    """A box in R^n, as gymnasium.spaces.Box for the float64 boxes skillbridge uses."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(int(n) for n in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._np_random = np.random.default_rng(seed)

    @property
    def np_random(self):
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """Uniform where both bounds are finite, else a standard normal (as Gymnasium)."""
        low, high = self.low, self.high
        bounded = np.isfinite(low) & np.isfinite(high)
        out = self._np_random.normal(size=self.shape)
        u = self._np_random.uniform(size=self.shape)
        out[bounded] = (low + (high - low) * u)[bounded]
        return out.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(
            x.shape == self.shape
            and np.can_cast(x.dtype, self.dtype)
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (
            isinstance(other, _Box)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )


class _Dict:
    """Named sub-spaces, as gymnasium.spaces.Dict (for dict observations)."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"


Box = gymnasium.spaces.Box if gymnasium is not None else _Box
Dict = gymnasium.spaces.Dict if gymnasium is not None else _Dict


def make_box(low, high, shape):
    return Box(low=low, high=high, shape=shape, dtype=np.float64)
