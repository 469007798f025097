"""``swarm-tracking``: trajectory tracking under parametric uncertainty and disturbances.

The paper (section 2.4, eqs. 12-15) claims that its adaptive low level (RLS estimates, a
Lyapunov adaptive gain and a sliding-mode term) keeps "tracking errors within 5 % of the
desired trajectory" under "parametric uncertainties of up to 20 %" and "external disturbances
with magnitudes up to 30 % of the control input".  This experiment measures that claim in the
dynamic motion model of the environment (``dynamics="dynamic"``: wheel forces, per-episode true
mass / inertia / drag drawn as nominal x U[1 - u, 1 + u], disturbances up to ``d`` x the
characteristic input; see :mod:`swarm_env.lowlevel`).

Usage::

    swarm-tracking --json tracking.json [--episodes 20] [--formation-episodes 10] [--workers 2]

Trajectories
------------
===============  ================================================================================
name             what is tracked
===============  ================================================================================
``circle``       one robot, circle of radius 0.5 m about the arena centre (1.6, 1.0), counter-
                 clockwise at 0.1 m/s (period 31.4 s), starting at its bottom point
``figure_eight`` one robot, lemniscate of Gerono ``x = c_x + A sin(w t)``, ``y = c_y + (A / 2)
                 sin(2 w t)`` with half-width A = 0.5 m and period 30 s (speed 0.07-0.15 m/s,
                 curvature up to 2 1/m at the lobe tips), starting at the crossing point
``formation``    the ``moving_four_nodes_10`` preset: 10 robots in 4 nodes whose beacons move at
                 0.03 m/s round a 12-gon of circumradius 0.35 m, driven by the paper's controller
                 ``baselines.REGISTRY["potential-field"]`` on the env's noisy observations (with
                 the preset's alternating activation); if that controller is not registered, by
                 :class:`SlotPursuit` on true positions (the JSON names the one used)
===============  ================================================================================

Single-robot runs are *low-level* experiments: an outer trajectory-tracking law -- Kanayama et
al. (1990), :func:`kanayama` -- reads the robot's **true** pose (``env.positions_m``,
``env.headings_rad``; no sensor noise) and turns the pose error into ``(v, omega)`` commands,
sent to the env as normalised actions; the low level under test tracks those commands with the
wheel forces.  The robot spawns within 2 cm of the reference's start point with a uniformly
random heading, so the first seconds are a transient (turning around, RLS and adaptive gain
converging), excluded by the settling window.

Error measure and characteristic length
---------------------------------------
Tracking error at sample ``k`` (time ``t_k = k dt``, after each env step): the distance between
the robot and the reference *point* at the same time, ``||p(t_k) - p_ref(t_k)||`` (time-indexed
tracking, so lag along the path counts).  For the formation: the mean over robots of the distance
to the own moving slot, :func:`swarm_env.metrics.formation_tracking_error_series` (= ``metrics.deviation_series`` on (T, N, 2)
slots).  Per episode the score is the RMS over the samples after the settling window, and

    ``error_pct = 100 x RMS / L``

with ``L`` the *characteristic length* of the trajectory: the half-width of the path a robot is
asked to follow -- the radius 0.5 m of the circle, the half-width A = 0.5 m of the figure-eight
(each lobe is 0.5 m wide), and the circumradius 0.35 m of the 12-gon every slot of the formation
moves on.  (The formation spacing, 0.30 m, would give values 0.35 / 0.30 = 1.17 times larger;
``error_m`` in the JSON holds the absolute figure for any other normalisation.)  Also reported:
``contour_pct`` (single robot: RMS distance to the nearest point of the path, i.e. the lag along
the path removed), ``max_error_pct`` (largest error after settling) and ``within_5pct`` (the
fraction of episodes whose ``error_pct`` is below 5).  ``ratio_to_nominal`` is the per-seed ratio
of a low level's RMS error to the nominal low level's on the same seed (same plant draw, same
disturbance, same start: seeds are paired over low levels and over the grid).

Grid: uncertainty u in {0, 0.1, 0.2} x disturbance d in {0, 0.15, 0.3} x low level in {nominal,
nominal+adaptive, adaptive}; seed ``--seed + k`` for episode k; 20 seeds per single-robot cell
and 10 per formation cell (a formation episode costs about 3.5 single-robot ones; 10 keep the
whole run near 1,000 CPU-seconds).  Episodes: single robot 40 s with the first 10 s left out
(30 s scored, one period of the figure-eight, 95 % of a circle lap); formation 60 s with the
first 30 s left out (the robots start scattered over the arena and the paper's controller with
alternating activation needs about 30 s to gather).  Extras (``--no-extras`` drops them):

- ``kinematic_rows``: every trajectory in the ideal kinematic motion model (the floor no low
  level can beat);
- ``sensitivity_rows``: the single-robot trajectories with a softer outer law
  (:data:`SOFT_GAINS`), kinematic and the three low levels at the worst cell u = 0.2, d = 0.3:
  how much of the result is owed to the outer loop;
- ``formation_variant_rows``: the same for the formation driven by the paper's controller with
  ``activation="simultaneous"``, and by :class:`SlotPursuit` (true positions, simultaneous):
  which part of the formation error is the low level's.

Every figure: mean and 95 % Student-t interval over seeds (:func:`swarm_env.metrics.mean_ci95`);
rows also hold the median and the per-seed values.  ``meta.provenance`` records the git commit
and hashes of the formation controller's sources.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import math
import shlex
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import metrics
from swarm_env.config import (
    ArenaConfig,
    FormationConfig,
    NodeSpec,
    RlsRate,
    RobotConfig,
    Shape,
    SwarmConfig,
)
from swarm_env.env import SwarmEnv
from swarm_env.lowlevel import PlantParameters
from swarm_env.scenarios import scenario_config

from .evaluate import provenance, to_json_text
from .evaluate import run_jobs as evaluate_run_jobs  # tracking's run_jobs wraps it

__all__ = [
    "DEFAULT_GAINS",
    "DISTURBANCES",
    "EXTRA_D",
    "EXTRA_U",
    "FORMATION_VARIANTS",
    "LOW_LEVELS",
    "REFERENCES",
    "SOFT_GAINS",
    "TRAJECTORIES",
    "UNCERTAINTIES",
    "CircleReference",
    "FigureEightReference",
    "Job",
    "OuterGains",
    "RefState",
    "Settings",
    "SlotPursuit",
    "aggregate",
    "build_jobs",
    "characteristic_length_m",
    "format_table",
    "formation_config",
    "kanayama",
    "main",
    "normalised_actions",
    "provenance",
    "run_experiment",
    "run_formation",
    "run_job",
    "run_jobs",
    "run_single",
    "single_robot_config",
    "to_json_text",
]

PROG = "swarm-tracking"
TRAJECTORIES = ("circle", "figure_eight", "formation")
LOW_LEVELS = ("nominal", "nominal+adaptive", "adaptive")
UNCERTAINTIES = (0.0, 0.1, 0.2)
DISTURBANCES = (0.0, 0.15, 0.3)
FORMATION_SCENARIO = "moving_four_nodes_10"
EXTRA_U, EXTRA_D = 0.2, 0.3
"""The one grid cell the extra rows (sensitivity, formation variants) repeat: the paper's worst case."""
FORMATION_VARIANTS = (("potential-field", "simultaneous"), ("pursuit", "simultaneous"))
"""Extra formation rows: the paper's controller without alternation, and pursuit on true positions."""
FORMATION_PATH_RADIUS_M = 0.35
"""Circumradius of the 12-gon each beacon (and so each slot) of the formation moves on, m."""
CLAIM_PCT = 5.0
"""The paper's bound on the tracking error, % of the trajectory."""


# ----------------------------------------------------------------------------------------------
# Reference trajectories
# ----------------------------------------------------------------------------------------------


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
class CircleReference:
    """Counter-clockwise circle at constant speed, starting at its bottom point heading +x."""

    centre_m: tuple[float, float] = (1.6, 1.0)
    """Centre, m."""
    radius_m: float = 0.5
    """Radius, m: the characteristic length."""
    speed_mps: float = 0.1
    """Speed along the circle, m/s."""

    name = "circle"

    @property
    def characteristic_length_m(self) -> float:
        """The radius, m."""
        return self.radius_m

    @property
    def period_s(self) -> float:
        """Time for one lap, s."""
        return 2.0 * math.pi * self.radius_m / self.speed_mps

    def state(self, t_s: Any) -> RefState:
        """Pose and feedforward at ``t_s`` (s; scalar or array)."""
        t = np.asarray(t_s, dtype=float)
        rate = self.speed_mps / self.radius_m
        angle = rate * t - math.pi / 2.0
        return RefState(
            x=self.centre_m[0] + self.radius_m * np.cos(angle),
            y=self.centre_m[1] + self.radius_m * np.sin(angle),
            theta=angle + math.pi / 2.0,
            v=np.full_like(t, self.speed_mps),
            omega=np.full_like(t, rate),
        )

    def path_distance(self, points_m: np.ndarray) -> np.ndarray:
        """(T,) distance of (T, 2) points to the circle, m (exact)."""
        radial = np.linalg.norm(np.asarray(points_m, float) - np.asarray(self.centre_m), axis=-1)
        return np.abs(radial - self.radius_m)


@dataclass(frozen=True)
class FigureEightReference:
    """Lemniscate of Gerono: ``x = c_x + A sin(w t)``, ``y = c_y + (A / 2) sin(2 w t)``.

    Starts at the crossing point heading 45 degrees; the right lobe is run clockwise, the left
    one counter-clockwise.  Speed ``A w sqrt(cos^2(w t) + cos^2(2 w t))`` (0.66 to 1.41 ``A w``),
    turn rate up to ``w`` at the lobe tips (curvature ``1 / A`` there).
    """

    centre_m: tuple[float, float] = (1.6, 1.0)
    """Crossing point, m."""
    half_width_m: float = 0.5
    """A: half the x extent of the figure, m (the characteristic length)."""
    period_s: float = 30.0
    """Time for the whole figure, s."""

    name = "figure_eight"

    @property
    def characteristic_length_m(self) -> float:
        """The half-width A, m."""
        return self.half_width_m

    def state(self, t_s: Any) -> RefState:
        """Pose and feedforward at ``t_s`` (s; scalar or array)."""
        t = np.asarray(t_s, dtype=float)
        a, w = self.half_width_m, 2.0 * math.pi / self.period_s
        u = w * t
        dx, dy = a * w * np.cos(u), a * w * np.cos(2.0 * u)
        ddx, ddy = -a * w * w * np.sin(u), -2.0 * a * w * w * np.sin(2.0 * u)
        speed_sq = dx * dx + dy * dy
        return RefState(
            x=self.centre_m[0] + a * np.sin(u),
            y=self.centre_m[1] + 0.5 * a * np.sin(2.0 * u),
            theta=np.arctan2(dy, dx),
            v=np.sqrt(speed_sq),
            omega=(dx * ddy - dy * ddx) / speed_sq,
        )

    def path_distance(self, points_m: np.ndarray) -> np.ndarray:
        """(T,) distance of (T, 2) points to the figure-eight, m (to 0.1 mm: dense samples)."""
        distance, _ = _path_tree(self).query(np.asarray(points_m, dtype=float))
        return np.asarray(distance, dtype=float)


@functools.lru_cache(maxsize=4)
def _path_tree(reference: FigureEightReference) -> Any:
    from scipy.spatial import cKDTree

    # ~3.1 m of path sampled every ~0.15 mm: the nearest sample is within 0.08 mm of the path
    t = np.linspace(0.0, reference.period_s, 20_000, endpoint=False)
    s = reference.state(t)
    return cKDTree(np.stack([s.x, s.y], axis=1))


REFERENCES: dict[str, CircleReference | FigureEightReference] = {
    "circle": CircleReference(),
    "figure_eight": FigureEightReference(),
}
"""The single-robot reference trajectories, by name."""


def characteristic_length_m(trajectory: str) -> float:
    """L of the trajectory (see the module docstring), m."""
    if trajectory == "formation":
        return FORMATION_PATH_RADIUS_M
    return REFERENCES[trajectory].characteristic_length_m


# ----------------------------------------------------------------------------------------------
# The outer tracking law (Kanayama et al. 1990)
# ----------------------------------------------------------------------------------------------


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


DEFAULT_GAINS = OuterGains()
"""Outer law of the main grid: 1 rad/s lateral bandwidth at 0.1 m/s, critically damped."""
SOFT_GAINS = OuterGains(kx_per_s=1.0, ky_per_m2=25.0, ktheta_per_m=10.0)
"""Softer outer law of the sensitivity rows: 0.5 rad/s at 0.1 m/s, critically damped."""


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


def normalised_actions(v_mps: np.ndarray, omega_radps: np.ndarray, robot: RobotConfig) -> np.ndarray:
    """(N, 2) float32 actions in [-1, 1] for commanded speeds and turn rates."""
    actions = np.stack(
        [np.asarray(v_mps) / robot.max_speed_mps, np.asarray(omega_radps) / robot.max_turn_rate_radps], axis=-1
    )
    return np.clip(actions, -1.0, 1.0).astype(np.float32).reshape(-1, 2)


# ----------------------------------------------------------------------------------------------
# Error measures
# ----------------------------------------------------------------------------------------------


# ----------------------------------------------------------------------------------------------
# Episodes
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Settings:
    """Episode lengths and settling windows (the same for every cell of the grid)."""

    duration_s: float = 40.0
    """Single-robot episode length, s (the figure-eight's period is 30 s, the circle's 31.4 s)."""
    settle_s: float = 10.0
    """Single-robot settling window excluded from the RMS, s."""
    formation_duration_s: float = 60.0
    """Formation episode length, s."""
    formation_settle_s: float = 30.0
    """Formation settling window (convergence from the random spawn), s."""
    formation_controller: str = "potential-field"
    """``potential-field`` (the paper's, if registered) or ``pursuit`` (:class:`SlotPursuit`)."""
    rls_rate: RlsRate = RlsRate.CONTROL
    """When the dynamic model's RLS estimates update (``ControlConfig.rls_rate``)."""


def single_robot_config(
    trajectory: str,
    *,
    dynamics: str = "dynamic",
    low_level: str = "adaptive",
    uncertainty: float = 0.0,
    disturbance: float = 0.0,
    duration_s: float = 40.0,
    rls_rate: RlsRate = RlsRate.CONTROL,
) -> SwarmConfig:
    """One robot in the 3.2 x 2.0 m arena, spawned within 2 cm of the reference's start point.

    The spawn box is one grid cell (diameter + clearance) wide, so the only randomness of the
    start is a +-2 cm jitter and the heading.  Ideal sensors (the outer law reads the true pose
    anyway), ``activation="simultaneous"`` (one node: always active).  The node's ghost sits at
    the trajectory's centre and plays no part.
    """
    reference = REFERENCES[trajectory]
    start = reference.state(0.0)
    x0, y0 = float(start.x), float(start.y)
    formation = FormationConfig()
    half = 0.5 * (RobotConfig().diameter_m + formation.spawn_clearance_m) + 0.005
    node = NodeSpec(beacon_xy_m=reference.centre_m, n_robots=1, shape=Shape.RING)
    base = SwarmConfig(
        scenario=f"tracking_{trajectory}",
        arena=ArenaConfig(width_m=3.2, height_m=2.0),
        formation=FormationConfig(nodes=(node,), spawn_region_m=(x0 - half, y0 - half, x0 + half, y0 + half)),
    )
    return base.with_overrides(
        dynamics=dynamics,
        low_level=_low_level_field(dynamics, low_level),
        param_uncertainty=uncertainty,
        disturbance_frac=disturbance,
        noise=False,
        activation="simultaneous",
        max_cycles=_steps(duration_s, base.physics.dt_s),
        rls_rate=rls_rate,
    )


def formation_config(
    *,
    dynamics: str = "dynamic",
    low_level: str = "adaptive",
    uncertainty: float = 0.0,
    disturbance: float = 0.0,
    duration_s: float = 60.0,
    activation: str | None = None,
    rls_rate: RlsRate = RlsRate.CONTROL,
) -> SwarmConfig:
    """The ``moving_four_nodes_10`` preset in the given motion model (sensors as in the preset).

    ``activation`` overrides the preset's schedule (``alternating``) when given.
    """
    base = scenario_config(FORMATION_SCENARIO)
    extra = {} if activation is None else {"activation": activation}
    return base.with_overrides(
        dynamics=dynamics,
        low_level=_low_level_field(dynamics, low_level),
        param_uncertainty=uncertainty,
        disturbance_frac=disturbance,
        max_cycles=_steps(duration_s, base.physics.dt_s),
        rls_rate=rls_rate,
        **extra,
    )


def _low_level_field(dynamics: str, low_level: str) -> str:
    # the kinematic model has no low level; its rows are labelled "kinematic"
    return "adaptive" if dynamics == "kinematic" else low_level


def _steps(duration_s: float, dt_s: float) -> int:
    steps = int(round(duration_s / dt_s))
    if steps < 1:
        raise ValueError(f"duration {duration_s} s is shorter than one control period ({dt_s} s)")
    return steps


def _score(error_t: np.ndarray, length_m: float, dt_s: float, settle_s: float) -> dict[str, float]:
    start = int(math.ceil(settle_s / dt_s - 1e-9))
    rms = metrics.rms_after(error_t, dt_s, settle_s)
    return {
        "error_m": rms,
        "error_pct": 100.0 * rms / length_m,
        "max_error_pct": 100.0 * float(np.max(error_t[start:])) / length_m,
    }


def run_single(
    trajectory: str,
    uncertainty: float,
    disturbance: float,
    low_level: str,
    seed: int,
    *,
    dynamics: str = "dynamic",
    gains: OuterGains = DEFAULT_GAINS,
    settings: Settings = Settings(),
    record: bool = False,
) -> dict[str, Any]:
    """One single-robot episode: the outer law on the true pose, the low level under test.

    At step k (time ``t_k``) the pose error is taken against the reference at ``t_k`` and the
    feedforward ``v_r, omega_r`` at the middle of the coming control period, ``t_k + dt / 2``.
    Returns the scores (``error_m``, ``error_pct``, ``contour_pct``, ``max_error_pct``), and with
    ``record`` the arrays ``time_s`` (T+1,), ``positions_m`` (T+1, 2), ``reference_m`` (T+1, 2),
    ``error_m_t`` (T+1,).
    """
    reference = REFERENCES[trajectory]
    config = single_robot_config(
        trajectory,
        dynamics=dynamics,
        low_level=low_level,
        uncertainty=uncertainty,
        disturbance=disturbance,
        duration_s=settings.duration_s,
        rls_rate=settings.rls_rate,
    )
    env = SwarmEnv(config)
    dt = config.physics.dt_s
    env.reset(seed=seed)
    agent = env.possible_agents[0]
    positions = [env.positions_m[0]]
    times = [env.time_s]
    while env.agents:
        t = env.time_s
        p = env.positions_m[0]
        v, omega = kanayama(
            p[0], p[1], env.headings_rad[0], reference.state(t), reference.state(t + 0.5 * dt), gains
        )
        env.step({agent: normalised_actions(v, omega, config.robot)[0]})
        positions.append(env.positions_m[0])
        times.append(env.time_s)
    env.close()
    positions_t = np.asarray(positions)
    time_t = np.asarray(times)
    ref = reference.state(time_t)
    reference_t = np.stack([ref.x, ref.y], axis=1)
    # N = 1: the deviation series is the distance to the reference point
    error_t = metrics.deviation_series(positions_t[:, None, :], reference_t[:, None, :])
    length = reference.characteristic_length_m
    result = _score(error_t, length, dt, settings.settle_s)
    contour = metrics.rms_after(reference.path_distance(positions_t), dt, settings.settle_s)
    result["contour_pct"] = 100.0 * contour / length
    drive = env.drive
    if drive is not None and drive.tracker.adaptive:
        result["estimate_ratio"] = _estimate_ratio(drive.tracker.theta_hat[0], drive.plant)
    if record:
        result.update(time_s=time_t, positions_m=positions_t, reference_m=reference_t, error_m_t=error_t)
    return result


ESTIMATES = ("mass", "linear_drag", "moment", "angular_drag")
"""The RLS estimates, in the order of :func:`_estimate_ratio`."""


def _estimate_ratio(theta_hat: np.ndarray, plant: PlantParameters) -> list[float]:
    """Final RLS estimate / truth of one robot's m, b_v, I, b_w (``theta_hat`` (2, 2), SI)."""
    truth = np.array(
        [[plant.mass_kg[0], plant.linear_drag_nspm[0]], [plant.moment_kgm2[0], plant.angular_drag_nmsprad[0]]]
    )
    return (theta_hat / truth).reshape(-1).tolist()


class SlotPursuit:
    """Outer law per robot to its moving slot, on true positions (the formation fallback).

    Desired world velocity ``u = s' + k_p (s - p) + r`` (slot velocity by finite difference of
    the slots, ``k_p`` 0.5 1/s, ``|u|`` capped at 0.15 m/s); heading error ``alpha`` to ``u``;
    ``v = |u| cos(alpha)``, ``omega = k_alpha alpha`` (``k_alpha`` 2 1/s).  ``r`` keeps robots
    from jamming on the way from the random spawn: from every robot closer than ``clear_m``
    (0.2 m, less than the formation spacing, so it is 0 in formation), a push of ``k_r (1 -
    d / clear_m)`` m/s away from it, turned 45 degrees to the right so that two robots meeting
    head-on pass each other instead of pushing forever.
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
        u = u * np.minimum(1.0, self.u_max / np.maximum(norm, 1e-12))[:, None]
        heading = env.headings_rad
        alpha = np.angle(np.exp(1j * (np.arctan2(u[:, 1], u[:, 0]) - heading)))
        v = np.linalg.norm(u, axis=1) * np.cos(alpha)
        return normalised_actions(v, self.k_alpha * alpha, self.robot)

    def _repulsion(self, positions: np.ndarray) -> np.ndarray:
        away = positions[:, None, :] - positions[None, :, :]  # (N, N, 2): from j to i
        distance = np.linalg.norm(away, axis=2)
        np.fill_diagonal(distance, np.inf)
        weight = self.k_r * np.clip(1.0 - distance / self.clear_m, 0.0, None) / np.maximum(distance, 1e-9)
        push = (weight[:, :, None] * away).sum(axis=1)
        c = s = math.sqrt(0.5)  # rotate by -45 degrees: keep to the right
        return np.stack([c * push[:, 0] + s * push[:, 1], -s * push[:, 0] + c * push[:, 1]], axis=1)


def resolve_formation_controller(requested: str) -> str:
    """The formation controller actually used: ``potential-field`` if registered, else ``pursuit``."""
    if requested == "pursuit":
        return "pursuit"
    try:
        from baselines import REGISTRY
    except ImportError:
        return "pursuit"
    return requested if requested in REGISTRY else "pursuit"


def run_formation(
    uncertainty: float,
    disturbance: float,
    low_level: str,
    seed: int,
    *,
    dynamics: str = "dynamic",
    settings: Settings = Settings(),
    controller: str | None = None,
    activation: str | None = None,
    record: bool = False,
) -> dict[str, Any]:
    """One episode of the moving formation; scores of :func:`swarm_env.metrics.formation_tracking_error_series`.

    ``controller`` (default ``settings.formation_controller``) and ``activation`` (default: the
    preset's) select the variant.  The scripted controller is reset with ``(n_robots, seed)``,
    as in ``training.rollout``.  With ``record``: ``time_s`` (T+1,) and ``error_m_t`` (T+1,).
    """
    config = formation_config(
        dynamics=dynamics,
        low_level=low_level,
        uncertainty=uncertainty,
        disturbance=disturbance,
        duration_s=settings.formation_duration_s,
        activation=activation,
        rls_rate=settings.rls_rate,
    )
    env = SwarmEnv(config)
    name = resolve_formation_controller(controller or settings.formation_controller)
    agents = env.possible_agents
    obs, _ = env.reset(seed=seed)
    if name == "pursuit":
        pursuit = SlotPursuit(config)
        pursuit.reset()
        policy: Callable[[dict[str, np.ndarray]], np.ndarray] = lambda _obs: pursuit.act(env)  # noqa: E731
    else:
        from baselines import make_controller

        controller = make_controller(name, env.obs_layout, config)
        controller.reset(config.n_robots, seed)
        policy = lambda o: controller.act(np.stack([o[a] for a in agents]))  # noqa: E731
    positions, slots = [env.positions_m], [env.slots_m]
    while env.agents:
        actions = np.asarray(policy(obs))
        obs, *_ = env.step(dict(zip(agents, actions)))
        positions.append(env.positions_m)
        slots.append(env.slots_m)
    env.close()
    error_t = metrics.formation_tracking_error_series(np.asarray(positions), np.asarray(slots))
    result = _score(error_t, FORMATION_PATH_RADIUS_M, config.physics.dt_s, settings.formation_settle_s)
    result["controller"] = name
    result["activation"] = config.activation.activation.value
    if record:
        result.update(time_s=np.arange(error_t.size) * config.physics.dt_s, error_m_t=error_t)
    return result


# ----------------------------------------------------------------------------------------------
# Jobs and the grid
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    """One episode of the experiment."""

    trajectory: str
    uncertainty: float
    disturbance: float
    low_level: str
    seed: int
    group: str = "rows"
    """Which table of the JSON the episode belongs to: rows, kinematic_rows, sensitivity_rows."""
    dynamics: str = "dynamic"
    gains: OuterGains = DEFAULT_GAINS
    settings: Settings = field(default_factory=Settings)
    controller: str | None = None
    """Formation only: ``potential-field`` or ``pursuit``; None = ``settings.formation_controller``."""
    activation: str | None = None
    """Formation only: activation schedule; None = the preset's (alternating)."""

    @property
    def cell(self) -> tuple:
        """The aggregation key: everything but the seed."""
        return (
            self.group, self.trajectory, self.uncertainty, self.disturbance, self.low_level, self.gains,
            self.controller, self.activation,
        )

    def with_low_level(self, low_level: str) -> Job:
        """The same job with another low level."""
        return dataclasses.replace(self, low_level=low_level)


def run_job(job: Job) -> dict[str, Any]:
    """Run one job (module level, so it pickles for worker processes); adds its CPU time."""
    start = time.process_time()
    if job.trajectory == "formation":
        result = run_formation(
            job.uncertainty,
            job.disturbance,
            job.low_level,
            job.seed,
            dynamics=job.dynamics,
            settings=job.settings,
            controller=job.controller,
            activation=job.activation,
        )
    else:
        result = run_single(
            job.trajectory,
            job.uncertainty,
            job.disturbance,
            job.low_level,
            job.seed,
            dynamics=job.dynamics,
            gains=job.gains,
            settings=job.settings,
        )
    result["cpu_s"] = time.process_time() - start
    return result


def _is_formation(job: Job) -> bool:
    return job.trajectory == "formation"


def run_jobs(jobs: Sequence[Job], workers: int = 1, *, progress: bool = False) -> list[dict[str, Any]]:
    """Results of :func:`run_job` in job order; ``workers > 1`` uses spawned processes.

    Every episode is a pure function of its job, so the results do not depend on ``workers``.
    Formation episodes (about 4x a single-robot one) are submitted first.
    """
    return evaluate_run_jobs(
        jobs, workers, progress=progress, desc=PROG, worker=run_job, submit_first=_is_formation
    )


def build_jobs(
    *,
    episodes: int = 20,
    formation_episodes: int = 10,
    seed: int = 0,
    trajectories: Sequence[str] = TRAJECTORIES,
    uncertainties: Sequence[float] = UNCERTAINTIES,
    disturbances: Sequence[float] = DISTURBANCES,
    low_levels: Sequence[str] = LOW_LEVELS,
    gains: OuterGains = DEFAULT_GAINS,
    settings: Settings = Settings(),
    extras: bool = True,
) -> list[Job]:
    """The grid (and the extras), seeds ``seed .. seed + episodes - 1`` in every cell."""
    jobs: list[Job] = []
    for trajectory in trajectories:
        if trajectory not in TRAJECTORIES:
            raise ValueError(f"unknown trajectory {trajectory!r}; valid: {', '.join(TRAJECTORIES)}")
        n = formation_episodes if trajectory == "formation" else episodes
        seeds = range(seed, seed + n)
        common = {"gains": gains, "settings": settings}
        for u in uncertainties:
            for d in disturbances:
                for ll in low_levels:
                    jobs += [Job(trajectory, float(u), float(d), ll, s, **common) for s in seeds]
        if not extras:
            continue
        jobs += [Job(trajectory, 0.0, 0.0, "kinematic", s, "kinematic_rows", "kinematic", **common) for s in seeds]
        if trajectory != "formation":
            group, variants = "sensitivity_rows", [{"gains": SOFT_GAINS, "settings": settings}]
        else:
            group = "formation_variant_rows"
            variants = [{**common, "controller": c, "activation": a} for c, a in FORMATION_VARIANTS]
        for variant in variants:
            jobs += [Job(trajectory, 0.0, 0.0, "kinematic", s, group, "kinematic", **variant) for s in seeds]
            for ll in low_levels:
                jobs += [Job(trajectory, EXTRA_U, EXTRA_D, ll, s, group, **variant) for s in seeds]
    return jobs


def _stat(values: Sequence[float]) -> dict[str, Any]:
    mean, low, high = metrics.mean_ci95(values)
    return {"mean": mean, "ci95": [low, high]}


def aggregate(jobs: Sequence[Job], results: Sequence[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """Rows per cell (mean and 95 % CI over seeds), grouped by the jobs' ``group``."""
    cells: dict[tuple, list[tuple[Job, dict[str, Any]]]] = {}
    for job, result in zip(jobs, results):
        cells.setdefault(job.cell, []).append((job, result))
    nominal_by_seed: dict[tuple, float] = {}
    for job, result in zip(jobs, results):
        if job.low_level == "nominal":
            nominal_by_seed[(job.cell, job.seed)] = result["error_m"]
    groups: dict[str, list[dict[str, Any]]] = {}
    for key, members in cells.items():
        job0 = members[0][0]
        errors = [r["error_pct"] for _, r in members]
        row: dict[str, Any] = {
            "trajectory": job0.trajectory,
            "uncertainty": job0.uncertainty,
            "disturbance": job0.disturbance,
            "low_level": job0.low_level,
            "error_pct": _stat(errors),
            "error_pct_median": float(np.median(errors)),
            "error_pct_per_seed": errors,
            "error_m": _stat([r["error_m"] for _, r in members]),
            "max_error_pct": _stat([r["max_error_pct"] for _, r in members]),
            "within_5pct": float(np.mean([e < CLAIM_PCT for e in errors])),
            "n_episodes": len(members),
            "seeds": [j.seed for j, _ in members],
            "dynamics": job0.dynamics,
        }
        if job0.trajectory == "formation":
            row["controller"] = members[0][1].get("controller")
            row["activation"] = members[0][1].get("activation")
        else:
            row["contour_pct"] = _stat([r["contour_pct"] for _, r in members])
            row["outer_gains"] = job0.gains.label
        if "estimate_ratio" in members[0][1]:
            final = np.array([r["estimate_ratio"] for _, r in members])
            row["estimate_ratio"] = {name: _stat(final[:, i]) for i, name in enumerate(ESTIMATES)}
        nominal_key = job0.with_low_level("nominal").cell
        ratios = [
            r["error_m"] / nominal_by_seed[(nominal_key, j.seed)]
            for j, r in members
            if (nominal_key, j.seed) in nominal_by_seed and nominal_by_seed[(nominal_key, j.seed)] > 0
        ]
        if job0.low_level not in ("nominal", "kinematic") and ratios:
            row["ratio_to_nominal"] = _stat(ratios)
        groups.setdefault(job0.group, []).append(row)
    return groups


def run_experiment(
    *,
    episodes: int = 20,
    formation_episodes: int = 10,
    seed: int = 0,
    workers: int = 1,
    trajectories: Sequence[str] = TRAJECTORIES,
    uncertainties: Sequence[float] = UNCERTAINTIES,
    disturbances: Sequence[float] = DISTURBANCES,
    low_levels: Sequence[str] = LOW_LEVELS,
    gains: OuterGains = DEFAULT_GAINS,
    settings: Settings = Settings(),
    extras: bool = True,
    progress: bool = False,
) -> dict[str, Any]:
    """Run the grid and return the JSON document (``rows``, extras, ``meta``)."""
    for name in low_levels:
        if name not in LOW_LEVELS:
            raise ValueError(f"unknown low level {name!r}; valid: {', '.join(LOW_LEVELS)}")
    if episodes < 1 or formation_episodes < 1:
        raise ValueError("episodes and formation_episodes must be >= 1")
    jobs = build_jobs(
        episodes=episodes,
        formation_episodes=formation_episodes,
        seed=seed,
        trajectories=trajectories,
        uncertainties=uncertainties,
        disturbances=disturbances,
        low_levels=low_levels,
        gains=gains,
        settings=settings,
        extras=extras,
    )
    source = provenance()
    start = time.perf_counter()
    results = run_jobs(jobs, workers, progress=progress)
    wall = time.perf_counter() - start
    groups = aggregate(jobs, results)
    document: dict[str, Any] = {"rows": groups.get("rows", [])}
    for name in ("kinematic_rows", "sensitivity_rows", "formation_variant_rows"):
        if name in groups:
            document[name] = groups[name]
    document["meta"] = {
        "error_definition": (
            "100 x RMS over samples after the settling window of the tracking error / L; "
            "single robot: distance to the reference point at the same time; formation: mean "
            "distance of the robots to their moving slots"
        ),
        "characteristic_length_m": {t: characteristic_length_m(t) for t in trajectories},
        "settings": dataclasses.asdict(settings),
        "formation_controller": resolve_formation_controller(settings.formation_controller)
        if "formation" in trajectories
        else None,
        "outer_law": "Kanayama et al. 1990 on the true pose",
        "outer_gains": dataclasses.asdict(gains),
        "soft_outer_gains": dataclasses.asdict(SOFT_GAINS),
        "references": {
            "circle": dataclasses.asdict(REFERENCES["circle"]),
            "figure_eight": dataclasses.asdict(REFERENCES["figure_eight"]),
        },
        "episodes": episodes,
        "formation_episodes": formation_episodes,
        "seed": seed,
        "workers": workers,
        "n_jobs": len(jobs),
        "wall_s": wall,
        "cpu_s": float(sum(r["cpu_s"] for r in results)),
        "cpu_s_by_group": {
            g: float(sum(r["cpu_s"] for j, r in zip(jobs, results) if j.group == g)) for g in groups
        },
        "provenance": source,
        "sources_changed_during_run": provenance()["source_sha256_16"] != source["source_sha256_16"],
    }
    return document


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------


def _cell(stat: dict[str, Any] | None) -> str:
    if stat is None or stat["mean"] is None or not math.isfinite(stat["mean"]):
        return "-"
    low, high = stat["ci95"]
    return f"{stat['mean']:.2f} [{low:.2f}, {high:.2f}]"


def format_table(rows: Sequence[dict[str, Any]], columns: Sequence[str] = LOW_LEVELS) -> str:
    """Error % (mean [95 % CI]) per trajectory, uncertainty and disturbance; low levels across."""
    by_key: dict[tuple, dict[str, dict[str, Any]]] = {}
    for row in rows:
        label = row["trajectory"]
        if row.get("controller"):
            label += f" ({row['controller']}, {row['activation']})"
        key = (label, row["uncertainty"], row["disturbance"])
        by_key.setdefault(key, {})[row["low_level"]] = row["error_pct"]
    present = [c for c in columns if any(c in v for v in by_key.values())]
    header = ["trajectory", "u", "d", *(f"{c} (%)" for c in present)]
    lines = [header]
    for (trajectory, u, d), stats in by_key.items():
        lines.append([trajectory, f"{u:g}", f"{d:g}", *(_cell(stats.get(c)) for c in present)])
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    out = ["  ".join(text.ljust(w) for text, w in zip(line, widths)).rstrip() for line in lines]
    out.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------
# CLI
# ----------------------------------------------------------------------------------------------


def _floats(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: expected comma-separated numbers") from exc
    if not values or any(not 0.0 <= v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError(f"{text!r}: expected numbers in [0, 1]")
    return values


def _names(valid: Sequence[str]) -> Callable[[str], list[str]]:
    def parse(text: str) -> list[str]:
        names = [v.strip() for v in text.split(",") if v.strip()]
        bad = [n for n in names if n not in valid]
        if not names or bad:
            raise argparse.ArgumentTypeError(f"{text!r}: valid names are {', '.join(valid)}")
        return names

    return parse


def _gains(text: str) -> OuterGains:
    try:
        kx, ky, kt = (float(v) for v in text.split(","))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KX,KY,KTHETA") from exc
    if min(kx, ky, kt) <= 0:
        raise argparse.ArgumentTypeError(f"{text!r}: gains must be > 0")
    return OuterGains(kx, ky, kt)


def _parser() -> argparse.ArgumentParser:
    d = Settings()
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Trajectory tracking under parametric uncertainty and disturbances (paper, "
        "section 2.4): RMS tracking error in %% of the trajectory's characteristic length for "
        "circle, figure_eight and the moving formation, over uncertainty x disturbance x low level.",
    )
    p.add_argument("--json", type=Path, help="write the results as JSON")
    p.add_argument("--episodes", type=int, default=20, help="seeds per single-robot cell (default 20)")
    p.add_argument("--formation-episodes", type=int, default=10, help="seeds per formation cell (default 10)")
    p.add_argument("--seed", type=int, default=0, help="episode k uses seed SEED + k in every cell (default 0)")
    p.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    p.add_argument("--trajectories", type=_names(TRAJECTORIES), default=list(TRAJECTORIES), help="comma-separated subset")
    p.add_argument("--uncertainties", type=_floats, default=list(UNCERTAINTIES), help="default 0,0.1,0.2")
    p.add_argument("--disturbances", type=_floats, default=list(DISTURBANCES), help="default 0,0.15,0.3")
    p.add_argument("--low-levels", type=_names(LOW_LEVELS), default=list(LOW_LEVELS), help="comma-separated subset")
    p.add_argument("--outer-gains", type=_gains, default=DEFAULT_GAINS, metavar="KX,KY,KTHETA",
                   help=f"Kanayama gains (default {DEFAULT_GAINS.label})")
    p.add_argument("--duration-s", type=float, default=d.duration_s, help=f"single-robot episode (default {d.duration_s:g} s)")
    p.add_argument("--settle-s", type=float, default=d.settle_s, help=f"single-robot settling window (default {d.settle_s:g} s)")
    p.add_argument("--formation-duration-s", type=float, default=d.formation_duration_s,
                   help=f"formation episode (default {d.formation_duration_s:g} s)")
    p.add_argument("--formation-settle-s", type=float, default=d.formation_settle_s,
                   help=f"formation settling window (default {d.formation_settle_s:g} s)")
    p.add_argument("--formation-controller", choices=["potential-field", "pursuit"], default=d.formation_controller,
                   help="potential-field (the paper's, falls back to pursuit if not registered) or pursuit")
    p.add_argument("--rls-rate", choices=[r.value for r in RlsRate], default=d.rls_rate.value,
                   help=f"when the RLS estimates update (default {d.rls_rate.value}: once per env step)")
    p.add_argument("--no-extras", action="store_true", help="skip the kinematic and soft-gain rows")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error(f"--workers {args.workers}: must be >= 1")
    if args.episodes < 1 or args.formation_episodes < 1:
        parser.error("--episodes and --formation-episodes must be >= 1")
    if not (0 <= args.settle_s < args.duration_s and 0 <= args.formation_settle_s < args.formation_duration_s):
        parser.error("each settling window must be >= 0 and shorter than its episode")
    if args.json is not None:
        try:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.touch()
        except OSError as exc:
            parser.error(f"cannot write {str(args.json)!r}: {exc}")
    settings = Settings(
        duration_s=args.duration_s,
        settle_s=args.settle_s,
        formation_duration_s=args.formation_duration_s,
        formation_settle_s=args.formation_settle_s,
        formation_controller=args.formation_controller,
        rls_rate=RlsRate(args.rls_rate),
    )
    document = run_experiment(
        episodes=args.episodes,
        formation_episodes=args.formation_episodes,
        seed=args.seed,
        workers=args.workers,
        trajectories=args.trajectories,
        uncertainties=args.uncertainties,
        disturbances=args.disturbances,
        low_levels=args.low_levels,
        gains=args.outer_gains,
        settings=settings,
        extras=not args.no_extras,
        progress=not args.no_progress,
    )
    argv_list = sys.argv[1:] if argv is None else list(argv)
    document["meta"]["command"] = shlex.join([PROG, *argv_list])
    print(format_table(document["rows"]))
    for name, title in (("kinematic_rows", "kinematic motion model (outer law alone)"),
                        ("sensitivity_rows", f"soft outer law {SOFT_GAINS.label}"),
                        ("formation_variant_rows", "formation variants")):
        if document.get(name):
            print(f"\n{title}:")
            print(format_table(document[name], columns=("kinematic", *LOW_LEVELS)))
    meta = document["meta"]
    print(f"\n{meta['n_jobs']} episodes, wall {meta['wall_s']:.0f} s, CPU {meta['cpu_s']:.0f} s, workers {meta['workers']}")
    if args.json is not None:
        args.json.write_text(to_json_text(document))
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
