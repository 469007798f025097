"""Actuation: normalised actions to robot commands, and the motion models that carry them out.

An action is ``Box(-1, 1, (2,))`` per robot: (forward speed, turn rate) as fractions of the
robot's limits.  Out-of-box actions are clipped (PettingZoo / Gymnasium convention).  Robots of
inactive nodes follow ``inactive_mode`` (:func:`inactive_commands`): ``scale`` multiplies both
commands by ``inactive_command_scale``, ``hold`` stands still (backing away from a robot sensed
too close in front), ``turn_only`` only turns, at the scaled turn rate.  A robot whose battery is
empty (with ``battery_depletion``) gets zero commands.

With ``action_type="discrete"`` an action is instead one index per robot into the action table
(:func:`action_table`: K rows of (forward speed m/s, turn rate rad/s)); :func:`discrete_actions`
turns the indices into the normalised actions above by one lookup, and everything after it is the
continuous path unchanged.  :func:`nearest_entries` maps continuous actions to the nearest rows
(the ``+discrete`` policy suffix).  See docs/actions.md.

A *motion model* (one class per :class:`~swarm_env.config.Dynamics` member, behind
:class:`MotionModel`, as VMAS's ``dynamics/`` classes) turns the commands into what the world
applies at every physics substep: :class:`KinematicMotion` drives the control bodies at the
commanded velocities; :class:`DynamicMotion` runs each copy's low-level tracking controller
(``lowlevel.py``) and applies its force and torque together with the true plant's drag and the
disturbances (:class:`DynamicDrive`).  The engine has one substep loop for both.  Each model
drives either one :class:`~swarm_env.world.World` per copy (``substep``) or the one
:class:`~swarm_env.world.SharedWorld` holding every copy (``substep_shared``, the vector env's
``physics="shared"``), there with one read and one write of all rows per substep; the dynamic
model then runs one batched low-level controller per group of copies reset together, bit for
bit each copy's own (:class:`DynamicMotion`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .config import (
    ActivationConfig,
    ControlConfig,
    Dynamics,
    InactiveMode,
    PhysicsConfig,
    RlsRate,
    RobotConfig,
    SwarmConfig,
)
from .lowlevel import (
    Disturbance,
    PlantParameters,
    TrackingController,
    draw_true_parameters,
)
from .robots import RobotParams
from .world import BodyState, SharedWorld, World, WorldBatch


@dataclass(frozen=True)
class Commands:
    """What each robot is told to do this step."""

    normalised: np.ndarray
    """(N, 2) applied (speed, turn rate) as fractions of the limits, in [-1, 1]."""
    speed_mps: np.ndarray
    """(N,) commanded forward speed, m/s."""
    turn_rate_radps: np.ndarray
    """(N,) commanded turn rate, rad/s."""

    def rows(self, rows: slice) -> Commands:
        """The commands of robots ``rows`` (views)."""
        return Commands(self.normalised[rows], self.speed_mps[rows], self.turn_rate_radps[rows])

    def with_rows(self, rows: slice, part: Commands) -> Commands:
        """A copy with robots ``rows`` replaced by ``part``."""
        replaced = []
        for mine, theirs in zip(
            (self.normalised, self.speed_mps, self.turn_rate_radps),
            (part.normalised, part.speed_mps, part.turn_rate_radps),
        ):
            values = mine.copy()
            values[rows] = theirs
            replaced.append(values)
        return Commands(*replaced)


def commands_from_actions(
    actions: np.ndarray,
    robot: RobotParams,
    active_robot: np.ndarray,
    activation: ActivationConfig,
    backing_off: np.ndarray | None = None,
    stopped: np.ndarray | None = None,
) -> Commands:
    """Clip the (N, 2) actions, apply the inactive mode, stop the ``stopped`` robots (N,) bool,
    map to each robot's SI limits (``robot``: the N robots' parameters, one row per action).
    ``backing_off`` (N,) bool marks the robots that the ``hold`` mode backs away
    (:func:`hold_backing_off`)."""
    normalised = np.minimum(np.maximum(actions, -1.0), 1.0)  # np.clip, without its call overhead
    normalised = inactive_commands(normalised, active_robot, activation, backing_off)
    if stopped is not None:
        normalised = normalised * ~stopped[:, None]
    return Commands(
        normalised=normalised,
        speed_mps=normalised[:, 0] * robot.max_speed_mps,
        turn_rate_radps=normalised[:, 1] * robot.max_turn_rate_radps,
    )


DEFAULT_SPEED_FRACTIONS = (0.0, 0.5, 1.0)
"""Forward speeds of the default action table, fractions of ``max_speed_mps`` (0.5: the paper
controller's 0.10 m/s cruise)."""
DEFAULT_TURN_FRACTIONS = (-0.6, -0.2, 0.0, 0.2, 0.6)
"""Turn rates of the default action table, fractions of ``max_turn_rate_radps``: of five 15-row
grids the one that cost the potential-field controller least on tuning seeds 1000-1099
(docs/actions.md)."""


def default_action_fractions() -> np.ndarray:
    """(15, 2) the default table as fractions of the limits: every speed of
    :data:`DEFAULT_SPEED_FRACTIONS` with every turn of :data:`DEFAULT_TURN_FRACTIONS`, speed
    major; row 2 is stop (0, 0)."""
    speed, turn = np.meshgrid(DEFAULT_SPEED_FRACTIONS, DEFAULT_TURN_FRACTIONS, indexing="ij")
    return np.stack([speed.reshape(-1), turn.reshape(-1)], axis=1)


def action_table(config: SwarmConfig) -> np.ndarray:
    """(K, 2) float64 the discrete actions' commands: row k is (forward speed m/s, turn rate
    rad/s) of index k, ``config.control.action_table`` or, when that is empty, the default table
    (:func:`default_action_fractions` times ``config.robot``'s limits).  Read without an env."""
    rows = config.control.action_table
    if rows:
        return np.array(rows, dtype=np.float64).reshape(-1, 2)
    limits = np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])
    return default_action_fractions() * limits


def discrete_actions(indices: np.ndarray, table: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """(R, 2) normalised actions of (R,) validated indices into the (K, 2) SI ``table``, over each
    robot's (R, 2) or shared (2,) limits (max speed m/s, max turn rate rad/s): one lookup; a row
    beyond a slower robot's limits is clipped by :func:`commands_from_actions` as any action is."""
    return table[indices] / limits


def nearest_entries(actions: np.ndarray, table: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """(R,) intp index of the row of the (K, 2) SI ``table`` nearest to each of the (R, 2)
    normalised ``actions`` (clipped to [-1, 1] first, as the env does), distance measured in
    fractions of the (2,) ``limits`` (m/s and rad/s would weigh the turn 18 times the speed);
    ties go to the lower index."""
    clipped = np.minimum(np.maximum(np.asarray(actions, dtype=np.float64), -1.0), 1.0)
    gap = clipped[:, None, :] - (table / limits)[None, :, :]
    return np.argmin(np.einsum("rkj,rkj->rk", gap, gap), axis=1)


def inactive_commands(
    normalised: np.ndarray, active_robot: np.ndarray, activation: ActivationConfig, backing_off: np.ndarray | None
) -> np.ndarray:
    """The (N, 2) clipped commands after the inactive mode (active robots keep theirs).

    - ``scale``: both commands times ``inactive_command_scale`` (the paper's Fig. 4 "smaller
      adjustments", with a factor of our choosing);
    - ``hold``: speed and turn 0 (the paper's Fig. 3, "retaining their positions"), except a
      robot marked ``backing_off``, which reverses at ``inactive_command_scale`` of full speed;
    - ``turn_only``: no forward speed, the turn times ``inactive_command_scale``.
    """
    scale = activation.inactive_command_scale
    mode = activation.inactive_mode
    if mode is InactiveMode.SCALE:
        return normalised * np.where(active_robot, 1.0, scale)[:, None]
    inactive = ~active_robot
    result = normalised.copy()
    if mode is InactiveMode.TURN_ONLY:
        result[inactive, 0] = 0.0
        result[inactive, 1] *= scale
        return result
    result[inactive] = 0.0
    if backing_off is not None:
        result[inactive & backing_off, 0] = -scale
    return result


def hold_backing_off(
    nbr_range_m: np.ndarray, nbr_bearing_rad: np.ndarray, nbr_valid: np.ndarray, clearance_m: float
) -> np.ndarray:
    """(N,) bool: the nearest sensed neighbour is closer than ``clearance_m`` and in front
    (|bearing| < 90 degrees), from the (N, K) readings; the ``hold`` mode backs such robots away."""
    ranges = np.where(nbr_valid, nbr_range_m, np.inf)  # K >= 1 (n_neighbours is positive)
    nearest = np.argmin(ranges, axis=1)[:, None]
    close = np.take_along_axis(ranges, nearest, axis=1)[:, 0] < clearance_m
    return close & (np.cos(np.take_along_axis(nbr_bearing_rad, nearest, axis=1)[:, 0]) > 0.0)


class DynamicDrive:
    """The dynamic motion model's drive: low-level tracking control, true plant, disturbances.

    Each physics substep turns the commanded (v, omega) into a forward force and a torque with
    the :class:`~swarm_env.lowlevel.TrackingController` (eq. 14), then adds what the controller
    does not know: the true robots' drag (parameters drawn per episode as nominal x U[1 - u,
    1 + u]) and external disturbances up to ``disturbance_frac`` of the control input.
    """

    def __init__(self, control: ControlConfig, robot: RobotConfig, n_robots: int, physics: PhysicsConfig,
                 robots: RobotParams | None = None) -> None:
        """``robots``: each robot's nominal model (default ``robot``'s for all)."""
        self._control = control
        self._robot = robot
        self._robots = robots
        self._n = n_robots
        # Built here so that a substep too long for the low-level gains fails at construction.
        self.tracker = make_tracker(control, robot, n_robots, physics, robots)
        self.plant = PlantParameters.nominal(robot, control, n_robots, robots)
        self._disturbance: Disturbance | None = None
        self._noise_rng: np.random.Generator | None = None
        """The generator the disturbance draws its per-call noise from (the episode's ``rng``)."""

    def reset(self, rng: np.random.Generator) -> PlantParameters:
        """Draw this episode's true parameters and disturbances; returns the parameters."""
        self.tracker.reset()
        self.plant = draw_true_parameters(
            self._robot, self._n, self._control.param_uncertainty, rng, control=self._control, robots=self._robots
        )
        self._disturbance = Disturbance.from_config(self._control, self._robot, self._n, rng, self._robots)
        self._noise_rng = rng
        return self.plant

    def wrench(self, commands: Commands, body: BodyState, time_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(N,) force along the heading (N) and (N,) torque (N m) acting on each robot body."""
        assert self._disturbance is not None, "reset() first"
        forward_speed = body.forward_speed_mps
        turn_rate = body.turn_rates_radps
        force, torque = self.tracker(commands.speed_mps, commands.turn_rate_radps, forward_speed, turn_rate)
        disturbance = self._disturbance(time_s)
        force = force + disturbance[:, 0] - self.plant.linear_drag_nspm * forward_speed
        torque = torque + disturbance[:, 1] - self.plant.angular_drag_nmsprad * turn_rate
        return force, torque


def make_tracker(control: ControlConfig, robot: RobotConfig, n_robots: int, physics: PhysicsConfig,
                 robots: RobotParams | None = None) -> TrackingController:
    """The low-level tracking controller of ``n_robots`` robots, called once per physics substep
    (``robots``: each robot's nominal model, default ``robot``'s)."""
    return TrackingController(
        control,
        robot,
        n_robots,
        physics.substep_s,
        rls_decimation=physics.substeps if control.rls_rate is RlsRate.CONTROL else 1,
        robots=robots,
    )


@dataclass
class _TrackerGroup:
    """Copies whose episodes began in one reset call, sharing one batched tracking controller.

    Copies reset together get the same sequence of controller calls from then on, so one
    controller over their rows computes, element by element, what each copy's own would (its
    arithmetic is elementwise over robots).  A copy reset again leaves the group (``live``
    False): its rows are still computed, with whatever they are fed, and ignored.
    """

    copies: np.ndarray
    """(K,) the copies, in order."""
    rows: np.ndarray
    """(K N,) their global rows."""
    live: np.ndarray
    """(K,) bool: the copy is still in the episode it began with the group."""
    tracker: TrackingController
    linear_drag_nspm: np.ndarray
    """(K N,) the copies' true linear drag, N s/m."""
    angular_drag_nmsprad: np.ndarray
    """(K N,) the copies' true angular drag, N m s/rad."""
    disturbances: _StackedDisturbances
    """The copies' disturbances, stacked."""


@dataclass
class _StackedDisturbances:
    """The :class:`~swarm_env.lowlevel.Disturbance` of K copies as (K N, 2) arrays: the same
    formula, ``bias + A_s sin(2 pi f t + phase) + noise``, with each copy's noise drawn from its
    own generator in copy order, so every copy gets the numbers its own disturbance would give."""

    bias: np.ndarray
    sine_amplitude: np.ndarray
    angular_frequency_radps: np.ndarray
    phase_rad: np.ndarray
    noise_amplitude: np.ndarray
    noise_rngs: list[np.random.Generator]

    @classmethod
    def of(cls, drives: Sequence[DynamicDrive]) -> _StackedDisturbances:
        parts = [drive._disturbance for drive in drives]
        assert all(part is not None for part in parts), "reset() the drives first"

        def stacked(name: str) -> np.ndarray:
            return np.concatenate([getattr(part, name) for part in parts])

        return cls(
            bias=stacked("bias"),
            sine_amplitude=stacked("sine_amplitude"),
            angular_frequency_radps=2.0 * math.pi * stacked("frequency_hz"),  # as Disturbance computes it
            phase_rad=stacked("phase_rad"),
            noise_amplitude=stacked("noise_amplitude"),
            noise_rngs=[drive._noise_rng for drive in drives],
        )

    def __call__(self, time_s: float, live_rows: np.ndarray | None, live_copies: np.ndarray | None,
                 n_robots: int) -> np.ndarray:
        """(rows, 2) disturbances at ``time_s`` of the live rows (None: all), drawing the live
        copies' noise."""
        rngs = self.noise_rngs if live_copies is None else [self.noise_rngs[k] for k in live_copies.tolist()]
        noise = np.concatenate([rng.uniform(-1.0, 1.0, size=(n_robots, 2)) for rng in rngs])

        def rows(values: np.ndarray) -> np.ndarray:
            return values if live_rows is None else values[live_rows]

        angle = rows(self.angular_frequency_radps) * time_s + rows(self.phase_rad)
        sine = rows(self.sine_amplitude) * np.sin(angle)
        return rows(self.bias) + sine + rows(self.noise_amplitude) * noise


# ----------------------------------------------------------------------------------------------
# Motion models: what a world applies at each substep
# ----------------------------------------------------------------------------------------------


class MotionModel(Protocol):
    """How the commands move the robots of M copies (one world per copy) through the substeps."""

    drives: tuple[DynamicDrive | None, ...]
    """Each copy's dynamic-model drive; None in the kinematic model."""

    def reset_copy(self, copy: int, rng: np.random.Generator) -> tuple[np.ndarray | None, np.ndarray | None]:
        """Start copy ``copy``'s episode; returns the robots' true (N,) masses and moments
        (None: the nominal ones)."""
        ...

    def substep(
        self, worlds: Sequence[World], commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        """Advance every world by one substep, number ``index`` of the current control period;
        ``rows`` are each copy's rows of ``commands``, ``step_count`` (M,) the steps done."""
        ...

    def start_shared(self, copies: list[int]) -> None:
        """Copies ``copies`` (each reset by :meth:`reset_copy`) start their episodes together in
        a shared world (``physics="shared"``)."""
        ...

    def substep_shared(
        self, world: SharedWorld, commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        """:meth:`substep` for the M copies held by one shared world (``physics="shared"``)."""
        ...


class KinematicMotion:
    """The control bodies follow the commanded unicycle velocities; contacts push back through
    the joints' bounded force (see :mod:`swarm_env.world`)."""

    def __init__(self, n_copies: int) -> None:
        self.drives: tuple[DynamicDrive | None, ...] = (None,) * n_copies
        self._batch = WorldBatch()
        """The worlds' substep arithmetic in one array (bit for bit each world's own)."""

    def reset_copy(self, copy: int, rng: np.random.Generator) -> tuple[None, None]:
        return None, None

    def start_shared(self, copies: list[int]) -> None:
        pass

    def substep(
        self, worlds: Sequence[World], commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        speed, turn = commands.speed_mps, commands.turn_rate_radps
        if len(worlds) == 1:  # no row slicing on the single env's hot path
            worlds[0].substep_kinematic(speed, turn)
            return
        self._batch.substep_kinematic(worlds, speed, turn)

    def substep_shared(
        self, world: SharedWorld, commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        world.substep_kinematic(commands.speed_mps, commands.turn_rate_radps)


class DynamicMotion:
    """Wheel forces from each copy's low-level tracking controller, the true plant's drag and
    the disturbances (:class:`DynamicDrive`), applied at every substep.

    With one world per copy each copy's drive runs on its own.  In a shared world
    (``substep_shared``) the copies reset in one call share one batched tracking controller
    (:class:`_TrackerGroup`), bit for bit what their own would compute; their plants and
    disturbances stay each copy's (``drives[m].plant``, its noise stream), but ``drives[m].tracker``
    is then not the one in use.  A group lives until its last copy is reset again, so copies
    whose episodes end at different steps fragment the groups, at worst towards one per copy
    (about the cost of the per-copy loop); copies that end together (a time limit) stay one.
    ``batch_trackers = False`` runs each copy's own tracker instead (the reference the groups are
    tested against).
    """

    def __init__(self, control: ControlConfig, robot: RobotConfig, n_robots: int, physics: PhysicsConfig,
                 n_copies: int, params: RobotParams | None = None) -> None:
        """``params``: every row's robot parameters, copy by copy (default ``robot``'s)."""
        self._params = params
        self.drives = tuple(
            DynamicDrive(control, robot, n_robots, physics,
                         None if params is None else params.rows(slice(k * n_robots, (k + 1) * n_robots)))
            for k in range(n_copies)
        )
        self._control, self._robot, self._physics = control, robot, physics
        self._n_robots = n_robots
        self._dt_s = physics.dt_s
        self._substep_s = physics.substep_s
        self.batch_trackers = True
        """Shared world: one tracker per group of copies reset together (False: one per copy)."""
        self._groups: list[_TrackerGroup] = []

    def reset_copy(self, copy: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        plant = self.drives[copy].reset(rng)
        return plant.mass_kg, plant.moment_kgm2

    def start_shared(self, copies: list[int]) -> None:
        started = np.asarray(copies, dtype=np.intp)
        for group in self._groups:
            group.live &= ~np.isin(group.copies, started)
        self._groups = [group for group in self._groups if group.live.any()]
        n = self._n_robots
        plants = [self.drives[copy].plant for copy in copies]
        self._groups.append(_TrackerGroup(
            copies=started,
            rows=(started[:, None] * n + np.arange(n)).reshape(-1),
            live=np.ones(len(copies), dtype=bool),
            tracker=make_tracker(self._control, self._robot, len(copies) * n, self._physics,
                                 None if self._params is None else self._params.rows(
                                     (started[:, None] * n + np.arange(n)).reshape(-1))),
            linear_drag_nspm=np.concatenate([p.linear_drag_nspm for p in plants]),
            angular_drag_nmsprad=np.concatenate([p.angular_drag_nmsprad for p in plants]),
            disturbances=_StackedDisturbances.of([self.drives[copy] for copy in copies]),
        ))

    def substep(
        self, worlds: Sequence[World], commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        for copy, (world, copy_rows) in enumerate(zip(worlds, rows)):
            body = world.read_state()
            time_s = step_count[copy] * self._dt_s + index * self._substep_s
            force, torque = self.drives[copy].wrench(commands.rows(copy_rows), body, time_s)
            world.substep_dynamic(force, torque, body)

    def substep_shared(
        self, world: SharedWorld, commands: Commands, rows: Sequence[slice], step_count: np.ndarray, index: int
    ) -> None:
        # One read and one write for all copies.
        body = world.read_state()
        force, torque = np.empty(body.turn_rates_radps.shape), np.empty(body.turn_rates_radps.shape)
        if not self.batch_trackers:
            for copy, copy_rows in enumerate(rows):
                time_s = step_count[copy] * self._dt_s + index * self._substep_s
                force[copy_rows], torque[copy_rows] = self.drives[copy].wrench(
                    commands.rows(copy_rows), body.rows(copy_rows), time_s
                )
            world.substep_dynamic(force, torque, body)
            return
        forward_speed, turn_rate = body.forward_speed_mps, body.turn_rates_radps
        n = self._n_robots
        for group in self._groups:
            group_rows = group.rows
            group_force, group_torque = group.tracker(
                commands.speed_mps[group_rows], commands.turn_rate_radps[group_rows],
                forward_speed[group_rows], turn_rate[group_rows],
            )
            all_live = bool(group.live.all())
            live_copies = None if all_live else np.flatnonzero(group.live)
            live = None if all_live else np.repeat(group.live, n)
            linear_drag, angular_drag = group.linear_drag_nspm, group.angular_drag_nmsprad
            if not all_live:
                group_rows, group_force, group_torque = group_rows[live], group_force[live], group_torque[live]
                linear_drag, angular_drag = linear_drag[live], angular_drag[live]
            # The copies of a group started together: one clock.
            first_live = group.copies[0] if all_live else group.copies[live_copies[0]]
            time_s = step_count[first_live] * self._dt_s + index * self._substep_s
            disturbance = group.disturbances(time_s, live, live_copies, n)
            v, w = forward_speed[group_rows], turn_rate[group_rows]
            force[group_rows] = group_force + disturbance[:, 0] - linear_drag * v
            torque[group_rows] = group_torque + disturbance[:, 1] - angular_drag * w
        world.substep_dynamic(force, torque, body)


def make_motion(control: ControlConfig, robot: RobotConfig, n_robots: int, physics: PhysicsConfig,
                n_copies: int, params: RobotParams | None = None) -> MotionModel:
    """The motion model ``control.dynamics`` names, for ``n_copies`` copies of ``n_robots``
    (``params``: every row's robot parameters, copy by copy; default ``robot``'s)."""
    if control.dynamics is Dynamics.DYNAMIC:
        return DynamicMotion(control, robot, n_robots, physics, n_copies, params)
    return KinematicMotion(n_copies)
