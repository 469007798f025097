"""Per-robot physical and sensing parameters, as arrays over robots (groundwork for
heterogeneous swarms).

:func:`robot_params` fills them from a config's one robot (``robot``, the IR and radio ranges
of ``sensors``, the packet rates of ``radio`` and the battery of ``energy``), every robot the
same; the engine reads these arrays instead of the scalar config fields, so that a swarm of
different robots needs only different arrays: the worlds (shapes, bodies, drive joints),
actuation (speed and turn limits), the dynamic model's nominal model (``lowlevel.py``),
proximity and sensing (radio range, IR band, body radius) and energy (battery capacity).  An arithmetic operation with an array of equal
values gives, element by element, the bits it gives with the scalar, so the default engine is
unchanged.  Pure numpy; nothing here builds an env.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .assignment import ANY_TYPE
from .config import (
    ANY_SLOT_TYPE,
    DEFAULT_ROBOT_TYPE,
    MIN_POSITIVE,
    EnergyConfig,
    RadioConfig,
    RobotConfig,
    SensorConfig,
    SwarmConfig,
    robot_type_names,
    robot_type_sections,
)

__all__ = ["RobotParams", "SensingParams", "robot_params", "robot_type_of", "slot_type_of", "uniform_robot_params"]


class SensingParams(NamedTuple):
    """The sensing stage's view of each robot (rows as the positions): a float where every robot
    has the same value (the same numbers as the array, without per-link gathers), else (R,)."""

    radius_m: float | np.ndarray
    """Body radius, m."""
    ir_min_range_m: float | np.ndarray
    """Shortest valid IR reading, m."""
    ir_max_range_m: float | np.ndarray
    """Longest valid IR reading, m."""
    comm_range_m: float | np.ndarray
    """Radio range as a receiver, m."""
    ir_noise_frac: float | np.ndarray | None = None
    """Standard deviation of the IR noise as a fraction of the range, 1 (None: the sensor config's)."""
    beacon_rx_range_m: float | np.ndarray | None = None
    """Range within which the robot hears its own beacon, m (None: ``comm_range_m``)."""

    def rows(self, rows: slice) -> SensingParams:
        """The view of rows ``rows`` (floats stay floats)."""
        return SensingParams(*(value if value is None or isinstance(value, float) else value[rows] for value in self))


@dataclass(frozen=True, eq=False)
class RobotParams:
    """Each robot's parameters: every field is a read-only (R,) float64 array, one entry per
    robot (R = N for one swarm; the vector env tiles them to M N rows, copy by copy)."""

    radius_m: np.ndarray
    """Body radius, m (collision shape, surface-to-surface IR gaps, occlusion of sight lines)."""
    mass_kg: np.ndarray
    """Nominal mass, kg (the body's mass unless the dynamic model draws a true one)."""
    moment_kgm2: np.ndarray
    """Nominal moment of inertia about the centre, kg m^2."""
    max_speed_mps: np.ndarray
    """Speed that a normalised speed command of 1 maps to, m/s."""
    max_turn_rate_radps: np.ndarray
    """Turn rate that a normalised turn command of 1 maps to, rad/s."""
    max_drive_force_n: np.ndarray
    """Largest force the drive exerts to track the commanded velocity, N."""
    max_drive_torque_nm: np.ndarray
    """Largest torque the drive exerts to track the commanded turn rate, N m."""
    ir_min_range_m: np.ndarray
    """Shortest valid IR reading of the robot's sensor (surface to surface), m."""
    ir_max_range_m: np.ndarray
    """Longest valid IR reading of the robot's sensor, m."""
    comm_range_m: np.ndarray
    """Radio range of the robot as a receiver: robots and its beacon farther away are not sensed, m."""
    ir_noise_frac: np.ndarray
    """Standard deviation of the robot's IR noise as a fraction of the range, 1."""
    beacon_rx_range_m: np.ndarray
    """Range within which the robot hears its own beacon, m (0: never)."""
    active_tx_hz: np.ndarray
    """Packet rate while the robot's node is active, Hz."""
    inactive_tx_hz: np.ndarray
    """Packet rate while the robot's node is inactive, Hz."""
    battery_capacity_j: np.ndarray
    """Battery capacity at the start of an episode, J."""

    def __post_init__(self) -> None:
        arrays = {}
        for field in dataclasses.fields(self):
            values = np.array(getattr(self, field.name), dtype=np.float64)  # a private copy
            if values.ndim != 1:
                raise ValueError(f"RobotParams.{field.name} must be a 1-D array over robots, got shape {values.shape}")
            if not np.isfinite(values).all():
                raise ValueError(f"RobotParams.{field.name} must hold finite numbers")
            lowest = 0.0 if field.name.endswith("_tx_hz") or field.name in ("ir_noise_frac", "beacon_rx_range_m") else MIN_POSITIVE
            if values.size and values.min() < lowest:
                allowed = ">= 0" if lowest == 0.0 else f">= {MIN_POSITIVE:g}"
                raise ValueError(f"RobotParams.{field.name} must be {allowed}, got a minimum of {values.min()!r}")
            values.flags.writeable = False
            arrays[field.name] = values
        sizes = {values.size for values in arrays.values()}
        if len(sizes) != 1:
            raise ValueError(f"RobotParams fields must all have one entry per robot, got sizes {sorted(sizes)}")
        for name, values in arrays.items():
            object.__setattr__(self, name, values)
        # Which fields are one value for every robot, found once (read on every step).
        uniform = {name: float(values[0]) for name, values in arrays.items() if values.size and (values == values[0]).all()}
        object.__setattr__(self, "_uniform", uniform)

    @property
    def n_robots(self) -> int:
        """Number of robots (rows)."""
        return int(self.radius_m.size)

    def as_dict(self) -> dict[str, np.ndarray]:
        """The arrays by parameter name."""
        return {field.name: getattr(self, field.name) for field in dataclasses.fields(self)}

    def replace(self, **arrays: np.ndarray) -> RobotParams:
        """A copy with the given fields replaced (checked as at construction)."""
        return dataclasses.replace(self, **arrays)

    def tile(self, n_copies: int) -> RobotParams:
        """The parameters of ``n_copies`` copies of this swarm, rows copy by copy (row m R + i)."""
        return RobotParams(**{name: np.tile(values, n_copies) for name, values in self.as_dict().items()})

    def rows(self, rows: slice | np.ndarray) -> RobotParams:
        """The parameters of rows ``rows``."""
        return RobotParams(**{name: values[rows] for name, values in self.as_dict().items()})

    def value(self, name: str) -> float | np.ndarray:
        """Field ``name`` as one float when every robot has the same value, else the array: the
        same numbers for elementwise arithmetic, without per-link gathers on the hot path."""
        return self._uniform.get(name, getattr(self, name))

    def sensing(self) -> SensingParams:
        """What the sensing stage reads of each robot (built once per instance: read every step;
        the arrays are read-only, so the tuple is shared)."""
        cached = self.__dict__.get("_sensing")
        if cached is None:
            cached = SensingParams(*(self.value(name) for name in SensingParams._fields))
            object.__setattr__(self, "_sensing", cached)
        return cached

    def tx_rates_hz(self) -> tuple[float | np.ndarray, float | np.ndarray]:
        """The (active, inactive) packet rates the radio stage reads, Hz: floats where every
        robot agrees (built once per instance, as :meth:`sensing`)."""
        cached = self.__dict__.get("_tx_rates_hz")
        if cached is None:
            cached = (self.value("active_tx_hz"), self.value("inactive_tx_hz"))
            object.__setattr__(self, "_tx_rates_hz", cached)
        return cached


def uniform_robot_params(
    robot: RobotConfig,
    n_robots: int,
    sensors: SensorConfig | None = None,
    radio: RadioConfig | None = None,
    energy: EnergyConfig | None = None,
) -> RobotParams:
    """``n_robots`` robots all of the config's one robot (default sections where None)."""
    sensors = SensorConfig() if sensors is None else sensors
    radio = RadioConfig() if radio is None else radio
    energy = EnergyConfig() if energy is None else energy
    scalars = {
        "radius_m": robot.radius_m,
        "mass_kg": robot.mass_kg,
        "moment_kgm2": robot.moment_kgm2,
        "max_speed_mps": robot.max_speed_mps,
        "max_turn_rate_radps": robot.max_turn_rate_radps,
        "max_drive_force_n": robot.max_drive_force_n,
        "max_drive_torque_nm": robot.max_drive_torque_nm,
        "ir_min_range_m": sensors.ir_min_range_m,
        "ir_max_range_m": sensors.ir_max_range_m,
        "comm_range_m": sensors.comm_range_m,
        "ir_noise_frac": sensors.ir_noise_frac,
        "beacon_rx_range_m": sensors.comm_range_m if sensors.beacon_rx_range_m is None else sensors.beacon_rx_range_m,
        "active_tx_hz": radio.radio_active_tx_hz,
        "inactive_tx_hz": radio.radio_inactive_tx_hz,
        "battery_capacity_j": energy.battery_capacity_j,
    }
    return RobotParams(**{name: np.full(int(n_robots), value, dtype=np.float64) for name, value in scalars.items()})


def robot_type_of(config: SwarmConfig) -> np.ndarray:
    """(N,) index of each robot's type in :func:`swarm_env.config.robot_type_names` (0: the base
    robot): robot i has the type of slot i, slots node by node in the order of each node's
    ``robot_types`` (a node without them holds base robots).  Pure: builds no env."""
    index = {name: k for k, name in enumerate(robot_type_names(config))}
    counts = [(index[name], count) for node in config.formation.nodes
              for name, count in (node.robot_types or ((DEFAULT_ROBOT_TYPE, node.n_robots),))]
    return np.repeat(np.array([k for k, _ in counts], dtype=np.intp), [count for _, count in counts])


def slot_type_of(config: SwarmConfig) -> np.ndarray | None:
    """(N,) index in :func:`swarm_env.config.robot_type_names` of the type each slot asks for
    (slots node by node, as ``NodeSpec.slot_types`` lists them; :data:`swarm_env.assignment.ANY_TYPE`
    where a slot takes any type), or None when no node lists slot types.  Pure: builds no env."""
    if not any(node.slot_types for node in config.formation.nodes):
        return None
    index = {name: k for k, name in enumerate(robot_type_names(config))}
    index[ANY_SLOT_TYPE] = ANY_TYPE
    return np.array([index[name] for node in config.formation.nodes  # once per config, not per step
                     for name in (node.slot_types or (ANY_SLOT_TYPE,) * node.n_robots)], dtype=np.intp)


def robot_params(config: SwarmConfig) -> RobotParams:
    """The (N,) parameter arrays of ``config``'s robots, each robot its type's (:func:`robot_type_of`;
    a type is the base robot of ``robot``, ``sensors``' IR and radio ranges, ``radio``'s packet
    rates and ``energy``'s battery, with the changes its ``RobotType`` lists).  Pure: builds no env."""
    if not config.robot.types:
        return uniform_robot_params(config.robot, config.n_robots, config.sensors, config.radio, config.energy)
    types = (None, *config.robot.types)
    per_type = []
    for robot_type in types:  # over the few types, not the robots
        robot, sensors, radio, energy = robot_type_sections(config, robot_type)
        per_type.append(uniform_robot_params(robot, 1, sensors, radio, energy))
    of_robot = robot_type_of(config)
    return RobotParams(**{name: np.concatenate([params.as_dict()[name] for params in per_type])[of_robot]
                          for name in per_type[0].as_dict()})
