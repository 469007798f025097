"""Configuration: one frozen dataclass per concern, SI units throughout.

Every field carries a one-line docstring with its unit.  Values are validated once, in
``__post_init__``; an invalid value raises ``ValueError`` naming the field, the value and what
is allowed.  Strings given for enum fields (``activation="simultaneous"``) are converted to the
enum there, so the rest of the code only ever sees enums.

``SwarmConfig`` aggregates the concerns and round-trips through plain dicts, YAML and JSON
(:meth:`SwarmConfig.to_dict`, :meth:`SwarmConfig.from_dict`, :meth:`SwarmConfig.to_yaml`,
:meth:`SwarmConfig.from_yaml`).  :meth:`SwarmConfig.with_overrides` applies flat keyword
overrides (``noise=False``, ``switch_interval_s=2.0``): every field name is unique across the
sub-configs, so a flat name always identifies one field.  A list given for a tuple field (as YAML
and JSON give them) becomes the tuple the field holds, there and only there.

:func:`parse_assignment` reads the ``KEY=VALUE`` text of every command line (``swarm-eval --set``
and ``SPEC@FIELD=VALUE``, ``swarm-train --set`` and ``--hp``): one set of rules for all of them.
"""

from __future__ import annotations

import dataclasses
import difflib
import enum
import functools
import json
import math
import re
import typing
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import tasks
from .slots import shape_offsets

# ----------------------------------------------------------------------------------------------
# Enumerations (never stringly-typed switches)
# ----------------------------------------------------------------------------------------------


class Activation(str, enum.Enum):
    """Which nodes may move at a given time."""

    ALTERNATING = "alternating"  #: one node at a time, in sequence (the paper's mechanism)
    SIMULTANEOUS = "simultaneous"  #: every node always active (the paper's baseline)
    ADAPTIVE = "adaptive"  #: the turn goes to the node with the largest sensed slot error (the paper's future work)


class InactiveMode(str, enum.Enum):
    """What the robots of an inactive node do with their commands."""

    SCALE = "scale"  #: both commands scaled by ``inactive_command_scale``
    HOLD = "hold"  #: stand still, backing away only from a robot sensed too close in front
    TURN_ONLY = "turn_only"  #: no forward motion; the turn command scaled by ``inactive_command_scale``


class RadioMac(str, enum.Enum):
    """Medium access of the shared radio channel that carries RSSI and identities."""

    IDEAL = "ideal"  #: every listed link is heard every step (no channel model)
    ALOHA = "aloha"  #: slotted ALOHA: each packet takes a random slot of the step
    TDMA = "tdma"  #: the active nodes own collision-free slots; the inactive ones share the rest by ALOHA


class Fusion(str, enum.Enum):
    """How RSSI and IR distances are combined (eq. 1)."""

    INVERSE_VARIANCE = "inverse_variance"  #: alpha = var_IR / (var_IR + var_RSSI)
    FIXED = "fixed"  #: alpha = ``fusion_alpha`` (the paper)


class FusionGate(str, enum.Enum):
    """Which IR readings enter the fusion (eq. 1)."""

    RSSI = "rssi"  #: only those within ``fusion_gate_sigma`` of the RSSI distance (static shadowing can lock a link out)
    HISTORY = "history"  #: also those that agree with the same link's previous IR reading


class Shape(str, enum.Enum):
    """Slot pattern of the robots of one node around its ghost node."""

    RING = "ring"  #: robots equally spaced on a circle around the ghost node
    TRIANGLE = "triangle"  #: robots on the perimeter of an equilateral triangle
    SQUARE = "square"  #: robots on the perimeter of a square
    LINE = "line"  #: robots on a line through the ghost node
    POINTS = "points"  #: explicit slot offsets given in ``NodeSpec.points_m``


class Assignment(str, enum.Enum):
    """How robots are matched to slots at reset."""

    INDEX = "index"  #: robot i takes slot i
    HUNGARIAN = "hungarian"  #: minimum total distance from the initial positions


class ObstacleKind(str, enum.Enum):
    """Geometry of a static obstacle."""

    CIRCLE = "circle"
    BOX = "box"


class Dynamics(str, enum.Enum):
    """Robot motion model inside the physics engine."""

    KINEMATIC = "kinematic"  #: commands tracked through joints with bounded force
    DYNAMIC = "dynamic"  #: differential drive with wheel forces, mass and inertia


class LowLevel(str, enum.Enum):
    """Low-level tracking controller between the action and the wheels (dynamic model only)."""

    NONE = "none"  #: raw commands mapped to wheel forces with the nominal parameters
    NOMINAL = "nominal"  #: feedback on the velocity error with nominal parameters
    NOMINAL_ADAPTIVE = "nominal+adaptive"  #: plus RLS estimates and Lyapunov adaptive gain
    ADAPTIVE = "adaptive"  #: plus the sliding-mode robust term (eq. 14)


class SafetyFilter(str, enum.Enum):
    """Which safety filter ``step`` applies to the actions before actuation."""

    OFF = "off"
    CBF = "cbf"


class ActionType(str, enum.Enum):
    """What a robot's action is."""

    CONTINUOUS = "continuous"  #: Box(-1, 1, (2,)): speed and turn rate as fractions of the limits
    DISCRETE = "discrete"  #: Discrete(K): an index into the action table (``swarm_env.action_table``)


class RewardPreset(str, enum.Enum):
    """Which set of reward terms the env pays (``swarm_env.rewards``)."""

    V1 = "v1"  #: formation shaping, deviation, distance, energy, near-miss, collision, success terms
    V2 = "v2"  #: v1's terms plus settled, in-slot distance and final deviation (docs/training.md, "Reward v2")


class RlsRate(str, enum.Enum):
    """How often the low level's RLS estimator (eq. 12) updates in the dynamic model."""

    CONTROL = "control"  #: once per env step, on the step's mean input and motion
    SUBSTEP = "substep"  #: at every physics substep, on that substep's input and motion


# ----------------------------------------------------------------------------------------------
# Validation helpers: each raises ValueError naming the field, the value and what is allowed
# ----------------------------------------------------------------------------------------------


MAX_MAGNITUDE = 1.0e6
"""Largest magnitude of any numeric config field (SI units): larger values are typos, and would
overflow the physics (a value of 1e300 used to pass into pymunk)."""
MAX_ROBOTS = 65_536
"""Most robots in one swarm.  Up to 4,096 robots the sensors keep dense (N, N + 2) link tables
(about 48 N^2 bytes per copy, 0.8 GB at 4,096); above, sparse ones of a few dozen links per
robot (see ``swarm_env.sensors``), and the whole process takes about 90 MB plus 19 kB per
robot (275 MB at 10,000 robots, measured): this bound keeps one swarm near 1.5 GB."""
_INT_BOUNDS = {
    "n_robots": MAX_ROBOTS,
    "n_neighbours": 64,
    "substeps": 1000,
    "solver_iterations": 1000,
    "max_cycles": 10_000_000,
    "width_px": 8192,
    "trail_steps": 100_000,
    "render_fps": 1000,
}
"""Upper bounds of the integer fields (others: ``MAX_MAGNITUDE``)."""
SUBSTEP_TRAVEL_FRACTION = 0.25
"""Largest move of a robot in one physics substep, as a fraction of the thinnest collider (the
robot radius, the wall half-thickness, the smallest obstacle half-size).  pymunk has no
continuous collision detection: a body that moves further than its own size in a substep can
pass through a wall."""


def robot_count(value: Any) -> int:
    """``value`` as a robot count (an int or numpy integer in 1..``MAX_ROBOTS``), checked before
    anything is built for it; ValueError naming ``n_robots`` otherwise."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) or not 1 <= value <= MAX_ROBOTS:
        raise ValueError(
            f"n_robots = {value!r} is invalid: must be an integer in 1..{MAX_ROBOTS:,} (one swarm's memory "
            "grows with N: about 19 kB per robot)"
        )
    return int(value)


def _fail(owner: str, name: str, value: Any, allowed: str) -> None:
    raise ValueError(f"{owner}.{name} = {value!r} is invalid: {allowed}")


def close_names(name: Any, allowed: Any) -> list[str]:
    """The allowed names closest to a mistyped ``name`` (:func:`difflib.get_close_matches`, at
    most three, best first; empty when none is close)."""
    return difflib.get_close_matches(str(name), sorted({str(a) for a in allowed}), n=3)


def did_you_mean(name: Any, allowed: Any) -> str:
    """``" (did you mean 'x'?)"`` for a mistyped ``name`` (:func:`close_names`), or ``""``."""
    close = close_names(name, allowed)
    return f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""


def unknown_fields_message(unknown: Any, allowed: Any) -> str:
    """``unknown field(s) [...] (...: did you mean ...?); allowed: [...]``: each allowed name once
    (sorted), and a suggestion for every unknown name close to an allowed one."""
    allowed = sorted(set(allowed))
    unknown = sorted(unknown)
    hints = [f"{name!r}: did you mean {' or '.join(repr(c) for c in close)}?"
             for name in unknown if (close := close_names(name, allowed))]
    hint = f" ({'; '.join(hints)})" if hints else ""
    return f"unknown field(s) {unknown}{hint}; allowed: {allowed}"


@functools.lru_cache(maxsize=None)
def _scalar_kinds(cls: type) -> tuple[tuple[str, type], ...]:
    """The fields of ``cls`` annotated plain ``float``, ``int`` or ``bool``, with that type."""
    hints = typing.get_type_hints(cls)
    return tuple((f.name, hints[f.name]) for f in dataclasses.fields(cls) if hints[f.name] in (float, int, bool))


def _normalise_scalars(obj: Any) -> None:
    """Check and normalise every plain numeric and boolean field of ``obj`` (run first in each
    section's ``__post_init__``): booleans must be ``bool`` (numpy's too); integers may be numpy
    integers and are stored as ``int``, within ``_INT_BOUNDS``; floats may be any real number
    type and are stored as ``float``, finite and within ``MAX_MAGNITUDE``."""
    owner = type(obj).__name__
    for name, kind in _scalar_kinds(type(obj)):
        value = getattr(obj, name)
        if kind is bool:
            if not isinstance(value, (bool, np.bool_)):
                _fail(owner, name, value, "must be true or false (a bool)")
            object.__setattr__(obj, name, bool(value))
        elif kind is int:
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
                _fail(owner, name, value, "must be an integer")
            bound = _INT_BOUNDS.get(name, int(MAX_MAGNITUDE))
            if abs(int(value)) > bound:
                _fail(owner, name, value, f"must be at most {bound:,} in magnitude")
            object.__setattr__(obj, name, int(value))
        else:
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
                _fail(owner, name, value, "must be a number")
            number = float(value)
            if not math.isfinite(number) or abs(number) > MAX_MAGNITUDE:
                _fail(owner, name, value, f"must be a finite number with magnitude at most {MAX_MAGNITUDE:g}")
            object.__setattr__(obj, name, number)


MIN_POSITIVE = 1.0e-9
"""Smallest value of a field that must be positive: below it, products such as a robot's moment
of inertia (0.5 m r^2) underflow to zero."""


def _positive(obj: Any, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not _is_real(value) or not value >= MIN_POSITIVE:
            _fail(type(obj).__name__, name, value, f"must be a finite number >= {MIN_POSITIVE:g} (positive)")


def _non_negative(obj: Any, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not _is_real(value) or value < 0:
            _fail(type(obj).__name__, name, value, "must be a finite number >= 0")


def _probability(obj: Any, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not _is_real(value) or not 0.0 <= value <= 1.0:
            _fail(type(obj).__name__, name, value, "must be a probability in [0, 1]")


def _positive_int(obj: Any, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            _fail(type(obj).__name__, name, value, "must be an integer >= 1")


def _non_negative_int(obj: Any, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            _fail(type(obj).__name__, name, value, "must be an integer >= 0")


def _is_real(value: Any) -> bool:
    return (
        isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    )


def _sequence(obj: Any, name: str, what: str) -> tuple[Any, ...]:
    """Field ``name`` of ``obj`` as a tuple; ValueError naming it unless it is a list or tuple."""
    value = getattr(obj, name)
    if not isinstance(value, (list, tuple)):
        _fail(type(obj).__name__, name, value, f"must be a sequence of {what}")
    return tuple(value)


def _section(cls: type, value: Any, owner: str, name: str, index: int) -> Any:
    """Entry ``index`` of a sequence field: a ``cls`` instance or a dict of its fields."""
    if isinstance(value, cls):
        return value
    if not isinstance(value, dict):
        _fail(owner, f"{name}[{index}]", value, f"must be a {cls.__name__} or a dict of its fields")
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(value) - known)
    if unknown:
        _fail(owner, f"{name}[{index}]", value, unknown_fields_message(unknown, known))
    return cls(**value)


def _coerce_enum(obj: Any, name: str, enum_type: type[enum.Enum]) -> None:
    value = getattr(obj, name)
    if isinstance(value, enum_type):
        return
    try:
        object.__setattr__(obj, name, enum_type(value))
    except ValueError:
        allowed = ", ".join(repr(member.value) for member in enum_type)
        _fail(type(obj).__name__, name, value, f"allowed values are {allowed}")


def _coerce_point(obj: Any, name: str) -> None:
    value = getattr(obj, name)
    try:
        point = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        point = ()
    if len(point) != 2 or not all(math.isfinite(v) for v in point):
        _fail(type(obj).__name__, name, value, "must be a pair of finite numbers (x, y) in metres")
    object.__setattr__(obj, name, point)


def _coerce_points(obj: Any, name: str) -> None:
    value = getattr(obj, name)
    try:
        points = tuple(tuple(float(v) for v in p) for p in value)
    except (TypeError, ValueError):
        points = ((math.nan,),)
    if not all(len(p) == 2 and all(math.isfinite(v) for v in p) for p in points):
        _fail(type(obj).__name__, name, value, "must be a sequence of finite (x, y) pairs in metres")
    object.__setattr__(obj, name, points)


def _coerce_type_counts(node: Any) -> None:
    """``node.robot_types`` as a tuple of (name, count) pairs summing to ``node.n_robots``."""
    value = node.robot_types
    allowed = "must be a sequence of (type name, count) pairs, e.g. [[big, 2], [small, 2]]"
    pairs = []
    for pair in _sequence(node, "robot_types", "(type name, count) pairs"):
        if not isinstance(pair, (list, tuple)) or len(pair) != 2:
            _fail("NodeSpec", "robot_types", value, allowed)
        name, count = pair
        if not isinstance(name, str) or not name:
            _fail("NodeSpec", "robot_types", value, f"{allowed}; {name!r} is not a type name")
        if isinstance(count, (bool, np.bool_)) or not isinstance(count, (int, np.integer)) or count < 1:
            _fail("NodeSpec", "robot_types", value, f"{allowed}; the count of {name!r} must be an integer >= 1")
        pairs.append((name, int(count)))
    if pairs and isinstance(node.n_robots, int) and sum(count for _, count in pairs) != node.n_robots:
        _fail("NodeSpec", "robot_types", value,
              f"the counts sum to {sum(count for _, count in pairs)}; they must sum to n_robots = {node.n_robots}")
    object.__setattr__(node, "robot_types", tuple(pairs))


def _coerce_slot_types(node: Any) -> None:
    """``node.slot_types`` as a tuple of names, one per slot (``n_robots`` of them) or none."""
    value = node.slot_types
    names = _sequence(node, "slot_types", f"type names, one per slot (or {ANY_SLOT_TYPE!r})")
    if any(not isinstance(name, str) or not name for name in names):
        _fail("NodeSpec", "slot_types", value, f"must be a sequence of type names, one per slot (or {ANY_SLOT_TYPE!r})")
    if names and isinstance(node.n_robots, int) and len(names) != node.n_robots:
        _fail("NodeSpec", "slot_types", value,
              f"lists {len(names)} slot types; it must list one per slot, n_robots = {node.n_robots}")
    object.__setattr__(node, "slot_types", tuple(names))

MAX_MESSAGE_DIM = 64
"""Largest ``message_dim``: the observation grows by K (D + 1) values."""

MAX_MESSAGE_SYMBOLS = 256
"""Largest discrete message alphabet (``message_levels ** message_dim``): one robot's Discrete(K S)
action has K S entries, one output each in a Q-network."""

MAX_ACTION_TABLE_ROWS = 4096
"""Most rows of ``action_table`` (a Q-network has one output per row)."""


def _coerce_action_table(obj: Any) -> None:
    """``action_table`` as a tuple of finite (speed, turn rate) float pairs, at most
    ``MAX_ACTION_TABLE_ROWS`` of them, no row twice (the robot limits are checked by
    :class:`SwarmConfig`, which knows the robot)."""
    value = getattr(obj, "action_table")
    try:
        rows = tuple(tuple(float(v) for v in row) for row in value)
    except (TypeError, ValueError):
        rows = ((math.nan,),)
    if not all(len(row) == 2 and all(math.isfinite(v) and abs(v) <= MAX_MAGNITUDE for v in row) for row in rows):
        _fail(type(obj).__name__, "action_table", value,
              "must be a sequence of finite (forward speed m/s, turn rate rad/s) pairs")
    if len(rows) > MAX_ACTION_TABLE_ROWS:
        _fail(type(obj).__name__, "action_table", f"<{len(rows)} rows>", f"must have at most {MAX_ACTION_TABLE_ROWS} rows")
    if len(set(rows)) != len(rows):
        twice = next(row for row in rows if rows.count(row) > 1)
        _fail(type(obj).__name__, "action_table", value, f"lists the command {twice} twice (each index must mean its own command)")
    object.__setattr__(obj, "action_table", rows)


def _check_action_table(robot: RobotConfig, control: ControlConfig) -> None:
    """Every row of ``action_table`` within the robot's limits: |speed| <= ``max_speed_mps``,
    |turn rate| <= ``max_turn_rate_radps``."""
    for k, (speed, turn) in enumerate(control.action_table):
        if abs(speed) > robot.max_speed_mps or abs(turn) > robot.max_turn_rate_radps:
            _fail("ControlConfig", "action_table", control.action_table,
                  f"row {k} = ({speed:g} m/s, {turn:g} rad/s) exceeds the robot's limits: |speed| <= "
                  f"max_speed_mps = {robot.max_speed_mps:g} m/s and |turn rate| <= max_turn_rate_radps = "
                  f"{robot.max_turn_rate_radps:g} rad/s")


# ----------------------------------------------------------------------------------------------
# The concerns
# ----------------------------------------------------------------------------------------------


DEFAULT_ROBOT_TYPE = "default"
"""Name of the robot type that the sections ``robot``, ``sensors``, ``radio`` and ``energy``
describe: the robots of every node without ``robot_types``."""

ANY_SLOT_TYPE = "any"
"""A ``NodeSpec.slot_types`` entry for a slot that takes a robot of any type (not a type name)."""

OMIT_AT_DEFAULT = "omit_at_default"
"""Field metadata key: :meth:`SwarmConfig.to_dict` leaves the field out while it holds its
default, so that configs written before the field existed keep their dicts (and cache keys)."""


def _inherited() -> Any:
    """A :class:`RobotType` parameter: None (the base robot's value), left out of dicts while None."""
    return field(default=None, metadata={OMIT_AT_DEFAULT: True})


@dataclass(frozen=True)
class RobotType:
    """A named robot type: the base robot (``robot``, the IR and radio ranges and IR noise of
    ``sensors``, the packet rates of ``radio``, the battery of ``energy``) with the parameters
    given here changed; a field left None keeps the base value."""

    name: str = ""
    """Type name, as ``NodeSpec.robot_types`` refers to it (not ``"default"``: that is the base robot)."""
    diameter_m: float | None = _inherited()
    """Body diameter, m (None: ``robot.diameter_m``)."""
    mass_kg: float | None = _inherited()
    """Mass, kg (None: ``robot.mass_kg``)."""
    max_speed_mps: float | None = _inherited()
    """Largest forward (and reverse) speed, m/s (None: ``robot.max_speed_mps``)."""
    max_turn_rate_radps: float | None = _inherited()
    """Largest turn rate, rad/s (None: ``robot.max_turn_rate_radps``)."""
    max_drive_force_n: float | None = _inherited()
    """Largest drive force, N (None: ``robot.max_drive_force_n``)."""
    max_drive_torque_nm: float | None = _inherited()
    """Largest drive torque, N m (None: ``robot.max_drive_torque_nm``)."""
    ir_min_range_m: float | None = _inherited()
    """Shortest valid IR reading of the type's sensor (surface to surface), m (None: ``sensors.ir_min_range_m``)."""
    ir_max_range_m: float | None = _inherited()
    """Longest valid IR reading of the type's sensor, m (None: ``sensors.ir_max_range_m``)."""
    ir_noise_frac: float | None = _inherited()
    """Standard deviation of the type's IR noise as a fraction of the range, 1 (None: ``sensors.ir_noise_frac``)."""
    comm_range_m: float | None = _inherited()
    """Radio range of the type as a receiver (RSSI sensing), m (None: ``sensors.comm_range_m``)."""
    beacon_rx_range_m: float | None = _inherited()
    """Range within which robots of the type hear their own beacon, m (0: never; None: ``sensors.beacon_rx_range_m``)."""
    radio_active_tx_hz: float | None = _inherited()
    """Packet rate while the robot's node is active, Hz (None: ``radio.radio_active_tx_hz``)."""
    radio_inactive_tx_hz: float | None = _inherited()
    """Packet rate while the robot's node is inactive, Hz (None: ``radio.radio_inactive_tx_hz``)."""
    battery_capacity_j: float | None = _inherited()
    """Battery capacity at the start of an episode, J (None: ``energy.battery_capacity_j``)."""

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", self.name):
            _fail("RobotType", "name", self.name, "must be an identifier (letters, digits, _; it names observation fields)")
        if self.name == DEFAULT_ROBOT_TYPE:
            _fail("RobotType", "name", self.name,
                  f"{DEFAULT_ROBOT_TYPE!r} is the base robot (sections robot, sensors, radio, energy); choose another name")
        if self.name == ANY_SLOT_TYPE:
            _fail("RobotType", "name", self.name,
                  f"{ANY_SLOT_TYPE!r} marks a slot of NodeSpec.slot_types that takes any type; choose another name")
        for name in ROBOT_TYPE_SECTIONS:
            value = getattr(self, name)
            if value is None:
                continue
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)) \
                    or not math.isfinite(float(value)):
                _fail(f"RobotType {self.name!r}", name, value, "must be a finite number or None (the base robot's value)")
            object.__setattr__(self, name, float(value))

    def changes(self, section: str) -> dict[str, float]:
        """The fields this type sets in section ``section`` (``"robot"``, ``"sensors"``,
        ``"radio"`` or ``"energy"``), by field name."""
        return {name: getattr(self, name) for name, owner in ROBOT_TYPE_SECTIONS.items()
                if owner == section and getattr(self, name) is not None}


ROBOT_TYPE_SECTIONS: dict[str, str] = {
    "diameter_m": "robot", "mass_kg": "robot", "max_speed_mps": "robot", "max_turn_rate_radps": "robot",
    "max_drive_force_n": "robot", "max_drive_torque_nm": "robot",
    "ir_min_range_m": "sensors", "ir_max_range_m": "sensors", "ir_noise_frac": "sensors", "comm_range_m": "sensors",
    "beacon_rx_range_m": "sensors",
    "radio_active_tx_hz": "radio", "radio_inactive_tx_hz": "radio", "battery_capacity_j": "energy",
}
"""The section each :class:`RobotType` parameter changes (the field of the same name there)."""


@dataclass(frozen=True)
class RobotConfig:
    """A small differential-drive robot (defaults: GRITSbot / Robotarium)."""

    diameter_m: float = 0.11
    """Robot body diameter, m."""
    mass_kg: float = 0.25
    """Robot mass, kg."""
    max_speed_mps: float = 0.20
    """Largest forward (and reverse) speed, m/s."""
    max_turn_rate_radps: float = 3.6
    """Largest turn rate, rad/s (2 v_max / axle length)."""
    max_drive_force_n: float = 2.0
    """Largest force the drive exerts to track the commanded velocity, N."""
    max_drive_torque_nm: float = 0.05
    """Largest torque the drive exerts to track the commanded turn rate, N m."""
    axle_length_m: float = 0.11
    """Distance between the wheels, m (dynamic model)."""
    wheel_radius_m: float = 0.016
    """Wheel radius, m (dynamic model)."""
    motor_gain_n_per_unit: float = 1.0
    """Wheel force per unit of motor command, N (dynamic model)."""
    types: tuple[RobotType, ...] = field(default=(), metadata={OMIT_AT_DEFAULT: True})
    """Named robot types beside the base robot (``"default"``), each this robot with some parameters changed; nodes choose them with ``NodeSpec.robot_types``."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        types = tuple(
            _section(RobotType, t, "RobotConfig", "types", k)
            for k, t in enumerate(_sequence(self, "types", "robot types (RobotType or dicts of its fields)"))
        )
        names = [t.name for t in types]
        repeated = sorted({name for name in names if names.count(name) > 1})
        if repeated:
            _fail("RobotConfig", "types", names, f"type names must be unique; repeated: {repeated}")
        object.__setattr__(self, "types", types)
        _positive(
            self,
            "diameter_m",
            "mass_kg",
            "max_speed_mps",
            "max_turn_rate_radps",
            "max_drive_force_n",
            "max_drive_torque_nm",
            "axle_length_m",
            "wheel_radius_m",
            "motor_gain_n_per_unit",
        )

    @property
    def radius_m(self) -> float:
        """Body radius, m."""
        return self.diameter_m / 2.0

    @property
    def moment_kgm2(self) -> float:
        """Moment of inertia of a uniform disc about its centre, kg m^2."""
        return 0.5 * self.mass_kg * self.radius_m**2


@dataclass(frozen=True)
class Obstacle:
    """A static obstacle: a circle (``radius_m``) or a box (``size_xy_m``, ``angle_rad``)."""

    kind: ObstacleKind = ObstacleKind.CIRCLE
    """Geometry: ``"circle"`` or ``"box"``."""
    center_xy_m: tuple[float, float] = (0.0, 0.0)
    """Centre in the arena frame, m."""
    radius_m: float = 0.1
    """Radius of a circle, m (ignored for boxes)."""
    size_xy_m: tuple[float, float] = (0.2, 0.2)
    """Full width and height of a box, m (ignored for circles)."""
    angle_rad: float = 0.0
    """Rotation of a box, rad (ignored for circles)."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "kind", ObstacleKind)
        _coerce_point(self, "center_xy_m")
        _coerce_point(self, "size_xy_m")
        _positive(self, "radius_m")
        if min(self.size_xy_m) <= 0:
            _fail("Obstacle", "size_xy_m", self.size_xy_m, "both sides must be > 0")
        if not _is_real(self.angle_rad):
            _fail("Obstacle", "angle_rad", self.angle_rad, "must be a finite number")


@dataclass(frozen=True)
class ArenaConfig:
    """The rectangular arena, with walls on its border, from (0, 0) to (width, height)."""

    width_m: float = 3.2
    """Arena width (x extent), m."""
    height_m: float = 2.0
    """Arena height (y extent), m."""
    wall_thickness_m: float = 0.05
    """Half-thickness of the wall segments (their collision radius), m."""
    obstacles: tuple[Obstacle, ...] = ()
    """Static obstacles inside the arena."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive(self, "width_m", "height_m", "wall_thickness_m")
        obstacles = tuple(
            _section(Obstacle, o, "ArenaConfig", "obstacles", k)
            for k, o in enumerate(_sequence(self, "obstacles", "obstacles (Obstacle or dicts of its fields)"))
        )
        object.__setattr__(self, "obstacles", obstacles)

    @property
    def diagonal_m(self) -> float:
        """Length of the arena diagonal, m (bounds every distance inside it)."""
        return math.hypot(self.width_m, self.height_m)


@dataclass(frozen=True)
class PhysicsConfig:
    """Time stepping and the pymunk solver, tuned for metre units."""

    dt_s: float = 0.1
    """Control period: one env step, s (the policy acts at 1 / dt_s Hz)."""
    substeps: int = 4
    """Physics substeps per env step; pymunk detects contacts only after a substep's move."""
    collision_slop_m: float = 0.001
    """Allowed overlap before the solver corrects it, m (pymunk's default 0.1 suits pixels)."""
    solver_iterations: int = 10
    """Iterations of the pymunk constraint solver per substep."""
    substep_lag: bool = False
    """Report pymunk's raw state, whose motion lags the command by one substep (the behaviour before the fix)."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive(self, "dt_s", "collision_slop_m")
        _positive_int(self, "substeps", "solver_iterations")

    @property
    def substep_s(self) -> float:
        """Duration of one physics substep, s."""
        return self.dt_s / self.substeps


@dataclass(frozen=True)
class SensorConfig:
    """Range, bearing and heading sensing; defaults from the design notes (section 2)."""

    noise: bool = True
    """False gives ideal sensors: exact ranges, bearings and headings, no dropout."""
    comm_range_m: float = 2.0
    """Radio range: beacons and robots farther than this are not sensed, m."""
    beacon_rx_range_m: float | None = field(default=None, metadata={OMIT_AT_DEFAULT: True})
    """Range within which a robot hears its own beacon, m, on top of ``comm_range_m`` (None: the radio range alone; 0: it never does, and learns its slot only from its neighbours)."""
    n_neighbours: int = 6
    """Number of neighbours in each observation, those with the shortest fused range (padded, with a validity mask)."""
    n_sensed_extra: int = 3
    """Robots sensed per step beyond ``n_neighbours`` (the nearest within radio range), whose fused ranges compete for the table, 1."""
    ir_min_range_m: float = 0.10
    """Shortest valid IR reading (surface to surface), m; closer targets fold back."""
    ir_max_range_m: float = 0.80
    """Longest valid IR reading, m."""
    ir_noise_frac: float = 0.03
    """Standard deviation of IR noise as a fraction of the range, 1."""
    ir_dropout_prob: float = 0.035
    """Probability that an IR reading is missing, 1."""
    ir_outlier_prob: float = 0.014
    """Probability that an IR reading is a uniform outlier over the valid band, 1."""
    ir_crosstalk_per_emitter: float = 0.0
    """IR cross-talk: dropout and outlier probability added to a reading per other active robot within the receiver's IR range, 1 (0 = none)."""
    ir_foldback: bool = True
    """Model the Sharp sensor's fold-back: a gap below the minimum reads as min^2 / gap."""
    ir_occlusion: bool = True
    """Block IR by robots, walls and obstacles on the line of sight."""
    ir_static_rays: int = 0
    """IR rangers reading the walls and obstacles, at K evenly spaced body-frame bearings 2 pi k / K (0 = none: no such observation field), 1."""
    rssi_ref_dbm: float = -59.0
    """RSSI at the 1 m reference distance (A in eq. 2), dBm; any finite value (0 dBm is a strong but real transmitter, about +40 dBm EIRP at 2.4 GHz, and robots invert RSSI with the same A, so A only moves links across ``radio_sensitivity_dbm``)."""
    rssi_path_loss_exp: float = 2.0
    """Path-loss exponent (n in eq. 2), 1."""
    rssi_shadowing_db: float = 3.0
    """Standard deviation of the static per-link shadowing, dB."""
    rssi_fading_db: float = 3.0
    """Standard deviation of the fast fading, redrawn every step, dB."""
    kalman_process_var_db2: float = 0.01
    """Kalman process noise Q of the RSSI random walk, dB^2 per step."""
    kalman_meas_var_db2: float = 9.0
    """Kalman measurement noise R of one RSSI sample, dB^2."""
    fusion: Fusion = Fusion.INVERSE_VARIANCE
    """How IR and RSSI distances combine (eq. 1): ``"inverse_variance"`` or ``"fixed"``."""
    fusion_alpha: float = 0.5
    """Weight of the RSSI distance when ``fusion="fixed"`` (alpha in eq. 1), 1."""
    fusion_gate: FusionGate = FusionGate.HISTORY
    """Which IR readings enter the fusion: ``"history"`` (agree with RSSI or with the link's previous IR reading) or ``"rssi"``."""
    fusion_gate_sigma: float = 3.0
    """An IR reading enters if it is within this many combined sigmas of the reference, 1 (0 = gate off)."""
    fusion_history_s: float = 0.5
    """Oldest previous IR reading of the same link the history gate compares with, s."""
    fusion_history_closing_mps: float = 0.4
    """Fastest change of a link's range between two IR readings the history gate allows beyond noise (two robots head-on at top speed), m/s."""
    bearing_noise_rad: float = math.radians(3.0)
    """Standard deviation of the relative bearing (eq. 4), rad."""
    heading_noise_rad: float = math.radians(3.0)
    """Standard deviation of the magnetometer's white noise, rad."""
    heading_bias_rms_rad: float = 0.0
    """RMS of the smooth spatial magnetometer bias field, rad (0 = none; indoor about 0.26)."""
    heading_bias_wavelength_m: float = 1.5
    """Typical wavelength of the spatial bias field, m."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive(
            self,
            "comm_range_m",
            "ir_min_range_m",
            "ir_max_range_m",
            "rssi_path_loss_exp",
            "kalman_meas_var_db2",
            "heading_bias_wavelength_m",
        )
        _non_negative(
            self,
            "ir_noise_frac",
            "rssi_shadowing_db",
            "rssi_fading_db",
            "kalman_process_var_db2",
            "bearing_noise_rad",
            "heading_noise_rad",
            "heading_bias_rms_rad",
            "fusion_gate_sigma",
            "fusion_history_s",
            "fusion_history_closing_mps",
        )
        _probability(self, "ir_dropout_prob", "ir_outlier_prob", "ir_crosstalk_per_emitter", "fusion_alpha")
        if self.beacon_rx_range_m is not None:
            _non_negative(self, "beacon_rx_range_m")
        _positive_int(self, "n_neighbours")
        _non_negative_int(self, "n_sensed_extra", "ir_static_rays")
        _coerce_enum(self, "fusion", Fusion)
        _coerce_enum(self, "fusion_gate", FusionGate)
        if not isinstance(self.noise, bool):
            _fail("SensorConfig", "noise", self.noise, "must be True or False")
        if self.ir_max_range_m <= self.ir_min_range_m:
            _fail(
                "SensorConfig",
                "ir_max_range_m",
                self.ir_max_range_m,
                f"must exceed ir_min_range_m = {self.ir_min_range_m}",
            )
        if not _is_real(self.rssi_ref_dbm):
            _fail("SensorConfig", "rssi_ref_dbm", self.rssi_ref_dbm, "must be a finite number")


@dataclass(frozen=True)
class RadioConfig:
    """The shared radio channel between proximity and sensing (``radio.py``)."""

    radio_mac: RadioMac = RadioMac.IDEAL
    """Medium access: ``"ideal"`` (every link heard every step), ``"aloha"`` or ``"tdma"``."""
    radio_slots_per_step: int = 10
    """Transmission slots in one control step (ALOHA, and the TDMA frame), 1."""
    radio_interference_range_m: float = 2.0
    """A transmitter this close to a receiver destroys packets sent in its slot there, m."""
    radio_sensitivity_dbm: float = -75.0
    """Receiver sensitivity: the RSSI at which a packet gets through half the time, dBm."""
    radio_sensitivity_width_db: float = 2.0
    """Width of the soft threshold (logistic scale) around the sensitivity, dB."""
    radio_active_tx_hz: float = 10.0
    """Packet rate of a robot of an active node, Hz (at most one packet per step)."""
    radio_inactive_tx_hz: float = 10.0
    """Packet rate of a robot of an inactive node, Hz (at most one packet per step)."""
    radio_beacon_tx_hz: float = 10.0
    """Packet rate of each beacon, Hz (at most one packet per step)."""
    radio_beacons_share_channel: bool = True
    """Beacons transmit on the robots' channel (and collide with them); False: a channel of their own."""
    radio_expire_s: float = 1.0
    """A neighbour or beacon not heard for longer than this leaves the table, s."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "radio_mac", RadioMac)
        _positive_int(self, "radio_slots_per_step")
        _positive(self, "radio_interference_range_m", "radio_sensitivity_width_db", "radio_expire_s")
        _non_negative(self, "radio_active_tx_hz", "radio_inactive_tx_hz", "radio_beacon_tx_hz")
        if not _is_real(self.radio_sensitivity_dbm):
            _fail("RadioConfig", "radio_sensitivity_dbm", self.radio_sensitivity_dbm, "must be a finite number")


@dataclass(frozen=True)
class EnergyConfig:
    """Energy bookkeeping per robot; plausible magnitudes for a 0.11 m robot, not from the paper."""

    energy_per_metre_j: float = 2.0
    """Locomotion energy per metre driven, J/m."""
    energy_drive_power_w: float = 0.5
    """Extra power drawn while a robot is commanded to move (motor drivers), W."""
    energy_idle_power_w: float = 0.2
    """Power drawn all the time (controller, sensors, radio listening), W."""
    energy_per_packet_sent_j: float = 2.0e-4
    """Energy of one packet transmitted, J."""
    energy_per_packet_received_j: float = 1.0e-4
    """Energy of one packet received, J."""
    battery_capacity_j: float = 13000.0
    """Battery capacity of each robot at the start of an episode, J (3.7 V, 1 Ah)."""
    battery_depletion: bool = False
    """A robot whose battery is empty stops and falls silent (False: only count the energy)."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _non_negative(
            self,
            "energy_per_metre_j",
            "energy_drive_power_w",
            "energy_idle_power_w",
            "energy_per_packet_sent_j",
            "energy_per_packet_received_j",
        )
        _positive(self, "battery_capacity_j")
        if not isinstance(self.battery_depletion, bool):
            _fail("EnergyConfig", "battery_depletion", self.battery_depletion, "must be a bool")


@dataclass(frozen=True)
class ActivationConfig:
    """The node-activation timer (paper, section 4)."""

    activation: Activation = Activation.ALTERNATING
    """Schedule: ``"alternating"`` (one node at a time), ``"simultaneous"`` (all) or ``"adaptive"``."""
    switch_interval_s: float = 3.0
    """How long each node stays active before the timer moves on, s."""
    activation_order: tuple[int, ...] = ()
    """Sequence of node indices the timer walks through; empty = 0, 1, ..., n_nodes - 1."""
    inactive_mode: InactiveMode = InactiveMode.SCALE
    """What inactive robots do: ``"scale"``, ``"hold"`` or ``"turn_only"`` (docs/mechanisms.md)."""
    inactive_command_scale: float = 0.25
    """Factor on the commands of inactive robots (``scale``; the turn in ``turn_only``), 1; a modelling choice, not the paper's."""
    hold_clearance_m: float = 0.15
    """``hold``: an inactive robot backs away from a robot sensed closer than this in front, m."""
    adaptive_min_dwell_s: float = 1.0
    """``adaptive``: a node keeps its turn at least this long, s."""
    adaptive_max_dwell_s: float = 6.0
    """``adaptive``: a node keeps its turn at most this long, s."""
    adaptive_settled_m: float = 0.05
    """``adaptive``: a node whose robots sense a mean slot error below this gives up its turn, m."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "activation", Activation)
        _coerce_enum(self, "inactive_mode", InactiveMode)
        _positive(self, "switch_interval_s", "adaptive_min_dwell_s", "adaptive_max_dwell_s", "adaptive_settled_m")
        _non_negative(self, "hold_clearance_m")
        _probability(self, "inactive_command_scale")
        if self.adaptive_max_dwell_s < self.adaptive_min_dwell_s:
            _fail("ActivationConfig", "adaptive_max_dwell_s", self.adaptive_max_dwell_s,
                  f"must be >= adaptive_min_dwell_s = {self.adaptive_min_dwell_s}")
        order = tuple(
            int(i) if isinstance(i, np.integer) else i for i in _sequence(self, "activation_order", "node indices")
        )
        if any(isinstance(i, bool) or not isinstance(i, int) or i < 0 for i in order):
            _fail(
                "ActivationConfig",
                "activation_order",
                self.activation_order,
                "must be a sequence of node indices >= 0",
            )
        object.__setattr__(self, "activation_order", order)


@dataclass(frozen=True)
class NodeSpec:
    """One node: a ghost node (beacon) and the slots of its robots around it."""

    beacon_xy_m: tuple[float, float] = (1.6, 1.0)
    """Initial position of the node's ghost node / beacon, m."""
    n_robots: int = 4
    """Number of robots (and slots) in the node."""
    shape: Shape = Shape.RING
    """Slot pattern around the ghost node."""
    spacing_m: float = 0.30
    """Distance between neighbouring slots, m (the desired inter-robot distance)."""
    rotation_rad: float = 0.0
    """Rotation of the slot pattern about the ghost node, rad."""
    points_m: tuple[tuple[float, float], ...] = ()
    """Explicit slot offsets from the ghost node, m (``shape="points"`` only)."""
    waypoints_m: tuple[tuple[float, float], ...] = ()
    """Beacon trajectory: points visited in order after the start, m (empty = static)."""
    beacon_speed_mps: float = 0.0
    """Beacon speed along its waypoints, m/s."""
    loop_waypoints: bool = True
    """Return to the start after the last waypoint and repeat."""
    robot_types: tuple[tuple[str, int], ...] = field(default=(), metadata={OMIT_AT_DEFAULT: True})
    """The node's robots by type: (type name, count) pairs in slot order, counts summing to ``n_robots`` (empty = all of type ``"default"``)."""
    slot_types: tuple[str, ...] = field(default=(), metadata={OMIT_AT_DEFAULT: True})
    """The type each slot asks for, one name per slot (``"any"``: no requirement); assignment puts only robots of that type there (empty = every slot takes any type)."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_type_counts(self)
        _coerce_slot_types(self)
        _coerce_point(self, "beacon_xy_m")
        _coerce_enum(self, "shape", Shape)
        _positive_int(self, "n_robots")
        _positive(self, "spacing_m")
        _non_negative(self, "beacon_speed_mps")
        _coerce_points(self, "points_m")
        _coerce_points(self, "waypoints_m")
        if not _is_real(self.rotation_rad):
            _fail("NodeSpec", "rotation_rad", self.rotation_rad, "must be a finite number")
        if self.shape is Shape.POINTS and len(self.points_m) != self.n_robots:
            _fail(
                "NodeSpec",
                "n_robots",
                self.n_robots,
                f"shape 'points' has {len(self.points_m)} explicit slots; n_robots must equal it",
            )
        if self.waypoints_m and self.beacon_speed_mps <= 0:
            _fail("NodeSpec", "beacon_speed_mps", self.beacon_speed_mps, "must be > 0 with waypoints")


@dataclass(frozen=True)
class FormationConfig:
    """The formation: its nodes, slot assignment and where robots start."""

    nodes: tuple[NodeSpec, ...] = (NodeSpec(),)
    """The nodes (groups of robots), each with its ghost node and slot pattern."""
    assignment: Assignment = Assignment.INDEX
    """Robot-to-slot assignment at reset: ``"index"`` or ``"hungarian"``."""
    spawn_region_m: tuple[float, float, float, float] = ()  # type: ignore[assignment]
    """Box (x_min, y_min, x_max, y_max) robots start in, m; empty = the whole arena."""
    spawn_clearance_m: float = 0.04
    """Smallest gap between robot bodies at the start, m."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        nodes = tuple(
            _section(NodeSpec, n, "FormationConfig", "nodes", k)
            for k, n in enumerate(_sequence(self, "nodes", "nodes (NodeSpec or dicts of its fields)"))
        )
        if not nodes:
            _fail("FormationConfig", "nodes", self.nodes, "at least one node is required")
        object.__setattr__(self, "nodes", nodes)
        _coerce_enum(self, "assignment", Assignment)
        _non_negative(self, "spawn_clearance_m")
        try:
            region = tuple(float(v) for v in _sequence(self, "spawn_region_m", "four numbers"))
        except (TypeError, ValueError):
            region = (math.nan,)
        if region and (
            len(region) != 4
            or not all(math.isfinite(v) for v in region)
            or region[2] <= region[0]
            or region[3] <= region[1]
        ):
            _fail(
                "FormationConfig",
                "spawn_region_m",
                self.spawn_region_m,
                "must be empty or (x_min, y_min, x_max, y_max) with x_max > x_min, y_max > y_min",
            )
        object.__setattr__(self, "spawn_region_m", region)

    @property
    def n_robots(self) -> int:
        """Total number of robots (= slots)."""
        return sum(n.n_robots for n in self.nodes)

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return len(self.nodes)


@dataclass(frozen=True)
class RewardConfig:
    """Weights of the per-robot reward terms (see ``rewards.py``)."""

    formation_weight: float = 10.0
    """Weight of the potential-based shaping on the own slot distance, 1/m."""
    deviation_weight: float = 1.0
    """Penalty per metre of own slot distance per second, 1/(m s)."""
    distance_weight: float = 0.5
    """Penalty per metre travelled, 1/m."""
    energy_weight: float = 0.0
    """Penalty per joule the robot used in the step, 1/J."""
    near_miss_weight: float = 1.0
    """Penalty per near-miss event the robot takes part in, 1."""
    collision_weight: float = 5.0
    """Penalty per physical contact the robot takes part in, 1."""
    team_mix: float = 0.0
    """Share of the team mean in each robot's reward, 1 (0 = own terms only, 1 = all shared)."""
    shaping_gamma: float = 0.99
    """Discount used in the potential-based shaping term, 1 (match the learner's gamma)."""
    success_bonus: float = 0.0
    """Reward given to every robot when the episode terminates on success, 1."""
    reward_preset: RewardPreset = RewardPreset.V1
    """Set of reward terms: ``v1`` (the terms above) or ``v2`` (also the three below), 1."""
    settled_bonus: float = 0.5
    """Reward per second a robot is settled: within ``convergence_tol_m`` of its slot, slower than ``settled_speed_mps`` (v2 only), 1/s."""
    settled_speed_mps: float = 0.01
    """Speed below which a robot inside the slot tolerance counts as still (v2 only), m/s."""
    in_slot_distance_weight: float = 50.0
    """Penalty per metre travelled while within ``convergence_tol_m`` of the slot, on top of ``distance_weight`` (v2 only), 1/m."""
    final_deviation_weight: float = 100.0
    """Penalty per metre of own slot distance on the step the episode ends (v2 only), 1/m."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "reward_preset", RewardPreset)
        _non_negative(
            self,
            "formation_weight",
            "deviation_weight",
            "distance_weight",
            "energy_weight",
            "near_miss_weight",
            "collision_weight",
            "success_bonus",
            "settled_bonus",
            "settled_speed_mps",
            "in_slot_distance_weight",
            "final_deviation_weight",
        )
        _probability(self, "team_mix", "shaping_gamma")


@dataclass(frozen=True)
class MetricsConfig:
    """Thresholds of the metrics (design notes, section 3)."""

    near_miss_m: float = 0.15
    """Centre distance below which a pair has a near-miss event, m."""
    near_miss_rearm_m: float = 0.17
    """Centre distance above which a pair's near-miss detector re-arms, m."""
    convergence_tol_m: float = 0.05
    """Deviation below which the formation counts as settled, m."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive(self, "near_miss_m", "near_miss_rearm_m", "convergence_tol_m")
        if self.near_miss_rearm_m < self.near_miss_m:
            _fail(
                "MetricsConfig",
                "near_miss_rearm_m",
                self.near_miss_rearm_m,
                f"must be >= near_miss_m = {self.near_miss_m}",
            )


@dataclass(frozen=True)
class EpisodeConfig:
    """When an episode ends."""

    max_cycles: int = 600
    """Steps before truncation (600 x 0.1 s = 60 s)."""
    terminate_on_success: bool = False
    """End the episode (termination) once the formation deviation is below the tolerance."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive_int(self, "max_cycles")
        if not isinstance(self.terminate_on_success, bool):
            _fail("EpisodeConfig", "terminate_on_success", self.terminate_on_success, "must be a bool")


@dataclass(frozen=True)
class ControlConfig:
    """Robot motion model and the low-level tracking controller (paper, section 2.4)."""

    dynamics: Dynamics = Dynamics.KINEMATIC
    """Motion model: ``"kinematic"`` or ``"dynamic"`` (wheel forces)."""
    low_level: LowLevel = LowLevel.ADAPTIVE
    """Low-level controller of the dynamic model: none, nominal, nominal+adaptive, adaptive."""
    param_uncertainty: float = 0.0
    """Half-width u of the per-episode parameter draw nominal x U[1 - u, 1 + u], 1."""
    disturbance_frac: float = 0.0
    """Magnitude of external disturbances as a fraction of the control input, 1."""
    ll_drag_linear_nspm: float = 0.5
    """Nominal linear drag b_v of the plant m v' = F - b_v v + d (see ``lowlevel.py``), N s/m."""
    ll_drag_angular_nmsprad: float = 0.002
    """Nominal angular drag b_w of the plant I w' = tau - b_w w + d, N m s/rad."""
    ll_bandwidth_radps: float = 12.0
    """Bandwidth of the proportional velocity feedback (gain = nominal inertia x this), rad/s."""
    ll_adapt_rate_per_s: float = 50.0
    """Adaptation rate Gamma of the Lyapunov gain law (eq. 13), per-unit, 1/s."""
    ll_adapt_sigma_per_s: float = 0.5
    """Sigma-modification leakage pulling the adaptive gain back to 0, 1/s."""
    ll_adapt_gain_max: float = 0.3
    """Largest per-unit adaptive gain |K| (input-limit fraction per speed-limit error), 1."""
    ll_robust_gain_frac: float = 0.15
    """Sliding-mode gain eta (eq. 15) as a fraction of the input limits, 1."""
    ll_boundary_layer_frac: float = 0.3
    """Boundary-layer half-width of the sliding term, fraction of the speed limits, 1 (0 = sign)."""
    ll_sliding_lambda_per_s: float = 5.0
    """Weight lambda_s of the error integral in the sliding surface s = e + lambda_s int(e), 1/s."""
    rls_rate: RlsRate = RlsRate.CONTROL
    """When the RLS estimates update: once per env step (``"control"``) or every substep."""
    rls_memory_s: float = 5.0
    """Forgetting time constant of the RLS estimator (lambda = exp(-update period / memory)), s."""
    rls_initial_cov: float = 1.0
    """Initial RLS covariance of the per-unit parameters (diagonal), 1."""
    rls_max_cov_trace: float = 10.0
    """Largest trace of the RLS covariance; larger is scaled down (no wind-up), 1."""
    rls_min_excitation: float = 0.05
    """Smallest per-unit regressor norm that triggers an RLS update, 1."""
    rls_param_min_frac: float = 0.5
    """Lower projection bound of the RLS estimates, fraction of nominal, 1."""
    rls_param_max_frac: float = 2.0
    """Upper projection bound of the RLS estimates, fraction of nominal, 1."""
    action_type: ActionType = ActionType.CONTINUOUS
    """A robot's action: ``"continuous"`` (Box(2) fractions of the limits) or ``"discrete"`` (Discrete(K) index into ``action_table``)."""
    action_table: tuple[tuple[float, float], ...] = ()
    """Discrete mode's K commands as (forward speed m/s, turn rate rad/s) rows; empty: the default table (docs/actions.md)."""
    message_dim: int = 0
    """D message values in [-1, 1] each robot sends in its radio packets (continuous: D more action values; discrete: a symbol of the alphabet); 0: no messages (docs/messages.md)."""
    message_levels: int = 2
    """Discrete mode with messages: the levels of each message value, evenly spaced in [-1, 1]; the alphabet has levels ** message_dim symbols."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "dynamics", Dynamics)
        _coerce_enum(self, "action_type", ActionType)
        _coerce_action_table(self)
        if not 0 <= self.message_dim <= MAX_MESSAGE_DIM:
            _fail("ControlConfig", "message_dim", self.message_dim, f"must be an integer in 0..{MAX_MESSAGE_DIM}")
        if not 2 <= self.message_levels <= MAX_MESSAGE_SYMBOLS:
            _fail("ControlConfig", "message_levels", self.message_levels, f"must be an integer in 2..{MAX_MESSAGE_SYMBOLS}")
        if self.action_type is ActionType.DISCRETE and self.message_levels ** self.message_dim > MAX_MESSAGE_SYMBOLS:
            _fail("ControlConfig", "message_dim", self.message_dim,
                  f"with action_type='discrete' the alphabet has message_levels ** message_dim = "
                  f"{self.message_levels} ** {self.message_dim} symbols; at most {MAX_MESSAGE_SYMBOLS} are allowed")
        _coerce_enum(self, "low_level", LowLevel)
        _coerce_enum(self, "rls_rate", RlsRate)
        _probability(self, "param_uncertainty", "disturbance_frac")
        _positive(
            self,
            "ll_drag_linear_nspm",
            "ll_drag_angular_nmsprad",
            "ll_bandwidth_radps",
            "rls_memory_s",
            "rls_initial_cov",
            "rls_max_cov_trace",
            "rls_param_min_frac",
            "rls_param_max_frac",
        )
        _non_negative(
            self,
            "ll_adapt_rate_per_s",
            "ll_adapt_sigma_per_s",
            "ll_adapt_gain_max",
            "ll_robust_gain_frac",
            "ll_boundary_layer_frac",
            "ll_sliding_lambda_per_s",
            "rls_min_excitation",
        )
        if self.rls_param_min_frac > 1.0:
            _fail("ControlConfig", "rls_param_min_frac", self.rls_param_min_frac, "must be <= 1")
        if self.rls_param_max_frac < 1.0:
            _fail("ControlConfig", "rls_param_max_frac", self.rls_param_max_frac, "must be >= 1")
        if self.rls_max_cov_trace < 2.0 * self.rls_initial_cov:
            _fail(
                "ControlConfig",
                "rls_max_cov_trace",
                self.rls_max_cov_trace,
                f"must be >= 2 x rls_initial_cov = {2.0 * self.rls_initial_cov}",
            )


CBF_PRESETS: dict[str, dict[str, Any]] = {
    # tuned on seeds 1000-1049 (docs/safety.md, "The settle preset"): the most settled episodes of
    # potential-field and potential-field@tuned in the declared grid
    "settle": {"cbf_pair_radii": True, "cbf_lookahead_m": 0.045, "cbf_radius_margin_m": 0.02, "cbf_deadlock_turn": 0.5},
    # settle with the QP preferring to steer (speed weight 16), chosen on seeds 1000-1049 by the rule
    # declared in docs/safety.md ("The settle2 preset"): the smallest largest deviation / time ratio
    # among the grid's settings with at most settle's total contacts
    "settle2": {"cbf_pair_radii": True, "cbf_lookahead_m": 0.045, "cbf_radius_margin_m": 0.02, "cbf_deadlock_turn": 0.5,
                "cbf_speed_weight": 16.0},
}
"""Named settings of the CBF filter (``SafetyConfig.cbf_preset``, the spec suffix ``+cbf@NAME``): name -> the fields it sets."""


@dataclass(frozen=True)
class SafetyConfig:
    """The control-barrier-function safety filter (swarm_env/safety.py, docs/safety.md); off by default."""

    safety_filter: SafetyFilter = SafetyFilter.OFF
    """Filter the actions inside ``step``: ``"off"`` or ``"cbf"`` (the wrappers ``safe()`` and ``+cbf`` filter regardless)."""
    cbf_safe_distance_m: float = 0.16
    """Centre-to-centre distance each robot keeps from every sensed neighbour, m."""
    cbf_lookahead_m: float = 0.03
    """Distance ahead of the wheel axle of the point the barriers constrain (unicycle mapping), m."""
    cbf_gamma_per_s: float = 2.0
    """Barrier gain gamma of h_dot >= -gamma h: how fast the robot may approach the boundary, 1/s."""
    cbf_share: float = 0.5
    """Fraction of each pair's barrier a robot takes on (0.5: both robots filter), 1."""
    cbf_foldback_band_m: float = 0.0
    """Neighbour ranges up to this far above the IR fold point (2 r + ir_min_range_m) are taken at their nearer fold-back preimage, m (0 = as sensed)."""
    cbf_static_safe_distance_m: float = 0.18
    """Distance from the robot's centre each robot keeps from every wall or obstacle point its IR rays sense (``ir_static_rays`` > 0), m."""
    cbf_pair_radii: bool = False
    """Keep ``r_i + r_j + cbf_radius_margin_m`` from each neighbour (each pair's radii, from the type flags when the swarm has types) instead of ``cbf_safe_distance_m``."""
    cbf_radius_margin_m: float = 0.03
    """Surface-to-surface gap kept from each neighbour when ``cbf_pair_radii``, m."""
    cbf_deadlock_turn: float = 0.0
    """Least right-hand turn (fraction of the turn-rate limit) a robot the filter blocks is commanded, before its QP is solved again, 1 (0 = off)."""
    cbf_deadlock_ratio: float = 0.25
    """A robot counts as blocked when the filter leaves less than this fraction of its commanded forward speed (of at least 0.1 of the limit), 1."""
    cbf_speed_weight: float = 1.0
    """Weight of a change of the forward command against a change of the turn command in the QP's cost, 1 (1 = the least Euclidean change; above 1 the robot steers along the barrier rather than braking)."""
    cbf_slot_relax_m: float = 0.0
    """With ``cbf_pair_radii``: the margin shrinks in proportion to the sensed distance to the own slot below this distance (to 0 at the slot), m (0 = off)."""
    cbf_preset: str = ""
    """A named filter setting (:data:`CBF_PRESETS`) whose values replace the fields it names ("" = none)."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _coerce_enum(self, "safety_filter", SafetyFilter)
        _positive(self, "cbf_safe_distance_m", "cbf_gamma_per_s", "cbf_share", "cbf_static_safe_distance_m", "cbf_speed_weight")
        _non_negative(self, "cbf_lookahead_m", "cbf_foldback_band_m", "cbf_radius_margin_m", "cbf_deadlock_turn", "cbf_deadlock_ratio",
                      "cbf_slot_relax_m")
        if self.cbf_share > 1.0:
            _fail("SafetyConfig", "cbf_share", self.cbf_share, "must be in (0, 1]")
        if self.cbf_deadlock_turn > 1.0:
            _fail("SafetyConfig", "cbf_deadlock_turn", self.cbf_deadlock_turn, "must be in [0, 1] (a fraction of the turn-rate limit)")
        if self.cbf_deadlock_ratio > 1.0:
            _fail("SafetyConfig", "cbf_deadlock_ratio", self.cbf_deadlock_ratio, "must be in [0, 1]")
        if not isinstance(self.cbf_preset, str):
            _fail("SafetyConfig", "cbf_preset", self.cbf_preset, f"must be a str: '' or one of {', '.join(sorted(CBF_PRESETS))}")
        if self.cbf_preset:
            if self.cbf_preset not in CBF_PRESETS:
                _fail("SafetyConfig", "cbf_preset", self.cbf_preset, f"unknown preset; known: {', '.join(sorted(CBF_PRESETS))} (or '' for none)")
            defaults = SafetyConfig()
            for name, value in CBF_PRESETS[self.cbf_preset].items():
                # a field the preset names may be left at its default (the preset sets it) or equal the preset's value
                if getattr(self, name) != getattr(defaults, name) and getattr(self, name) != value:
                    _fail("SafetyConfig", name, getattr(self, name),
                          f"conflicts with cbf_preset={self.cbf_preset!r}, which sets it to {value!r} (drop one of the two)")
                object.__setattr__(self, name, value)
        if self.cbf_slot_relax_m > 0 and not self.cbf_pair_radii:
            _fail("SafetyConfig", "cbf_slot_relax_m", self.cbf_slot_relax_m,
                  "needs cbf_pair_radii=true (it shrinks the pair-radii margin); set it or leave cbf_slot_relax_m at 0")


@dataclass(frozen=True)
class TaskConfig:
    """The task on top of the engine: extra reward terms, observation fields, a termination rule (swarm_env/tasks.py, docs/tasks.md)."""

    task: str = tasks.DEFAULT_TASK
    """Task name: registered with ``swarm_env.register_task``, an entry point of ``swarm_env.tasks``, or ``"module:Class"``; ``"formation"`` = the engine alone."""

    def __post_init__(self) -> None:
        name = self.task
        if not isinstance(name, str) or not name:
            _fail("TaskConfig", "task", name, "must be a task name (a non-empty str)")
        if tasks.find_task(name) is None:
            known = tasks.known_task_names()
            raise ValueError(
                f"TaskConfig.task = {name!r} is invalid{did_you_mean(name, known)}: not a known task; known tasks: "
                f"{', '.join(known)} (register one with swarm_env.register_task, an entry point of "
                f"{tasks.ENTRY_POINT_GROUP!r}, or give 'module:Class')"
            )


@dataclass(frozen=True)
class RenderConfig:
    """Rendering (pygame-ce)."""

    width_px: int = 640
    """Frame width, px (rounded up to a multiple of 16 for video codecs)."""
    trail_steps: int = 30
    """Length of the trails drawn behind robots, steps."""
    render_fps: int = 10
    """Frame rate of ``render_mode="human"`` and of written animations, 1/s."""

    def __post_init__(self) -> None:
        _normalise_scalars(self)
        _positive_int(self, "width_px", "trail_steps", "render_fps")


# ----------------------------------------------------------------------------------------------
# The aggregate
# ----------------------------------------------------------------------------------------------

_SECTIONS: dict[str, type] = {
    "robot": RobotConfig,
    "arena": ArenaConfig,
    "physics": PhysicsConfig,
    "sensors": SensorConfig,
    "radio": RadioConfig,
    "energy": EnergyConfig,
    "activation": ActivationConfig,
    "formation": FormationConfig,
    "reward": RewardConfig,
    "metrics": MetricsConfig,
    "episode": EpisodeConfig,
    "control": ControlConfig,
    "render": RenderConfig,
    "safety": SafetyConfig,
    "task": TaskConfig,
}


@dataclass(frozen=True)
class SwarmConfig:
    """The whole configuration of a swarm environment: one section per concern."""

    scenario: str = "custom"
    """Name of the preset this configuration was built from (informational)."""
    robot: RobotConfig = field(default_factory=RobotConfig)
    """The robots' body and drive."""
    arena: ArenaConfig = field(default_factory=ArenaConfig)
    """Arena size, walls and obstacles."""
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    """Time step and physics engine settings."""
    sensors: SensorConfig = field(default_factory=SensorConfig)
    """Sensing and its noise."""
    radio: RadioConfig = field(default_factory=RadioConfig)
    """The shared radio channel."""
    energy: EnergyConfig = field(default_factory=EnergyConfig)
    """Energy costs and batteries."""
    activation: ActivationConfig = field(default_factory=ActivationConfig)
    """Node-activation schedule."""
    formation: FormationConfig = field(default_factory=FormationConfig)
    """Nodes, ghost nodes, slots and spawn region."""
    reward: RewardConfig = field(default_factory=RewardConfig)
    """Reward weights."""
    metrics: MetricsConfig = field(default_factory=MetricsConfig)
    """Metric thresholds."""
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    """Episode length and termination."""
    control: ControlConfig = field(default_factory=ControlConfig)
    """Motion model and low-level controller."""
    render: RenderConfig = field(default_factory=RenderConfig)
    """Rendering."""
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    """The action safety filter (off by default)."""
    task: TaskConfig = field(default_factory=TaskConfig)
    """The task: extra reward terms, observation fields and termination (default: none)."""

    def __post_init__(self) -> None:
        for name, cls in _SECTIONS.items():
            value = getattr(self, name)
            if isinstance(value, dict):
                object.__setattr__(self, name, _from_dict(cls, value, name))
            elif not isinstance(value, cls):
                _fail("SwarmConfig", name, value, f"must be a {cls.__name__} or a dict of its fields")
        order = self.activation.activation_order
        if order and (sorted(set(order)) != list(range(self.n_nodes))):
            _fail(
                "ActivationConfig",
                "activation_order",
                order,
                f"must visit every node index 0..{self.n_nodes - 1} at least once",
            )
        if self.n_robots > MAX_ROBOTS:
            _fail("FormationConfig", "nodes", f"<{self.n_nodes} nodes>", f"hold {self.n_robots:,} robots; at most "
                  f"{MAX_ROBOTS:,} are allowed (one swarm's memory grows with N: about 19 kB per robot)")
        _check_inside_arena(self.arena, self.formation)
        _check_action_table(self.robot, self.control)
        _check_substep_travel(self.robot, self.arena, self.physics)
        _check_robot_types(self)

    # -- derived values --------------------------------------------------------------------

    @property
    def n_robots(self) -> int:
        """Total number of robots."""
        return self.formation.n_robots

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return self.formation.n_nodes

    # -- overrides -------------------------------------------------------------------------

    def with_overrides(self, **overrides: Any) -> SwarmConfig:
        """Return a copy with fields replaced by flat name (``noise=False``) or by section.

        A section name (``sensors=SensorConfig(...)`` or ``sensors={"noise": False}``) replaces
        or updates a whole section.  Unknown names raise ``ValueError`` listing what is allowed.
        """
        sections: dict[str, Any] = {}
        updates: dict[str, dict[str, Any]] = {}
        field_owner = _field_owners()
        for key, value in overrides.items():
            # "activation" names both a section and its mode field: the value's type decides.
            if key in _SECTIONS and isinstance(value, dict):
                updates.setdefault(key, {}).update(value)
            elif key in _SECTIONS and (isinstance(value, _SECTIONS[key]) or key not in field_owner):
                sections[key] = value
            elif key in field_owner:
                updates.setdefault(field_owner[key], {})[key] = value
            elif key == "scenario":
                sections[key] = value
            else:
                # "activation" is a section and a field: each allowed name once
                allowed = sorted({*field_owner, *_SECTIONS, "scenario"})
                raise ValueError(f"unknown config field {key!r}{did_you_mean(key, allowed)}; "
                                 f"allowed fields: {', '.join(allowed)}")
        for section, changes in updates.items():
            base = sections.get(section, getattr(self, section))
            known = {f.name for f in dataclasses.fields(base)}
            unknown = set(changes) - known
            if unknown:
                raise ValueError(f"section {section!r}: {unknown_fields_message(unknown, known)}")
            values = {name: _field_value(type(base), name, value) for name, value in changes.items()}
            sections[section] = dataclasses.replace(base, **values)
        return dataclasses.replace(self, **sections)

    # -- serialisation ---------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """Plain nested dict of built-in types (enums as their values, tuples as lists)."""
        return _to_plain(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SwarmConfig:
        """Inverse of :meth:`to_dict`; unknown keys raise ``ValueError``."""
        return _from_dict(cls, data, "SwarmConfig")

    def to_json(self) -> str:
        """JSON text of :meth:`to_dict`."""
        return json.dumps(self.to_dict(), indent=2)

    @classmethod
    def from_json(cls, text: str) -> SwarmConfig:
        """Inverse of :meth:`to_json`."""
        return cls.from_dict(json.loads(text))

    def to_yaml(self) -> str:
        """YAML text of :meth:`to_dict`."""
        import yaml

        return yaml.safe_dump(self.to_dict(), sort_keys=False)

    @classmethod
    def from_yaml(cls, text: str, source: str | None = None) -> SwarmConfig:
        """Inverse of :meth:`to_yaml` (safe loader: plain data only).  Malformed YAML raises
        ``ValueError`` naming ``source`` (the file the text came from; default "YAML text") and
        the line and column of the problem."""
        import yaml

        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise ValueError(yaml_error_message(exc, source or "YAML text")) from None
        return cls.from_dict(data)


def yaml_error_message(exc: Exception, source: str) -> str:
    """One line for a ``yaml.YAMLError`` of ``source``: ``SOURCE: line L, column C: not valid YAML:
    PROBLEM`` (1-based, from the error's ``problem_mark`` when it has one)."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark is not None else ""
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    context = getattr(exc, "context", None)
    return f"{source}: {where}not valid YAML: {problem}" + (f" ({context})" if context else "")


def _check_inside_arena(arena: ArenaConfig, formation: FormationConfig) -> None:
    """The spawn region, every beacon, beacon waypoint and slot lie inside the arena, and every
    obstacle overlaps it."""

    def inside(x: float, y: float) -> bool:
        return 0.0 <= x <= arena.width_m and 0.0 <= y <= arena.height_m

    size = f"the arena [0, {arena.width_m:g}] x [0, {arena.height_m:g}] m"
    region = formation.spawn_region_m
    if region and not (inside(region[0], region[1]) and inside(region[2], region[3])):
        _fail("FormationConfig", "spawn_region_m", region, f"must lie inside {size}")
    for k, node in enumerate(formation.nodes):
        if not inside(*node.beacon_xy_m):
            _fail(f"FormationConfig.nodes[{k}]", "beacon_xy_m", node.beacon_xy_m, f"must lie inside {size}")
        for point in node.waypoints_m:
            if not inside(*point):
                _fail(f"FormationConfig.nodes[{k}]", "waypoints_m", node.waypoints_m,
                      f"every waypoint must lie inside {size}; {point} does not")
        offsets = shape_offsets(node.shape.value, node.n_robots, node.spacing_m, node.rotation_rad, node.points_m)
        _check_slots_inside(arena, node, k, offsets, size)
    for k, obstacle in enumerate(arena.obstacles):
        if not obstacle_overlaps_arena(obstacle, arena):
            _fail(f"ArenaConfig.obstacles[{k}]", "center_xy_m", obstacle.center_xy_m,
                  f"the {obstacle.kind.value} lies entirely outside {size} (an obstacle must overlap the arena)")


def _check_slots_inside(arena: ArenaConfig, node: NodeSpec, index: int, offsets: np.ndarray, size: str) -> None:
    """Every slot of ``node`` inside the arena, wherever its beacon is: at the start and at each
    waypoint (the slots move with the beacon on straight segments, and the arena is convex, so
    these are the extreme positions)."""
    beacons = np.asarray([node.beacon_xy_m, *node.waypoints_m], dtype=np.float64)
    slots = beacons[:, None, :] + offsets[None, :, :]  # (positions, slots, 2)
    tolerance_m = 1e-9  # a slot on the wall, computed with rounding, is on the wall
    x, y = slots[..., 0], slots[..., 1]
    outside = (x < -tolerance_m) | (x > arena.width_m + tolerance_m) | (y < -tolerance_m) | (y > arena.height_m + tolerance_m)
    if outside.any():
        position, slot = (int(i) for i in np.argwhere(outside)[0])
        where = "the start" if position == 0 else f"waypoint {position - 1}"
        x, y = slots[position, slot]
        bx, by = beacons[position]
        pattern = "points_m" if node.shape is Shape.POINTS else "spacing_m"
        _fail(f"FormationConfig.nodes[{index}]", pattern, getattr(node, pattern),
              f"slot {slot} of node {index} lies at ({x:.3g}, {y:.3g}) m with the beacon at {where} "
              f"({bx:.3g}, {by:.3g}), outside {size}; shrink {pattern} or move the beacon")


def obstacle_overlaps_arena(obstacle: Obstacle, arena: ArenaConfig) -> bool:
    """Whether ``obstacle`` has area in common with the arena rectangle (touching from outside
    does not count): a circle nearer to the rectangle than its radius; a box not separated from
    it along any axis of either (the separating-axis test of two convex polygons)."""
    cx, cy = obstacle.center_xy_m
    if obstacle.kind is ObstacleKind.CIRCLE:
        gap = math.hypot(cx - min(max(cx, 0.0), arena.width_m), cy - min(max(cy, 0.0), arena.height_m))
        return gap < obstacle.radius_m
    c, s = math.cos(obstacle.angle_rad), math.sin(obstacle.angle_rad)
    hx, hy = obstacle.size_xy_m[0] / 2, obstacle.size_xy_m[1] / 2
    box = np.array([[cx + c * dx - s * dy, cy + s * dx + c * dy] for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))])
    rect = np.array([[0.0, 0.0], [arena.width_m, 0.0], [arena.width_m, arena.height_m], [0.0, arena.height_m]])
    for axis in np.array([[1.0, 0.0], [0.0, 1.0], [c, s], [-s, c]]):
        a, b = box @ axis, rect @ axis
        if a.max() <= b.min() or b.max() <= a.min():
            return False
    return True


def substep_travel_m(robot: RobotConfig, physics: PhysicsConfig) -> float:
    """Bound on a robot's move in one physics substep, m: ``v h + a h^2 / 2`` with the speed
    limit ``v``, the drive's acceleration ``a = max_drive_force_n / mass_kg`` and ``h`` the substep."""
    h = physics.substep_s
    acceleration = robot.max_drive_force_n / robot.mass_kg
    return robot.max_speed_mps * h + 0.5 * acceleration * h * h


def _check_substep_travel(robot: RobotConfig, arena: ArenaConfig, physics: PhysicsConfig) -> None:
    """Reject a time step, speed and force that let a robot move further in one substep than
    ``SUBSTEP_TRAVEL_FRACTION`` of the thinnest collider (it could tunnel through it)."""
    sizes = {"robot radius (diameter_m / 2)": robot.radius_m, "wall_thickness_m": arena.wall_thickness_m}
    for k, obstacle in enumerate(arena.obstacles):
        half = obstacle.radius_m if obstacle.kind is ObstacleKind.CIRCLE else 0.5 * min(obstacle.size_xy_m)
        sizes[f"obstacles[{k}] half-size"] = half
    thinnest, size = min(sizes.items(), key=lambda item: item[1])
    limit = SUBSTEP_TRAVEL_FRACTION * size
    travel = substep_travel_m(robot, physics)
    if travel <= limit:
        return
    # the longest substep h with v h + a h^2 / 2 <= limit, and the substeps that give it
    v, a = robot.max_speed_mps, robot.max_drive_force_n / robot.mass_kg
    h_max = (math.sqrt(v * v + 2.0 * a * limit) - v) / a
    needed = math.ceil(physics.dt_s / h_max - 1e-9)
    raise ValueError(
        f"PhysicsConfig.substeps = {physics.substeps} is invalid with dt_s = {physics.dt_s:g} s, "
        f"max_speed_mps = {v:g} and max_drive_force_n / mass_kg = {a:g} m/s^2: a robot may move "
        f"{1e3 * travel:.1f} mm per substep, more than {SUBSTEP_TRAVEL_FRACTION:g} x the {thinnest} "
        f"({1e3 * limit:.1f} mm), and could pass through it; use substeps >= {needed}, "
        "a shorter dt_s, or a lower speed or force"
    )


def robot_type_sections(config: Any, robot_type: RobotType | None) -> tuple[RobotConfig, SensorConfig, RadioConfig, EnergyConfig]:
    """The sections ``robot``, ``sensors``, ``radio`` and ``energy`` of ``config`` as they hold
    for robots of ``robot_type`` (None: the base robot); each is validated as a section is.
    ValueError naming the type when its values break a section's rules."""
    robot = dataclasses.replace(config.robot, types=())
    if robot_type is None:
        return robot, config.sensors, config.radio, config.energy
    sections = {"robot": robot, "sensors": config.sensors, "radio": config.radio, "energy": config.energy}
    try:
        resolved = tuple(dataclasses.replace(base, **robot_type.changes(name)) for name, base in sections.items())
    except ValueError as exc:
        raise ValueError(f"robot type {robot_type.name!r} (RobotConfig.types): {exc}") from None
    return resolved  # type: ignore[return-value]


def robot_type_names(config: Any) -> tuple[str, ...]:
    """Every robot type ``config`` knows: ``"default"`` (the base robot) and ``robot.types``."""
    return (DEFAULT_ROBOT_TYPE, *(t.name for t in config.robot.types))


def _check_robot_types(config: Any) -> None:
    """Every declared type valid (its sections' rules, the substep-travel bound, the discrete
    action table within its limits), and every type a node names declared."""
    for robot_type in config.robot.types:
        robot, *_ = robot_type_sections(config, robot_type)
        try:
            _check_substep_travel(robot, config.arena, config.physics)
            _check_action_table(robot, config.control)
        except ValueError as exc:
            raise ValueError(f"robot type {robot_type.name!r} (RobotConfig.types): {exc}") from None
    known = robot_type_names(config)
    for k, node in enumerate(config.formation.nodes):
        for name, _ in node.robot_types:
            if name not in known:
                _fail(f"FormationConfig.nodes[{k}]", "robot_types", node.robot_types,
                      f"unknown robot type {name!r}{did_you_mean(name, known)}; known types: {', '.join(known)} "
                      "(declare types in robot.types)")
    _check_slot_types(config, known)


def _check_slot_types(config: Any, known: tuple[str, ...]) -> None:
    """Every slot type a node asks for declared; enough robots of each type for the slots that
    ask for it; with index assignment (robot k in slot k) every typed slot's robot of its type."""
    if not any(node.slot_types for node in config.formation.nodes):
        return
    for k, node in enumerate(config.formation.nodes):
        for name in node.slot_types:
            if name != ANY_SLOT_TYPE and name not in known:
                _fail(f"FormationConfig.nodes[{k}]", "slot_types", node.slot_types,
                      f"unknown robot type {name!r}{did_you_mean(name, (*known, ANY_SLOT_TYPE))}; known types: "
                      f"{', '.join(known)} (declare types in robot.types), or {ANY_SLOT_TYPE!r} for a slot of any type")
    robots = [name for node in config.formation.nodes
              for name, count in (node.robot_types or ((DEFAULT_ROBOT_TYPE, node.n_robots),)) for _ in range(count)]
    slots = [name for node in config.formation.nodes for name in (node.slot_types or (ANY_SLOT_TYPE,) * node.n_robots)]
    for name in known:
        asked, held = slots.count(name), robots.count(name)
        if asked > held:
            _fail("FormationConfig", "nodes", f"<slot_types of {config.n_nodes} nodes>",
                  f"{asked} slots ask for robot type {name!r} but the nodes' robot_types hold only {held} robots of it")
    if config.formation.assignment is Assignment.INDEX:
        for slot, (asked, robot) in enumerate(zip(slots, robots)):
            if asked not in (ANY_SLOT_TYPE, robot):
                _fail("FormationConfig", "assignment", config.formation.assignment.value,
                      f"'index' puts robot {slot} (type {robot!r}) in slot {slot}, which asks for type {asked!r}; "
                      "list robot_types in the slots' order or use assignment 'hungarian'")


def _field_owners() -> dict[str, str]:
    """Map every leaf field name to the section that owns it (names are unique)."""
    owners: dict[str, str] = {}
    for section, cls in _SECTIONS.items():
        for f in dataclasses.fields(cls):
            if f.name in owners:  # pragma: no cover - guarded by a test
                raise RuntimeError(f"field name {f.name!r} is not unique across sections")
            owners[f.name] = section
    return owners


def _field_value(cls: type, name: str, value: Any) -> Any:
    """``value`` for field ``name`` of ``cls``: a list given for a tuple field becomes the tuple
    (nested ones and dicts of sub-configs too, by the field's type); anything else is kept."""
    if not isinstance(value, list):
        return value
    hint = typing.get_type_hints(cls)[name]
    return _convert(hint, value, f"{cls.__name__}.{name}") if typing.get_origin(hint) is tuple else value


ASSIGNMENT_KEY = r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*"
"""The ``KEY`` of ``KEY=VALUE``: an identifier, or dotted identifiers (``ppo.n_steps``)."""


def parse_assignment(text: str) -> tuple[str, Any]:
    """``"KEY=VALUE"`` -> ``(key, value)``, the one reading of assignments on every command line.

    ``KEY`` is an identifier or dotted identifiers (:data:`ASSIGNMENT_KEY`: ``max_cycles``,
    ``ppo.n_steps``), white space around it ignored; ``VALUE`` is everything after the first
    ``=``, read as YAML: ``false``, ``3.0``, ``simultaneous``, ``[0, 2, 1, 3]`` (an empty value is
    null).  Lists stay lists here: :meth:`SwarmConfig.with_overrides` makes the tuples its fields
    need, and hyperparameters keep lists.  Raises ``ValueError`` naming ``text`` and the form.
    """
    import yaml

    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not re.fullmatch(ASSIGNMENT_KEY, key):
        raise ValueError(
            f"{text!r} is not KEY=VALUE with KEY an identifier or dotted identifiers "
            "(e.g. max_cycles=300, activation=simultaneous, ppo.n_steps=64)"
        )
    try:
        return key, yaml.safe_load(raw)
    except yaml.YAMLError as exc:
        raise ValueError(f"{text!r}: the value after '=' is not valid YAML: {exc}") from exc


def _to_plain(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _to_plain(getattr(value, f.name)) for f in dataclasses.fields(value)
                if not (f.metadata.get(OMIT_AT_DEFAULT) and getattr(value, f.name) == f.default)}
    if isinstance(value, enum.Enum):
        return value.value
    if isinstance(value, (tuple, list)):
        return [_to_plain(v) for v in value]
    return value


def _from_dict(cls: type, data: Any, where: str) -> Any:
    if not isinstance(data, dict):
        raise ValueError(f"{where}: expected a mapping of {cls.__name__} fields, got {data!r}")
    hints = typing.get_type_hints(cls)
    known = {f.name for f in dataclasses.fields(cls)}
    unknown = set(data) - known
    if unknown:
        raise ValueError(f"{where}: {unknown_fields_message(unknown, known)}")
    kwargs = {}
    for name, value in data.items():
        kwargs[name] = _convert(hints[name], value, f"{where}.{name}")
    return cls(**kwargs)


def _convert(hint: Any, value: Any, where: str) -> Any:
    origin = typing.get_origin(hint)
    if dataclasses.is_dataclass(hint):
        return value if isinstance(value, hint) else _from_dict(hint, value, where)
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ValueError(f"{where} = {value!r} is invalid: expected a list")
        args = typing.get_args(hint)
        item_hint = args[0] if args else Any
        return tuple(_convert(item_hint, v, f"{where}[{k}]") for k, v in enumerate(value))
    return value


def reference_markdown() -> str:
    """Markdown tables of every config field with its default and docstring (docs/config.md)."""
    import ast
    import inspect
    import sys

    module = sys.modules[__name__]
    tree = ast.parse(inspect.getsource(module))
    docs: dict[tuple[str, str], str] = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            for here, after in zip(node.body, node.body[1:]):
                if isinstance(here, ast.AnnAssign) and isinstance(after, ast.Expr):
                    docs[(node.name, here.target.id)] = str(after.value.value).strip()
    lines = [
        "# Configuration reference",
        "",
        "Generated from `swarm_env/config.py` by `swarm_env.config.reference_markdown()`; every field can be",
        "overridden by its flat name: `swarm_env.parallel_env(scenario, **{field: value})`.",
    ]
    for section, cls in _SECTIONS.items():
        lines += ["", f"## `{section}` ({cls.__name__})", "", "| field | default | meaning |", "|---|---|---|"]
        for f in dataclasses.fields(cls):
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
            shown = _to_plain(default)
            if isinstance(shown, float):
                shown = f"{shown:.6g}"
            text = docs.get((cls.__name__, f.name), "").replace("|", "\\|")
            lines.append(f"| `{f.name}` | `{shown}` | {text} |")
    lines += ["", "Node specs (`formation.nodes`) are `NodeSpec` entries:", "", "| field | default | meaning |", "|---|---|---|"]
    for f in dataclasses.fields(NodeSpec):
        text = docs.get(("NodeSpec", f.name), "").replace("|", "\\|")
        lines.append(f"| `{f.name}` | `{_to_plain(f.default)}` | {text} |")
    lines += ["", "Robot types (`robot.types`) are `RobotType` entries:", "", "| field | default | meaning |", "|---|---|---|"]
    for f in dataclasses.fields(RobotType):
        text = docs.get(("RobotType", f.name), "").replace("|", "\\|")
        lines.append(f"| `{f.name}` | `{_to_plain(f.default)}` | {text} |")
    return "\n".join(lines) + "\n"

