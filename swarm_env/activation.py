"""Node activation: which nodes may move at a given time (paper, section 4).

The paper's mechanism is an activation timer that walks through the nodes in a predefined
sequence, each node active for a fixed switching interval.  ``simultaneous`` keeps every node
active (the paper's baseline).  ``adaptive`` (the paper's future work, :class:`AdaptiveSchedule`)
gives the turn to the node whose robots sense the largest slot error.  What inactive robots do
is the actuation stage's ``inactive_mode``.  Research code can also choose the active nodes from
outside at every step (``SwarmVectorEnv.step(actions, active_nodes=...)``).

Schedules are an extension point: anything implementing :class:`ActivationSchedule` can be
registered in ``SCHEDULES`` under a new :class:`~swarm_env.config.Activation` member.  The
vector env drives every kind through one batched protocol, :class:`CopySchedule`
(:func:`copy_schedule` builds it): timers are wrapped in :class:`TimerSchedule`, the adaptive
rule implements it itself, so copies out of lockstep need no loop over copies.
"""

from __future__ import annotations

import math

from collections.abc import Callable, Sequence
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


class CopySchedule(Protocol):
    """The active nodes and phase of every copy of a vector env, batched over copies.

    Rows of ``time_s`` are the copies ``first .. stop - 1`` (their episode times, s).
    """

    n_nodes: int
    """Number of nodes."""
    reads_node_error: bool
    """Whether :meth:`update` needs the nodes' sensed slot error (None is passed otherwise)."""
    updates: bool
    """Whether :meth:`update` changes anything (False: the engine skips the call)."""

    def reset(self, copies: Sequence[int]) -> None:
        """Start the episodes of ``copies`` at time 0."""
        ...

    def update(self, time_s: np.ndarray, node_error_m: np.ndarray | None) -> None:
        """Advance every copy to ``time_s`` (M,), given each node's (M, n_nodes) mean sensed slot error."""
        ...

    def active(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        """(stop - first, n_nodes) bool: the active nodes of copies ``first .. stop - 1``."""
        ...

    def phase(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        """(stop - first,) the phase of copies ``first .. stop - 1``, in [0, 1]."""
        ...


class AlternatingSchedule:
    """One node at a time, in ``order``, each for ``interval_s`` seconds."""

    def __init__(self, n_nodes: int, interval_s: float, order: tuple[int, ...] = ()) -> None:
        self.n_nodes = n_nodes
        self.interval_s = interval_s
        self.order = np.asarray(order if order else range(n_nodes), dtype=np.intp)

    def _slot(self, time_s: float) -> int:
        # The epsilon keeps t = k * interval (accumulated as k * dt) on the new slot's side.
        return math.floor(time_s / self.interval_s + 1e-9)  # np.floor's value, without a numpy scalar

    def active_nodes(self, time_s: float) -> np.ndarray:
        active = np.zeros(self.n_nodes, dtype=bool)
        active[self.order[self._slot(time_s) % len(self.order)]] = True
        return active

    def phase(self, time_s: float) -> float:
        return max(0.0, float(time_s / self.interval_s - self._slot(time_s)))

    def active_nodes_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T, n_nodes) bool: :meth:`active_nodes` at each of the (T,) times."""
        ticks = time_s / self.interval_s
        slots = np.floor(ticks + 1e-9).astype(np.int64)
        return self.order[slots % len(self.order)][:, None] == np.arange(self.n_nodes)

    def phase_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T,) :meth:`phase` at each of the (T,) times (the same numbers)."""
        ticks = time_s / self.interval_s
        return np.maximum(0.0, ticks - np.floor(ticks + 1e-9))


class SimultaneousSchedule:
    """Every node always active; the phase still follows the timer so observations match."""

    def __init__(self, n_nodes: int, interval_s: float, order: tuple[int, ...] = ()) -> None:
        self.n_nodes = n_nodes
        self.interval_s = interval_s

    def active_nodes(self, time_s: float) -> np.ndarray:
        return np.ones(self.n_nodes, dtype=bool)

    def phase(self, time_s: float) -> float:
        ticks = time_s / self.interval_s
        return max(0.0, float(ticks - math.floor(ticks + 1e-9)))

    def active_nodes_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T, n_nodes) bool: every node at each of the (T,) times."""
        return np.ones((np.shape(time_s)[0], self.n_nodes), dtype=bool)

    def phase_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T,) :meth:`phase` at each of the (T,) times (the same numbers)."""
        ticks = time_s / self.interval_s
        return np.maximum(0.0, ticks - np.floor(ticks + 1e-9))


class BatchedTimer(ActivationSchedule, Protocol):
    """A timer schedule that also evaluates many times at once."""

    n_nodes: int

    def active_nodes_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T, n_nodes) bool: the active nodes at each of the (T,) times."""
        ...

    def phase_at(self, time_s: np.ndarray) -> np.ndarray:
        """(T,) the phase at each of the (T,) times."""
        ...


class TimerSchedule:
    """A timer (:class:`BatchedTimer`) as a :class:`CopySchedule`: no state per copy, every
    copy's nodes follow from its own time."""

    reads_node_error = False
    updates = False

    def __init__(self, timer: BatchedTimer) -> None:
        self.timer = timer
        self.n_nodes = timer.n_nodes

    def reset(self, copies: Sequence[int]) -> None:
        """Nothing to do: a timer starts every episode at its time 0."""

    def update(self, time_s: np.ndarray, node_error_m: np.ndarray | None) -> None:
        """Nothing to do: a timer reads only the time."""

    def active(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        if time_s.size == 1:  # one copy: the scalar rule (the same answer), without array temporaries
            return self.timer.active_nodes(float(time_s[0]))[None]
        return self.timer.active_nodes_at(time_s)

    def phase(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        if time_s.size == 1:
            return np.array([self.timer.phase(float(time_s[0]))])
        return self.timer.phase_at(time_s)


class AdaptiveSchedule:
    """The turn goes to the node whose robots sense the largest slot error (one state per copy).

    Rule, evaluated at every step for each copy: the active node keeps its turn for at least
    ``adaptive_min_dwell_s``; after that it gives the turn up as soon as its robots' mean sensed
    slot error drops below ``adaptive_settled_m``, and after ``adaptive_max_dwell_s`` in any
    case.  The next turn goes to the other node with the largest mean sensed slot error (the
    lowest index on a tie).  An episode starts with the first node of ``activation_order``.
    The sensed error of a robot is the length of its observed slot vector (``slot_body_x_m``,
    ``slot_body_y_m``); robots that do not sense their beacon are left out of the mean (a node
    none of whose robots senses it has error 0).  The phase is the turn's elapsed time over
    ``adaptive_max_dwell_s``.  A :class:`CopySchedule`.
    """

    reads_node_error = True
    updates = True

    def __init__(self, config: ActivationConfig, n_nodes: int, n_copies: int) -> None:
        self.n_nodes = n_nodes
        self.min_dwell_s = config.adaptive_min_dwell_s
        self.max_dwell_s = config.adaptive_max_dwell_s
        self.settled_m = config.adaptive_settled_m
        self.first_node = config.activation_order[0] if config.activation_order else 0
        self.current = np.full(n_copies, self.first_node, dtype=np.intp)
        """(M,) the active node of each copy."""
        self.turn_start_s = np.zeros(n_copies)
        """(M,) when each copy's current turn began, s."""

    def reset(self, copies: list[int]) -> None:
        """Start the episodes of ``copies``: the first node's turn, at time 0."""
        self.current[copies] = self.first_node
        self.turn_start_s[copies] = 0.0

    def update(self, time_s: np.ndarray, node_error_m: np.ndarray) -> None:
        """Advance every copy to ``time_s`` (M,) given each node's (M, n_nodes) mean sensed slot error."""
        copies = np.arange(self.current.size)
        dwell = time_s - self.turn_start_s
        own_error = node_error_m[copies, self.current]
        switch = (dwell >= self.max_dwell_s - 1e-9) | ((dwell >= self.min_dwell_s - 1e-9) & (own_error < self.settled_m))
        if self.n_nodes < 2 or not switch.any():
            return
        others = node_error_m.copy()
        others[copies, self.current] = -np.inf
        chosen = np.argmax(others, axis=1)
        self.current = np.where(switch, chosen, self.current)
        self.turn_start_s = np.where(switch, time_s, self.turn_start_s)

    def active(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        """(stop - first, n_nodes) bool: the active node of copies ``first .. stop - 1`` (as of
        the last :meth:`update`; ``time_s`` is not needed)."""
        return self.current[first:stop, None] == np.arange(self.n_nodes)

    def phase(self, time_s: np.ndarray, first: int, stop: int) -> np.ndarray:
        """(stop - first,) elapsed fraction of each copy's current turn's longest dwell."""
        return np.clip((time_s - self.turn_start_s[first:stop]) / self.max_dwell_s, 0.0, 1.0)


def node_slot_error_m(slot_vector_m: np.ndarray, beacon_valid: np.ndarray, node_of_robot: np.ndarray, n_nodes: int) -> np.ndarray:
    """(M, n_nodes) mean sensed slot error of each node's robots, from (M, N, 2) observed slot
    vectors, (M, N) beacon validity and the (M, N) node of each robot (0 for a node none of
    whose robots senses its beacon)."""
    m = slot_vector_m.shape[0]
    error = np.sqrt((slot_vector_m * slot_vector_m).sum(axis=2)) * beacon_valid
    index = (np.arange(m)[:, None] * n_nodes + node_of_robot).reshape(-1)
    total = np.bincount(index, error.reshape(-1), minlength=m * n_nodes)
    count = np.bincount(index, beacon_valid.reshape(-1).astype(np.float64), minlength=m * n_nodes)
    return (total / np.maximum(count, 1.0)).reshape(m, n_nodes)


SCHEDULES: dict[Activation, Callable[[int, float, tuple[int, ...]], BatchedTimer]] = {
    Activation.ALTERNATING: AlternatingSchedule,
    Activation.SIMULTANEOUS: SimultaneousSchedule,
}
"""Schedule constructors by activation mode: ``(n_nodes, interval_s, order) -> schedule``."""


def make_schedule(config: ActivationConfig, n_nodes: int) -> BatchedTimer:
    """Build the timer schedule that ``config`` names (``adaptive`` has no timer: it is
    :class:`AdaptiveSchedule`, which the engine keeps per copy)."""
    if config.activation is Activation.ADAPTIVE:
        raise ValueError("activation='adaptive' has no timer schedule: build an AdaptiveSchedule")
    return SCHEDULES[config.activation](n_nodes, config.switch_interval_s, config.activation_order)


def copy_schedule(config: ActivationConfig, n_nodes: int, n_copies: int) -> CopySchedule:
    """The schedule of ``n_copies`` copies: :class:`AdaptiveSchedule` or the named timer."""
    if config.activation is Activation.ADAPTIVE:
        return AdaptiveSchedule(config, n_nodes, n_copies)
    return TimerSchedule(make_schedule(config, n_nodes))
