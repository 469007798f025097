"""Episodes of the tracking experiment: their configs, one run of each kind, and its score.

:func:`run_single` runs one robot with the Kanayama outer law (:func:`baselines.tracking.kanayama`)
on its true pose along a reference (:mod:`experiments.tracking.references`);
:func:`run_formation` runs the ``moving_four_nodes_10`` formation with the paper's controller (or
:class:`~baselines.tracking.SlotPursuit`).  Both return the scores of the tracking error after
the settling window: ``error_m`` (RMS), ``error_pct`` (RMS / L), ``max_error_pct``, and for a
single robot ``contour_pct`` and, where the RLS runs, ``estimate_ratio``.  :class:`Settings` holds
the episode lengths and windows shared by every cell of the grid.

Not here: the grid of cells and its aggregation (:mod:`experiments.tracking.grid`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from baselines import REGISTRY, make_controller
from baselines.potential_field import BeaconVelocityEstimator
from baselines.tracking import OuterGains, SlotPursuit, kanayama, normalised_actions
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

from ..policies import make_policy
from .references import FORMATION_PATH_RADIUS_M, REFERENCES

__all__ = [
    "DEFAULT_GAINS",
    "ESTIMATES",
    "FORMATION_SCENARIO",
    "OracleSlotVelocity",
    "SOFT_GAINS",
    "Settings",
    "formation_config",
    "resolve_formation_controller",
    "run_formation",
    "run_single",
    "scripted_name",
    "single_robot_config",
]

FORMATION_SCENARIO = "moving_four_nodes_10"
"""The preset of the formation episodes."""
DEFAULT_GAINS = OuterGains()
"""Outer law of the main grid: 1 rad/s lateral bandwidth at 0.1 m/s, critically damped."""
SOFT_GAINS = OuterGains(kx_per_s=1.0, ky_per_m2=25.0, ktheta_per_m=10.0)
"""Softer outer law of the sensitivity rows: 0.5 rad/s at 0.1 m/s, critically damped."""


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
    inactive_mode: str | None = None,
    static_beacons: bool = False,
    rls_rate: RlsRate = RlsRate.CONTROL,
) -> SwarmConfig:
    """The ``moving_four_nodes_10`` preset in the given motion model (sensors as in the preset).

    ``activation`` overrides the preset's schedule (``alternating``) and ``inactive_mode`` its
    ``inactive_mode`` (``scale``) when given.  ``static_beacons`` keeps every beacon at its
    start point (the same formation and spawn, nothing to track): the error floor of the
    controller in the same window.
    """
    base = scenario_config(FORMATION_SCENARIO)
    if static_beacons:
        nodes = tuple(dataclasses.replace(n, waypoints_m=(), beacon_speed_mps=0.0) for n in base.formation.nodes)
        base = dataclasses.replace(base, formation=dataclasses.replace(base.formation, nodes=nodes))
    extra: dict[str, Any] = {} if activation is None else {"activation": activation}
    if inactive_mode is not None:
        extra["inactive_mode"] = inactive_mode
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


class OracleSlotVelocity(BeaconVelocityEstimator):
    """The error budget's ideal slot-velocity estimator: returns ``truth_mps`` ((N, 2) world
    frame, m/s), which the episode loop sets from the env's true slots before every step.  An
    ablation only: no robot senses this."""

    def __init__(self, n_robots: int) -> None:
        super().__init__(alpha=1.0, beta=0.0, gate_m=math.inf, reacquire_steps=1, dt_s=1.0, max_mps=math.inf)
        self.truth_mps = np.zeros((n_robots, 2))

    def update(self, s: Any, displacement_m: np.ndarray) -> np.ndarray:
        self.velocity_world_mps = np.array(self.truth_mps, dtype=np.float64)
        return self.velocity_world_mps.copy()


def _slot_errors_sq(env: SwarmEnv, obs: np.ndarray, filtered_world_m: np.ndarray) -> tuple[float, float]:
    """Mean squared error, m^2, over the robots that sense their beacon, of the observation's
    slot vector (``slot_body_*``, body frame) and of a controller's filtered one (robot to slot,
    world frame), against the true vector; nan when no robot senses its beacon."""
    layout = env.obs_layout
    valid = np.asarray(layout.get(obs, "beacon_valid"), dtype=np.float64) > 0.5
    if not np.any(valid):
        return math.nan, math.nan
    true_world = env.slots_m - env.positions_m
    c, s = np.cos(env.headings_rad), np.sin(env.headings_rad)
    true_body = np.stack([c * true_world[:, 0] + s * true_world[:, 1], -s * true_world[:, 0] + c * true_world[:, 1]], axis=1)
    sensed_body = np.stack([layout.get(obs, "slot_body_x_m"), layout.get(obs, "slot_body_y_m")], axis=1)
    sensed = np.sum((sensed_body - true_body) ** 2, axis=1)[valid]
    filtered = np.sum((filtered_world_m - true_world) ** 2, axis=1)[valid]
    return float(np.mean(sensed)), float(np.mean(filtered))


def resolve_formation_controller(requested: str) -> str:
    """The formation controller actually used: ``pursuit``, or a scripted controller's spec
    (``potential-field``, ``potential-field@tuned``, ``NAME[FIELD=VALUE,...]``) if its controller is
    registered, else ``pursuit``."""
    if requested == "pursuit":
        return "pursuit"
    return requested if scripted_name(requested) in REGISTRY else "pursuit"


def scripted_name(spec: str) -> str:
    """The controller name of a scripted spec: the text before any ``@`` preset or ``[`` gains."""
    return spec.split("[", 1)[0].split("@", 1)[0]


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
    inactive_mode: str | None = None,
    feedforward_gain: float | None = None,
    static_beacons: bool = False,
    config_overrides: dict[str, Any] | None = None,
    oracle_feedforward: bool = False,
    record: bool = False,
) -> dict[str, Any]:
    """One episode of the moving formation; scores of :func:`swarm_env.metrics.formation_tracking_error_series`.

    ``controller`` (default ``settings.formation_controller``), ``activation`` and
    ``inactive_mode`` (default: the preset's) select the variant; ``feedforward_gain`` (default:
    the controller's) replaces the scripted controller's ``feedforward_gain`` (0: without the
    slot-velocity feed-forward, the controller as it was before it); ``static_beacons`` see
    :func:`formation_config`.  ``config_overrides`` are flat config fields applied on top (for
    the error budget's ablations, e.g. ``noise=False``, ``inactive_command_scale=1.0``).
    ``oracle_feedforward`` (an ablation, not a controller) feeds a controller that has a
    slot-velocity estimator (``beacon_velocity``) the true slot velocity instead of its estimate
    (:class:`OracleSlotVelocity`).  The scripted controller is reset with ``(n_robots, seed)``,
    as the episode recorder resets it (:mod:`swarm_env.episodes`).  For such a controller the
    result also holds ``slot_velocity_error_mps``: the mean over the robots and the steps after
    the settling window of the norm of (estimated - true) slot velocity; for one with a slot
    tracker (``tracker``) ``sensed_slot_error_m`` and ``filtered_slot_error_m``: the RMS error
    of the observed slot vector and of the tracker's filtered one over the same steps and the
    robots that sense their beacon (:func:`_slot_errors_sq`).  With ``record``:
    ``time_s`` (T+1,) and ``error_m_t`` (T+1,).
    """
    config = formation_config(
        dynamics=dynamics,
        low_level=low_level,
        uncertainty=uncertainty,
        disturbance=disturbance,
        duration_s=settings.formation_duration_s,
        activation=activation,
        inactive_mode=inactive_mode,
        static_beacons=static_beacons,
        rls_rate=settings.rls_rate,
    )
    if config_overrides:
        config = config.with_overrides(**config_overrides)
    env = SwarmEnv(config)
    name = resolve_formation_controller(controller or settings.formation_controller)
    agents = env.possible_agents
    obs, _ = env.reset(seed=seed)
    if name == "pursuit":
        pursuit = SlotPursuit(config)
        pursuit.reset()
        policy: Callable[[dict[str, np.ndarray]], np.ndarray] = lambda _obs: pursuit.act(env)  # noqa: E731
    else:
        controller = make_controller(name, env.obs_layout, config) if name in REGISTRY else make_policy(name, env)
        gains = getattr(controller, "gains", None)
        if feedforward_gain is not None:
            if not hasattr(gains, "feedforward_gain"):
                raise ValueError(f"controller {name!r} has no feedforward_gain")
            controller = type(controller)(env.obs_layout, config, dataclasses.replace(gains, feedforward_gain=feedforward_gain))
            gains = controller.gains
        used_gain = getattr(gains, "feedforward_gain", None)
        if oracle_feedforward:
            if not isinstance(getattr(controller, "beacon_velocity", None), BeaconVelocityEstimator):
                raise ValueError(f"oracle_feedforward: controller {name!r} has no slot-velocity estimator")
            controller.beacon_velocity = OracleSlotVelocity(config.n_robots)
        controller.reset(config.n_robots, seed)
        policy = lambda o: controller.act(np.stack([o[a] for a in agents]))  # noqa: E731
    estimator = None if name == "pursuit" else getattr(controller, "beacon_velocity", None)
    dt = config.physics.dt_s
    tracker = None if name == "pursuit" else getattr(controller, "tracker", None)
    positions, slots = [env.positions_m], [env.slots_m]
    velocity_error: list[float] = []
    sensed_slot_sq: list[float] = []
    filtered_slot_sq: list[float] = []
    while env.agents:
        # The true slot velocity over the last step (a backward difference: the oracle is one
        # step late at the 12-gon's corners, 3 mm/s for one period).
        truth = (slots[-1] - slots[-2]) / dt if len(slots) > 1 else np.zeros_like(slots[-1])
        if isinstance(estimator, OracleSlotVelocity):
            estimator.truth_mps = truth
        actions = np.asarray(policy(obs))
        if isinstance(estimator, BeaconVelocityEstimator):
            miss = estimator.velocity_world_mps - truth
            velocity_error.append(float(np.mean(np.hypot(miss[:, 0], miss[:, 1]))))
        if tracker is not None:
            sensed, filtered = _slot_errors_sq(env, np.stack([obs[a] for a in agents]), tracker.slot_world_m)
            sensed_slot_sq.append(sensed)
            filtered_slot_sq.append(filtered)
        obs, *_ = env.step(dict(zip(agents, actions)))
        positions.append(env.positions_m)
        slots.append(env.slots_m)
    env.close()
    error_t = metrics.formation_tracking_error_series(np.asarray(positions), np.asarray(slots))
    result = _score(error_t, FORMATION_PATH_RADIUS_M, dt, settings.formation_settle_s)
    first = int(math.ceil(settings.formation_settle_s / dt - 1e-9))  # entry k: the step at time k dt
    if velocity_error:
        result["slot_velocity_error_mps"] = float(np.mean(velocity_error[first:]))
    if sensed_slot_sq:
        result["sensed_slot_error_m"] = float(np.sqrt(np.nanmean(sensed_slot_sq[first:])))
        result["filtered_slot_error_m"] = float(np.sqrt(np.nanmean(filtered_slot_sq[first:])))
    result["controller"] = name
    result["activation"] = config.activation.activation.value
    result["inactive_mode"] = config.activation.inactive_mode.value
    result["feedforward_gain"] = None if name == "pursuit" else used_gain
    result["beacons"] = "static" if static_beacons else "moving"
    result["oracle_feedforward"] = oracle_feedforward
    result["config_overrides"] = dict(config_overrides or {})
    if record:
        result.update(time_s=np.arange(error_t.size) * config.physics.dt_s, error_m_t=error_t)
    return result
