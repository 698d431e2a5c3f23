"""The spaces brio's environments use when Gymnasium is not installed: Box, Discrete and MultiDiscrete with
Gymnasium's attributes and methods (shape, dtype, low/high or n, sample, contains, seed). With Gymnasium importable
the environments use gymnasium.spaces instead (brio.envs)."""

import numpy as np


class Space:
    """A set of values with a seeded generator for sample(); seed None means seed 0 (every draw is seeded)."""

    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.seed(seed)

    def seed(self, seed=None):
        """Reseeds sample()'s generator (None: 0); returns [seed]."""
        seed = 0 if seed is None else seed
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """Real vectors between low and high (each may be infinite), of shape and dtype."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")

    def sample(self):
        """A value drawn uniformly between finite bounds, from a normal or exponential law beside infinite ones."""
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        out = np.empty(self.shape, dtype=np.float64)
        both = np.isfinite(lo) & np.isfinite(hi)
        below = np.isfinite(lo) & ~np.isfinite(hi)
        above = ~np.isfinite(lo) & np.isfinite(hi)
        neither = ~np.isfinite(lo) & ~np.isfinite(hi)
        out[both] = self.np_random.uniform(lo[both], hi[both])
        out[below] = lo[below] + self.np_random.exponential(size=int(below.sum()))
        out[above] = hi[above] - self.np_random.exponential(size=int(above.sum()))
        out[neither] = self.np_random.normal(size=int(neither.sum()))
        return out.astype(self.dtype)

    def contains(self, x):
        """True for an array of this shape (castable to dtype) inside the bounds."""
        x = np.asarray(x)
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class Discrete(Space):
    """The integers start to start + n - 1."""

    def __init__(self, n, seed=None, start=0):
        super().__init__((), np.int64, seed)
        self.n = int(n)
        self.start = int(start)

    def sample(self):
        """One of the n integers, uniformly."""
        return np.int64(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        """True for an integer (Python or NumPy, or a 0-d integer array) in range."""
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)):
            v = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            v = int(x)
        else:
            return False
        return self.start <= v < self.start + self.n

    def __repr__(self):
        return f"Discrete({self.n})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class MultiDiscrete(Space):
    """Integer vectors whose i-th value is 0 to nvec[i] - 1 (a batch of Discrete actions)."""

    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        super().__init__(self.nvec.shape, np.int64, seed)

    def sample(self):
        """Each value uniformly in its range."""
        return (self.np_random.random(self.nvec.shape) * self.nvec).astype(np.int64)

    def contains(self, x):
        """True for an integer array of this shape with every value in range."""
        x = np.asarray(x)
        return (x.shape == self.shape and np.issubdtype(x.dtype, np.integer) and bool(np.all(x >= 0))
                and bool(np.all(x < self.nvec)))

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)


class Dict(Space):
    """Named spaces: a value is a dict with a value of each (the observation with its image patch)."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        super().__init__((), object, seed)

    def seed(self, seed=None):
        """Reseeds each named space (None: 0) in order."""
        seed = 0 if seed is None else seed
        for k, space in enumerate(getattr(self, "spaces", {}).values()):
            space.seed(seed + k)
        return [seed]

    def __getitem__(self, key):
        return self.spaces[key]

    def sample(self):
        """A value of each space."""
        return {k: space.sample() for k, space in self.spaces.items()}

    def contains(self, x):
        """True for a dict with exactly these keys, each value in its space."""
        return (isinstance(x, dict) and set(x) == set(self.spaces)
                and all(space.contains(x[k]) for k, space in self.spaces.items()))

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {v!r}" for k, v in self.spaces.items()) + ")"

    def __eq__(self, other):
        return isinstance(other, Dict) and self.spaces == other.spaces

