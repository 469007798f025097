"""Sanity baselines: ``zero`` (stand still) and ``random`` (uniform actions)."""

from __future__ import annotations

import numpy as np

from swarm_env import ObsLayout, SwarmConfig


class ZeroController:
    """Commands nothing: every robot holds still."""

    name = "zero"
    rows_independent = True

    def __init__(self, layout: ObsLayout, config: SwarmConfig) -> None:
        self._n = 0

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self._n = n_robots

    def reset_rows(self, rows: slice) -> None:
        """Nothing to reset: the controller keeps no per-robot state."""

    def act(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros((obs.shape[0], 2), dtype=np.float32)


class RandomController:
    """Uniform random actions from its own seeded generator."""

    name = "random"

    def __init__(self, layout: ObsLayout, config: SwarmConfig) -> None:
        self._rng = np.random.default_rng(0)

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self._rng = np.random.default_rng(seed)

    def act(self, obs: np.ndarray) -> np.ndarray:
        return self._rng.uniform(-1.0, 1.0, size=(obs.shape[0], 2)).astype(np.float32)
