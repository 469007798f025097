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

:class:`World` is one copy in its own space (the vector env's ``physics="exact"``);
:class:`SharedWorld` holds M copies side by side in few spaces (``physics="shared"``), with the
same bodies, joints, solver settings and reporting conventions, one batch read and write and one
``space.step`` per space and substep; its numbers equal :class:`World`'s up to the last bits
(see its docstring).  Its ``drive="force"`` (``physics="shared_force"``) replaces the kinematic
model's control bodies and joints by one bounded force and torque per robot and substep: the
same in free motion, slipperier in contact (see :class:`SharedWorld`).
"""

from __future__ import annotations

from dataclasses import dataclass
from collections.abc import Sequence
from typing import Any

import numpy as np
import pymunk
import pymunk.batch as pmb
import pymunk.space as _pymunk_space

from .config import ArenaConfig, Dynamics, ObstacleKind, PhysicsConfig, RobotConfig
from .robots import RobotParams, uniform_robot_params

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

try:  # pymunk.batch's own body iterators, called without its per-call wrappers (see _SpaceDriver)
    from pymunk._chipmunk import ffi as _ffi
    from pymunk._chipmunk import lib as _lib

    _GET_BODIES = _ffi.addressof(_lib, "pmSpaceBodyGetIteratorFuncBatched")
    _SET_BODIES = _ffi.addressof(_lib, "pmSpaceBodySetIteratorFuncBatched")
    _DIRECT_BATCH = hasattr(pmb.Buffer, "_float_arr") and hasattr(pmb.Buffer, "_int_arr")
except (ImportError, AttributeError):  # another pymunk layout: the public pymunk.batch calls
    _DIRECT_BATCH = False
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

    def rows(self, rows: slice) -> BodyState:
        """The state of robots ``rows`` (views)."""
        return BodyState(*(getattr(self, name)[rows] for name in self.__dataclass_fields__))

    @property
    def forward_speed_mps(self) -> np.ndarray:
        """(N,) speed along the heading, m/s."""
        return self.velocities_mps[:, 0] * self.heading_cos + self.velocities_mps[:, 1] * self.heading_sin

    @property
    def lateral_speed_mps(self) -> np.ndarray:
        """(N,) speed to the left of the heading (wheel slip), m/s."""
        return -self.heading_sin * self.velocities_mps[:, 0] + self.heading_cos * self.velocities_mps[:, 1]


class _SpaceDriver:
    """Reading and driving one pymunk space's bodies through ``pymunk.batch``: shared by
    :class:`World` (one copy) and a :class:`SharedWorld`'s spaces (many copies).

    Uses the subclass's ``space``, ``_buffer``, ``_write_buffer`` / ``_write_values`` (bound to
    each other), ``_n_bodies``, ``_robot_rows``, ``_control_rows``, ``_lead_s``, ``_physics``,
    ``_masses_kg`` and ``_grip_limit_n``.
    """

    def _check_ready(self) -> None:
        """Raise if the space cannot be stepped yet (a subclass's check; none here)."""

    # pymunk.batch.get_space_bodies / set_space_bodies build a pmBatchedData struct, read an enum
    # flag's value and wrap the result in a new buffer on every call: about 10 us of Python per
    # read and 5 per write, against well under 1 us for pymunk's C iteration over a copy's 20
    # bodies.  With _DIRECT_BATCH the structs are built once per buffer, the C iterator is called
    # as pymunk.batch calls it, and the read view is kept while pymunk's array stays in place.
    _BATCH_IO = ("_read_data", "_read_array", "_read_view", "_write_data")
    """Attributes of the direct batch calls (cffi objects and views: rebuilt, never pickled)."""

    def _reset_batch_io(self) -> None:
        """Forget the direct batch calls' structs and view (new buffers)."""
        self._read_data = None
        self._read_array = None
        self._read_view = None
        self._write_data: dict[pmb.BodyFields, Any] = {}

    def _read_all(self) -> np.ndarray:
        """(n_bodies, 6) rows of angle, x, y, vx, vy, omega in native body order (a view of the
        read buffer, overwritten by the next read)."""
        if not _DIRECT_BATCH:
            self._buffer.clear()
            pmb.get_space_bodies(self.space, _STATE_FIELDS, self._buffer)
            return np.frombuffer(self._buffer.float_buf(), dtype=np.float64).reshape(self._n_bodies, 6)
        if self._read_data is None:
            self._read_data = _batched_data(self._buffer, _STATE_FIELDS)
        floats = self._buffer._float_arr
        floats.num = 0  # Buffer.clear()
        _lib.cpSpaceEachBody(self.space._space, _GET_BODIES, self._read_data)
        view = self._read_view
        if view is None or floats.arr != self._read_array or floats.num != view.size:  # pymunk moved or grew it
            self._read_array = floats.arr
            view = self._read_view = np.frombuffer(_ffi.buffer(floats.arr, 8 * floats.num), dtype=np.float64)
        return view.reshape(self._n_bodies, 6)

    def _write_bodies(self, fields: pmb.BodyFields) -> None:
        """``pymunk.batch.set_space_bodies(space, fields, write buffer)``."""
        if not _DIRECT_BATCH:
            pmb.set_space_bodies(self.space, fields, self._write_buffer)
            return
        data = self._write_data.get(fields)
        if data is None:
            data = self._write_data[fields] = _batched_data(self._write_buffer, fields)
        floats = self._write_buffer._float_arr
        count = floats.num
        floats.num = 0  # the iterator reads from the start (as set_space_bodies)
        _lib.cpSpaceEachBody(self.space._space, _SET_BODIES, data)
        floats.num = count

    def read_state(self) -> BodyState:
        """Positions, headings and velocities of all robots, after the move pymunk has pending
        (see the module docstring; the raw state with ``PhysicsConfig.substep_lag``), positions
        in each copy's own frame."""
        rows = self._read_all()[self._robot_rows]
        lead = self._lead_s
        headings = rows[:, 0] + lead * rows[:, 5]
        return BodyState(
            positions_m=self._local_xy(rows) + lead * rows[:, 3:5],
            headings_rad=headings,
            velocities_mps=rows[:, 3:5].copy(),
            turn_rates_radps=rows[:, 5].copy(),
            heading_cos=np.cos(headings),
            heading_sin=np.sin(headings),
        )

    def read_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """(N, 2) positions, m, and (N,) headings, rad: :meth:`read_state`'s, without the rest."""
        rows = self._read_all()[self._robot_rows]
        lead = self._lead_s
        return self._local_xy(rows) + lead * rows[:, 3:5], rows[:, 0] + lead * rows[:, 5]

    def _local_xy(self, rows: np.ndarray) -> np.ndarray:
        """The robots' raw (x, y) columns of ``rows`` in their copy's frame (here the space's own)."""
        return rows[:, 1:3]

    def substep_kinematic(self, speed_mps: np.ndarray, turn_rate_radps: np.ndarray) -> None:
        """Drive the control bodies at the commanded unicycle velocities for one substep."""
        self._check_ready()
        _control_velocities(self._read_all(), self._robot_rows, self._control_rows, self._lead_s,
                            speed_mps, turn_rate_radps, out=self._write_values)
        self._write_bodies(_VELOCITY_FIELDS)
        _step_space(self.space, self._physics.substep_s)

    def substep_dynamic(self, force_n: np.ndarray, torque_nm: np.ndarray, body: BodyState) -> None:
        """Apply forward force and torque per robot, plus lateral wheel grip, for one substep.

        ``body`` is the state read (:meth:`read_state`) since the last substep; its headings and
        velocities are reused rather than read from pymunk again.
        """
        self._check_ready()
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
        self._write_bodies(_FORCE_FIELDS)
        _step_space(self.space, self._physics.substep_s)



class World(_SpaceDriver):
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
        params: RobotParams | None = None,
    ) -> None:
        """The world with its first episode's robots (see :meth:`reset` for the arguments);
        ``params`` are the N robots' own parameters (default: ``robot``'s for every robot):
        shape radius, nominal mass and moment, drive joint limits."""
        n = int(positions_m.shape[0])
        self._params = uniform_robot_params(robot, n) if params is None else params
        if self._params.n_robots != n:
            raise ValueError(f"World: params of {self._params.n_robots} robots for {n} positions")
        self._physics = physics
        self._lead_s = 0.0 if physics.substep_lag else physics.substep_s
        """How far ahead of pymunk's raw state the reported state is: the pending move, s."""
        self._dynamics = Dynamics(dynamics)
        self.n_robots = int(positions_m.shape[0])
        self.robot_contacts = np.zeros(self.n_robots, dtype=np.int64)
        """Physical robot-robot contacts begun since the last ``pop_contacts``, per robot."""
        self.static_contacts = np.zeros(self.n_robots, dtype=np.int64)
        """Contacts with walls or obstacles begun since the last ``pop_contacts``, per robot."""
        self._pair_log: list[tuple[int, int]] | None = None
        """The (row, row) of each robot-robot contact begun since the last ``pop_contact_pairs``
        (None: not logged; :meth:`log_contact_pairs` turns it on for contacts by type pair)."""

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
        params = self._params
        self._masses_kg = np.array(params.mass_kg) if masses_kg is None else np.asarray(masses_kg, float)
        self._grip_limit_n = self._masses_kg * _LATERAL_GRIP_MPS2
        moments = np.array(params.moment_kgm2) if moments_kgm2 is None else np.asarray(moments_kgm2, float)
        self._add_robots(positions_m, headings_rad, moments)
        self.robot_contacts[:] = 0
        self.static_contacts[:] = 0
        if self._pair_log is not None:
            self._pair_log.clear()
        self._init_batch()

    # -- construction ----------------------------------------------------------------------

    def _add_arena(self, arena: ArenaConfig) -> None:
        _add_arena_shapes(self.space, arena, None)

    def _add_robots(self, positions_m: np.ndarray, headings_rad: np.ndarray, moments_kgm2: np.ndarray) -> None:
        """Add the episode's robot bodies and shapes (and the kinematic model's control bodies
        and joints), remembered in ``_episode_items`` for the next reset to remove."""
        self._episode_items, self._robot_bodies, _ = _add_robot_bodies(
            self.space, self._params, self._dynamics, positions_m, headings_rad, self._masses_kg, moments_kgm2
        )

    _layout_serial = 0
    """Counts row layouts made by any :class:`World` (a :class:`WorldBatch` rebuilds when it moves)."""

    def _init_batch(self) -> None:
        """Locate robot and control rows in pymunk's native body order (checked, not assumed)."""
        World._layout_serial += 1
        self._layout_version = World._layout_serial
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
        self._reset_batch_io()

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        for name in ("_buffer", "_ids_buffer", "_write_buffer", *self._BATCH_IO):  # cffi objects do not pickle; rebuilt on load
            state.pop(name, None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._make_buffers()
        World._layout_serial += 1  # new buffers: a batch holding this world must rebind them
        self._layout_version = World._layout_serial

    # -- contact events --------------------------------------------------------------------

    def _on_robot_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        shape_a, shape_b = arbiter.shapes
        self.robot_contacts[shape_a.robot_index] += 1
        self.robot_contacts[shape_b.robot_index] += 1
        if self._pair_log is not None:
            self._pair_log.append((shape_a.robot_index, shape_b.robot_index))

    def log_contact_pairs(self) -> None:
        """Log which two robots each robot-robot contact begun joins (:meth:`pop_contact_pairs`)."""
        if self._pair_log is None:
            self._pair_log = []

    def pop_contact_pairs(self) -> np.ndarray:
        """(P, 2) the robots of each robot-robot contact begun since the last call, and clear
        (empty unless :meth:`log_contact_pairs` was called)."""
        return _popped_pairs(self._pair_log)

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

class WorldBatch:
    """The kinematic substep of many :class:`World` s (one copy each, ``physics="exact"``) with
    its arithmetic done once for all of them.

    Each world still reads, writes and steps its own space (one ``pymunk.batch`` read, one write
    and one ``space.step`` per world and substep, as alone); what is shared is the numpy around
    them: the headings, their cosine and sine and the control bodies' velocities are computed in
    one array over every world's rows instead of a dozen small calls per world.  The operations
    are elementwise and the same, so every world's numbers are bit for bit its own substep's
    (:meth:`World.substep_kinematic`).  The worlds' write buffers are bound to row blocks of one
    array, filled in place.  A world's reset (a new row layout) or a new world rebuilds the
    batch's row maps on the next substep.
    """

    def __init__(self, drives: bool = True) -> None:
        """``drives``: this batch drives the worlds (:meth:`substep_kinematic`) and binds their
        write buffers; False: it only reads them (:meth:`read_pose`), leaving the buffers alone
        (one driving batch per set of worlds)."""
        self.drives = bool(drives)
        self._worlds: tuple[World, ...] = ()
        self._serial = -1
        self._versions: tuple[int, ...] = ()

    def __getstate__(self) -> dict:
        return {"drives": self.drives}  # row maps and buffer bindings are rebuilt on first use after a load

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["drives"])

    def _bind(self, worlds: Sequence[World]) -> None:
        """Row maps of ``worlds`` in one stacked array (and, when driving, their write buffers
        bound to row blocks of one array)."""
        sizes = [world._n_bodies for world in worlds]
        starts = np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp)
        if self.drives:
            self._write_values = np.zeros((int(starts[-1]), 3))
            for world, first, stop in zip(worlds, starts[:-1], starts[1:]):
                world._write_values = self._write_values[first:stop]
                world._write_buffer.set_float_buf(world._write_values.reshape(-1))

        def rows_of(name: str) -> np.ndarray:
            return np.concatenate([np.arange(world._n_bodies)[getattr(world, name)] + first
                                   for world, first in zip(worlds, starts[:-1])]).astype(np.intp)

        self._robot_rows = rows_of("_robot_rows")
        self._control_rows = rows_of("_control_rows")
        self._lead_s = worlds[0]._lead_s
        self._substep_s = worlds[0]._physics.substep_s
        self._worlds = tuple(worlds)
        self._versions = tuple(world._layout_version for world in worlds)

    def _ready(self, worlds: Sequence[World]) -> None:
        if self._serial == World._layout_serial and len(worlds) == len(self._worlds):
            return
        if (len(worlds) != len(self._worlds) or any(a is not b for a, b in zip(worlds, self._worlds))
                or tuple(world._layout_version for world in worlds) != self._versions):
            self._bind(worlds)
        self._serial = World._layout_serial

    def read_pose(self, worlds: Sequence[World]) -> tuple[np.ndarray, np.ndarray]:
        """Every world's :meth:`World.read_pose`, stacked world by world (the same numbers)."""
        self._ready(worlds)
        robots = np.concatenate([world._read_all() for world in worlds])[self._robot_rows]
        lead = self._lead_s
        return robots[:, 1:3] + lead * robots[:, 3:5], robots[:, 0] + lead * robots[:, 5]

    def substep_kinematic(self, worlds: Sequence[World], speed_mps: np.ndarray, turn_rate_radps: np.ndarray) -> None:
        """:meth:`World.substep_kinematic` of every world, ``speed_mps`` and ``turn_rate_radps``
        their rows stacked world by world (the worlds' robots in order)."""
        if not self.drives:
            raise RuntimeError("WorldBatch(drives=False) only reads its worlds")
        self._ready(worlds)
        reads = np.concatenate([world._read_all() for world in worlds])
        _control_velocities(reads, self._robot_rows, self._control_rows, self._lead_s, speed_mps, turn_rate_radps,
                            out=self._write_values)
        substep_s = self._substep_s
        for world in worlds:
            world._write_bodies(_VELOCITY_FIELDS)
            _step_space(world.space, substep_s)


def _control_velocities(rows: np.ndarray, robot_rows: Any, control_rows: Any, lead_s: float,
                        speed_mps: np.ndarray, turn_rate_radps: np.ndarray, out: np.ndarray) -> np.ndarray:
    """The body velocities of one substep, written into ``out`` (bodies, 3): the unicycle command
    on the control bodies (``control_rows``), along each robot's heading as it will be while the
    new velocity acts (the read heading plus ``lead_s`` of its turn rate; ``rows`` as read: angle,
    x, y, vx, vy, angular velocity, ``robot_rows`` the robots' rows); every other body keeps the
    velocity it was read with."""
    robots = rows[robot_rows]
    headings = robots[:, 0] + lead_s * robots[:, 5]
    out[:] = rows[:, 3:6]
    out[control_rows, 0] = speed_mps * np.cos(headings)
    out[control_rows, 1] = speed_mps * np.sin(headings)
    out[control_rows, 2] = turn_rate_radps
    return out


def _batched_data(buffer: pmb.Buffer, fields: pmb.BodyFields) -> Any:
    """The ``pmBatchedData`` struct that ``pymunk.batch`` builds per call, for ``buffer`` and
    ``fields``, built once (it points at the buffer's arrays, which stay for its lifetime)."""
    data = _ffi.new("pmBatchedData *")
    data.fields = fields.value
    data.floatArray = buffer._float_arr
    data.intArray = buffer._int_arr
    return data


def _step_space(space: pymunk.Space, dt_s: float) -> None:
    """``space.step(dt_s)``, without pymunk's Python bookkeeping around its C step when none is due.

    ``Space.step`` checks newly added bodies, runs the C step with the space locked, then adds
    and removes what callbacks deferred and runs post-step callbacks: about 2 us of Python per
    call, paid per copy and substep on the exact path, where nothing is ever deferred (the
    contact callbacks only count).  When anything is pending before the step, or with threading,
    it is ``space.step`` itself; work deferred during the step is done afterwards as it does.
    """
    if (not _DIRECT_BATCH or space.threaded or space._bodies_to_check or space._add_later or space._remove_later
            or space._post_step_callbacks):
        space.step(dt_s)
        return
    space._locked = True
    try:
        # through pymunk.space's own name for the library, as Space.step calls it (the benchmark's
        # C-step clock, swarm_env.bench.pymunk_step_clock, swaps that name for a timing proxy)
        _pymunk_space.lib.cpSpaceStep(space._space, dt_s)
        space._removed_shapes.clear()
    finally:
        space._locked = False
    if space._add_later or space._remove_later or space._post_step_callbacks:  # deferred by a callback
        space.add(*space._add_later)
        space._add_later.clear()
        removed = set()
        while space._remove_later:
            item, _ = space._remove_later.popitem()
            if item not in removed:
                removed.add(item)
                space._remove(item)
        for key in space._post_step_callbacks:
            space._post_step_callbacks[key](space)
        space._post_step_callbacks.clear()


def _direct_batch_works() -> bool:
    """Whether this pymunk's batch struct builds as :func:`_batched_data` expects (once, at import)."""
    try:
        _batched_data(pmb.Buffer(), _STATE_FIELDS)
        space = pymunk.Space()
        for name in ("_bodies_to_check", "_add_later", "_remove_later", "_post_step_callbacks", "_removed_shapes",
                     "_locked", "_space", "_remove", "threaded"):
            getattr(space, name)
        _pymunk_space.lib.cpSpaceStep
    except (AttributeError, TypeError, KeyError):  # cffi names a changed struct field so
        return False
    return True


_DIRECT_BATCH = _DIRECT_BATCH and _direct_batch_works()


def _add_arena_shapes(space: pymunk.Space, arena: ArenaConfig, origin: tuple[float, float] | None) -> None:
    """Add the arena's walls and obstacles to ``space``, its origin moved to ``origin`` (m)."""
    static = space.static_body
    t, w, h = arena.wall_thickness_m, arena.width_m, arena.height_m
    ox, oy = origin if origin is not None else (0.0, 0.0)
    # Segments lie one radius outside the border so that their inner faces are the border.
    corners = [(-t, -t), (w + t, -t), (w + t, h + t), (-t, h + t)]
    if origin is not None:
        corners = [(x + ox, y + oy) for x, y in corners]
    shapes: list[pymunk.Shape] = [
        pymunk.Segment(static, corners[k], corners[(k + 1) % 4], t) for k in range(4)
    ]
    for obstacle in arena.obstacles:
        if obstacle.kind is ObstacleKind.CIRCLE:
            cx, cy = obstacle.center_xy_m
            center = (cx, cy) if origin is None else (cx + ox, cy + oy)
            shapes.append(pymunk.Circle(static, obstacle.radius_m, center))
        else:
            half_w, half_h = obstacle.size_xy_m[0] / 2, obstacle.size_xy_m[1] / 2
            c, s = np.cos(obstacle.angle_rad), np.sin(obstacle.angle_rad)
            cx, cy = obstacle.center_xy_m
            vertices = [
                (cx + c * x - s * y, cy + s * x + c * y)
                for x, y in ((-half_w, -half_h), (half_w, -half_h), (half_w, half_h), (-half_w, half_h))
            ]
            if origin is not None:
                vertices = [(x + ox, y + oy) for x, y in vertices]
            shapes.append(pymunk.Poly(static, vertices))
    for shape in shapes:
        shape.collision_type = STATIC_COLLISION_TYPE
        shape.friction = 0.5
        shape.elasticity = 0.0
    space.add(*shapes)


def _add_robot_bodies(
    space: pymunk.Space,
    params: RobotParams,
    dynamics: Dynamics,
    positions_m: np.ndarray,
    headings_rad: np.ndarray,
    masses_kg: np.ndarray,
    moments_kgm2: np.ndarray,
    robot_indices: np.ndarray | None = None,
    control_bodies: bool = True,
) -> tuple[list[Any], list[pymunk.Body], list[pymunk.Body]]:
    """Add robots at ``positions_m`` (N, 2, space coordinates) with ``headings_rad`` (N,) and
    their (N,) masses and moments, and in the kinematic model their control bodies and joints;
    ``params`` (N rows) give each robot's shape radius and drive joint limits.
    The shapes' ``robot_index`` (the contact counters' row) is ``robot_indices`` (default 0 .. N-1).
    ``control_bodies = False`` leaves out the kinematic model's control bodies and joints (the
    shared path's force drive, :meth:`_SharedSpace.substep_kinematic`).
    Robot bodies are added first, then the control bodies (pymunk keeps that order until a removal).
    Returns everything added (for the next reset to remove), the robot and the control bodies."""
    bodies: list[pymunk.Body] = []
    items: list[Any] = []
    for index in range(positions_m.shape[0]):
        body = pymunk.Body(float(masses_kg[index]), float(moments_kgm2[index]))
        body.position = (float(positions_m[index, 0]), float(positions_m[index, 1]))
        body.angle = float(headings_rad[index])
        shape = pymunk.Circle(body, float(params.radius_m[index]))
        shape.collision_type = ROBOT_COLLISION_TYPE
        shape.friction = 0.3
        shape.elasticity = 0.0
        shape.robot_index = index if robot_indices is None else int(robot_indices[index])
        space.add(body, shape)
        bodies.append(body)
        items += [body, shape]
    controls: list[pymunk.Body] = []
    if dynamics is Dynamics.KINEMATIC and control_bodies:
        max_forces, max_torques = params.max_drive_force_n.tolist(), params.max_drive_torque_nm.tolist()
        for body, max_force, max_torque in zip(bodies, max_forces, max_torques):
            control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            control.position = body.position
            control.angle = body.angle
            pivot = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
            pivot.max_bias = 0.0
            pivot.max_force = max_force
            gear = pymunk.GearJoint(control, body, 0.0, 1.0)
            gear.max_bias = 0.0
            gear.max_force = max_torque
            space.add(control, pivot, gear)
            items += [control, pivot, gear]
            controls.append(control)
    return items, bodies, controls


def _as_slice(rows: list[int]) -> slice | np.ndarray:
    """Rows as a slice when they are contiguous (the usual case): cheaper than fancy indexing."""
    if rows and rows == list(range(rows[0], rows[0] + len(rows))):
        return slice(rows[0], rows[0] + len(rows))
    return np.asarray(rows, dtype=np.intp)


SHARED_DRIVES = ("joints", "force")
"""The kinematic model's drives on the shared path: the exact path's control bodies and joints,
or one bounded force and torque per robot (:class:`SharedWorld`)."""

COPIES_PER_SPACE = 128
"""Most copies one pymunk space of :class:`SharedWorld` holds.  A space's step costs more per
copy as it grows (the bodies fall out of the CPU caches, the broadphase tree deepens): measured
with four_nodes_10 at 1024 copies, the physics stage took 29-30 ms per env-step in spaces of 64
or 128 copies, 32.5 ms in spaces of 256 and 44 ms in one space (pymunk's spatial hash instead of
its bounding-box tree: 42 ms in spaces of 128, 50 ms in one).  Larger batches are therefore split
into spaces of this many copies, each still stepped once per substep.  With the force drive (no
joints) the size matters less: 14.5-15.8 us per copy-step at 1024 copies in spaces of 64 to
1024 copies, 18.5 in spaces of 32 (docs/benchmarks.md, "Physics paths")."""


class SharedWorld:
    """M copies of the world in few pymunk spaces (one per :data:`COPIES_PER_SPACE` copies),
    each stepped once per substep: the ``physics="shared"`` path of the vector env.

    Within a space, copy m's arena (walls, obstacles) and robots sit in their own region of the
    plane, the arena's origin moved to ``origins_m[m]`` on a grid whose pitch leaves
    ``_REGION_GAP_M`` between the outer faces of neighbouring walls, so no shape of one copy can
    touch another's.  Each substep makes one ``pymunk.batch`` read and one write per space.  Rows
    are global: robot i of copy m is row ``m * N + i`` of every array, and positions are reported
    in each copy's own (arena) frame, with :class:`World`'s conventions (the pending move, the
    ``substep_lag`` option).  Contacts are counted per row by the same collision handlers.

    A copy's reset removes its robots (bodies, shapes, control bodies and joints) and adds new
    ones, as :meth:`World.reset` does, so no contact cache survives; the other copies keep
    theirs.  Removing bodies reorders pymunk's body array, so the row maps are rebuilt from the
    body ids after each reset (never assumed).

    Versus one :class:`World` per copy the numbers may differ in the last bits: coordinates
    carry the region's offset (rounded to the offset's ulp), and the solver visits contacts and
    joints of all copies of a space in one sequence whose order within a copy depends on the
    broadphase and on earlier removals.  For the same operations (seeds, M) the results are
    bitwise identical.  A pickled copy continues bitwise until the first partial reset; after
    one, pymunk re-adds the bodies and joints in another order than the removals left them, so
    the clone continues correctly but may differ from the original in the last bits.

    The kinematic model's drive (``drive``; the dynamic model has none, its forces come from the
    motion model):

    - ``"joints"`` (``physics="shared"``): :class:`World`'s control bodies, pivot and gear joints.
    - ``"force"`` (``physics="shared_force"``): no control bodies or joints.  Before each substep
      a robot gets the force ``m (v_cmd - v) / h`` and torque ``I (w_cmd - w) / h`` that bring its
      velocity and turn rate to the commanded ones within the substep ``h``, the force's length
      bounded by ``max_drive_force_n`` and the torque by ``max_drive_torque_nm`` (the joints'
      bounds on their accumulated impulse per substep, ``cpvclamp`` and a clamp).  pymunk adds
      it to the velocity before its contact solver, so in free motion the robot moves as on the
      joints to rounding.  In contact it differs: the joints keep tracking inside the solver's
      iterations (a robot pressed on a wall or robot pushes with the full bounded force, and the
      friction that goes with it), the force acts once before the contacts, which then resolve
      between free 0.25 kg discs.  Contacts therefore slip more and last shorter: under the
      paper's controller (four_nodes_10, 400 steps, 96 seeds) 4.6 robot-robot contacts begun per
      episode against 3.5 on the exact path (paired t-test p < 0.001), with deviation and settled
      fraction unchanged within their intervals; see docs/benchmarks.md, "Physics paths".  About
      half the joints' physics cost (no constraints for the solver's 10 iterations, half the
      bodies to read and write).
    """

    def __init__(
        self,
        robot: RobotConfig,
        arena: ArenaConfig,
        physics: PhysicsConfig,
        dynamics: Dynamics,
        n_copies: int,
        n_robots: int,
        copies_per_space: int | None = None,
        spatial_hash: bool = False,
        params: RobotParams | None = None,
        drive: str = "joints",
    ) -> None:
        """An empty world for ``n_copies`` copies of ``n_robots``; :meth:`reset_copies` must
        start every copy before the first substep.  ``copies_per_space`` bounds a space's size
        (default :data:`COPIES_PER_SPACE`);
        ``spatial_hash`` selects pymunk's spatial hash instead of its default bounding-box tree;
        ``params`` are every row's robot parameters, copy by copy (default: ``robot``'s);
        ``drive`` is the kinematic model's drive, one of :data:`SHARED_DRIVES` (see above)."""
        if not isinstance(drive, str) or drive not in SHARED_DRIVES:
            raise ValueError(f"SharedWorld: drive = {drive!r} is invalid; allowed: {', '.join(map(repr, SHARED_DRIVES))}")
        self.drive = drive
        """The kinematic model's drive: ``"joints"`` or ``"force"``."""
        if copies_per_space is None:
            copies_per_space = COPIES_PER_SPACE
        if copies_per_space < 1:
            raise ValueError(f"SharedWorld: copies_per_space = {copies_per_space!r} must be >= 1")
        self.n_copies = int(n_copies)
        self.n_robots = int(n_robots)
        rows = self.n_copies * self.n_robots
        params = uniform_robot_params(robot, rows) if params is None else params
        if params.n_robots != rows:
            raise ValueError(f"SharedWorld: params of {params.n_robots} rows for {n_copies} copies of {n_robots} robots")
        self.robot_contacts = np.zeros(rows, dtype=np.int64)
        """Physical robot-robot contacts begun since the last ``pop_contacts``, per row."""
        self.static_contacts = np.zeros(rows, dtype=np.int64)
        """Contacts with walls or obstacles begun since the last ``pop_contacts``, per row."""
        n = self.n_robots
        spans = [(first, min(self.n_copies, first + copies_per_space))
                 for first in range(0, self.n_copies, int(copies_per_space))]
        self._blocks = [
            _SharedSpace(params.rows(slice(first * n, stop * n)), arena, physics, dynamics, first, stop,
                         n, self.robot_contacts, self.static_contacts, spatial_hash, drive)
            for first, stop in spans
        ]
        self.origins_m = np.concatenate([block.origins_m for block in self._blocks])
        """(M, 2) where each copy's arena origin lies in its space, m."""
        self._block_rows = [slice(b.first * self.n_robots, b.stop * self.n_robots) for b in self._blocks]
        self._pair_log: list[tuple[int, int]] | None = None
        """The rows of each robot-robot contact begun, shared with the blocks (None: not logged)."""

    @property
    def spaces(self) -> tuple[pymunk.Space, ...]:
        """The pymunk spaces, copies ``k * copies_per_space ..`` in space k (diagnostics)."""
        return tuple(block.space for block in self._blocks)

    def reset_copies(
        self,
        copies: list[int],
        positions_m: np.ndarray,
        headings_rad: np.ndarray,
        masses_kg: list[np.ndarray | None] | None = None,
        moments_kgm2: list[np.ndarray | None] | None = None,
    ) -> None:
        """Start episodes for ``copies``: their robots at ``positions_m`` (copies, N, 2), in the
        copy's frame, with ``headings_rad`` (copies, N), at rest; ``masses_kg`` /
        ``moments_kgm2`` list each copy's (N,) true parameters (None: the nominal ones)."""
        n = self.n_robots
        if positions_m.shape != (len(copies), n, 2) or headings_rad.shape != (len(copies), n):
            raise ValueError(
                f"SharedWorld.reset_copies: positions {positions_m.shape} / headings {headings_rad.shape} for "
                f"{len(copies)} copies of {n} robots"
            )
        for block in self._blocks:
            mine = [k for k, copy in enumerate(copies) if block.first <= copy < block.stop]
            if mine:
                block.reset_copies(
                    [copies[k] for k in mine], positions_m[mine], headings_rad[mine],
                    None if masses_kg is None else [masses_kg[k] for k in mine],
                    None if moments_kgm2 is None else [moments_kgm2[k] for k in mine],
                )

    def log_contact_pairs(self) -> None:
        """Log which two rows each robot-robot contact begun joins (:meth:`pop_contact_pairs`)."""
        if self._pair_log is None:
            self._pair_log = []
            for block in self._blocks:
                block.pair_log = self._pair_log

    def pop_contact_pairs(self) -> np.ndarray:
        """(P, 2) the (global) rows of each robot-robot contact begun since the last call, and
        clear (empty unless :meth:`log_contact_pairs` was called)."""
        return _popped_pairs(self._pair_log)

    def pop_contacts(self) -> tuple[np.ndarray, np.ndarray]:
        """Return and clear the per-row (M N,) (robot-robot, robot-static) contact counts."""
        robot, static = self.robot_contacts.copy(), self.static_contacts.copy()
        self.robot_contacts[:] = 0  # in place: the spaces' collision handlers count into these arrays
        self.static_contacts[:] = 0
        return robot, static

    def read_pose(self, first: int = 0, stop: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Positions in each copy's frame (rows, 2), m, and headings (rows,), rad, after the
        pending move (as :meth:`World.read_pose`), of copies ``first .. stop - 1`` (default: all),
        reading only the spaces that hold them."""
        stop = self.n_copies if stop is None else stop
        blocks = [block for block in self._blocks if block.first < stop and block.stop > first]
        if len(blocks) == 1:
            positions, headings = blocks[0].read_pose()
        else:
            poses = [block.read_pose() for block in blocks]
            positions, headings = np.concatenate([p[0] for p in poses]), np.concatenate([p[1] for p in poses])
        if first == blocks[0].first and stop == blocks[-1].stop:
            return positions, headings
        rows = slice((first - blocks[0].first) * self.n_robots, (stop - blocks[0].first) * self.n_robots)
        return positions[rows], headings[rows]

    def read_state(self) -> BodyState:
        """Every robot's (M N rows) :class:`BodyState`, positions in its copy's frame."""
        if len(self._blocks) == 1:
            return self._blocks[0].read_state()
        states = [block.read_state() for block in self._blocks]
        return BodyState(*(np.concatenate([getattr(s, name) for s in states]) for name in BodyState.__dataclass_fields__))

    def body_masses_kg(self) -> np.ndarray:
        """(M N,) the masses of the robots' pymunk bodies, kg (diagnostics)."""
        return np.array([body.mass for block in self._blocks for bodies in block.copy_bodies for body in bodies])

    def substep_kinematic(self, speed_mps: np.ndarray, turn_rate_radps: np.ndarray) -> None:
        """Drive every copy's control bodies at the (M N,) commanded velocities for one substep."""
        if len(self._blocks) == 1:
            self._blocks[0].substep_kinematic(speed_mps, turn_rate_radps)
            return
        for block, rows in zip(self._blocks, self._block_rows):
            block.substep_kinematic(speed_mps[rows], turn_rate_radps[rows])

    def substep_dynamic(self, force_n: np.ndarray, torque_nm: np.ndarray, body: BodyState) -> None:
        """:meth:`World.substep_dynamic` for all (M N,) rows; ``body`` from :meth:`read_state`."""
        if len(self._blocks) == 1:
            self._blocks[0].substep_dynamic(force_n, torque_nm, body)
            return
        for block, rows in zip(self._blocks, self._block_rows):
            block.substep_dynamic(force_n[rows], torque_nm[rows], body.rows(rows))


class _SharedSpace(_SpaceDriver):
    """One pymunk space of a :class:`SharedWorld`: copies ``first .. stop - 1``, their rows
    ``first N .. stop N - 1`` of the world's arrays, in one ``space.step`` per substep."""

    def __init__(
        self,
        params: RobotParams,
        arena: ArenaConfig,
        physics: PhysicsConfig,
        dynamics: Dynamics,
        first: int,
        stop: int,
        n_robots: int,
        robot_contacts: np.ndarray,
        static_contacts: np.ndarray,
        spatial_hash: bool,
        drive: str = "joints",
    ) -> None:
        self._params = params
        """The rows' robot parameters (local rows: copy ``first``'s robot 0 is row 0)."""
        self._physics = physics
        self._lead_s = 0.0 if physics.substep_lag else physics.substep_s
        """How far ahead of pymunk's raw state the reported state is: the pending move, s."""
        self._dynamics = Dynamics(dynamics)
        self.first, self.stop = int(first), int(stop)
        n_copies = self.stop - self.first
        self.n_robots = int(n_robots)
        rows = n_copies * self.n_robots
        self._robot_contacts = robot_contacts
        self._static_contacts = static_contacts
        """The world's (M N,) contact counters (shared, counted in place by global row)."""
        self.pair_log: list[tuple[int, int]] | None = None
        """The world's log of robot-robot contact rows (shared; None: not logged)."""
        self.origins_m = region_origins(arena, n_copies)
        """(copies, 2) where each copy's arena origin lies in the space, m."""
        self._origin_of_row = np.repeat(self.origins_m, self.n_robots, axis=0)

        space = pymunk.Space()
        space.solver_mode = pymunk.SolverMode.BASELINE
        space.iterations = physics.solver_iterations
        space.collision_slop = physics.collision_slop_m
        space.gravity = (0.0, 0.0)
        if spatial_hash:
            # Cells twice a robot's diameter; pymunk advises a count ~10x the number of shapes.
            space.use_spatial_hash(4.0 * float(params.radius_m.max()), 10 * (rows + 8 * n_copies))
        self.space = space
        for origin in self.origins_m:
            _add_arena_shapes(space, arena, (float(origin[0]), float(origin[1])))
        self._copy_items: list[list[Any]] = [[] for _ in range(n_copies)]
        self.copy_bodies: list[list[pymunk.Body]] = [[] for _ in range(n_copies)]
        """Each copy's robot bodies, in robot order."""
        self._copy_controls: list[list[pymunk.Body]] = [[] for _ in range(n_copies)]
        self._copy_robot_ids = [np.zeros(0, dtype=np.int64)] * n_copies
        self._copy_control_ids = [np.zeros(0, dtype=np.int64)] * n_copies
        self._masses_kg = np.array(params.mass_kg)
        self._grip_limit_n = self._masses_kg * _LATERAL_GRIP_MPS2
        self._joint_drive = drive == "joints"
        """The kinematic model drives through control bodies and joints (else by bounded forces)."""
        self._moments_kgm2 = np.array(params.moment_kgm2)
        """(rows,) the robots' true moments of inertia, kg m^2."""
        self._force_limit_n = np.array(params.max_drive_force_n)
        """(rows,) the force drive's bound on the force's magnitude, N."""
        self._torque_limit_nm = np.array(params.max_drive_torque_nm)
        """(rows,) the force drive's bound on the torque's magnitude, N m."""
        self._set_drive_scales()
        self._started = np.zeros(n_copies, dtype=bool)
        self._n_bodies = 0
        self._make_buffers()
        space.on_collision(ROBOT_COLLISION_TYPE, ROBOT_COLLISION_TYPE, begin=self._on_robot_contact)
        space.on_collision(ROBOT_COLLISION_TYPE, STATIC_COLLISION_TYPE, begin=self._on_static_contact)

    def reset_copies(
        self,
        copies: list[int],
        positions_m: np.ndarray,
        headings_rad: np.ndarray,
        masses_kg: list[np.ndarray | None] | None,
        moments_kgm2: list[np.ndarray | None] | None,
    ) -> None:
        """:meth:`SharedWorld.reset_copies` for copies of this space (global copy indices)."""
        n = self.n_robots
        local = [copy - self.first for copy in copies]
        old = [item for k in local for item in self._copy_items[k]]
        if old:
            self.space.remove(*old)
            self.space._removed_shapes.clear()  # as in World.reset
        params = self._params
        moments = np.empty((len(copies), n))
        for j, (copy, k) in enumerate(zip(copies, local)):
            rows = slice(k * n, (k + 1) * n)
            mass = None if masses_kg is None else masses_kg[j]
            moment = None if moments_kgm2 is None else moments_kgm2[j]
            self._masses_kg[rows] = params.mass_kg[rows] if mass is None else np.asarray(mass, float)
            moments[j] = params.moment_kgm2[rows] if moment is None else np.asarray(moment, float)
            self._moments_kgm2[rows] = moments[j]
            self._robot_contacts[copy * n : (copy + 1) * n] = 0
            self._static_contacts[copy * n : (copy + 1) * n] = 0
        # One call for all reset copies: every robot body, then every control body, so that after
        # a reset of the whole space the rows are two contiguous runs (slices, not index arrays).
        local_rows = (np.asarray(local)[:, None] * n + np.arange(n)).reshape(-1)
        items, bodies, controls = _add_robot_bodies(
            self.space, params.rows(local_rows), self._dynamics, (positions_m + self.origins_m[local][:, None]).reshape(-1, 2),
            headings_rad.reshape(-1), self._masses_kg[local_rows], moments.reshape(-1),
            robot_indices=self.first * n + local_rows, control_bodies=self._joint_drive,
        )
        robot_ids = np.array([b.id for b in bodies], dtype=np.int64)  # Body.id is a Python property: read once
        control_ids = np.array([b.id for b in controls], dtype=np.int64)
        robot_items, control_items = items[: 2 * len(bodies)], items[2 * len(bodies) :]
        for j, k in enumerate(local):
            self._copy_items[k] = robot_items[2 * j * n : 2 * (j + 1) * n] + control_items[3 * j * n : 3 * (j + 1) * n]
            self.copy_bodies[k] = bodies[j * n : (j + 1) * n]
            self._copy_controls[k] = controls[j * n : (j + 1) * n]
            self._copy_robot_ids[k] = robot_ids[j * n : (j + 1) * n]
            self._copy_control_ids[k] = control_ids[j * n : (j + 1) * n]
        self._grip_limit_n = self._masses_kg * _LATERAL_GRIP_MPS2
        self._set_drive_scales()
        self._started[local] = True
        self._init_batch()

    def _set_drive_scales(self) -> None:
        # Force per m/s (torque per rad/s) that changes a robot's velocity by that much in one substep.
        substep_s = self._physics.substep_s
        self._mass_per_substep = self._masses_kg / substep_s
        """(rows,) mass / substep, kg/s."""
        self._moment_per_substep = self._moments_kgm2 / substep_s
        """(rows,) moment of inertia / substep, kg m^2/s."""

    def _init_batch(self) -> None:
        """Locate every row's robot and control body in pymunk's native body order."""
        ids = self._ids_buffer
        ids.clear()
        pmb.get_space_bodies(self.space, pmb.BodyFields.BODY_ID, ids)
        native_ids = np.frombuffer(ids.int_buf(), dtype=np.int64)
        self._n_bodies = len(native_ids)
        by_id = np.argsort(native_ids)
        sorted_ids = native_ids[by_id]

        def native_rows(wanted: np.ndarray) -> slice | np.ndarray:
            rows = by_id[np.searchsorted(sorted_ids, wanted)]
            if not np.array_equal(native_ids[rows], wanted):
                raise RuntimeError("SharedWorld: a robot or control body is missing from its pymunk space")
            return _as_slice(rows.tolist())

        self._robot_rows = native_rows(np.concatenate(self._copy_robot_ids))
        self._control_rows = native_rows(np.concatenate(self._copy_control_ids))
        if self._write_values.shape[0] != self._n_bodies:
            # Rebound only when the body count changes (copies starting); pymunk never frees a
            # Buffer, so the buffer object itself stays.
            self._write_values = np.zeros((self._n_bodies, 3))
            self._write_buffer.set_float_buf(self._write_values.reshape(-1))

    def _make_buffers(self) -> None:
        self._buffer = pmb.Buffer()
        self._ids_buffer = pmb.Buffer()
        self._write_buffer = pmb.Buffer()
        self._write_values = np.zeros((self._n_bodies, 3))
        if self._write_values.size:
            self._write_buffer.set_float_buf(self._write_values.reshape(-1))
        self._reset_batch_io()

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        for name in ("_buffer", "_ids_buffer", "_write_buffer", *self._BATCH_IO):  # cffi objects do not pickle; rebuilt on load
            state.pop(name, None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._make_buffers()
        # An unpickled body has a new id, and pymunk re-adds the bodies in the order it lists them,
        # not in the native order that partial resets had permuted: locate every row again.
        self._copy_robot_ids = [np.array([b.id for b in bodies], dtype=np.int64) for bodies in self.copy_bodies]
        self._copy_control_ids = [np.array([b.id for b in bodies], dtype=np.int64) for bodies in self._copy_controls]
        if self._started.any():
            self._init_batch()

    def _on_robot_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        shape_a, shape_b = arbiter.shapes
        self._robot_contacts[shape_a.robot_index] += 1
        self._robot_contacts[shape_b.robot_index] += 1
        if self.pair_log is not None:
            self.pair_log.append((shape_a.robot_index, shape_b.robot_index))

    def _on_static_contact(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        for shape in arbiter.shapes:
            if shape.collision_type == ROBOT_COLLISION_TYPE:
                self._static_contacts[shape.robot_index] += 1

    def substep_kinematic(self, speed_mps: np.ndarray, turn_rate_radps: np.ndarray) -> None:
        """One substep of the kinematic model: the joints' (:class:`World`'s), or with the force
        drive the bounded force and torque that bring each robot's velocity and turn rate to
        the commanded ones within the substep (see :class:`SharedWorld`)."""
        if self._joint_drive:
            super().substep_kinematic(speed_mps, turn_rate_radps)
            return
        self._check_ready()
        robots = self._read_all()[self._robot_rows]
        headings = robots[:, 0] + self._lead_s * robots[:, 5]  # the heading while the new velocity acts
        per_substep = self._mass_per_substep
        force_x = (speed_mps * np.cos(headings) - robots[:, 3]) * per_substep
        force_y = (speed_mps * np.sin(headings) - robots[:, 4]) * per_substep
        torque = (turn_rate_radps - robots[:, 5]) * self._moment_per_substep
        # The pivot joint clamps its impulse vector's length (cpvclamp), not each component.
        length = np.sqrt(force_x * force_x + force_y * force_y)
        scale = np.minimum(1.0, self._force_limit_n / np.maximum(length, _TINY_FORCE_N))
        torque_limit = self._torque_limit_nm
        torque = np.minimum(np.maximum(torque, -torque_limit), torque_limit)
        forces = self._write_values
        rows = self._robot_rows
        forces[rows, 0] = force_x * scale
        forces[rows, 1] = force_y * scale
        forces[rows, 2] = torque
        self._write_bodies(_FORCE_FIELDS)
        _step_space(self.space, self._physics.substep_s)

    def _local_xy(self, rows: np.ndarray) -> np.ndarray:
        # x - origin is exact (Sterbenz) for a robot inside its region: the frame change adds no error.
        return rows[:, 1:3] - self._origin_of_row

    def _check_ready(self) -> None:
        if not self._started.all():
            never = (self.first + np.flatnonzero(~self._started)).tolist()
            raise RuntimeError(f"SharedWorld: copies {never} were never reset")


_TINY_FORCE_N = 1e-300
"""Floor of the force's length in the force drive's clamp (a zero force divides nothing), N."""

_REGION_GAP_M = 1.0
"""Free space between the outer wall faces of neighbouring copies' regions, m."""


def region_origins(arena: ArenaConfig, n_copies: int) -> np.ndarray:
    """(M, 2) arena origins of M copies on a near-square grid, row by row, m.

    The pitch is the arena plus both walls plus ``_REGION_GAP_M``: wall segments lie one
    thickness outside the border and are as thick again, so a region spans ``size + 4 t``.
    """
    t = arena.wall_thickness_m
    pitch_x = arena.width_m + 4.0 * t + _REGION_GAP_M
    pitch_y = arena.height_m + 4.0 * t + _REGION_GAP_M
    columns = int(np.ceil(np.sqrt(n_copies)))
    index = np.arange(n_copies)
    return np.stack([(index % columns) * pitch_x, (index // columns) * pitch_y], axis=1).astype(np.float64)


_NO_PAIRS = np.zeros((0, 2), dtype=np.int64)
_NO_PAIRS.flags.writeable = False  # shared by every step without a contact


def _popped_pairs(log: list[tuple[int, int]] | None) -> np.ndarray:
    """(P, 2) int64 rows of a contact-pair log, which is then emptied in place (it is shared)."""
    if not log:
        return _NO_PAIRS
    pairs = np.array(log, dtype=np.int64)
    log.clear()
    return pairs
