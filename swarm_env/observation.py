"""Observations: the public named layout, and assembly from the sensor readings.

Every robot gets the same fixed-size float32 vector.  Read it through :class:`ObsLayout`, never
by magic indices::

    layout = env.obs_layout
    rng = layout.get(obs_batch, "beacon_range_m")          # (B,)
    nbr = layout.get(obs_batch, "nbr_range_m")             # (B, K)

Scalar fields come back with shape ``(B,)``, neighbour fields with shape ``(B, K)``, and
``nbr_message`` (``message_dim`` D > 0: the messages heard, :mod:`swarm_env.messages`) with
shape ``(B, K, D)``; the message block follows the neighbour fields.  A task
(:mod:`swarm_env.tasks`, ``config.task``) appends its own scalar fields after the engine's; they
are named in the layout like the others (``layout.task_names``).  Neighbour
fields hold the K robots with the shortest sensed range (of the nearest few within radio range),
shortest first; empty slots come last, zero with ``nbr_valid = 0``.  Ranges are fused RSSI/IR estimates (eq. 1) of centre distances; bearings are
relative to the robot's heading (eq. 4), given as sine and cosine so they are continuous.
With ``SensorConfig.ir_static_rays`` = K_s > 0 (opt-in) two blocks of K_s entries follow the
neighbour fields: ``static_range_m`` and ``static_valid``, the IR rays to the walls and obstacles
at the fixed body-frame bearings ``layout.static_bearings_rad`` (:mod:`swarm_env.static_ir`);
they come back with shape ``(B, K_s)``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from .channel import channel_age_bound_s
from .config import SwarmConfig, robot_type_names
from .formations import slot_offsets
from .robots import robot_type_of
from .sensors import Readings
from .static_ir import ray_bearings_rad
from .tasks import ObsField, task_class

# (name, bound kind, description): the kind selects the bounds in ObsLayout.bounds ("unit" [-1, 1],
# "flag" [0, 1], "range", "vector", "age"); a scalar field has width 1, a neighbour field width K.
_SCALAR_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("heading_sin", "unit", "sine of the magnetometer heading"),
    ("heading_cos", "unit", "cosine of the magnetometer heading"),
    ("command_speed", "unit", "last applied forward-speed command, fraction of the limit"),
    ("command_turn", "unit", "last applied turn-rate command, fraction of the limit"),
    ("node_active", "flag", "1 if the robot's node is active now"),
    ("activation_phase", "flag", "elapsed fraction of the activation timer's interval"),
    ("beacon_range_m", "range", "fused distance to the own node's beacon, m"),
    ("beacon_bearing_sin", "unit", "sine of the relative bearing to the own beacon"),
    ("beacon_bearing_cos", "unit", "cosine of the relative bearing to the own beacon"),
    ("beacon_valid", "flag", "1 if the own beacon is sensed"),
    ("slot_body_x_m", "vector", "estimated vector to the own slot, body frame forward, m"),
    ("slot_body_y_m", "vector", "estimated vector to the own slot, body frame left, m"),
)
_RADIO_SCALAR_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("beacon_age_s", "age", "time since the own beacon's last packet, s (radio channels only)"),
)
_NEIGHBOUR_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("nbr_range_m", "range", "fused distance to each neighbour, m"),
    ("nbr_bearing_sin", "unit", "sine of the relative bearing to each neighbour"),
    ("nbr_bearing_cos", "unit", "cosine of the relative bearing to each neighbour"),
    ("nbr_valid", "flag", "1 if the neighbour slot holds a sensed robot"),
    ("nbr_same_node", "flag", "1 if the neighbour belongs to the robot's own node"),
)
_RADIO_NEIGHBOUR_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("nbr_age_s", "age", "time since each neighbour's last packet, s (radio channels only)"),
)
_STATIC_RAY_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("static_range_m", "range", "IR range from the centre to the wall or obstacle surface along each static ray (bearing 2 pi k / K_s), m; 0 = no reading (ir_static_rays > 0 only)"),
    ("static_valid", "flag", "1 if the static ray holds an in-band IR reading (ir_static_rays > 0 only)"),
)
_MESSAGE_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("nbr_message", "unit", "last message received from each neighbour, D values in [-1, 1] (message_dim > 0 only)"),
    ("nbr_message_age_s", "message_age", "time since that message was sent, s; the bound when none yet (message_dim > 0 only)"),
)
"""The message block (``message_dim`` D > 0): ``nbr_message`` is K D wide, slot-major (neighbour k's
D values together), ``nbr_message_age_s`` K wide; after the neighbour fields and the static rays,
before a task's."""
_ALL_ENGINE_NAMES = frozenset(
    name
    for name, _, _ in (
        *_SCALAR_FIELDS, *_RADIO_SCALAR_FIELDS, *_NEIGHBOUR_FIELDS, *_RADIO_NEIGHBOUR_FIELDS, *_STATIC_RAY_FIELDS,
        *_MESSAGE_FIELDS,
    )
)
"""Every engine field name on any channel: a task field may take none of them."""


@dataclass(frozen=True)
class ObsLayout:
    """Named slices of the observation vector."""

    n_neighbours: int
    """K, the number of neighbour entries."""
    range_bound_m: float
    """Upper bound of every range field, m (fused readings are clipped to it)."""
    vector_bound_m: float
    """Bound of the slot-vector components, m."""
    age_bound_s: float | None = None
    """Bound of the packet-age fields, s (the radio's expiry); None: the ideal channel, no age fields."""
    message_dim: int = 0
    """D, the values of one message (``message_dim``); 0: no message fields."""
    message_age_bound_s: float = 1.0
    """Bound of ``nbr_message_age_s``, s (``radio_expire_s``): the age of a slot with no message yet."""
    task_fields: tuple[ObsField, ...] = ()
    """The task's scalar fields (:mod:`swarm_env.tasks`), after the engine's; () for the default task."""
    robot_types: tuple[str, ...] = ()
    """Names of the robot types of a swarm of several types: each adds a flag ``type_NAME`` (the
    robot's own type) and a neighbour flag ``nbr_type_NAME``; () with one type (no type fields)."""
    n_static_rays: int = 0
    """K_s, the number of static IR rays (``SensorConfig.ir_static_rays``); 0: no static-ray fields."""
    slices: dict[str, slice] = field(init=False, repr=False)
    """Field name -> slice of the observation vector."""

    def __post_init__(self) -> None:
        slices: dict[str, slice] = {}
        start = 0
        for name, _, _ in self._scalar_fields:
            slices[name] = slice(start, start + 1)
            start += 1
        for name, _, _ in self._neighbour_fields:
            slices[name] = slice(start, start + self.n_neighbours)
            start += self.n_neighbours
        for name, _, _ in self._static_fields:
            slices[name] = slice(start, start + self.n_static_rays)
            start += self.n_static_rays
        if self.message_dim:
            slices["nbr_message"] = slice(start, start + self.n_neighbours * self.message_dim)
            start += self.n_neighbours * self.message_dim
            slices["nbr_message_age_s"] = slice(start, start + self.n_neighbours)
            start += self.n_neighbours
        for task_field in self.task_fields:
            if task_field.name in slices or task_field.name in _ALL_ENGINE_NAMES:
                raise ValueError(f"task observation field {task_field.name!r} has the name of an engine field")
            slices[task_field.name] = slice(start, start + 1)
            start += 1
        object.__setattr__(self, "slices", slices)

    @functools.cached_property
    def _scalar_fields(self) -> tuple[tuple[str, str, str], ...]:
        fields = _SCALAR_FIELDS if self.age_bound_s is None else _SCALAR_FIELDS + _RADIO_SCALAR_FIELDS
        return fields + tuple((f"type_{name}", "flag", f"1 if the robot is of type {name!r}") for name in self.robot_types)

    @functools.cached_property
    def _neighbour_fields(self) -> tuple[tuple[str, str, str], ...]:
        fields = _NEIGHBOUR_FIELDS if self.age_bound_s is None else _NEIGHBOUR_FIELDS + _RADIO_NEIGHBOUR_FIELDS
        return fields + tuple((f"nbr_type_{name}", "flag", f"1 if the neighbour is of type {name!r} (its packets tell)")
                              for name in self.robot_types)

    @functools.cached_property
    def first_column(self) -> dict[str, int]:
        """Field name -> index of its first column in the observation vector."""
        return {name: piece.start for name, piece in self.slices.items()}

    @functools.cached_property
    def type_columns(self) -> tuple[slice, slice]:
        """The columns of every ``type_NAME`` flag and of every ``nbr_type_NAME`` block, in type
        order: each set is adjacent (the last scalars, the last neighbour blocks)."""
        if not self.robot_types:
            raise ValueError("ObsLayout.type_columns: the layout has no robot types (robot_types is empty)")
        first, last = self.robot_types[0], self.robot_types[-1]
        return (slice(self.slices[f"type_{first}"].start, self.slices[f"type_{last}"].stop),
                slice(self.slices[f"nbr_type_{first}"].start, self.slices[f"nbr_type_{last}"].stop))

    @property
    def _static_fields(self) -> tuple[tuple[str, str, str], ...]:
        return _STATIC_RAY_FIELDS if self.n_static_rays > 0 else ()

    @property
    def size(self) -> int:
        """Length of the observation vector."""
        return self.engine_size + len(self.task_fields)

    @functools.cached_property
    def engine_size(self) -> int:
        """Length of the engine's part of the vector (the task's fields follow it)."""
        message_width = (self.message_dim + 1) * self.n_neighbours if self.message_dim else 0
        return (len(self._scalar_fields) + len(self._neighbour_fields) * self.n_neighbours
                + len(self._static_fields) * self.n_static_rays + message_width)

    @functools.cached_property
    def scalar_names(self) -> tuple[str, ...]:
        """The per-robot fields, in vector order (they come first)."""
        return tuple(name for name, _, _ in self._scalar_fields)

    @functools.cached_property
    def neighbour_names(self) -> tuple[str, ...]:
        """The per-neighbour blocks of K entries each, in vector order (after the scalars)."""
        return tuple(name for name, _, _ in self._neighbour_fields)

    @functools.cached_property
    def static_names(self) -> tuple[str, ...]:
        """The per-ray blocks of K_s entries each, in vector order (after the neighbour blocks; () without rays)."""
        return tuple(name for name, _, _ in self._static_fields)

    @functools.cached_property
    def static_bearings_rad(self) -> np.ndarray:
        """(K_s,) body-frame bearing of each static ray, ``2 pi k / K_s`` wrapped to (-pi, pi], rad."""
        return ray_bearings_rad(self.n_static_rays)

    @functools.cached_property
    def message_names(self) -> tuple[str, ...]:
        """The message block's fields, in vector order (after the static rays'); () without messages."""
        return tuple(name for name, _, _ in _MESSAGE_FIELDS) if self.message_dim else ()

    @functools.cached_property
    def task_names(self) -> tuple[str, ...]:
        """The task's fields, in vector order (last)."""
        return tuple(f.name for f in self.task_fields)

    @property
    def names(self) -> tuple[str, ...]:
        """All field names, in vector order."""
        return tuple(self.slices)

    @staticmethod
    def describe() -> dict[str, str]:
        """Field name -> one-line description (docs/observation.md is generated from it: tools/docs_tables.py)."""
        fields = (*_SCALAR_FIELDS, *_RADIO_SCALAR_FIELDS, *_NEIGHBOUR_FIELDS, *_RADIO_NEIGHBOUR_FIELDS, *_STATIC_RAY_FIELDS,
                  *_MESSAGE_FIELDS)
        return {name: text for name, _, text in fields}

    def get(self, obs: np.ndarray, name: str) -> np.ndarray:
        """The field ``name`` of a (..., size) observation array: (...,), (..., K), or (..., K, D)
        for ``nbr_message``."""
        if name not in self.slices:
            raise KeyError(f"unknown observation field {name!r}; fields: {', '.join(self.slices)}")
        if name == "nbr_message":
            return obs[..., self.slices[name]].reshape(*obs.shape[:-1], self.n_neighbours, self.message_dim)
        if name.startswith("nbr_") or name in self.static_names:
            return obs[..., self.slices[name]]
        return obs[..., self.slices[name].start]

    @functools.cached_property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) float32 vectors of the observation space (computed once)."""
        limits = {
            "unit": (-1.0, 1.0),
            "flag": (0.0, 1.0),
            "range": (0.0, self.range_bound_m),
            "vector": (-self.vector_bound_m, self.vector_bound_m),
            "age": (0.0, self.age_bound_s or 0.0),
            "message_age": (0.0, self.message_age_bound_s),
        }
        low = np.empty(self.size, dtype=np.float32)
        high = np.empty(self.size, dtype=np.float32)
        for name, kind, _ in (*self._scalar_fields, *self._neighbour_fields, *self._static_fields,
                              *(_MESSAGE_FIELDS if self.message_dim else ())):
            low[self.slices[name]], high[self.slices[name]] = limits[kind]
        for task_field in self.task_fields:
            low[self.slices[task_field.name]], high[self.slices[task_field.name]] = task_field.low, task_field.high
        low.flags.writeable = False
        high.flags.writeable = False
        return low, high


def obs_layout(config: SwarmConfig) -> ObsLayout:
    """The observation layout of ``config``'s env, without building one.

    Range fields are bounded by twice the radio range (fused readings may overshoot it), the
    slot vector by that plus the largest slot offset of any node, and the packet-age fields
    (shared channel only) by the radio's expiry, and so is the message age (``message_dim`` > 0).
    The task's fields (``config.task``) come last.
    """
    sensors = config.sensors
    range_bound = 2.0 * sensors.comm_range_m
    largest_offset = max(float(np.max(np.linalg.norm(slot_offsets(node), axis=1))) for node in config.formation.nodes)
    return ObsLayout(
        n_neighbours=sensors.n_neighbours,
        range_bound_m=range_bound,
        vector_bound_m=range_bound + largest_offset,
        age_bound_s=channel_age_bound_s(config.radio),
        message_dim=config.control.message_dim,
        message_age_bound_s=config.radio.radio_expire_s,
        task_fields=task_class(config.task.task).observation_fields,
        robot_types=observed_robot_types(config),
        n_static_rays=sensors.ir_static_rays,
    )


def observed_robot_types(config: SwarmConfig) -> tuple[str, ...]:
    """The robot types the observation names (declaration order): those the swarm's robots
    have, when there are several; () for a swarm of one type (its layout has no type fields)."""
    in_use = set(robot_type_of(config).tolist())
    names = robot_type_names(config)
    return tuple(names[k] for k in sorted(in_use)) if len(in_use) > 1 else ()


def build_observations(
    layout: ObsLayout,
    readings: Readings,
    *,
    commands_normalised: np.ndarray,
    active_robot: np.ndarray,
    phase: float | np.ndarray,
    slot_offsets_m: np.ndarray,
    same_node: np.ndarray,
    robot_type: np.ndarray | None = None,
    nbr_type: np.ndarray | None = None,
    static_rays: tuple[np.ndarray, np.ndarray] | None = None,
    fast_trig: bool = False,
) -> np.ndarray:
    """(N, size) float32 observations, clipped into the layout's bounds; the message block
    (``message_dim`` > 0) and the task's fields are left for the engine to write.

    ``static_rays`` is the (N, K_s) sensed ranges (m) and validity flags of the static IR rays
    (:func:`swarm_env.static_ir.static_ir_readings`), given when the layout has them.

    ``phase`` is the activation timer's phase, one value for all robots or (N,) per robot.
    With ``layout.robot_types``, ``robot_type`` (N,) and ``nbr_type`` (N, K) are the robot's and
    each listed neighbour's type as an index into them (-1: an empty slot).

    ``slot_offsets_m`` are the slots' offsets from the beacon in the arena frame (part of the
    formation definition every robot knows); they are rotated into the body frame with the
    *sensed* heading, so magnetometer error shows up in the slot estimate as it would on a robot.

    ``fast_trig`` (the vector env's ``sensing="fast"``): the sines and cosines of the heading and
    bearings in float32 (a few float32 roundings apart from the default's float64 ones).
    """
    n = readings.heading_rad.shape[0]
    obs = np.empty((n, layout.size), dtype=np.float32)
    # Every field is written straight into its columns (ufuncs with ``out=`` there run in
    # float64 and round once into float32, as a cast of the float64 result would): no stacked
    # float64 copy of the fields.  Fields not in the layout (the radio's ages on the ideal
    # channel) are skipped.
    column, block = layout.first_column, layout.slices
    # numpy's float32 sin and cos run SIMD loops (about 0.5 ns an element), its float64 ones
    # call libm per element (11-15 ns here): the opt-in path takes float32, the observation's type
    angle = _as_float32 if fast_trig else _unchanged
    heading = angle(readings.heading_rad)
    sin_h, cos_h = np.sin(heading), np.cos(heading)
    # Invalid links carry 0 in every reading (see `Readings`), so their sines are already 0;
    # cosines and the slot vector need the mask.  Masks multiply: cheaper than np.where.
    beacon_valid = readings.beacon_valid
    beacon_mask = beacon_valid.astype(np.float64)
    beacon_bearing = angle(readings.beacon_bearing_rad)
    cos_b = np.cos(beacon_bearing) * beacon_mask
    beacon_range = readings.beacon_range_m
    off_x, off_y = slot_offsets_m[:, 0], slot_offsets_m[:, 1]
    # Only ranges and the slot vector can leave their bounds (noisy RSSI over-reads); the sines,
    # cosines, flags, phase and clipped commands are in range by construction.  Clipping before
    # the cast to float32 gives the same values as after it (rounding is monotone).
    bound = layout.vector_bound_m
    sin_b = np.sin(beacon_bearing)
    np.maximum(np.minimum((beacon_range * cos_b + cos_h * off_x + sin_h * off_y) * beacon_mask, bound), -bound,
               out=obs[:, column["slot_body_x_m"]])
    np.maximum(np.minimum((beacon_range * sin_b - sin_h * off_x + cos_h * off_y) * beacon_mask, bound), -bound,
               out=obs[:, column["slot_body_y_m"]])
    obs[:, column["heading_sin"]] = sin_h
    obs[:, column["heading_cos"]] = cos_h
    obs[:, column["command_speed"]] = commands_normalised[:, 0]
    obs[:, column["command_turn"]] = commands_normalised[:, 1]
    obs[:, column["node_active"]] = active_robot
    obs[:, column["activation_phase"]] = phase
    np.minimum(beacon_range, layout.range_bound_m, out=obs[:, column["beacon_range_m"]])
    obs[:, column["beacon_bearing_sin"]] = sin_b
    obs[:, column["beacon_bearing_cos"]] = cos_b
    obs[:, column["beacon_valid"]] = beacon_valid
    valid = readings.nbr_valid
    np.minimum(readings.nbr_range_m, layout.range_bound_m, out=obs[:, block["nbr_range_m"]])
    nbr_bearing = angle(readings.nbr_bearing_rad)
    np.sin(nbr_bearing, out=obs[:, block["nbr_bearing_sin"]])
    np.multiply(np.cos(nbr_bearing), valid, out=obs[:, block["nbr_bearing_cos"]])
    obs[:, block["nbr_valid"]] = valid
    obs[:, block["nbr_same_node"]] = same_node & valid
    if "beacon_age_s" in column:  # the radio's fields
        obs[:, column["beacon_age_s"]] = readings.beacon_age_s
        obs[:, block["nbr_age_s"]] = readings.nbr_age_s
    if layout.robot_types:  # all types' flags in one pass each: their columns are adjacent
        own_columns, nbr_columns = layout.type_columns
        kinds = np.arange(len(layout.robot_types))
        np.equal(robot_type[:, None], kinds, out=obs[:, own_columns])
        # (N, T K) columns type by type, each a block of K: a view of obs as (N, T, K)
        np.equal(nbr_type[:, None, :], kinds[:, None], out=obs[:, nbr_columns].reshape(n, len(kinds), -1))
    if layout.n_static_rays:
        if static_rays is None:
            raise ValueError("build_observations: the layout has static IR rays (n_static_rays > 0) but static_rays is None")
        ray_range, ray_valid = static_rays
        obs[:, layout.slices["static_range_m"]] = np.minimum(ray_range, layout.range_bound_m)
        obs[:, layout.slices["static_valid"]] = ray_valid
    # the message block (message_dim > 0) is the engine's to write: it knows what was sent
    return obs


def _as_float32(values: np.ndarray) -> np.ndarray:
    """``values`` rounded to float32 (``fast_trig``: numpy's SIMD sin and cos loops)."""
    return values.astype(np.float32)


def _unchanged(values: np.ndarray) -> np.ndarray:
    """``values`` as they are (the default: float64 sin and cos)."""
    return values
