"""The physical world: the only module that touches pymunk.

A fresh ``pymunk.Space`` is built per episode from the config.  Robots are dynamic discs.  In the
kinematic model each robot is dragged by a kinematic *control body* through a ``PivotJoint`` and
a ``GearJoint`` whose ``max_force`` is bounded (as in pymunk's ``examples/tank.py``): the
commanded velocity is tracked as long as the drive is strong enough, and contacts with walls,
obstacles and other robots push back physically.  Both joints have ``max_bias = 0`` so they only
match velocities and never yank a robot back to a drifted control body.  In the dynamic model
(``dynamics="dynamic"``) the world instead applies a forward force and a torque per robot, and
wheel friction removes lateral slip up to a friction limit.

Everything crosses the boundary as numpy arrays, through ``pymunk.batch`` (one call per
substep, not one per robot).  Metre units: ``collision_slop`` is set to a millimetre, not
pymunk's pixel-sized default, and the baseline (non-SIMD) solver is selected because the SIMD
solver gives different results.  Same inputs give bitwise-identical trajectories.

Command-to-motion latency.  ``Space.step(h)`` first moves every body with the velocity it had
*before* the step (``x += v h``, ``angle += omega h``), then finds contacts and solves the new
velocities from the commands.  Its raw state after a substep is therefore one substep behind the
command: the velocity the substep produced has not moved anything yet.  The world reports (and
steers with) the state *after* that pending move, which is exactly where the next step's first
act puts the body: from rest a constant command moves a robot ``v n h`` in n substeps, as
semi-implicit Euler does, instead of ``v (n - 1) h``.  The pymunk dynamics are unchanged; what
the prediction leaves out is the contact solver's position correction (``v_bias``, which pymunk
does not expose), so a robot in penetrating contact is reported up to that correction (a
fraction of the overlap) off.  ``PhysicsConfig.substep_lag = True`` reports the raw state (the
old behaviour).  See docs/lowlevel.md, "Command-to-motion latency".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pymunk
import pymunk.batch as pmb

from .config import ArenaConfig, Dynamics, ObstacleKind, PhysicsConfig, RobotConfig

ROBOT_COLLISION_TYPE = 1
STATIC_COLLISION_TYPE = 2

_STATE_FIELDS = (
    pmb.BodyFields.ANGLE
    | pmb.BodyFields.POSITION
    | pmb.BodyFields.VELOCITY
    | pmb.BodyFields.ANGULAR_VELOCITY
)
_VELOCITY_FIELDS = pmb.BodyFields.VELOCITY | pmb.BodyFields.ANGULAR_VELOCITY
_FORCE_FIELDS = pmb.BodyFields.FORCE | pmb.BodyFields.TORQUE
# Coulomb limit of the wheels' sideways grip: mu * g with mu ~ 0.8 (rubber on floor).
_LATERAL_GRIP_MPS2 = 0.8 * 9.81


@dataclass(frozen=True)
class BodyState:
    """Kinematic state of every robot, read after a (sub)step."""

    positions_m: np.ndarray
    """(N, 2) centre positions, m."""
    headings_rad: np.ndarray
    """(N,) headings (unwrapped, as pymunk integrates them), rad."""
    velocities_mps: np.ndarray
    """(N, 2) world-frame velocities, m/s."""
    turn_rates_radps: np.ndarray
    """(N,) angular velocities, rad/s."""

    heading_cos: np.ndarray
    """(N,) cosine of the headings."""
    heading_sin: np.ndarray
    """(N,) sine of the headings."""

    @property
    def forward_speed_mps(self) -> np.ndarray:
        """(N,) speed along the heading, m/s."""
        return self.velocities_mps[:, 0] * self.heading_cos + self.velocities_mps[:, 1] * self.heading_sin

    @property
    def lateral_speed_mps(self) -> np.ndarray:
        """(N,) speed to the left of the heading (wheel slip), m/s."""
        return -self.heading_sin * self.velocities_mps[:, 0] + self.heading_cos * self.velocities_mps[:, 1]


class World:
    """A pymunk space holding the arena, obstacles and N robots.

    One ``World`` serves every episode of a copy: :meth:`reset` replaces the robots (new bodies,
    shapes and drive joints, so no contact cache, joint impulse or cached arbiter survives from
    the previous episode) while the space, its static arena, its collision handlers and the
    ``pymunk.batch`` buffers stay.  A discarded space that used collision handlers, and a
    discarded ``pymunk.batch.Buffer``, are never freed by pymunk: building a world per episode
    leaked about 3-5 KB per reset.
    """

    def __init__(
        self,
        robot: RobotConfig,
        arena: ArenaConfig,
        physics: PhysicsConfig,
        dynamics: Dynamics,
        positions_m: np.ndarray,
        headings_rad: np.ndarray,
        masses_kg: np.ndarray | None = None,
        moments_kgm2: np.ndarray | None = None,
    ) -> None:
        """The world with its first episode's robots (see :meth:`reset` for the arguments)."""
        self._robot = robot
        self._physics = physics
        self._lead_s = 0.0 if physics.substep_lag else physics.substep_s
        """How far ahead of pymunk's raw state the reported state is: the pending move, s."""
        self._dynamics = Dynamics(dynamics)
        self.n_robots = int(positions_m.shape[0])
        self.robot_contacts = np.zeros(self.n_robots, dtype=np.int64)
        """Physical robot-robot contacts begun since the last ``pop_contacts``, per robot."""
        self.static_contacts = np.zeros(self.n_robots, dtype=np.int64)
        """Contacts with walls or obstacles begun since the last ``pop_contacts``, per robot."""

        space = pymunk.Space()
        space.solver_mode = pymunk.SolverMode.BASELINE
        space.iterations = physics.solver_iterations
        space.collision_slop = physics.collision_slop_m
        space.gravity = (0.0, 0.0)
        self.space = space
        self._add_arena(arena)
        self._episode_items: list[Any] = []
        self._robot_bodies: list[pymunk.Body] = []
        self._make_buffers()
        self.reset(positions_m, headings_rad, masses_kg, moments_kgm2)
        space.on_collision(ROBOT_COLLISION_TYPE, ROBOT_COLLISION_TYPE, begin=self._on_robot_contact)
        space.on_collision(ROBOT_COLLISION_TYPE, STATIC_COLLISION_TYPE, begin=self._on_static_contact)

    def reset(
        self,
        positions_m: np.ndarray,
        headings_rad: np.ndarray,
        masses_kg: np.ndarray | None = None,
        moments_kgm2: np.ndarray | None = None,
    ) -> None:
        """Start an episode: N robots at ``positions_m`` (N, 2) with ``headings_rad`` (N,), at
        rest; ``masses_kg`` / ``moments_kgm2`` (N,) give each robot its own true parameters
        (default: the nominal ones)."""
        if positions_m.shape[0] != self.n_robots:
            raise ValueError(f"World.reset: {positions_m.shape[0]} positions for a world of {self.n_robots} robots")
        if self._episode_items:
            self.space.remove(*self._episode_items)
            # pymunk keeps removed shapes alive until the next space step, for collision callbacks
            # that might still name them; their "separate" events fired during the removal, so
            # nothing refers to them any more (reset after reset would otherwise pile them up).
            self.space._removed_shapes.clear()
        robot, n = self._robot, self.n_robots
        self._masses_kg = np.full(n, robot.mass_kg) if masses_kg is None else np.asarray(masses_kg, float)
        self._grip_limit_n = self._masses_kg * _LATERAL_GRIP_MPS2
        moments = np.full(n, robot.moment_kgm2) if moments_kgm2 is None else np.asarray(moments_kgm2, float)
        self._add_robots(positions_m, headings_rad, moments)
        self.robot_contacts[:] = 0
        self.static_contacts[:] = 0
        self._init_batch()

    # -- construction ----------------------------------------------------------------------

    def _add_arena(self, arena: ArenaConfig) -> None:
        static = self.space.static_body
        t, w, h = arena.wall_thickness_m, arena.width_m, arena.height_m
        # Segments lie one radius outside the border so that their inner faces are the border.
        corners = [(-t, -t), (w + t, -t), (w + t, h + t), (-t, h + t)]
        shapes: list[pymunk.Shape] = [
            pymunk.Segment(static, corners[k], corners[(k + 1) % 4], t) for k in range(4)
        ]
        for obstacle in arena.obstacles:
            if obstacle.kind is ObstacleKind.CIRCLE:
                shapes.append(pymunk.Circle(static, obstacle.radius_m, obstacle.center_xy_m))
            else:
                half_w, half_h = obstacle.size_xy_m[0] / 2, obstacle.size_xy_m[1] / 2
                c, s = np.cos(obstacle.angle_rad), np.sin(obstacle.angle_rad)
                cx, cy = obstacle.center_xy_m
                vertices = [
                    (cx + c * x - s * y, cy + s * x + c * y)
                    for x, y in ((-half_w, -half_h), (half_w, -half_h), (half_w, half_h), (-half_w, half_h))
                ]
                shapes.append(pymunk.Poly(static, vertices))
        for shape in shapes:
            shape.collision_type = STATIC_COLLISION_TYPE
            shape.friction = 0.5
            shape.elasticity = 0.0
        self.space.add(*shapes)

    def _add_robots(self, positions_m: np.ndarray, headings_rad: np.ndarray, moments_kgm2: np.ndarray) -> None:
        """Add the episode's robot bodies and shapes (and the kinematic model's control bodies
        and joints), remembered in ``_episode_items`` for the next reset to remove."""
        robot = self._robot
        self._robot_bodies = []
        items: list[Any] = []
        for index in range(self.n_robots):
            body = pymunk.Body(float(self._masses_kg[index]), float(moments_kgm2[index]))
            body.position = (float(positions_m[index, 0]), float(positions_m[index, 1]))
            body.angle = float(headings_rad[index])
            shape = pymunk.Circle(body, robot.radius_m)
            shape.collision_type = ROBOT_COLLISION_TYPE
            shape.friction = 0.3
            shape.elasticity = 0.0
            shape.robot_index = index
            self.space.add(body, shape)
            self._robot_bodies.append(body)
            items += [body, shape]
        if self._dynamics is Dynamics.KINEMATIC:
            for body in self._robot_bodies:
                control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
                control.position = body.position
                control.angle = body.angle
                pivot = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
                pivot.max_bias = 0.0
                pivot.max_force = robot.max_drive_force_n
                gear = pymunk.GearJoint(control, body, 0.0, 1.0)
                gear.max_bias = 0.0
                gear.max_force = robot.max_drive_torque_nm
                self.space.add(control, pivot, gear)
                items += [control, pivot, gear]
        self._episode_items = items

    def _init_batch(self) -> None:
        """Locate robot and control rows in pymunk's native body order (checked, not assumed)."""
        ids = self._ids_buffer
        ids.clear()
        pmb.get_space_bodies(self.space, pmb.BodyFields.BODY_ID, ids)
        native_ids = np.frombuffer(ids.int_buf(), dtype=np.int64)
        row_of_id = {int(body_id): row for row, body_id in enumerate(native_ids)}
        self._n_bodies = len(native_ids)
        controls = [b for b in self.space.bodies if b.body_type == pymunk.Body.KINEMATIC]
        self._robot_rows = _as_slice([row_of_id[b.id] for b in self._robot_bodies])
        self._control_rows = _as_slice([row_of_id[b.id] for b in controls])
        if self._write_values.shape[0] != self._n_bodies:  # the first episode: bind the write buffer once
            self._write_values = np.zeros((self._n_bodies, 3))
            self._write_buffer.set_float_buf(self._write_values.reshape(-1))

    def _make_buffers(self) -> None:
        # Made once per world (pymunk never frees a discarded Buffer); the write buffer is bound to
        # a persistent array that each substep fills in place.
        self._buffer = pmb.Buffer()
        self._ids_buffer = pmb.Buffer()
        self._write_buffer = pmb.Buffer()
        self._write_values = np.zeros((getattr(self, "_n_bodies", 0), 3))
        if self._write_values.size:
            self._write_buffer.set_float_buf(self._write_values.reshape(-1))

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        for name in ("_buffer", "_ids_buffer", "_write_buffer"):  # cffi buffers do not pickle; rebuilt on load
            del state[name]
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._make_buffers()

    # -- contact events --------------------------------------------------------------------

    def _on_robot_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        shape_a, shape_b = arbiter.shapes
        self.robot_contacts[shape_a.robot_index] += 1
        self.robot_contacts[shape_b.robot_index] += 1

    def _on_static_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        for shape in arbiter.shapes:
            if shape.collision_type == ROBOT_COLLISION_TYPE:
                self.static_contacts[shape.robot_index] += 1

    def pop_contacts(self) -> tuple[np.ndarray, np.ndarray]:
        """Return and clear the per-robot (robot-robot, robot-static) contact counts."""
        robot, static = self.robot_contacts.copy(), self.static_contacts.copy()
        self.robot_contacts[:] = 0
        self.static_contacts[:] = 0
        return robot, static

    # -- reading and driving ---------------------------------------------------------------

    def _read_all(self) -> np.ndarray:
        """(n_bodies, 6) rows of angle, x, y, vx, vy, omega in native body order."""
        self._buffer.clear()
        pmb.get_space_bodies(self.space, _STATE_FIELDS, self._buffer)
        return np.frombuffer(self._buffer.float_buf(), dtype=np.float64).reshape(self._n_bodies, 6)

    def read_state(self) -> BodyState:
        """Positions, headings and velocities of all robots, after the move pymunk has pending
        (see the module docstring; the raw state with ``PhysicsConfig.substep_lag``)."""
        rows = self._read_all()[self._robot_rows]
        lead = self._lead_s
        headings = rows[:, 0] + lead * rows[:, 5]
        return BodyState(
            positions_m=rows[:, 1:3] + lead * rows[:, 3:5],
            headings_rad=headings,
            velocities_mps=rows[:, 3:5].copy(),
            turn_rates_radps=rows[:, 5].copy(),
            heading_cos=np.cos(headings),
            heading_sin=np.sin(headings),
        )

    def substep_kinematic(self, speed_mps: np.ndarray, turn_rate_radps: np.ndarray) -> None:
        """Drive the control bodies at the commanded unicycle velocities for one substep."""
        rows = self._read_all()
        robots = rows[self._robot_rows]
        headings = robots[:, 0] + self._lead_s * robots[:, 5]  # the heading while the new velocity acts
        velocities = self._write_values
        velocities[:] = rows[:, 3:6]  # dynamic rows keep their own velocities
        control = self._control_rows
        velocities[control, 0] = speed_mps * np.cos(headings)
        velocities[control, 1] = speed_mps * np.sin(headings)
        velocities[control, 2] = turn_rate_radps
        pmb.set_space_bodies(self.space, _VELOCITY_FIELDS, self._write_buffer)
        self.space.step(self._physics.substep_s)

    def substep_dynamic(self, force_n: np.ndarray, torque_nm: np.ndarray, body: BodyState) -> None:
        """Apply forward force and torque per robot, plus lateral wheel grip, for one substep.

        ``body`` is the state read (:meth:`read_state`) since the last substep; its headings and
        velocities are reused rather than read from pymunk again.
        """
        cos_h, sin_h = body.heading_cos, body.heading_sin
        mass = self._masses_kg
        # Force that cancels the sideways slip within one substep, bounded by the tyres' grip.
        grip_limit = self._grip_limit_n
        grip = np.minimum(np.maximum(-mass * body.lateral_speed_mps / self._physics.substep_s, -grip_limit), grip_limit)
        forces = self._write_values
        robots = self._robot_rows
        forces[robots, 0] = cos_h * force_n - sin_h * grip
        forces[robots, 1] = sin_h * force_n + cos_h * grip
        forces[robots, 2] = torque_nm
        pmb.set_space_bodies(self.space, _FORCE_FIELDS, self._write_buffer)
        self.space.step(self._physics.substep_s)


def _as_slice(rows: list[int]) -> slice | np.ndarray:
    """Rows as a slice when they are contiguous (the usual case): cheaper than fancy indexing."""
    if rows and rows == list(range(rows[0], rows[0] + len(rows))):
        return slice(rows[0], rows[0] + len(rows))
    return np.asarray(rows, dtype=np.intp)
