"""Box, Discrete and Dict spaces with gym's names and behaviour, without gym.

VIMA-Bench's ``env.action_space`` and ``env.observation_space`` are gym spaces; code reads
their ``low``, ``high``, ``shape`` and ``dtype``, clips to them, samples from them and checks
``contains``. These classes do the same, as gym 0.21 (VIMA-Bench's pin) does.

    >>> box = Box(low=[0.25, -0.5], high=[0.75, 0.5], shape=(2,), dtype=np.float32)
    >>> box.contains(np.array([0.5, 0.0], dtype=np.float32))
    True
"""

from __future__ import annotations

import numpy as np


class Box:
    """Values of one shape and dtype between ``low`` and ``high``, element by element."""

    def __init__(self, low, high, shape=None, dtype=np.float32):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        self.shape = tuple(shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

    def why_not(self, x) -> str | None:
        """Why ``x`` is not in the space (its shape, dtype or a value out of bounds), or None."""
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (TypeError, ValueError):
                return f"is {x!r}, not an array of {self.dtype}"
        if x.shape != self.shape:
            return f"has shape {x.shape}; the space's is {self.shape}"
        if not np.can_cast(x.dtype, self.dtype):
            return f"has dtype {x.dtype}, which does not cast safely to {self.dtype}"
        if x.dtype.kind == "f" and np.isnan(x).any():
            return f"holds NaN: {x.tolist()}"
        if np.any(x < self.low) or np.any(x > self.high):
            return (f"is {x.tolist()}, outside the bounds low={self.low.tolist()} "
                    f"high={self.high.tolist()}")
        return None

    def contains(self, x) -> bool:
        return self.why_not(x) is None

    __contains__ = contains

    def sample(self, rng: np.random.Generator | None = None) -> np.ndarray:
        rng = rng or np.random.default_rng()
        return rng.uniform(self.low, self.high).astype(self.dtype)

    def __repr__(self) -> str:
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype.name})"

    def __eq__(self, other) -> bool:
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))


class Discrete:
    """The integers 0 .. n - 1."""

    def __init__(self, n: int):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)

    def contains(self, x) -> bool:
        try:
            return int(x) == x and 0 <= int(x) < self.n
        except (TypeError, ValueError):
            return False

    __contains__ = contains

    def sample(self, rng: np.random.Generator | None = None) -> int:
        return int((rng or np.random.default_rng()).integers(self.n))

    def __repr__(self) -> str:
        return f"Discrete({self.n})"

    def __eq__(self, other) -> bool:
        return isinstance(other, Discrete) and self.n == other.n


class Dict(dict):
    """Named spaces; indexes like a dict (``space["pose0_position"]``)."""

    def contains(self, x) -> bool:
        return (isinstance(x, dict) and set(x) == set(self)
                and all(self[k].contains(x[k]) for k in self))

    __contains__ = dict.__contains__

    def sample(self, rng: np.random.Generator | None = None) -> dict:
        rng = rng or np.random.default_rng()
        return {k: space.sample(rng) for k, space in self.items()}

    @property
    def spaces(self) -> dict:
        return dict(self)

    def __repr__(self) -> str:
        return "Dict(" + ", ".join(f"{k}: {v!r}" for k, v in self.items()) + ")"
