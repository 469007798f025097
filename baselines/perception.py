"""Perception and motion helpers shared by the scripted baselines (pure numpy, vectorised).

Each controller reads only its own observation row through :class:`swarm_env.ObsLayout`; the
helpers here turn rows into body-frame arrays, filter them with per-robot state (reset per
episode), and map a desired heading to an action.  Body frame: x forward, y left.

Why filters at all.  The env's sensors are realistic enough to defeat a controller that reads
the observation at face value (numbers measured on ``four_nodes_10`` with default noise):

* **Slot estimate** (``slot_body_*``): about 1 cm of heading/bearing noise at a slot, plus
  outliers: an IR dropout or outlier falls back to RSSI, whose static shadowing biases the
  beacon range by up to +-40 % (several cm at a slot), and inside ``ir_min_range_m + r`` of the
  beacon the IR reading folds back and reads *far*, which traps a robot next to its beacon.
  :class:`SlotTracker` predicts the slot with odometry and rejects measurements that jump.
  What it cannot see: a beacon link whose static shadowing makes RSSI read under about half
  the distance gets its (correct) IR reading rejected by the env's fusion gate for good, and
  the slot estimate is then consistently wrong (by up to 0.25 m seen on ``one_node_4``).
* **Neighbour ranges**: below ``2 r + ir_min_range_m`` (0.21 m centre distance) the IR reading
  folds back: a neighbour at 0.17 m reads 0.28 m, one at 0.15 m reads 0.36 m, and closer ones
  fall back to an RSSI estimate that lags by seconds (Kalman Q = 0.01 dB^2/step).  Face-value
  collision avoidance therefore steers into close robots.  :class:`CloseRangeMemory` reads
  the ambiguous band near the fold point conservatively and remembers close neighbours for a
  few steps.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Any, ClassVar, NamedTuple

import numpy as np

from swarm_env import ObsLayout, SwarmConfig
from swarm_env.config import DEFAULT_ROBOT_TYPE, robot_type_sections
from swarm_env.formations import slot_offsets


@dataclass(frozen=True)
class FrontEndGains:
    """Gains shared by every baseline: cruise and parking, collision guard, slot tracker, memory.

    Each controller's gains dataclass extends this one, so the shared front end is tuned once.
    """

    cruise_speed_mps: float = 0.10
    """Constant forward speed while moving (eq. 11), m/s."""
    park_in_m: float = 0.02
    """Stop when the slot estimate is closer than this (eqs. 10-11 stop band), m."""
    park_out_m: float = 0.04
    """Resume when it is farther than this, m."""
    clearance_m: float = 0.12
    """Collision avoidance: headings that come closer than this to a tracked neighbour are blocked, m."""
    lookahead_m: float = 0.05
    """Collision avoidance: length of the straight path checked along each heading, m."""
    tracker_weight: float = 0.3
    """Slot tracker: share of an accepted innovation applied per step, 1."""
    tracker_gate_m: float = 0.06
    """Slot tracker: innovations larger than this are rejected, m."""
    tracker_reacquire_steps: int = 30
    """Slot tracker: consecutive rejections after which the track restarts from the measurement."""
    fold_band_m: float = 0.04
    """Close-range memory: readings up to this far above the IR fold point are read at their nearer preimage, m."""
    front_band_m: float = 0.1
    """Collision avoidance: the same band's width for neighbours straight ahead, m."""
    front_cone_rad: float = 0.7
    """Collision avoidance: half-angle of 'straight ahead' for ``front_band_m``, rad."""
    memory_hold_steps: int = 20
    """Close-range memory: control periods a close neighbour is remembered at most (0 = off)."""
    memory_merge_m: float = 0.04
    """Close-range memory: a new close reading this near a remembered point replaces it, m."""


def stack_last(*arrays: np.ndarray) -> np.ndarray:
    """Same-shape arrays stacked along a new last axis: ``np.stack(arrays, axis=-1)`` without
    its per-call overhead (these helpers run every control period)."""
    out = np.empty((*np.shape(arrays[0]), len(arrays)), dtype=np.result_type(*arrays))
    for k, array in enumerate(arrays):
        out[..., k] = array
    return out


def clamp(values: np.ndarray, low: float | np.ndarray, high: float | np.ndarray) -> np.ndarray:
    """``np.clip(values, low, high)`` without its per-call overhead."""
    return np.minimum(np.maximum(values, low), high)


def rotate(vectors: np.ndarray, cos_a: np.ndarray, sin_a: np.ndarray) -> np.ndarray:
    """Rotate (N, 2) ``vectors`` counter-clockwise by the angles given as (N,) cos and sin."""
    x, y = vectors[:, 0], vectors[:, 1]
    return stack_last(cos_a * x - sin_a * y, sin_a * x + cos_a * y)


def desired_distance_m(config: SwarmConfig) -> float:
    """``th``: the smallest distance between two slots of one node, m (formation spacing).

    Robots do not know their node index, so one value serves all nodes; every preset uses one
    spacing for all its nodes.  Falls back to the first node's ``spacing_m`` if no node has two
    robots.
    """
    best = math.inf
    for node in config.formation.nodes:
        offsets = slot_offsets(node)
        if len(offsets) < 2:
            continue
        d = np.linalg.norm(offsets[:, None] - offsets[None, :], axis=2)
        best = min(best, float(np.min(d[np.triu_indices(len(offsets), 1)])))
    return best if math.isfinite(best) else float(config.formation.nodes[0].spacing_m)


@dataclass(frozen=True)
class Sensed:
    """One step's observation rows, unpacked into body-frame arrays (float64)."""

    heading_cos: np.ndarray
    """(N,) cosine of the magnetometer heading."""
    heading_sin: np.ndarray
    """(N,) sine of the magnetometer heading."""
    speed_applied: np.ndarray
    """(N,) forward-speed command applied in the last step, fraction of the limit."""
    beacon_body_m: np.ndarray
    """(N, 2) measured vector to the own beacon, body frame, m (0 where invalid)."""
    beacon_valid: np.ndarray
    """(N,) bool: the beacon is sensed."""
    slot_body_m: np.ndarray
    """(N, 2) measured vector to the own slot, body frame, m (0 where invalid)."""
    nbr_range_m: np.ndarray
    """(N, K) fused neighbour ranges, m (inf where invalid)."""
    nbr_cos: np.ndarray
    """(N, K) cosine of the neighbour bearings."""
    nbr_sin: np.ndarray
    """(N, K) sine of the neighbour bearings."""
    nbr_valid: np.ndarray
    """(N, K) bool: the neighbour entry holds a sensed robot."""
    nbr_same_node: np.ndarray
    """(N, K) bool: the neighbour is in the own node."""
    own_type: np.ndarray | None = None
    """(N,) the robot's type, an index into ``layout.robot_types`` (None: one type, no type fields)."""
    nbr_type: np.ndarray | None = None
    """(N, K) each listed neighbour's type, as ``own_type`` (-1: unknown, heard by IR only, or empty)."""


class RowLimits(NamedTuple):
    """Each observation row's body and limits, from its type (a swarm of several types): what
    the controllers scale their clearances and gains by.  The gains are set for the base robot:
    a clearance between two robots is the gain's plus ``r_i + r_j - 2 r_base`` (so it is
    ``r_i + r_j`` plus the base pair's margin), and speeds in m/s scale by ``v_max,i / v_max,base``."""

    radius_m: np.ndarray
    """(N,) the robot's body radius, m."""
    nbr_radius_m: np.ndarray
    """(N, K) each listed neighbour's radius, m (the largest type's where its type is unknown)."""
    largest_radius_m: float
    """The largest body radius of the swarm's types (a neighbour of unknown type), m."""
    base_radius_m: float
    """The base robot's radius, m: the gains' clearances are set for two of these."""
    max_speed_mps: np.ndarray
    """(N,) the speed a normalised command of 1 gives the robot, m/s."""
    max_turn_radps: np.ndarray
    """(N,) the turn rate a normalised command of 1 gives the robot, rad/s."""
    ir_min_m: np.ndarray
    """(N,) the shortest valid IR reading of the robot's sensor (its fold point as a gap), m."""
    speed_scale: np.ndarray
    """(N,) the robot's speed limit over the base robot's, 1."""

    def pair_excess_m(self) -> np.ndarray:
        """(N, K) ``r_i + r_j - 2 r_base`` for each listed neighbour, m."""
        return self.radius_m[:, None] + self.nbr_radius_m - 2.0 * self.base_radius_m

    def unknown_excess_m(self) -> np.ndarray:
        """(N, 1) the same for a neighbour of unknown type (taken as the largest), m."""
        return (self.radius_m + self.largest_radius_m - 2.0 * self.base_radius_m)[:, None]


@dataclass(frozen=True)
class TypeTable:
    """Each observed robot type's body and limits (index = ``layout.robot_types``), as the
    config declares them; :meth:`rows` reads every observation row's (its type flags)."""

    radius_m: np.ndarray
    """(T,) body radius of each type, m."""
    max_speed_mps: np.ndarray
    """(T,) speed limit of each type, m/s."""
    max_turn_radps: np.ndarray
    """(T,) turn-rate limit of each type, rad/s."""
    ir_min_m: np.ndarray
    """(T,) shortest valid IR reading of each type's sensor, m."""
    base_radius_m: float
    """The base robot's radius, m."""
    base_max_speed_mps: float
    """The base robot's speed limit, m/s."""

    def rows(self, s: Sensed) -> RowLimits:
        """Every row's limits from ``s.own_type`` and ``s.nbr_type``."""
        own = s.own_type
        largest = float(self.radius_m.max())
        nbr_radius = np.where(s.nbr_type >= 0, self.radius_m[np.maximum(s.nbr_type, 0)], largest)
        return RowLimits(
            radius_m=self.radius_m[own], nbr_radius_m=nbr_radius, largest_radius_m=largest,
            base_radius_m=self.base_radius_m, max_speed_mps=self.max_speed_mps[own],
            max_turn_radps=self.max_turn_radps[own], ir_min_m=self.ir_min_m[own],
            speed_scale=self.max_speed_mps[own] / self.base_max_speed_mps,
        )


def type_table(layout: ObsLayout, config: SwarmConfig) -> TypeTable | None:
    """The :class:`TypeTable` of the observed types, or None for a swarm of one type (the
    controllers then use the config's one robot, exactly as before types existed)."""
    if not layout.robot_types:
        return None
    declared = {t.name: t for t in config.robot.types}
    sections = [robot_type_sections(config, None if name == DEFAULT_ROBOT_TYPE else declared[name])
                for name in layout.robot_types]  # a few types
    return TypeTable(
        radius_m=np.array([robot.radius_m for robot, *_ in sections]),
        max_speed_mps=np.array([robot.max_speed_mps for robot, *_ in sections]),
        max_turn_radps=np.array([robot.max_turn_rate_radps for robot, *_ in sections]),
        ir_min_m=np.array([sensors.ir_min_range_m for _, sensors, *_ in sections]),
        base_radius_m=config.robot.radius_m,
        base_max_speed_mps=config.robot.max_speed_mps,
    )


def _read_types(layout: ObsLayout, o: np.ndarray, nbr_valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N,) own and (N, K) neighbour type indices from the ``type_*`` flags (-1: none set)."""
    own = np.stack([layout.get(o, f"type_{name}") for name in layout.robot_types], axis=-1) > 0.5
    nbr = np.stack([layout.get(o, f"nbr_type_{name}") for name in layout.robot_types], axis=-1) > 0.5
    own_type = np.where(own.any(axis=-1), np.argmax(own, axis=-1), 0)
    nbr_type = np.where(nbr.any(axis=-1) & nbr_valid, np.argmax(nbr, axis=-1), -1)
    return own_type, nbr_type


def unpack(layout: ObsLayout, obs: np.ndarray) -> Sensed:
    """Read the fields every baseline needs, sanitised (NaN-free, unit vectors normalised)."""
    o = np.array(obs, dtype=np.float64)
    if not np.isfinite(o).all():  # np.nan_to_num costs more than the check: only when needed
        o = np.nan_to_num(o, nan=0.0, posinf=0.0, neginf=0.0)
    get = layout.get
    hc, hs = get(o, "heading_cos"), get(o, "heading_sin")
    norm = np.hypot(hc, hs)
    ok = norm > 1e-9
    hc = np.where(ok, hc / np.where(ok, norm, 1.0), 1.0)
    hs = np.where(ok, hs / np.where(ok, norm, 1.0), 0.0)
    valid = get(o, "beacon_valid") > 0.5
    rng = np.maximum(get(o, "beacon_range_m"), 0.0)
    bc, bs = get(o, "beacon_bearing_cos"), get(o, "beacon_bearing_sin")
    bn = np.hypot(bc, bs)
    bok = bn > 1e-9
    bc = np.where(bok, bc / np.where(bok, bn, 1.0), 0.0)
    bs = np.where(bok, bs / np.where(bok, bn, 1.0), 0.0)
    beacon = np.where(valid[:, None], stack_last(rng * bc, rng * bs), 0.0)
    slot = np.where(valid[:, None], stack_last(get(o, "slot_body_x_m"), get(o, "slot_body_y_m")), 0.0)
    nvalid = get(o, "nbr_valid") > 0.5
    nc, ns = get(o, "nbr_bearing_cos"), get(o, "nbr_bearing_sin")
    nn = np.hypot(nc, ns)
    nok = nn > 1e-9
    nvalid = nvalid & nok
    nc = np.where(nok, nc / np.where(nok, nn, 1.0), 0.0)
    ns = np.where(nok, ns / np.where(nok, nn, 1.0), 0.0)
    own_type, nbr_type = _read_types(layout, o, nvalid) if layout.robot_types else (None, None)
    return Sensed(
        heading_cos=hc,
        heading_sin=hs,
        speed_applied=clamp(get(o, "command_speed"), -1.0, 1.0),
        beacon_body_m=beacon,
        beacon_valid=valid,
        slot_body_m=slot,
        nbr_range_m=np.where(nvalid, np.maximum(get(o, "nbr_range_m"), 0.0), np.inf),
        nbr_cos=nc,
        nbr_sin=ns,
        nbr_valid=nvalid,
        nbr_same_node=nvalid & (get(o, "nbr_same_node") > 0.5),
        own_type=own_type,
        nbr_type=nbr_type,
    )


class PerRobotState:
    """Mixin of the front-end parts: per-robot state arrays (robot on the first axis) named in
    ``state_names``, allocated by ``reset(n_robots)``; :meth:`reset_rows` resets some rows only."""

    state_names: ClassVar[tuple[str, ...]]

    def reset(self, n_robots: int) -> None:
        raise NotImplementedError

    def reset_rows(self, rows: slice) -> None:
        """Put robots ``rows`` back in their state after :meth:`reset`; the others keep theirs."""
        n_rows = len(range(*rows.indices(getattr(self, self.state_names[0]).shape[0])))
        fresh = copy.copy(self)  # reset() rebinds the arrays, so the original keeps its own
        fresh.reset(n_rows)
        for name in self.state_names:
            values = getattr(self, name).copy()  # the old array may be shared with a caller
            values[rows] = getattr(fresh, name)
            setattr(self, name, values)


class Odometry(PerRobotState):
    """Dead reckoning from the applied speed command and the magnetometer heading.

    The observation's ``command_speed`` is the command applied during the last step, so the
    robot moved ``speed x max_speed x dt`` along (about) the mean of the previous and the
    current heading since the previous observation.
    """

    state_names = ("_prev_cos", "_prev_sin", "_started")

    def __init__(self, step_m_per_unit: float, dt_s: float = 0.0) -> None:
        self.step_m_per_unit = step_m_per_unit
        self.dt_s = dt_s
        """Control period, s (a row's step per unit command is its own speed limit times it)."""
        self.reset(0)

    def reset(self, n_robots: int) -> None:
        self._prev_cos = np.ones(n_robots)
        self._prev_sin = np.zeros(n_robots)
        self._started = np.zeros(n_robots, dtype=bool)

    def update(self, s: Sensed, limits: RowLimits | None = None) -> np.ndarray:
        """(N, 2) arena-frame displacement since the previous observation, m (``limits``: each
        row's own speed limit, several types)."""
        hc, hs = s.heading_cos, s.heading_sin
        pc = np.where(self._started, self._prev_cos, hc)
        ps = np.where(self._started, self._prev_sin, hs)
        mc, ms = hc + pc, hs + ps
        mn = np.hypot(mc, ms)
        ok = mn > 1e-9
        mc = np.where(ok, mc / np.where(ok, mn, 1.0), hc)
        ms = np.where(ok, ms / np.where(ok, mn, 1.0), hs)
        self._prev_cos, self._prev_sin = hc, hs
        step_m_per_unit = self.step_m_per_unit if limits is None else limits.max_speed_mps * self.dt_s
        speed = np.where(self._started, s.speed_applied, 0.0) * step_m_per_unit
        self._started = np.ones_like(self._started)
        return speed[:, None] * stack_last(mc, ms)


class SlotTracker(PerRobotState):
    """Per-robot estimate of the own slot (and so of the beacon), in the arena frame.

    Predict with odometry, update with the measured slot vector where its innovation is within
    ``gate_m`` (weight ``weight``), re-acquire from the measurement after ``reacquire_steps``
    consecutive rejections.  The slot's offset from the beacon (arena frame) is recovered exactly
    from each valid observation (``slot - beacon`` rotated by the sensed heading) and kept.
    """

    state_names = ("slot_world_m", "offset_world_m", "known", "rejections")

    def __init__(self, weight: float, gate_m: float, reacquire_steps: int) -> None:
        self.weight = weight
        self.gate_m = gate_m
        self.reacquire_steps = reacquire_steps
        self.reset(0)

    def reset(self, n_robots: int) -> None:
        self.slot_world_m = np.zeros((n_robots, 2))
        self.offset_world_m = np.zeros((n_robots, 2))
        self.known = np.zeros(n_robots, dtype=bool)
        self.rejections = np.zeros(n_robots, dtype=np.int64)

    def update(self, s: Sensed, displacement_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(slot body (N, 2), beacon body (N, 2), known (N,)) after this step's observation."""
        hc, hs = s.heading_cos, s.heading_sin
        self.slot_world_m = np.where(self.known[:, None], self.slot_world_m - displacement_m, self.slot_world_m)
        valid = s.beacon_valid
        z = rotate(s.slot_body_m, hc, hs)
        offset = rotate(s.slot_body_m - s.beacon_body_m, hc, hs)
        self.offset_world_m = np.where(valid[:, None], offset, self.offset_world_m)
        innovation = z - self.slot_world_m
        inside = np.hypot(innovation[:, 0], innovation[:, 1]) <= self.gate_m
        accept = valid & self.known & inside
        reject = valid & self.known & ~inside
        self.rejections = np.where(reject, self.rejections + 1, np.where(accept, 0, self.rejections))
        take = (valid & ~self.known) | (self.rejections >= self.reacquire_steps)
        self.slot_world_m = np.where(
            take[:, None], z, np.where(accept[:, None], self.slot_world_m + self.weight * innovation, self.slot_world_m)
        )
        self.rejections = np.where(take, 0, self.rejections)
        self.known = self.known | valid
        slot_body = rotate(self.slot_world_m, hc, -hs)
        beacon_body = rotate(self.slot_world_m - self.offset_world_m, hc, -hs)
        return slot_body, beacon_body, self.known.copy()


class Hysteresis(PerRobotState):
    """A per-robot boolean flag that sets below ``low`` and clears above ``high``."""

    state_names = ("state",)

    def __init__(self) -> None:
        self.state = np.zeros(0, dtype=bool)

    def reset(self, n_robots: int) -> None:
        self.state = np.zeros(n_robots, dtype=bool)

    def update(self, value: np.ndarray, low: float, high: float) -> np.ndarray:
        self.state = np.where(self.state, value <= high, value < low)
        return self.state.copy()


def nbr_vectors(s: Sensed) -> np.ndarray:
    """(N, K, 2) body-frame vectors to the neighbours (0 where invalid), m."""
    r = np.where(s.nbr_valid, s.nbr_range_m, 0.0)
    return stack_last(r * s.nbr_cos, r * s.nbr_sin)


def repulsion(s: Sensed, gain: float, influence_m: float | np.ndarray, ranges_m: np.ndarray | None = None) -> np.ndarray:
    """(N, 2) eq. (6) with a linear ramp: ``gain (1 - r / d_inf)`` away from neighbours within ``d_inf``.

    ``ranges_m`` (N, K) replaces the sensed ranges (e.g. fold-back-aware ones); ``influence_m``
    is one distance or (N, K) one per neighbour (pairs of other sizes), m.
    """
    r = s.nbr_range_m if ranges_m is None else ranges_m
    close = s.nbr_valid & (r < influence_m)
    mag = np.where(close, gain * (1.0 - np.where(close, r, influence_m) / influence_m), 0.0)
    return -stack_last(np.sum(mag * s.nbr_cos, axis=1), np.sum(mag * s.nbr_sin, axis=1))


@dataclass(frozen=True)
class Obstacles:
    """Points to keep clear of, in the body frame."""

    range_m: np.ndarray
    """(N, M) distance to each point, m (inf where invalid)."""
    cos: np.ndarray
    """(N, M) cosine of each point's bearing."""
    sin: np.ndarray
    """(N, M) sine of each point's bearing."""
    valid: np.ndarray
    """(N, M) bool: the entry holds a point."""
    excess_m: np.ndarray | None = None
    """(N, M) how much larger the pair of robot and point is than two base robots,
    ``r_i + r_j - 2 r_base``, m: added to the clearance (None: one type, nothing added)."""

    def rows(self, index: np.ndarray) -> Obstacles:
        """The obstacles of some robots only."""
        excess = None if self.excess_m is None else self.excess_m[index]
        return Obstacles(self.range_m[index], self.cos[index], self.sin[index], self.valid[index], excess)


class CloseRangeMemory(PerRobotState):
    """Fold-back-aware neighbour points for collision avoidance (arena frame, odometry).

    Below the fold point ``d_f = 2 r + ir_min`` (0.21 m) the IR ranger reads *far*: true
    0.18 m reads 0.25 m, 0.16 m reads 0.31 m, and closer ones fall back to an RSSI estimate that
    lags by seconds.  Two rules make the readings usable for avoidance:

    * a reading in ``[d_f, d_f + band_m]`` is taken at the nearer of its two possible true
      distances (the fold-back preimage ``2 r + ir_min^2 / (z - 2 r)``), so a neighbour up to
      ``band_m`` inside the fold point is never seen farther than it is (and a formation
      neighbour beyond ``d_f + band_m`` is read as it is);
    * such close points are remembered, moved with the robot's own odometry (neighbours are
      assumed to hold still, which parked and inactive ones nearly do), for as long as they stay
      within ``keep_m`` of the robot and at most ``hold_steps`` control periods; a new close
      reading within ``merge_m`` of a remembered point replaces it.  So a neighbour that slips
      deeper into the fold-back zone, where its reading jumps far, keeps blocking.

    Neighbours that come closer than the band without passing through it (both robots moving
    fast) remain a blind spot of this sensor model.
    """

    state_names = ("points_m", "age", "ok")

    def __init__(
        self,
        size: int,
        hold_steps: int,
        band_m: float,
        keep_m: float,
        merge_m: float,
        fold_m: float,
        ir_min_m: float,
        front_band_m: float = 0.0,
        front_cone_rad: float = 0.0,
    ) -> None:
        self.size = max(int(size), 0)
        self.hold_steps = hold_steps
        self.band_m = band_m
        self.keep_m = keep_m
        self.merge_m = merge_m
        self.fold_m = fold_m
        self.ir_min_m = ir_min_m
        self.fold_point_m = fold_m + ir_min_m
        self.front_band_m = front_band_m
        self.front_cone_rad = front_cone_rad
        self.reset(0)

    def reset(self, n_robots: int) -> None:
        self.points_m = np.zeros((n_robots, self.size, 2))
        self.age = np.zeros((n_robots, self.size), dtype=np.int64)
        self.ok = np.zeros((n_robots, self.size), dtype=bool)

    def _fold(self, limits: RowLimits | None) -> tuple[float | np.ndarray, float | np.ndarray]:
        """(centre distance minus IR gap, shortest valid gap) of each listed neighbour: the
        config's ``2 r`` and ``ir_min`` with one type, else (N, K) ``r_i + r_j`` and (N, 1) the
        robot's own sensor's minimum, m."""
        if limits is None:
            return self.fold_m, self.ir_min_m
        return limits.radius_m[:, None] + limits.nbr_radius_m, limits.ir_min_m[:, None]

    def interpret(self, s: Sensed, front: bool = False, limits: RowLimits | None = None) -> np.ndarray:
        """(N, K) neighbour ranges with the fold-back band read at its nearer preimage, m.

        With ``front``, neighbours within ``front_cone_rad`` of straight ahead use the wider
        ``front_band_m`` (the robot never drives at a neighbour that might be close).  With
        ``limits`` (several types) the fold point of each pair is ``r_i + r_j + ir_min_i``.
        """
        z = s.nbr_range_m
        width = self.band_m
        if front and self.front_band_m > self.band_m:
            width = np.where(s.nbr_cos > math.cos(self.front_cone_rad), self.front_band_m, self.band_m)
        fold_m, ir_min_m = self._fold(limits)
        fold_point_m = self.fold_point_m if limits is None else fold_m + ir_min_m
        band = s.nbr_valid & (z >= fold_point_m) & (z <= fold_point_m + width)
        pre = fold_m + ir_min_m**2 / np.maximum(z - fold_m, 1e-6)
        return np.where(band, np.minimum(z, pre), z)

    def update(self, s: Sensed, displacement_m: np.ndarray, limits: RowLimits | None = None) -> Obstacles:
        """This step's neighbours (fold-aware ranges) plus the remembered close points (with
        ``limits``, several types: each point's pair excess over two base robots, a remembered
        point taken as a robot of the largest type)."""
        n, k = s.nbr_range_m.shape
        if self.points_m.shape[0] != n:
            self.reset(n)
        r = np.where(s.nbr_valid, self.interpret(s, front=True, limits=limits), np.inf)
        excess = None if limits is None else limits.pair_excess_m()
        if self.size == 0:
            return Obstacles(range_m=r, cos=s.nbr_cos, sin=s.nbr_sin, valid=s.nbr_valid, excess_m=excess)
        hc, hs = s.heading_cos, s.heading_sin
        rows = np.arange(n)[:, None]
        rr = np.where(s.nbr_valid, r, 0.0)
        bx, by = rr * s.nbr_cos, rr * s.nbr_sin
        world = stack_last(hc[:, None] * bx - hs[:, None] * by, hs[:, None] * bx + hc[:, None] * by)
        if limits is None:
            fold_point_m, keep_m = self.fold_point_m, self.keep_m
        else:
            fold_m, ir_min_m = self._fold(limits)
            fold_point_m = fold_m + ir_min_m
            # a remembered point may be a robot of any type: kept out to the largest pair's band
            keep_m = (limits.radius_m + limits.largest_radius_m)[:, None] + ir_min_m + self.band_m
        close = s.nbr_valid & (r <= fold_point_m + self.band_m)

        pts = self.points_m - displacement_m[:, None, :]
        age = self.age + 1
        dist = np.hypot(pts[..., 0], pts[..., 1])
        ok = self.ok & (dist <= keep_m) & (age <= self.hold_steps)
        # Remembered points that a new close reading lands on are replaced by it.
        gap = np.hypot(pts[:, :, None, 0] - world[:, None, :, 0], pts[:, :, None, 1] - world[:, None, :, 1])
        ok = ok & ~np.any(close[:, None, :] & (gap < self.merge_m), axis=2)
        key = np.where(ok, -age, np.iinfo(np.int64).min)
        slots = np.argsort(key, axis=1, kind="stable")[:, : min(k, self.size)]
        write = close[:, : slots.shape[1]]
        pts[rows, slots] = np.where(write[..., None], world[:, : slots.shape[1]], pts[rows, slots])
        age[rows, slots] = np.where(write, 0, age[rows, slots])
        ok[rows, slots] = write | ok[rows, slots]
        self.points_m, self.age, self.ok = pts, age, ok

        # Remembered points other than this step's, in the body frame.
        fresh = np.zeros_like(ok)
        fresh[rows, slots] = write
        use = ok & ~fresh
        mx = hc[:, None] * pts[..., 0] + hs[:, None] * pts[..., 1]
        my = -hs[:, None] * pts[..., 0] + hc[:, None] * pts[..., 1]
        mr = np.hypot(mx, my)
        use = use & (mr > 1e-9)
        ms = np.where(use, mr, 1.0)
        return Obstacles(
            range_m=np.concatenate([r, np.where(use, mr, np.inf)], axis=1),
            cos=np.concatenate([s.nbr_cos, np.where(use, mx / ms, 0.0)], axis=1),
            sin=np.concatenate([s.nbr_sin, np.where(use, my / ms, 0.0)], axis=1),
            valid=np.concatenate([s.nbr_valid, use], axis=1),
            excess_m=None if excess is None else np.concatenate(
                [excess, np.broadcast_to(limits.unknown_excess_m(), use.shape)], axis=1),
        )


# Heading offsets from the desired heading swept by the collision avoidance, rad: 0, then
# 5, 10, ... degrees to the left (positive) and to the right (negative).
_SWEEP = np.radians(np.arange(0.0, 180.0 + 1e-9, 5.0))
_SWEEP_COS, _SWEEP_SIN = np.cos(_SWEEP), np.sin(_SWEEP)


def _blocked(obstacles: Obstacles, cos_h: np.ndarray, sin_h: np.ndarray, clearance_m: float, lookahead_m: float) -> np.ndarray:
    """(N, C) bool: which headings (N, C) given as cos/sin come closer than ``clearance_m`` to an obstacle.

    Driving straight along heading ``h`` for ``lookahead_m`` passes a point at range ``r`` and
    relative angle ``a`` at the distance ``sqrt(r^2 - 2 t r cos a + t^2)``, with
    ``t = clip(r cos a, 0, lookahead)`` the closest point of the segment.  Points already
    inside the clearance block only the headings that approach them (``cos a > 0``).
    """
    o = obstacles
    valid = o.valid
    columns = valid.any(axis=0)
    excess = o.excess_m
    if not columns.all():  # slots empty in every row block nothing: skip them
        valid, ranges, cos_o, sin_o = valid[:, columns], o.range_m[:, columns], o.cos[:, columns], o.sin[:, columns]
        excess = None if excess is None else excess[:, columns]
    else:
        ranges, cos_o, sin_o = o.range_m, o.cos, o.sin
    if excess is not None:  # several types: r_i + r_j plus the base pair's margin, per point
        clearance_m = (clearance_m + excess)[:, None, :]
    r = np.where(valid, ranges, np.inf)[:, None, :]
    r0 = np.where(valid, ranges, 0.0)[:, None, :]
    cos_a = cos_h[:, :, None] * cos_o[:, None, :] + sin_h[:, :, None] * sin_o[:, None, :]
    along = clamp(r0 * cos_a, 0.0, lookahead_m)
    closest2 = r0 * r0 - 2.0 * along * r0 * cos_a + along * along
    hit = valid[:, None, :] & np.isfinite(r) & (closest2 < clearance_m * clearance_m) & (cos_a > 0.0)
    return np.any(hit, axis=2)


# With many robots to sweep, the nearest offsets are tested first and the rest only for robots
# those leave undecided (most find a free heading within 25 degrees while a formation
# assembles); with few, one pass costs less than the extra calls.  Both give the same headings.
_SWEEP_CHUNKS = (0, 6, _SWEEP.size)
_CHUNKED_SWEEP_MIN_ROWS = 20


def _first_free_offsets(
    obstacles: Obstacles,
    dc: np.ndarray,
    ds: np.ndarray,
    side: np.ndarray,
    clearance_m: float,
    lookahead_m: float,
    chunks: tuple[int, ...],
) -> tuple[np.ndarray, np.ndarray]:
    """(R,) index into ``_SWEEP`` of the first free heading to the left and to the right of the
    desired heading (cos ``dc``, sin ``ds``, (R, 1)); ``_SWEEP.size`` where a side has none.

    Only what :func:`avoid_heading` uses is resolved: a robot without a committed ``side``
    needs the nearer side's first free offset, a committed one its side's (or, if that side is
    blocked throughout, the other side's).  ``chunks`` are the offset indices at which the sweep
    may stop.  Each candidate is tested exactly as in a full sweep.
    """
    m = _SWEEP.size
    pending = np.arange(dc.shape[0])
    for start, stop in zip(chunks[:-1], chunks[1:]):
        sweep_c, sweep_s = _SWEEP_COS[start:stop], _SWEEP_SIN[start:stop]
        c, s = (dc, ds) if start == 0 else (dc[pending], ds[pending])
        cand_c = np.concatenate([c * sweep_c - s * sweep_s, c * sweep_c + s * sweep_s], axis=1)
        cand_s = np.concatenate([s * sweep_c + c * sweep_s, s * sweep_c - c * sweep_s], axis=1)
        sweep_obstacles = obstacles if start == 0 else obstacles.rows(pending)
        free = ~_blocked(sweep_obstacles, cand_c, cand_s, clearance_m, lookahead_m).reshape(len(c), 2, stop - start)
        found = free.any(axis=2).T  # (2, rows): left, right
        offset = start + np.argmax(free, axis=2).T
        if start == 0:
            first = np.where(found, offset, m)
        else:
            earlier = first[:, pending]
            first[:, pending] = np.where(found & (earlier == m), offset, earlier)
        if stop == m:
            break
        left_known, right_known = first[0, pending] < m, first[1, pending] < m
        side_p = side[pending]
        # A committed side blocked throughout falls back to the other side, which then needs
        # its own first free offset: such robots stay in the sweep until both are known.
        decided = np.where(side_p == 1, left_known, np.where(side_p == -1, right_known, left_known | right_known))
        pending = pending[~decided]
        if pending.size == 0:
            break
    return first[0], first[1]


def avoid_heading(
    obstacles: Obstacles, desired_rad: np.ndarray, side: np.ndarray, clearance_m: float, lookahead_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Collision avoidance with a committed detour side (boundary following).

    ``side`` (N,) is -1 (detour to the right), 0 (none) or +1 (left).  If the desired heading
    is free it is kept and the side is cleared.  Otherwise the robot keeps (or picks, by the
    nearer free heading) a side and steers to the first free heading swept from the desired
    one towards that side, so that it follows the obstacles' boundary instead of dithering.
    Returns (heading error to steer by (N,), rad; forward free (N,) bool: the current heading
    (body x) is free, so the robot may advance; the updated side (N,)).
    """
    n = desired_rad.shape[0]
    dc, ds = np.cos(desired_rad)[:, None], np.sin(desired_rad)[:, None]
    # First the desired heading (the sweep's offset 0) and straight ahead, for every robot; the
    # sweep is needed only where the desired heading is blocked (about a quarter of the robots
    # while a formation assembles), so it runs on those rows alone.
    first_c = np.concatenate([dc * _SWEEP_COS[:1] - ds * _SWEEP_SIN[:1], np.ones((n, 1))], axis=1)
    first_s = np.concatenate([ds * _SWEEP_COS[:1] + dc * _SWEEP_SIN[:1], np.zeros((n, 1))], axis=1)
    first = _blocked(obstacles, first_c, first_s, clearance_m, lookahead_m)
    forward_free = ~first[:, 1]
    chosen = desired_rad.copy()
    new_side = np.zeros_like(side)
    rows = np.flatnonzero(first[:, 0])
    if rows.size == 0:
        return chosen, forward_free, new_side
    chunks = _SWEEP_CHUNKS if rows.size >= _CHUNKED_SWEEP_MIN_ROWS else (0, _SWEEP.size)
    first_left, first_right = _first_free_offsets(
        obstacles.rows(rows), dc[rows], ds[rows], side[rows], clearance_m, lookahead_m, chunks
    )
    m = _SWEEP.size
    any_left, any_right = first_left < m, first_right < m
    pick = np.where(first_left <= first_right, 1, -1)
    side_rows = side[rows]
    row_side = np.where(side_rows != 0, side_rows, pick)
    # A committed side with no free heading left on it falls back to the other side.
    row_side = np.where((row_side == 1) & ~any_left & any_right, -1, np.where((row_side == -1) & ~any_right & any_left, 1, row_side))
    offset = np.where(row_side == 1, _SWEEP[np.minimum(first_left, m - 1)], -_SWEEP[np.minimum(first_right, m - 1)])
    free = np.where(row_side == 1, any_left, any_right)
    desired_rows = desired_rad[rows]
    chosen[rows] = np.where(free, desired_rows + offset, desired_rows)
    new_side[rows] = row_side
    return chosen, forward_free, new_side


@dataclass(frozen=True)
class MotionMapping:
    """The heading/speed mapping shared by the baselines (eqs. 8-11)."""

    k_theta: float
    """Heading gain of eq. (9): fraction of the heading error corrected per control period, 1."""
    turn_in_place_rad: float
    """Heading error above which the robot turns on the spot instead of driving, rad."""
    cruise_frac: float
    """Cruise speed as a fraction of the speed limit, 1."""
    turn_limit_frac: float
    """Largest turn-rate command, fraction of the limit, 1."""
    dt_s: float
    """Control period, s."""
    max_turn_radps: float | np.ndarray
    """Turn-rate limit, rad/s (or (N,) each robot's, several types)."""

    def for_rows(self, limits: RowLimits | None) -> MotionMapping:
        """This mapping with each row's own turn-rate limit (``limits``; None: unchanged)."""
        if limits is None:
            return self
        return MotionMapping(self.k_theta, self.turn_in_place_rad, self.cruise_frac, self.turn_limit_frac,
                             self.dt_s, limits.max_turn_radps)

    def actions(self, heading_error_rad: np.ndarray, drive: np.ndarray) -> np.ndarray:
        """(N, 2) float32 actions: eq. (9) turn rate; cruise speed where ``drive`` and aligned."""
        err = np.angle(np.exp(1j * heading_error_rad))  # wrap to (-pi, pi]
        turn = clamp(self.k_theta * err / (self.dt_s * self.max_turn_radps), -self.turn_limit_frac, self.turn_limit_frac)
        speed = np.where(drive & (np.abs(err) < self.turn_in_place_rad), self.cruise_frac, 0.0)
        turn = np.where(drive, turn, 0.0)
        return clamp(stack_last(speed, turn), -1.0, 1.0).astype(np.float32)


def build_front_end(layout: ObsLayout, config: SwarmConfig, g: Any) -> tuple[Odometry, SlotTracker, CloseRangeMemory]:
    """The shared front end from a gains object with the ``tracker_*``, ``fold_band_m``,
    ``front_*`` and ``memory_*`` fields (see :class:`baselines.potential_field.PotentialFieldGains`)."""
    robot, sensors, dt = config.robot, config.sensors, config.physics.dt_s
    odometry = Odometry(robot.max_speed_mps * dt, dt)
    slots = SlotTracker(g.tracker_weight, g.tracker_gate_m, g.tracker_reacquire_steps)
    fold_m = 2.0 * robot.radius_m
    # The fold-back rules are part of knowing one's IR ranger: off for a sensor without it.
    folds = sensors.noise and sensors.ir_foldback
    memory = CloseRangeMemory(
        size=2 * layout.n_neighbours if (g.memory_hold_steps > 0 and folds) else 0,
        hold_steps=g.memory_hold_steps,
        band_m=g.fold_band_m if folds else 0.0,
        keep_m=fold_m + sensors.ir_min_range_m + g.fold_band_m,
        merge_m=g.memory_merge_m,
        fold_m=fold_m,
        ir_min_m=sensors.ir_min_range_m,
        front_band_m=g.front_band_m if folds else 0.0,
        front_cone_rad=g.front_cone_rad,
    )
    return odometry, slots, memory
