"""Outer trajectory-tracking laws: where a robot should drive to follow a moving reference.

These controllers read the **true** pose from the environment (no sensor noise): they are the
outer loop of the tracking experiment (:mod:`experiments.tracking`), which measures how well a
low level (:mod:`swarm_env.lowlevel`) tracks the ``(v, omega)`` commands they give.  Not in
``baselines.REGISTRY``: they need the reference (or the env's slots), not just observations.

Kanayama et al. (1990), "A stable tracking control method for an autonomous mobile robot"
(:func:`kanayama`).  With the reference pose ``(x_r, y_r, theta_r)`` and feedforward
``(v_r, omega_r)``, the pose error in the robot frame is::

    e_x     =  cos(theta) (x_r - x) + sin(theta) (y_r - y)
    e_y     = -sin(theta) (x_r - x) + cos(theta) (y_r - y)
    e_theta =  wrap(theta_r - theta)

and the law::

    v     = v_r cos(e_theta) + k_x e_x
    omega = omega_r + v_r (k_y e_y + k_theta sin(e_theta))

Linearised about the reference at speed ``v_r`` the lateral error obeys
``s^2 + v_r k_theta s + v_r^2 k_y = 0`` (:class:`OuterGains`).  :class:`SlotPursuit` is a
simpler pursuit of each robot's moving formation slot, with a short-range push that lets robots
pass each other.  :func:`normalised_actions` turns ``(v, omega)`` into env actions.

Not here: the reference trajectories and the experiment (:mod:`experiments.tracking`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarm_env.config import RobotConfig, SwarmConfig
from swarm_env.env import SwarmEnv
from swarm_env.robots import RobotParams, robot_params

__all__ = ["OuterGains", "RefState", "SlotPursuit", "kanayama", "normalised_actions"]


@dataclass(frozen=True)
class RefState:
    """Reference pose and its feedforward velocities at some times (arrays or floats)."""

    x: Any
    """x position, m."""
    y: Any
    """y position, m."""
    theta: Any
    """Heading (direction of motion), rad."""
    v: Any
    """Forward speed, m/s."""
    omega: Any
    """Turn rate, rad/s."""


@dataclass(frozen=True)
class OuterGains:
    """Gains of the Kanayama tracking law.

    Linearised about the reference at speed ``v_r`` the lateral error obeys ``s^2 + v_r
    k_theta s + v_r^2 k_y = 0``: natural frequency ``v_r sqrt(k_y)``, damping ``k_theta / (2
    sqrt(k_y))``.  The defaults give 1 rad/s, critically damped, at 0.1 m/s; the along-track
    error decays at ``k_x``.
    """

    kx_per_s: float = 2.0
    """Along-track gain k_x, 1/s."""
    ky_per_m2: float = 100.0
    """Cross-track gain k_y, 1/m^2."""
    ktheta_per_m: float = 20.0
    """Heading gain k_theta, 1/m."""

    @property
    def label(self) -> str:
        """``kx,ky,ktheta`` as typed on the command line."""
        return f"{self.kx_per_s:g},{self.ky_per_m2:g},{self.ktheta_per_m:g}"


def kanayama(
    x_m: np.ndarray,
    y_m: np.ndarray,
    theta_rad: np.ndarray,
    pose: RefState,
    feedforward: RefState,
    gains: OuterGains,
) -> tuple[np.ndarray, np.ndarray]:
    """Kanayama's law: ``(v, omega)`` from the pose error in the robot frame.

    ``e_x, e_y`` = reference position minus robot position, rotated into the robot frame;
    ``e_theta`` = wrapped reference heading minus robot heading; ``v = v_r cos e_theta + k_x
    e_x``, ``omega = omega_r + v_r (k_y e_y + k_theta sin e_theta)``.  ``pose`` gives the
    reference position and heading, ``feedforward`` its ``v_r, omega_r`` (they may be taken at
    different times).  Unsaturated; the caller clips to the robot's limits.
    """
    dx = np.asarray(pose.x) - x_m
    dy = np.asarray(pose.y) - y_m
    c, s = np.cos(theta_rad), np.sin(theta_rad)
    ex = c * dx + s * dy
    ey = -s * dx + c * dy
    etheta = np.angle(np.exp(1j * (np.asarray(pose.theta) - theta_rad)))
    vr, wr = np.asarray(feedforward.v), np.asarray(feedforward.omega)
    v = vr * np.cos(etheta) + gains.kx_per_s * ex
    omega = wr + vr * (gains.ky_per_m2 * ey + gains.ktheta_per_m * np.sin(etheta))
    return v, omega


def normalised_actions(v_mps: np.ndarray, omega_radps: np.ndarray, robot: RobotConfig | RobotParams) -> np.ndarray:
    """(N, 2) float32 actions in [-1, 1] for commanded speeds (m/s) and turn rates (rad/s).

    ``robot``: the base robot (one ``max_speed_mps``, ``max_turn_rate_radps`` for all), or
    :func:`swarm_env.robot_params`' per-robot arrays ((N,) limits: each robot's own).
    """
    actions = np.stack(
        [np.asarray(v_mps) / robot.max_speed_mps, np.asarray(omega_radps) / robot.max_turn_rate_radps], axis=-1
    )
    return np.clip(actions, -1.0, 1.0).astype(np.float32).reshape(-1, 2)


class SlotPursuit:
    """Outer law per robot to its moving slot, on true positions (the formation fallback).

    Desired world velocity ``u = s' + k_p (s - p) + r`` (slot velocity by finite difference of
    the slots, ``k_p`` 0.5 1/s, ``|u|`` capped at 0.15 m/s); heading error ``alpha`` to ``u``;
    ``v = |u| cos(alpha)``, ``omega = k_alpha alpha`` (``k_alpha`` 2 1/s).  ``r`` keeps robots
    from jamming on the way from the random spawn: from every robot closer than ``clear_m``
    (0.2 m, less than the formation spacing, so it is 0 in formation), a push of ``k_r (1 -
    d / clear_m)`` m/s away from it, turned 45 degrees to the right so that two robots meeting
    head-on pass each other instead of pushing forever.

    Per robot (:func:`swarm_env.robot_params`, so a heterogeneous swarm is served too): ``|u|``
    is also capped at the robot's own ``max_speed_mps``, the actions are normalised by its own
    limits, and a pair's ``clear_m`` grows by ``r_i + r_j - 2 r_base`` (``r_base`` the base
    robot's radius; 0 between two base robots, so a homogeneous swarm is unchanged).
    """

    name = "pursuit"

    def __init__(
        self,
        config: SwarmConfig,
        k_p: float = 0.5,
        k_alpha: float = 2.0,
        u_max: float = 0.15,
        k_r: float = 0.15,
        clear_m: float = 0.2,
    ) -> None:
        self.robot = config.robot
        self.params = robot_params(config)
        radius_m = self.params.radius_m
        # A pair's clearance grows with its bodies beyond two base robots' (0 with one type).
        self._clear_excess_m = radius_m[:, None] + radius_m[None, :] - 2.0 * (0.5 * config.robot.diameter_m)
        self._u_max_mps = np.minimum(u_max, self.params.max_speed_mps)
        self.dt_s = config.physics.dt_s
        self.k_p, self.k_alpha, self.u_max = k_p, k_alpha, u_max
        self.k_r, self.clear_m = k_r, clear_m
        self._previous: np.ndarray | None = None

    def reset(self) -> None:
        self._previous = None

    def act(self, env: SwarmEnv) -> np.ndarray:
        slots = env.slots_m
        velocity = np.zeros_like(slots) if self._previous is None else (slots - self._previous) / self.dt_s
        self._previous = slots
        positions = env.positions_m
        u = velocity + self.k_p * (slots - positions) + self._repulsion(positions)
        norm = np.linalg.norm(u, axis=1)
        u = u * np.minimum(1.0, self._u_max_mps / np.maximum(norm, 1e-12))[:, None]
        heading = env.headings_rad
        alpha = np.angle(np.exp(1j * (np.arctan2(u[:, 1], u[:, 0]) - heading)))
        v = np.linalg.norm(u, axis=1) * np.cos(alpha)
        return normalised_actions(v, self.k_alpha * alpha, self.params)

    def _repulsion(self, positions: np.ndarray) -> np.ndarray:
        away = positions[:, None, :] - positions[None, :, :]  # (N, N, 2): from j to i
        distance = np.linalg.norm(away, axis=2)
        np.fill_diagonal(distance, np.inf)
        clear_m = self.clear_m + self._clear_excess_m
        weight = self.k_r * np.clip(1.0 - distance / clear_m, 0.0, None) / np.maximum(distance, 1e-9)
        push = (weight[:, :, None] * away).sum(axis=1)
        c = s = math.sqrt(0.5)  # rotate by -45 degrees: keep to the right
        return np.stack([c * push[:, 0] + s * push[:, 1], -s * push[:, 0] + c * push[:, 1]], axis=1)
