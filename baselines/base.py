"""The controller interface every baseline implements, and the helpers around it.

A controller is decentralised: it maps a batch of observations (one row per robot, read through
:class:`swarm_env.ObsLayout`) to a batch of actions in ``[-1, 1]^2``.  It may keep per-robot
state between steps (e.g. hysteresis flags); ``reset`` clears it at the start of an episode.
"""

from __future__ import annotations

from typing import Any, ClassVar, Protocol

import numpy as np

from swarm_env import ObsLayout, SwarmConfig

from .perception import (
    FrontEndGains,
    Hysteresis,
    MotionMapping,
    PerRobotState,
    RowLimits,
    Sensed,
    build_front_end,
    desired_distance_m,
    type_table,
    unpack,
)


class Controller(Protocol):
    """Observations (N, obs_size) in, actions (N, 2) in [-1, 1] out."""

    name: str

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        """Clear per-episode state for ``n_robots`` robots (``seed`` for stochastic ones)."""
        ...

    def act(self, obs: np.ndarray) -> np.ndarray:
        """(N, 2) float32 actions for the (N, obs_size) observations."""
        ...


class ControllerFactory(Protocol):
    """Builds a controller for an environment's observation layout and configuration."""

    def __call__(self, layout: ObsLayout, config: SwarmConfig) -> Controller: ...


def act_on_dicts(controller: Controller, observations: dict[str, np.ndarray], agents: list[str]) -> dict[str, Any]:
    """Run ``controller`` on PettingZoo per-agent observation dicts; returns the action dict."""
    batch = np.stack([observations[a] for a in agents])
    actions = controller.act(batch)
    return dict(zip(agents, actions))


class FrontEndController:
    """Scaffolding of the scripted baselines: gains, the shared perception front end, parking.

    Every step :meth:`act` unpacks the observations, advances odometry, the slot tracker and the
    close-range memory (:mod:`baselines.perception`), and hands the results to the subclass's
    :meth:`_control`, which returns the actions.  Per-robot state is reset per episode, and
    whenever the number of observation rows changes.  Subclasses set ``name`` and
    ``gains_class``, and may add parts in :meth:`_build` (per-robot state parts also in
    :meth:`_state_parts`) and other per-episode state in :meth:`_reset_state`.
    """

    name: ClassVar[str]
    gains_class: ClassVar[type[FrontEndGains]]
    rows_independent: ClassVar[bool] = True
    """Each robot's actions depend only on its own observations and state (no random stream
    shared by the batch), so one instance can serve the robots of several env copies, each
    copy's rows reset on their own with :meth:`reset_rows`."""

    def __init__(self, layout: ObsLayout, config: SwarmConfig, gains: FrontEndGains | None = None) -> None:
        self.layout = layout
        self.config = config
        self.gains = gains if gains is not None else self.default_gains()
        self.desired_m = desired_distance_m(config)
        """``th``: the formation spacing, m (see :func:`~baselines.perception.desired_distance_m`)."""
        self.odometry, self.tracker, self.neighbours = build_front_end(layout, config, self.gains)
        self.types = type_table(layout, config)
        """Each observed robot type's body and limits (None: one type, the config's robot)."""
        self.limits: RowLimits | None = None
        """The latest observation rows' bodies and limits from their types (None: one type)."""
        self.parked = Hysteresis()
        self.last: dict[str, np.ndarray] = {}
        """The previous step's internals (diagnostics)."""
        self._build()
        self.reset(0)

    @classmethod
    def default_gains(cls) -> FrontEndGains:
        """The gains this controller uses when none are given: ``gains_class()``, unless a variant
        sets its own (a policy spec's ``NAME[FIELD=VALUE,...]`` overrides apply on top of these)."""
        return cls.gains_class()

    @property
    def parked_now(self) -> np.ndarray:
        """(N,) bool: the robots that the latest :meth:`act` parked at their slots (a copy)."""
        return self.parked.state.copy()

    def _build(self) -> None:
        """Controller-specific parts made from the gains (before the first reset)."""

    def _state_parts(self) -> tuple[PerRobotState, ...]:
        """The parts holding per-robot state; a subclass adds its own to the tuple."""
        return (self.odometry, self.tracker, self.neighbours, self.parked)

    def _reset_state(self, n_robots: int, seed: int | None) -> None:
        """Controller-specific per-episode state outside the parts (e.g. a random stream)."""

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self._n = n_robots
        for part in self._state_parts():
            part.reset(n_robots)
        self.side = np.zeros(n_robots, dtype=np.int64)
        """Committed detour side per robot (collision guard)."""
        self._reset_state(n_robots, seed)

    def reset_rows(self, rows: slice) -> None:
        """Reset the per-robot state of robots ``rows`` only, as :meth:`reset` would."""
        if not self.rows_independent:
            raise TypeError(f"{self.name}: rows share a random stream; reset() the whole batch instead")
        for part in self._state_parts():
            part.reset_rows(rows)
        self.side = self.side.copy()
        self.side[rows] = 0

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.atleast_2d(obs)
        if obs.shape[0] != self._n:
            self.reset(obs.shape[0])
        sensed = unpack(self.layout, obs)
        self.limits = self.row_limits(sensed)
        moved = self.odometry.update(sensed, self.limits)
        slot, beacon, known = self.tracker.update(sensed, moved)
        obstacles = self.neighbours.update(sensed, moved, self.limits)
        return self._control(sensed, slot, beacon, known, obstacles)

    def row_limits(self, sensed: Sensed) -> RowLimits | None:
        """Each row's body and limits from its type flags (several types), else None."""
        return None if self.types is None else self.types.rows(sensed)

    def pair_excess_m(self) -> float | np.ndarray:
        """What a clearance or influence distance between a robot and each listed neighbour
        grows by over the base pair's, ``r_i + r_j - 2 r_base``: (N, K), m (0.0 with one type)."""
        return 0.0 if self.limits is None else self.limits.pair_excess_m()

    def _control(
        self, s: Sensed, slot: np.ndarray, beacon: np.ndarray, known: np.ndarray, obstacles: np.ndarray
    ) -> np.ndarray:
        """(N, 2) float32 actions from the front end's estimates (body frame): ``slot`` and
        ``beacon`` (N, 2) vectors, ``known`` (N,) whether a slot estimate exists, ``obstacles``
        the tracked neighbour points for the collision guard."""
        raise NotImplementedError


def steering(k_theta: float, turn_in_place_rad: float, gains: FrontEndGains, config: SwarmConfig) -> MotionMapping:
    """The eqs. (8)-(11) heading/speed mapping at the gains' cruise speed and the robot's limits."""
    robot = config.robot
    return MotionMapping(
        k_theta=k_theta,
        turn_in_place_rad=turn_in_place_rad,
        cruise_frac=min(1.0, gains.cruise_speed_mps / robot.max_speed_mps),
        turn_limit_frac=1.0,
        dt_s=config.physics.dt_s,
        max_turn_radps=robot.max_turn_rate_radps,
    )
