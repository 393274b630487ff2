"""Observation and action spaces: Gymnasium's when it is importable (it is
not a Debian 12 package), else two small classes with the same shapes and
the methods agents use (sample, contains, seed)."""

import numpy as np

try:
    from gymnasium.spaces import Box, Discrete
except ImportError:

    class Box:
        """A box in R^n: Gymnasium's Box(low, high, shape, dtype)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            shape = tuple(shape) if shape is not None else np.shape(low)
            self.shape = shape
            self.low = np.full(shape, low, dtype=self.dtype)
            self.high = np.full(shape, high, dtype=self.dtype)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            # An unbounded side is sampled within 1000 of 0 (Gymnasium draws it from
            # a normal or an exponential instead).
            low = np.where(np.isfinite(self.low), self.low, -1e3)
            high = np.where(np.isfinite(self.high), self.high, 1e3)
            return self.np_random.uniform(low, high).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                    and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

        def __contains__(self, x):
            return self.contains(x)

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Discrete:
        """{0, ..., n - 1}: Gymnasium's Discrete(n)."""

        def __init__(self, n, seed=None):
            self.n = int(n)
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            return int(self.np_random.integers(self.n))

        def contains(self, x):
            try:
                return int(x) == x and 0 <= int(x) < self.n
            except (TypeError, ValueError):
                return False

        def __contains__(self, x):
            return self.contains(x)

        def __repr__(self):
            return f"Discrete({self.n})"

__all__ = ["Box", "Discrete"]
