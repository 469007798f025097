"""Node activation: which nodes may move at a given time (paper, section 4).

The paper's mechanism is an activation timer that walks through the nodes in a predefined
sequence, each node active for a fixed switching interval.  ``simultaneous`` keeps every node
active (the paper's baseline).  Robots of inactive nodes have their commands scaled by
``ActivationConfig.inactive_command_scale`` in the actuation stage (0 = hold position).

Schedules are an extension point: anything implementing :class:`ActivationSchedule` can be
registered in ``SCHEDULES`` under a new :class:`~swarm_env.config.Activation` member.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from .config import Activation, ActivationConfig


class ActivationSchedule(Protocol):
    """Maps time to the set of active nodes and the timer's phase."""

    def active_nodes(self, time_s: float) -> np.ndarray:
        """(n_nodes,) bool: which nodes are active at ``time_s``."""
        ...

    def phase(self, time_s: float) -> float:
        """Fraction of the current switching interval that has elapsed, in [0, 1)."""
        ...


class AlternatingSchedule:
    """One node at a time, in ``order``, each for ``interval_s`` seconds."""

    def __init__(self, n_nodes: int, interval_s: float, order: tuple[int, ...] = ()) -> None:
        self.n_nodes = n_nodes
        self.interval_s = interval_s
        self.order = np.asarray(order if order else range(n_nodes), dtype=np.intp)

    def _slot(self, time_s: float) -> int:
        # The epsilon keeps t = k * interval (accumulated as k * dt) on the new slot's side.
        return int(np.floor(time_s / self.interval_s + 1e-9))

    def active_nodes(self, time_s: float) -> np.ndarray:
        active = np.zeros(self.n_nodes, dtype=bool)
        active[self.order[self._slot(time_s) % len(self.order)]] = True
        return active

    def phase(self, time_s: float) -> float:
        return max(0.0, float(time_s / self.interval_s - self._slot(time_s)))


class SimultaneousSchedule:
    """Every node always active; the phase still follows the timer so observations match."""

    def __init__(self, n_nodes: int, interval_s: float, order: tuple[int, ...] = ()) -> None:
        self.n_nodes = n_nodes
        self.interval_s = interval_s

    def active_nodes(self, time_s: float) -> np.ndarray:
        return np.ones(self.n_nodes, dtype=bool)

    def phase(self, time_s: float) -> float:
        ticks = time_s / self.interval_s
        return max(0.0, float(ticks - np.floor(ticks + 1e-9)))


SCHEDULES: dict[Activation, Callable[[int, float, tuple[int, ...]], ActivationSchedule]] = {
    Activation.ALTERNATING: AlternatingSchedule,
    Activation.SIMULTANEOUS: SimultaneousSchedule,
}
"""Schedule constructors by activation mode: ``(n_nodes, interval_s, order) -> schedule``."""


def make_schedule(config: ActivationConfig, n_nodes: int) -> ActivationSchedule:
    """Build the schedule that ``config`` names."""
    return SCHEDULES[config.activation](n_nodes, config.switch_interval_s, config.activation_order)
