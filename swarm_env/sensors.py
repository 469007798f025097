"""Sensing: what each robot measures about its own beacon, its neighbours and its heading.

One pipeline stage, pure numpy, vectorised over robots and links; every random number comes from
the ``np.random.Generator`` passed in.  The env calls :func:`occlusion_geometry` once per arena,
:func:`init_sensor_state` at every reset and :func:`sense_table` at every step (:func:`sense`
followed by :func:`sensed_order`, in one pass and in blocks of copies).  :func:`sense` runs the
stage functions in order: :func:`sight_links` (which links, their geometry) ->
:func:`draw_sensor_noise` -> :func:`filtered_rssi` (RSSI and the Kalman filters of the links
observed this step) and :func:`ir_ranges` (IR with occlusion) -> :func:`fuse` (eq. 1) ->
bearings and the magnetometer.

Sensor model (paper, section 2.1; defaults from the design notes, section 2)
----------------------------------------------------------------------------
Every robot senses one *link* to its own beacon (ghost node) and one to each of the robots the
caller listed for it (the env lists the ``n_neighbours + n_sensed_extra`` nearest within radio
range, who is physically there; :func:`sensed_order` then keeps the ``n_neighbours`` with the
shortest *fused* range, so the table's order carries no ground truth).  Per link:

===========  ======================================================================================
RSSI         log-distance model ``RSSI = A - 10 n log10(d) + shadowing + fading``.  Shadowing is
             static per pair (symmetric, drawn at reset), fading is redrawn every step.
Kalman       eq. (3): a scalar random-walk filter per directed link on the RSSI in dB, process
             noise Q = ``kalman_process_var_db2`` per step, measurement noise R =
             ``kalman_meas_var_db2``.  A link not observed for m steps predicts ``P += m Q``;
             a link never observed, or unseen for longer than the filter's memory ``1 / K``
             steps (K its steady-state gain: about 30 steps for the defaults), restarts at
             ``x = z, P = R``.
Inversion    eq. (2): ``D_RSSI = 10 ** ((A - x) / (10 n))``.  Its variance, for the fusion, is
             ``D_RSSI^2 (ln 10 / (10 n))^2 (shadowing^2 + P)``: filtering averages the fading away
             but cannot remove the static shadowing.
IR           Sharp GP2Y0A21: measures the surface-to-surface gap (``d - 2r`` to a robot,
             ``d - r`` to a beacon, which is a point emitter).  A gap below the minimum folds back
             and reads ``min^2 / gap`` (the sensor reads "far" when very close and cannot tell);
             multiplicative noise ``gap (1 + frac N(0, 1))``; uniform outliers over the valid
             band; dropouts; readings outside ``[ir_min_range_m, ir_max_range_m]`` are invalid,
             and so are occluded ones.  The line of sight is blocked by another robot whose
             centre projects strictly between its ends and lies within the robot radius of it,
             by a static circle it comes within the radius of, or by a static segment it comes
             within the segment's half-thickness of.  The reported IR distance is centre to
             centre again (reading + 2r, or + r).
Fusion       eq. (1): ``D = alpha D_RSSI + (1 - alpha) D_IR`` with inverse-variance
             ``alpha = var_IR / (var_IR + var_RSSI)``, ``var_IR = (frac gap_reading)^2``, or the
             paper's fixed alpha.  ``alpha = 1`` wherever no IR reading entered: an invalid one,
             or one rejected by the gate (:func:`gate_ir`).  A reading enters if it lies within
             ``fusion_gate_sigma`` combined sigmas of the RSSI distance or (``fusion_gate =
             "history"``, the default) of the link's previous IR reading: the static shadowing
             biases RSSI for a whole episode, so gating against RSSI alone locks a few links'
             correct IR out for good (measured in docs/results.md).
Bearing      eq. (4): ``atan2(dy, dx) - true heading + N(0, bearing_noise_rad)``, in the body
             frame (the bearing sensor is mounted on the body, so it does not see magnetometer
             error).
===========  ======================================================================================

Heading: magnetometer, ``true heading + bias(position) + N(0, heading_noise_rad)``, where the bias
is a smooth random field (a sum of ``BIAS_FIELD_WAVES`` plane waves with random directions,
wavelengths around ``heading_bias_wavelength_m`` and phases) with RMS ``heading_bias_rms_rad``
over the plane.

All angles are wrapped to (-pi, pi].  Entries of invalid links (padding, beacon out of radio range)
are 0 in every float field.  With ``noise=False`` the sensors are ideal: exact centre distances,
bearings and headings, and no random number is drawn at all (the generator stream is untouched);
the diagnostics then report every listed link as IR-valid, the exact distance as the RSSI range,
and alpha = ``fusion_alpha`` (fixed) or 0.5 (inverse variance: both variances are zero).

Implementation notes: planar points are handled as complex numbers (``x + 1j y``), so one product
``conj(a) * b`` yields both the dot (real part) and the cross product (imaginary part) of two
vectors; this keeps the number of numpy calls per step small, which is what a step costs for
small swarms.  M independent copies of a swarm (the vector env) stack their rows and are sensed
in one call, each from its own generator: copy m reads exactly what it would alone.

Link tables
-----------
Each link's memory (static shadowing, Kalman x and P, last update step, last IR reading and its
step) lives in (rows, W) arrays indexed by (receiver, column).  Column W - 2 is the robot's own
beacon and column W - 1 is a scratch slot that absorbs the writes of unobserved links, so the
update needs no boolean compaction.  The robot links come one of two ways:

- **dense** (up to ``DENSE_LINK_MAX_ROBOTS`` = 4,096 robots, the default there): W = N + 2,
  column j is robot j; the pair shadowing is one ``standard_normal((N, N))`` draw at reset
  (upper triangle, mirrored).  About 48 N^2 bytes per copy.
- **sparse** (above 4,096 robots): W = C + 2 with C = ``LINK_SLOTS_PER_LISTED (2) x
  (n_neighbours + n_sensed_extra)`` slots per robot (18 by default), and ``link_partner`` names
  the robot each slot holds.  A listed partner keeps its slot; a new one takes the least
  recently listed slot of the row (free slots first), which restarts as a never-observed link.
  The pair shadowing is counter-based (:func:`pair_shadowing_normal`: a hash of the episode's
  key, drawn from the sensor generator, and the unordered pair), so it is symmetric and the
  same each time a pair comes back, with no N x N array.  About 60 (C + 2) N bytes per copy
  (1.2 kB per robot with the defaults).

What differs in the sparse tables: the pair shadowing values and the sensor generator's stream
(no N x N draw); and a link whose slot was evicted restarts its Kalman filter and forgets its
IR history and packet time when listed again.  The dense tables do the same for a link unseen
for longer than the filter's memory (about 30 steps), the fusion history (0.5 s) and the radio
expiry (1 s), and a slot is evicted only after C (18) other robots were listed since it was
(each holds one of the other slots, listed later): so in practice only links that left a robot's
neighbourhood long ago lose anything.
Links never evicted update exactly as in the dense tables (the tests compare the two).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .arrays import row_counts, row_starts
from .config import ArenaConfig, Fusion, FusionGate, ObstacleKind, SensorConfig
from .radio import RadioInputs, hear
from .robots import SensingParams

NEVER_HEARD_STEP = -(2**40)
"""``last_update_step`` of a link never observed (far before any step of an episode)."""
MIN_RSSI_DISTANCE_M = 0.01
"""Distances are clamped to this before the log of the path-loss model, m (log10(0) = -inf)."""
MIN_IR_GAP_M = 1e-3
"""Fold-back guard, m: touching or overlapping bodies read ``min^2 / MIN_IR_GAP_M`` (invalid)."""
BIAS_FIELD_WAVES = 8
"""Number of plane waves summed into the magnetometer bias field."""
BIAS_WAVELENGTH_SPREAD = 2.0
"""Ratio of the longest to the shortest bias wavelength (log-uniform around the configured one)."""
DENSE_LINK_MAX_ROBOTS = 4096
"""Largest swarm whose link tables are dense, (N, N + 2); larger ones get sparse tables."""
LINK_SLOTS_PER_LISTED = 2
"""Slots per robot of the sparse link tables, per link listed each step (see :func:`default_link_capacity`)."""

_LN10 = math.log(10.0)
# Relative margin at the far end of a sight line inside which a robot centre is taken to be the
# target itself (rounding puts the target's own projection within ~1e-15 of the end).
_END_MARGIN = 1.0e-9
# Guard for the squared length of a degenerate (zero-length) line of sight, m^2.
_MIN_LINK_LEN2_M2 = 1.0e-18
# From this many links on, the robot occlusion test runs on the links still readable only: the
# compaction's few extra numpy calls cost more than they save on a small batch.
_COMPACT_MIN_LINKS = 256


# ----------------------------------------------------------------------------------------------
# Static occluders
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class OcclusionGeometry:
    """Static geometry that blocks IR lines of sight (walls, box edges, circular obstacles)."""

    segments: np.ndarray
    """(S, 4) x0, y0, x1, y1 of static line segments (walls, box edges), m."""
    segment_radius_m: np.ndarray
    """(S,) half-thickness of each segment, m."""
    circles: np.ndarray
    """(C, 3) x, y, radius of static circular obstacles, m."""

    # Derived once here so that `sense` does not redo it every step.
    _seg_start: np.ndarray = field(init=False, repr=False)  # (S,) complex
    _seg_edge: np.ndarray = field(init=False, repr=False)  # (S,) complex, end - start
    _seg_len2: np.ndarray = field(init=False, repr=False)  # (S,) |edge|^2
    _seg_half_width: np.ndarray = field(init=False, repr=False)  # (S,) radius * |edge|
    _disc_centre: np.ndarray = field(init=False, repr=False)  # (D,) complex
    _disc_radius: np.ndarray = field(init=False, repr=False)  # (D,)
    _bounds: np.ndarray = field(init=False, repr=False)  # (4, S + D) x_lo, y_lo, -x_hi, -y_hi

    def __post_init__(self) -> None:
        segments = _as_table(self.segments, 4, "segments")
        radius = np.array(self.segment_radius_m, dtype=np.float64).reshape(-1)
        circles = _as_table(self.circles, 3, "circles")
        if radius.shape != (segments.shape[0],):
            raise ValueError(
                f"OcclusionGeometry.segment_radius_m has shape {radius.shape}; "
                f"expected ({segments.shape[0]},), one radius per segment"
            )
        if np.any(radius < 0) or np.any(circles[:, 2] <= 0):
            raise ValueError("OcclusionGeometry: segment radii must be >= 0 and circle radii > 0")
        start = segments[:, 0] + 1j * segments[:, 1]
        edge = (segments[:, 2] + 1j * segments[:, 3]) - start
        # A thick segment is a capsule: the rectangle around it is tested in `_blocked_by_segments`,
        # its round ends are tested as discs together with the circles.  Walls share corners, so
        # duplicate ends are dropped.
        thick = radius > 0
        ends = np.concatenate([segments[thick, :2], segments[thick, 2:]])
        end_radius = np.concatenate([radius[thick], radius[thick]])
        discs = np.unique(np.vstack([circles, np.column_stack([ends, end_radius])]), axis=0)
        seg_lo = np.minimum(segments[:, :2], segments[:, 2:]) - radius[:, None]
        seg_hi = np.maximum(segments[:, :2], segments[:, 2:]) + radius[:, None]
        bounds = np.vstack(
            [
                np.hstack([seg_lo, -seg_hi]),
                np.hstack([discs[:, :2] - discs[:, 2:], -(discs[:, :2] + discs[:, 2:])]),
            ]
        ).T.copy()
        derived = {
            "segments": segments,
            "segment_radius_m": radius,
            "circles": circles,
            "_seg_start": start,
            "_seg_edge": edge,
            "_seg_len2": np.abs(edge) ** 2,
            "_seg_half_width": radius * np.abs(edge),
            "_disc_centre": discs[:, 0] + 1j * discs[:, 1],
            "_disc_radius": discs[:, 2].copy(),
            "_bounds": bounds,
        }
        for name, value in derived.items():
            value.setflags(write=False)
            object.__setattr__(self, name, value)

    def _near(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Masks of the segments and discs whose bounding boxes meet the box ``lo``-``hi``.

        Nothing outside the bounding box of all sight-line endpoints can block one of them;
        for a swarm inside the arena this removes the border walls from the per-link tests.
        """
        near = (self._bounds <= np.concatenate([hi, -lo])[:, None]).all(axis=0)
        n_seg = self._seg_start.shape[0]
        return near[:n_seg], near[n_seg:]


def _as_table(value: object, width: int, name: str) -> np.ndarray:
    table = np.array(value, dtype=np.float64)
    if table.size == 0:
        return np.zeros((0, width))
    if table.ndim != 2 or table.shape[1] != width or not np.all(np.isfinite(table)):
        raise ValueError(
            f"OcclusionGeometry.{name} has shape {table.shape}; expected finite (n, {width})"
        )
    return table


def occlusion_geometry(arena: ArenaConfig) -> OcclusionGeometry:
    """The static IR occluders of ``arena``: box edges and circles.

    The border walls are left out: the world puts their collision shapes outside the arena
    rectangle, and a straight line between two points inside a convex arena never reaches them.
    """
    segments: list[np.ndarray] = []
    radius: list[np.ndarray] = []
    circles = []
    for obstacle in arena.obstacles:
        cx, cy = obstacle.center_xy_m
        if obstacle.kind is ObstacleKind.CIRCLE:
            circles.append([cx, cy, obstacle.radius_m])
            continue
        half_x, half_y = obstacle.size_xy_m[0] / 2.0, obstacle.size_xy_m[1] / 2.0
        local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * (half_x, half_y)
        c, s = math.cos(obstacle.angle_rad), math.sin(obstacle.angle_rad)
        box = local @ np.array([[c, s], [-s, c]]) + (cx, cy)
        segments.append(np.hstack([box, np.roll(box, -1, axis=0)]))
        radius.append(np.zeros(4))
    return OcclusionGeometry(
        segments=np.vstack(segments) if segments else np.zeros((0, 4)),
        segment_radius_m=np.concatenate(radius) if radius else np.zeros(0),
        circles=np.array(circles, dtype=np.float64).reshape(-1, 3),
    )


# ----------------------------------------------------------------------------------------------
# Per-episode state
# ----------------------------------------------------------------------------------------------


@dataclass(eq=False)
class SensorState:
    """Per-episode sensor state, created by :func:`init_sensor_state` and mutated by :func:`sense`.

    It holds M >= 1 independent copies of an N-robot swarm (M = 1 for one env; see
    :func:`stack_sensor_states`).  The link arrays are (M N, W), one row per receiving robot:
    row ``m * N + i`` is robot i of copy m.  Column ``W - 2`` is the robot's own beacon and
    column ``W - 1`` is scratch (see the module notes); the columns before are its links to
    other robots, stored one of two ways (see "Link tables" in the module notes):

    - dense (``link_partner`` None, up to ``DENSE_LINK_MAX_ROBOTS`` robots): W = N + 2, column j
      is robot j of the same copy;
    - sparse (above it): W = C + 2, column s is slot s, which holds the link to robot
      ``link_partner[row, s]`` (-1: free), C = ``link_capacity`` slots per robot.

    Use the ``pair_*`` and ``beacon_*`` views rather than the raw columns.
    """

    n_robots: int
    """Number of robots N of one copy."""
    shadowing_db: np.ndarray
    """(M N, W) static shadowing per link, dB; symmetric between the two ends of a robot pair."""
    rssi_estimate_dbm: np.ndarray
    """(M N, W) Kalman estimate x of each link's RSSI, dBm."""
    rssi_variance_db2: np.ndarray
    """(M N, W) Kalman variance P of each estimate, dB^2 (inf: never observed)."""
    last_update_step: np.ndarray
    """(M N, W) env step at which each link was last observed, i.e. heard (int64;
    ``NEVER_HEARD_STEP`` if never)."""
    ir_last_m: np.ndarray
    """(M N, W) each link's latest IR reading (centre distance, in band and in sight, gated
    or not), m: the history gate's reference."""
    ir_last_step: np.ndarray
    """(M N, W) env step of ``ir_last_m`` (int64; ``NEVER_HEARD_STEP`` if never read)."""
    bias_wavevectors_radpm: np.ndarray
    """(M, BIAS_FIELD_WAVES, 2) wave vectors of each copy's magnetometer bias field, rad/m."""
    bias_phases_rad: np.ndarray
    """(M, BIAS_FIELD_WAVES) phases of the bias waves, rad."""
    bias_amplitudes_rad: np.ndarray
    """(M, BIAS_FIELD_WAVES) amplitudes of the bias waves, rad (all 0 = no bias)."""
    link_partner: np.ndarray | None = None
    """Sparse tables only: (M N, C) the robot (index within the copy) whose link each slot
    holds, -1 = free (int32); None for dense tables."""
    link_listed: np.ndarray | None = None
    """Sparse tables only: (M N, C) the row's listing count (``link_clock``) when each slot's
    partner was last listed (int64; ``NEVER_HEARD_STEP`` for a free slot): the eviction order."""
    link_clock: np.ndarray | None = None
    """Sparse tables only: (M N,) how many times each row's links were listed (int64)."""
    shadowing_key: np.ndarray | None = None
    """Sparse tables only: (M, 2) uint64 key of each copy's counter-based pair shadowing
    (:func:`pair_shadowing_normal`), drawn from the episode's sensor generator."""
    drawn_pair_shadowing_db: np.ndarray | None = None
    """Sparse tables with the dense draw (``init_sensor_state(..., link_capacity=C)`` at
    N <= ``DENSE_LINK_MAX_ROBOTS``, for comparisons): (M N, N) the pair shadowing drawn as the
    dense tables draw it, dB; None otherwise."""
    shadowing_sigma_db: float = 0.0
    """Sparse tables only: standard deviation of the pair shadowing a new slot takes, dB."""

    _row_offset: np.ndarray = field(init=False, repr=False)  # (M N, 1) flat index of each row
    _beacon_col: np.ndarray = field(init=False, repr=False)  # (M N, 1) filled with W - 2
    _scratch_col: int = field(init=False, repr=False)  # W - 1
    _copy_start: np.ndarray = field(init=False, repr=False)  # (M N, 1) first row of the row's copy
    _has_bias: bool = field(init=False, repr=False)

    def __post_init__(self) -> None:
        n = self.n_robots
        rows, width = self.shadowing_db.shape
        row_index = np.arange(rows, dtype=np.intp)[:, None]
        self._row_offset = row_index * width
        self._beacon_col = np.full(row_index.shape, width - 2, dtype=np.intp)
        self._scratch_col = width - 1
        self._copy_start = row_index // n * n
        self._has_bias = bool(np.any(self.bias_amplitudes_rad != 0))

    @property
    def n_copies(self) -> int:
        """Number of copies M."""
        return self.shadowing_db.shape[0] // self.n_robots

    @property
    def sparse(self) -> bool:
        """True for sparse (slot) link tables, False for dense (N + 2 column) ones."""
        return self.link_partner is not None

    @property
    def link_capacity(self) -> int:
        """Robot links each row holds: C slots (sparse) or N columns (dense)."""
        return self.shadowing_db.shape[1] - 2

    def _pair_table(self, table: np.ndarray, fill: float) -> np.ndarray:
        """(M N, N) robot-robot part of a link table: a view (dense), or a new array (sparse)
        with ``fill`` where the row holds no slot for the pair."""
        if self.link_partner is None:
            return table[:, : self.n_robots]
        out = np.full((table.shape[0], self.n_robots), fill, dtype=table.dtype)
        held = self.link_partner >= 0
        rows = np.nonzero(held)[0]
        out[rows, self.link_partner[held]] = table[:, : self.link_capacity][held]
        return out

    @property
    def pair_shadowing_db(self) -> np.ndarray:
        """(M N, N) static shadowing of the robot-robot links, dB (a view; a new (M N, N) array
        of every pair's shadowing for sparse tables: for diagnostics on small swarms)."""
        if self.link_partner is None:
            return self.shadowing_db[:, : self.n_robots]
        n = self.n_robots
        if self.drawn_pair_shadowing_db is not None:
            return self.drawn_pair_shadowing_db.copy()
        receiver = np.arange(self.shadowing_db.shape[0]) % n
        keys = self.shadowing_key[np.arange(self.shadowing_db.shape[0]) // n]
        sender = np.arange(n)[None, :]
        pair = pair_shadowing_normal(keys[:, None, :], receiver[:, None], sender)
        return self.shadowing_sigma_db * np.where(receiver[:, None] == sender, 0.0, pair)  # no self link

    @property
    def beacon_shadowing_db(self) -> np.ndarray:
        """(M N,) static shadowing of each robot's link to its own beacon, dB (view)."""
        return self.shadowing_db[:, -2]

    @property
    def pair_estimate_dbm(self) -> np.ndarray:
        """(M N, N) Kalman RSSI estimate of robot j's signal at robot i, dBm (view; a new array,
        0 where no slot is held, for sparse tables)."""
        return self._pair_table(self.rssi_estimate_dbm, 0.0)

    @property
    def beacon_estimate_dbm(self) -> np.ndarray:
        """(M N,) Kalman RSSI estimate of each robot's own beacon, dBm (view)."""
        return self.rssi_estimate_dbm[:, -2]

    @property
    def pair_variance_db2(self) -> np.ndarray:
        """(M N, N) Kalman variance of the robot-robot estimates, dB^2 (view; a new array, inf
        where no slot is held, for sparse tables)."""
        return self._pair_table(self.rssi_variance_db2, np.inf)

    @property
    def beacon_variance_db2(self) -> np.ndarray:
        """(M N,) Kalman variance of the beacon estimates, dB^2 (view)."""
        return self.rssi_variance_db2[:, -2]

    def copies(self, first: int, stop: int) -> SensorState:
        """The state of copies ``first .. stop - 1``, sharing memory with this one (writes go through)."""
        rows = slice(first * self.n_robots, stop * self.n_robots)
        per_row = {name: getattr(self, name)[rows] for name in _ROW_ARRAYS if getattr(self, name) is not None}
        per_copy = {name: getattr(self, name)[first:stop] for name in _COPY_ARRAYS if getattr(self, name) is not None}
        return SensorState(n_robots=self.n_robots, shadowing_sigma_db=self.shadowing_sigma_db, **per_row, **per_copy)

    def assign_copy(self, copy: int, fresh: SensorState) -> None:
        """Overwrite copy ``copy`` with the one-copy state ``fresh``, in place."""
        if fresh.shadowing_db.shape[1] != self.shadowing_db.shape[1] or fresh.sparse != self.sparse:
            raise ValueError("SensorState.assign_copy: the fresh state's link tables differ in layout")
        target = self.copies(copy, copy + 1)
        for name in _ROW_ARRAYS + _COPY_ARRAYS:
            if getattr(target, name) is not None:
                getattr(target, name)[...] = getattr(fresh, name)
        self._has_bias = bool(np.any(self.bias_amplitudes_rad != 0))


_ROW_ARRAYS = (
    "shadowing_db",
    "rssi_estimate_dbm",
    "rssi_variance_db2",
    "last_update_step",
    "ir_last_m",
    "ir_last_step",
    "link_partner",
    "link_listed",
    "link_clock",
    "drawn_pair_shadowing_db",
)
"""SensorState arrays with one row per robot (copies stacked)."""
_COPY_ARRAYS = (
    "bias_wavevectors_radpm",
    "bias_phases_rad",
    "bias_amplitudes_rad",
    "shadowing_key",
)
"""SensorState arrays with one entry per copy."""
_STATE_ARRAYS = _ROW_ARRAYS + _COPY_ARRAYS


def stack_sensor_states(states: list[SensorState]) -> SensorState:
    """One state holding the copies of ``states`` one after the other (new arrays)."""
    sizes = {state.n_robots for state in states}
    if len(sizes) != 1:
        raise ValueError(f"stack_sensor_states: the states hold different swarm sizes {sorted(sizes)}")
    layouts = {(state.shadowing_db.shape[1], state.sparse, state.drawn_pair_shadowing_db is None) for state in states}
    if len(layouts) != 1:
        raise ValueError("stack_sensor_states: the states' link tables differ in layout (dense / sparse, capacity)")
    present = [name for name in _STATE_ARRAYS if getattr(states[0], name) is not None]
    stacked = {name: np.concatenate([getattr(state, name) for state in states]) for name in present}
    return SensorState(n_robots=sizes.pop(), shadowing_sigma_db=states[0].shadowing_sigma_db, **stacked)


def default_link_capacity(cfg: SensorConfig) -> int:
    """Slots per robot of the sparse link tables: ``LINK_SLOTS_PER_LISTED`` times the links
    listed per step (``n_neighbours + n_sensed_extra``)."""
    return LINK_SLOTS_PER_LISTED * (cfg.n_neighbours + cfg.n_sensed_extra)


def init_sensor_state(
    cfg: SensorConfig, n_robots: int, rng: np.random.Generator, *, link_capacity: int | None = None
) -> SensorState:
    """Fresh sensor state (one copy) for an episode of ``n_robots``: shadowing, empty filters, bias field.

    With ``cfg.noise`` every draw happens whatever the sigmas are, so changing one noise level
    does not shift the random numbers of the others; without it nothing is drawn.

    The link tables are dense up to ``DENSE_LINK_MAX_ROBOTS`` robots and sparse above, with
    :func:`default_link_capacity` slots per robot.  ``link_capacity`` forces sparse tables of
    that many slots at any N; at N <= ``DENSE_LINK_MAX_ROBOTS`` they keep the dense draw of the
    pair shadowing (same generator stream, same values), so they read exactly what the dense
    tables read as long as no slot is evicted (the comparison the tests make).
    """
    n = int(n_robots)
    if n < 1:
        raise ValueError(f"init_sensor_state: n_robots = {n_robots!r} must be >= 1")
    sparse = link_capacity is not None or n > DENSE_LINK_MAX_ROBOTS
    capacity = default_link_capacity(cfg) if link_capacity is None else int(link_capacity)
    if sparse and capacity < cfg.n_neighbours + cfg.n_sensed_extra:
        raise ValueError(
            f"init_sensor_state: link_capacity = {link_capacity!r} must be >= n_neighbours + n_sensed_extra "
            f"= {cfg.n_neighbours + cfg.n_sensed_extra} (the links listed per step)"
        )
    width = capacity + 2 if sparse else n + 2
    shadowing = np.zeros((n, width))
    waves = BIAS_FIELD_WAVES
    wavevectors = np.zeros((waves, 2))
    phases = np.zeros(waves)
    amplitudes = np.zeros(waves)
    key = np.zeros((1, 2), dtype=np.uint64)
    drawn_pairs = None
    if cfg.noise:
        if not sparse or n <= DENSE_LINK_MAX_ROBOTS:
            pair = np.triu(rng.standard_normal((n, n)), 1)
            pair_db = cfg.rssi_shadowing_db * (pair + pair.T)
            if sparse:
                drawn_pairs = pair_db
            else:
                shadowing[:, :n] = pair_db
        else:  # no N x N draw: each pair's value comes from its key (pair_shadowing_normal)
            key = rng.integers(0, 2**64, size=(1, 2), dtype=np.uint64, endpoint=False)
        shadowing[:, -2] = cfg.rssi_shadowing_db * rng.standard_normal(n)
        direction, log_spread, phase = rng.random((3, waves))
        wavelength = cfg.heading_bias_wavelength_m * BIAS_WAVELENGTH_SPREAD ** (log_spread - 0.5)
        angle = 2.0 * math.pi * direction
        direction_xy = np.column_stack([np.cos(angle), np.sin(angle)])
        wavevectors = (2.0 * math.pi / wavelength)[:, None] * direction_xy
        phases = 2.0 * math.pi * phase
        # Distinct plane waves are orthogonal over the plane, each contributing amplitude^2 / 2.
        amplitudes = np.full(waves, cfg.heading_bias_rms_rad * math.sqrt(2.0 / waves))
    links = {}
    if sparse:
        links = {
            "link_partner": np.full((n, capacity), -1, dtype=np.int32),
            "link_listed": np.full((n, capacity), NEVER_HEARD_STEP, dtype=np.int64),
            "link_clock": np.zeros(n, dtype=np.int64),
            "shadowing_key": key,
            "drawn_pair_shadowing_db": drawn_pairs,
            "shadowing_sigma_db": cfg.rssi_shadowing_db if cfg.noise else 0.0,
        }
    return SensorState(
        n_robots=n,
        shadowing_db=shadowing,
        rssi_estimate_dbm=np.zeros((n, width)),
        rssi_variance_db2=np.full((n, width), np.inf),
        last_update_step=np.full((n, width), NEVER_HEARD_STEP, dtype=np.int64),
        ir_last_m=np.zeros((n, width)),
        ir_last_step=np.full((n, width), NEVER_HEARD_STEP, dtype=np.int64),
        bias_wavevectors_radpm=wavevectors[None],
        bias_phases_rad=phases[None],
        bias_amplitudes_rad=amplitudes[None],
        **links,
    )


# ----------------------------------------------------------------------------------------------
# Sparse link tables: the slots, and the counter-based pair shadowing
# ----------------------------------------------------------------------------------------------


_GOLDEN_GAMMA = 0x9E3779B97F4A7C15
_TWO_POW_MINUS_53 = 2.0**-53


def _mix64(value: np.ndarray) -> np.ndarray:
    """SplitMix64's finaliser on uint64 arrays: a bijection whose output bits all depend on
    every input bit (wrapping arithmetic, as intended)."""
    z = value + np.uint64(_GOLDEN_GAMMA)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def pair_shadowing_normal(key: np.ndarray, robot_a: np.ndarray, robot_b: np.ndarray) -> np.ndarray:
    """Standard normal draw of the unordered robot pair (a, b) under ``key`` (..., 2) uint64.

    Counter-based: the pair's counter ``min(a, b) 2^32 + max(a, b)`` is hashed with the key
    (SplitMix64's finaliser, twice, into two 53-bit uniforms) and turned into N(0, 1) by the
    Box-Muller transform, so the value is symmetric, needs no N x N array and is the same
    whenever it is asked for.  Arrays broadcast; a and b are robot indices < 2^32.
    """
    a = np.asarray(robot_a, dtype=np.int64)
    b = np.asarray(robot_b, dtype=np.int64)
    key = np.asarray(key, dtype=np.uint64)
    counter = (np.minimum(a, b).astype(np.uint64) << np.uint64(32)) | np.maximum(a, b).astype(np.uint64)
    with np.errstate(over="ignore"):
        first = _mix64(_mix64(counter ^ key[..., 0]))
        second = _mix64(first ^ key[..., 1])
    radius_u = ((first >> np.uint64(11)).astype(np.float64) + 1.0) * _TWO_POW_MINUS_53  # (0, 1]
    angle_u = (second >> np.uint64(11)).astype(np.float64) * _TWO_POW_MINUS_53  # [0, 1)
    return np.sqrt(-2.0 * np.log(radius_u)) * np.cos(2.0 * math.pi * angle_u)


def _slot_columns(state: SensorState, local_idx: np.ndarray, listed: np.ndarray) -> np.ndarray:
    """(rows, K) the slot of each listed link in a sparse state (``local_idx`` the partners as
    indices within the copy, ``listed`` which entries are links); unlisted entries get the
    scratch column.

    A partner that holds a slot keeps it; a new one takes the row's least recently listed slot
    (free slots first, ties to the lowest slot), which is reset to a never-observed link with
    the pair's static shadowing.  The links listed this step never evict each other (C >= K).
    """
    partner = state.link_partner
    rows, k = local_idx.shape
    if k > partner.shape[1]:
        raise ValueError(f"sense: {k} links listed per robot exceed the sparse link tables' {partner.shape[1]} slots")
    # Unlisted entries probe for -2, which no slot holds (free slots hold -1).
    probe = np.where(listed, local_idx, -2).astype(partner.dtype)
    match = probe[:, :, None] == partner[:, None, :]
    # A partner holds at most one slot of a row: the hits, in (row, link) order, name each held
    # link's slot (cheaper than an argmax and a gather over the short slot axis).
    held_link, held_slot = np.divmod(np.flatnonzero(match), partner.shape[1])
    slot = np.zeros((rows, k), dtype=np.intp)
    slot.reshape(-1)[held_link] = held_slot
    held = np.zeros((rows, k), dtype=bool)
    held.reshape(-1)[held_link] = True
    state.link_clock += 1
    now = state.link_clock[:, None]
    held_row = held_link // k
    state.link_listed[held_row, held_slot] = now[held_row, 0]
    new = listed & ~held
    if new.any():
        new_rows = np.flatnonzero(new.any(axis=1))
        wanted = new[new_rows]
        # The slots held by this step's links were just stamped `now`, the largest value: they sort last.
        order = np.argsort(state.link_listed[new_rows], axis=1, kind="stable")
        rank = np.cumsum(wanted, axis=1) - 1
        taken = order[np.arange(new_rows.size)[:, None], np.maximum(rank, 0)]
        row_of, col_of = np.nonzero(wanted)
        target_row = new_rows[row_of]
        target_slot = taken[row_of, col_of]
        partner_local = local_idx[target_row, col_of]
        slot[target_row, col_of] = target_slot
        _reset_slots(state, target_row, target_slot, partner_local)
        state.link_listed[target_row, target_slot] = now[target_row, 0]
    return np.where(listed, slot, state._scratch_col)


def _reset_slots(state: SensorState, row: np.ndarray, slot: np.ndarray, partner_local: np.ndarray) -> None:
    """Give slots ``slot`` of rows ``row`` to the links from ``partner_local``: never observed,
    with the pair's static shadowing."""
    state.link_partner[row, slot] = partner_local
    state.rssi_estimate_dbm[row, slot] = 0.0
    state.rssi_variance_db2[row, slot] = np.inf
    state.last_update_step[row, slot] = NEVER_HEARD_STEP
    state.ir_last_m[row, slot] = 0.0
    state.ir_last_step[row, slot] = NEVER_HEARD_STEP
    if state.drawn_pair_shadowing_db is not None:
        shadowing = state.drawn_pair_shadowing_db[row, partner_local]
    elif state.shadowing_sigma_db == 0.0:
        shadowing = 0.0
    else:
        n = state.n_robots
        key = state.shadowing_key[row // n]
        shadowing = state.shadowing_sigma_db * pair_shadowing_normal(key, row % n, partner_local)
    state.shadowing_db[row, slot] = shadowing


# ----------------------------------------------------------------------------------------------
# Readings
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Readings:
    """What the robots sensed in one step (float64 / bool arrays; invalid entries are 0)."""

    heading_rad: np.ndarray
    """(N,) magnetometer heading, rad, wrapped to (-pi, pi]."""
    beacon_range_m: np.ndarray
    """(N,) fused centre distance to the own beacon, m (0 where invalid)."""
    beacon_bearing_rad: np.ndarray
    """(N,) bearing of the own beacon in the body frame, rad, wrapped (0 where invalid)."""
    beacon_valid: np.ndarray
    """(N,) bool: the own beacon is within radio range."""
    beacon_ir_valid: np.ndarray
    """(N,) bool: the IR reading of the own beacon entered the fusion (diagnostic)."""
    beacon_ir_read: np.ndarray
    """(N,) bool: an IR reading of the own beacon in band and in sight, before the gate (diagnostic)."""
    beacon_ir_range_m: np.ndarray
    """(N,) the IR centre distance to the own beacon where ``beacon_ir_read``, m (diagnostic; 0 elsewhere)."""
    nbr_range_m: np.ndarray
    """(N, K) fused centre distance to each listed neighbour, m (0 where invalid)."""
    nbr_bearing_rad: np.ndarray
    """(N, K) bearing of each neighbour in the body frame, rad, wrapped (0 where invalid)."""
    nbr_valid: np.ndarray
    """(N, K) bool: a neighbour is listed in this slot."""
    nbr_ir_valid: np.ndarray
    """(N, K) bool: the IR reading entered the fusion (diagnostic)."""
    nbr_ir_read: np.ndarray
    """(N, K) bool: an IR reading in band and in sight, before the fusion gate (diagnostic)."""
    nbr_ir_range_m: np.ndarray
    """(N, K) the IR centre distance where ``nbr_ir_read``, m (diagnostic; 0 elsewhere)."""
    nbr_rssi_range_m: np.ndarray
    """(N, K) Kalman-filtered RSSI distance, m (diagnostic; 0 where invalid)."""
    nbr_alpha: np.ndarray
    """(N, K) weight on the RSSI distance actually used in eq. (1) (diagnostic; 0 where invalid)."""
    nbr_age_s: np.ndarray
    """(N, K) time since the neighbour's last packet was heard, s (0 on the ideal channel and where invalid)."""
    beacon_age_s: np.ndarray
    """(N,) time since the own beacon's last packet was heard, s (0 on the ideal channel and where invalid)."""
    packets_sent: np.ndarray
    """(N,) int packets each robot transmitted this step (1 on the ideal channel)."""
    packets_received: np.ndarray
    """(N,) int packets each robot heard on its listed links this step."""
    packets_offered: np.ndarray
    """(N,) int packets sent to each robot on its listed links this step, heard or not."""


# ----------------------------------------------------------------------------------------------
# Small pure functions
# ----------------------------------------------------------------------------------------------


def wrap_angle(angle_rad: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi]."""
    # atan2(y, x) is -pi only for y = -0.0 and x < 0; sin is -0.0 only at -0.0, where cos is 1.
    return np.arctan2(np.sin(angle_rad), np.cos(angle_rad))


_TWO_PI = 2.0 * math.pi


def wrap_angle_fast(angle_rad: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi] by arithmetic, rad: :func:`wrap_angle` up to rounding (the
    ``sensing="fast"`` path; 2-3 ns an element against about 50 for the three transcendentals)."""
    return angle_rad - _TWO_PI * np.ceil((angle_rad - math.pi) / _TWO_PI)


def path_loss_rssi_dbm(distance_m: np.ndarray, ref_dbm: float, path_loss_exp: float) -> np.ndarray:
    """Noise-free log-distance RSSI ``A - 10 n log10(d)`` (d clamped to ``MIN_RSSI_DISTANCE_M``)."""
    return ref_dbm - 10.0 * path_loss_exp * np.log10(np.maximum(distance_m, MIN_RSSI_DISTANCE_M))


def rssi_distance_m(rssi_dbm: np.ndarray, ref_dbm: float, path_loss_exp: float) -> np.ndarray:
    """Eq. (2): the distance with noise-free RSSI ``rssi_dbm``, ``10 ** ((A - RSSI) / (10 n))``."""
    return np.exp((ref_dbm - rssi_dbm) * (_LN10 / (10.0 * path_loss_exp)))


def steady_state_gain(process_var: float, meas_var: float) -> float:
    """Gain K of the scalar random-walk filter at steady state (the predicted P solves
    ``P^2 = Q (P + R)``); 0 when Q = 0."""
    predicted = (process_var + math.sqrt(process_var**2 + 4.0 * process_var * meas_var)) / 2.0
    return predicted / (predicted + meas_var)


def kalman_memory_steps(process_var: float, meas_var: float) -> float:
    """How far back, in steps, a settled filter effectively remembers: ``1 / K`` (inf if Q = 0).

    A link unseen for longer than this restarts from its next sample (see `kalman_update`).
    """
    gain = steady_state_gain(process_var, meas_var)
    return math.inf if gain == 0.0 else 1.0 / gain


_kalman_memory_steps = functools.lru_cache(maxsize=16)(kalman_memory_steps)
""":func:`kalman_memory_steps` of the config's floats, computed once per pair (read every step)."""


def kalman_update(
    estimate: np.ndarray,
    variance: np.ndarray,
    measurement: np.ndarray,
    steps_since_update: np.ndarray,
    process_var: float,
    meas_var: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One predict + update of scalar random-walk filters (eq. 3); returns (x, P, gain).

    Predict ``P += Q * steps``; update ``K = P / (P + R)``, ``x += K (z - x)``, ``P = (1 - K) P``.
    A filter never updated (``P = inf``) or not updated for more than
    :func:`kalman_memory_steps` restarts with ``K = 1``: ``x = z``, ``P = R``.  (The robots have
    moved since; an estimate older than the filter's own memory would only bias the first
    readings of a link that comes back into view.)
    """
    # The step counts (integers) in float64 once: both uses below would each cast them again
    # (the same exact conversion), through numpy's buffered loop.
    steps = np.asarray(steps_since_update, dtype=np.float64)
    predicted = variance + process_var * steps
    continuing = steps <= _kalman_memory_steps(process_var, meas_var)
    # R where the filter continues, 0 where it restarts: 1 - that / (P + that) is P / (P + R)
    # or exactly 1, and a never-seen link gives R / inf = 0, with no inf / inf evaluated.
    continuing_r = meas_var * continuing
    gain = 1.0 - continuing_r / (predicted + continuing_r)
    new_estimate = estimate + gain * (measurement - estimate)
    # (1 - K) P equals K R; the latter also gives P = R on restart, where P may be inf.
    return new_estimate, gain * meas_var, gain


def heading_bias_rad(state: SensorState, positions_m: np.ndarray, copy: int = 0) -> np.ndarray:
    """The magnetometer bias field of copy ``copy`` at ``positions_m`` (..., 2), rad."""
    phase = np.asarray(positions_m, dtype=np.float64) @ state.bias_wavevectors_radpm[copy].T
    return np.cos(phase + state.bias_phases_rad[copy]) @ state.bias_amplitudes_rad[copy]


def _copies_heading_bias_rad(state: SensorState, positions_m: np.ndarray) -> np.ndarray:
    """(M N,) :func:`heading_bias_rad` of every copy at its robots' (M N, 2) positions, in one
    batched product per step: each copy's block is the same matrix product as alone."""
    copies = state.n_copies
    phase = positions_m.reshape(copies, -1, 2) @ state.bias_wavevectors_radpm.transpose(0, 2, 1)
    waves = np.cos(phase + state.bias_phases_rad[:, None, :])
    return (waves @ state.bias_amplitudes_rad[:, :, None]).reshape(-1)


def ir_gap_reading_m(
    true_gap_m: np.ndarray, cfg: SensorConfig, ir_min_range_m: float | np.ndarray | None = None
) -> np.ndarray:
    """Noise-free IR reading of a surface gap: ``min^2 / gap`` below the minimum (fold-back);
    ``ir_min_range_m`` (a float, or a column per receiving robot) replaces ``cfg``'s minimum."""
    if not cfg.ir_foldback:
        return true_gap_m
    low = cfg.ir_min_range_m if ir_min_range_m is None else ir_min_range_m
    folded = low**2 / np.maximum(true_gap_m, MIN_IR_GAP_M)
    return np.where(true_gap_m < low, folded, true_gap_m)


# ----------------------------------------------------------------------------------------------
# Line of sight
# ----------------------------------------------------------------------------------------------


def _blocked_by_robots(
    link: np.ndarray, link_len2: np.ndarray, rel_centre: np.ndarray, radius_m: float | np.ndarray
) -> np.ndarray:
    """True where the sight line 0 -> link passes within ``radius_m`` of a robot centre.

    ``link`` and ``rel_centre`` are complex, relative to the observing robot; ``link``,
    ``link_len2`` (its squared length), ``rel_centre`` and ``radius_m`` (a float, or each
    centre's radius) broadcast against each other, e.g.
    (N, L, 1) links against (N, 1, C) centres give (N, L, C).  Only centres projecting strictly
    between the two ends count.  That alone excludes the observer (its centre projects to
    exactly 0) and, with a relative margin of ``_END_MARGIN``, the link's own target (it
    projects to the far end up to rounding); a genuine blocker that close to an end would
    overlap that robot's body.
    """
    product = np.conj(link) * rel_centre
    along, across = product.real, product.imag
    # The thresholds are per link: scale them before broadcasting over the centres.
    along_limit = (1.0 - _END_MARGIN) * link_len2
    across_limit = (radius_m * radius_m) * link_len2
    return (along > 0.0) & (along < along_limit) & (across * across < across_limit)


def _blocked_by_any_robot(
    link: np.ndarray,
    link_len2: np.ndarray,
    rel_by_candidate: np.ndarray,
    row: np.ndarray,
    radius_m: float | np.ndarray,
) -> np.ndarray:
    """(L,) True where `_blocked_by_robots` finds any of the candidates on the sight line.

    ``link`` and ``link_len2`` (L,) are links of the robots ``row`` (L,); ``rel_by_candidate``
    (C, N) holds each robot's candidates relative to it, ``radius_m`` their radius (a float for
    all, or (C, N)).  One candidate rank at a time: a few (L,) arrays that stay in the cache,
    instead of (C, L) temporaries (the same products and comparisons, so the same answer bit
    for bit).
    """
    link_conj = np.conj(link)
    along_limit = (1.0 - _END_MARGIN) * link_len2
    per_candidate = isinstance(radius_m, np.ndarray)
    across_limit = None if per_candidate else (radius_m * radius_m) * link_len2
    blocked = np.zeros(link.shape, dtype=bool)
    # One set of (L,) buffers for every rank: the product and the tests.
    test, hit, across_sq = np.empty(link.shape, dtype=bool), np.empty(link.shape, dtype=bool), np.empty(link.shape)
    product = np.empty(link.shape, dtype=np.complex128)
    along, across = product.real, product.imag
    for rank, candidates in enumerate(rel_by_candidate):
        if per_candidate:
            radius = radius_m[rank].take(row)
            across_limit = (radius * radius) * link_len2
        np.multiply(link_conj, candidates.take(row), out=product)
        np.greater(along, 0.0, out=hit)
        hit &= np.less(along, along_limit, out=test)
        hit &= np.less(np.multiply(across, across, out=across_sq), across_limit, out=test)
        blocked |= hit
    return blocked


def _blocked_by_discs(
    link: np.ndarray, link_len2: np.ndarray, rel_centre: np.ndarray, radius_m: np.ndarray
) -> np.ndarray:
    """(N, L, D) True where the sight line 0 -> link comes within ``radius_m`` of a disc centre.

    Unlike `_blocked_by_robots` this is the true point-to-segment distance, so a sight line
    ending inside a disc (a beacon placed in an obstacle) is blocked too.
    """
    link3 = link[:, :, None]
    along = (np.conj(link3) * rel_centre[:, None, :]).real / link_len2[:, :, None]
    closest = np.minimum(np.maximum(along, 0.0), 1.0) * link3
    return np.abs(rel_centre[:, None, :] - closest) < radius_m


def _blocked_by_segments(
    origin: np.ndarray,
    target: np.ndarray,
    link: np.ndarray,
    start: np.ndarray,
    edge: np.ndarray,
    len2: np.ndarray,
    half_width: np.ndarray,
) -> np.ndarray:
    """(N, L, S) True where a sight line crosses a segment or ends in the rectangle around it.

    The round ends of thick segments are left to `_blocked_by_discs`: together the two tests
    find every sight line that comes within the segment's radius.  (A sight line that enters
    the rectangle and leaves it through a long side crosses the segment; through a short side
    it passes through an end disc.)
    """
    edge_conj = np.conj(edge)
    target_rel = edge_conj * (target[:, :, None] - start)  # real: along the edge, imag: across
    origin_rel = origin[:, None] - start
    origin_across = (edge_conj * origin_rel).imag[:, None, :]
    link_conj = np.conj(link)[:, :, None]
    start_side = (link_conj * origin_rel[:, None, :]).imag
    end_side = (link_conj * (origin_rel - edge)[:, None, :]).imag
    crossing = (origin_across * target_rel.imag < 0.0) & (start_side * end_side < 0.0)
    along = target_rel.real
    inside = (np.abs(target_rel.imag) < half_width) & (along > 0.0) & (along < len2)
    return crossing | inside


def _line_of_sight_blocked(
    origin: np.ndarray,
    target: np.ndarray,
    link: np.ndarray,
    link_len2: np.ndarray,
    occluder_idx: np.ndarray,
    robot_radius_m: float | np.ndarray,
    geometry: OcclusionGeometry,
    positions_m: np.ndarray,
    beacons_m: np.ndarray,
    considered: np.ndarray | None = None,
) -> np.ndarray:
    """(N, L) True where another robot, a static circle or a static segment blocks the link.

    ``robot_radius_m`` is every robot's radius, or (N,) each row's (an occluder blocks with its own).

    Every sight line ends at a robot (``positions_m``, (N, 2)) or a beacon (``beacons_m``); static
    items outside the bounding box of those ends are skipped.  ``considered`` (N, L) bool, if
    given, marks the links whose answer is used: elsewhere robots may go unchecked (False).
    """
    if occluder_idx.shape[1]:
        # Padding indexes the last robot of the copy (see `sense`): checking a real robot that
        # was not listed is harmless, and the observer and the target exclude themselves (see
        # _blocked_by_robots).
        per_robot = isinstance(robot_radius_m, np.ndarray)
        if considered is None or link.size < _COMPACT_MIN_LINKS:
            robot_rel = origin.take(occluder_idx) - origin[:, None]
            radius = robot_radius_m.take(occluder_idx)[:, None, :] if per_robot else robot_radius_m
            # np.logical_or.reduce is what ndarray.any runs, without its Python-level wrapper
            blocked = np.logical_or.reduce(_blocked_by_robots(
                link[:, :, None], link_len2[:, :, None], robot_rel[:, None, :], radius
            ), axis=2)
        else:  # only the considered links (about half: the rest is out of band or dropped)
            flat = np.flatnonzero(considered)
            row = flat // link.shape[1]
            blocked = np.zeros(link.shape, dtype=bool)
            blocked.reshape(-1)[flat] = _blocked_by_any_robot(
                link.take(flat), link_len2.take(flat), origin.take(occluder_idx.T) - origin, row,
                robot_radius_m.take(occluder_idx.T) if per_robot else robot_radius_m,
            )
    else:
        blocked = np.zeros(link.shape, dtype=bool)
    if geometry._bounds.shape[1] == 0:
        return blocked
    # x and y apart: a min over axis 0 of an (N, 2) array runs one inner loop per row
    xs, ys = (positions_m[:, 0], beacons_m[:, 0]), (positions_m[:, 1], beacons_m[:, 1])
    lo = np.array([min(v.min() for v in xs), min(v.min() for v in ys)])
    hi = np.array([max(v.max() for v in xs), max(v.max() for v in ys)])
    seg_near, disc_near = geometry._near(lo, hi)
    if disc_near.any():
        rel_centre = geometry._disc_centre[disc_near] - origin[:, None]
        hit = _blocked_by_discs(link, link_len2, rel_centre, geometry._disc_radius[disc_near])
        blocked |= hit.any(axis=2)
    if seg_near.any():
        hit = _blocked_by_segments(
            origin,
            target,
            link,
            geometry._seg_start[seg_near],
            geometry._seg_edge[seg_near],
            geometry._seg_len2[seg_near],
            geometry._seg_half_width[seg_near],
        )
        blocked |= hit.any(axis=2)
    return blocked


# ----------------------------------------------------------------------------------------------
# The stage
# ----------------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=16)
def _surface_offsets_m(n_neighbours: int, robot_radius_m: float) -> np.ndarray:
    """(K + 1,) centre distance minus IR gap per link: 2 r to a robot, r to the beacon (read-only)."""
    offsets = np.full(n_neighbours + 1, 2.0 * robot_radius_m)
    offsets[n_neighbours] = robot_radius_m
    offsets.flags.writeable = False
    return offsets


def _link_surface_offsets_m(radius_m: float | np.ndarray, neighbour_idx: np.ndarray) -> np.ndarray:
    """Centre distance minus IR gap per link, (K + 1,) for one radius or (rows, K + 1) for each
    row's own (``radius_m`` (rows,)): r_i + r_j to neighbour j, r_i to the beacon."""
    k = neighbour_idx.shape[1]
    if not isinstance(radius_m, np.ndarray):
        return _surface_offsets_m(k, radius_m)
    own = radius_m[:, None]
    return np.concatenate([own + radius_m.take(neighbour_idx), own], axis=1)  # padding: masked later


def _column(values: float | np.ndarray) -> float | np.ndarray:
    """A per-row value as a column against (rows, links) arrays (a float stays a float)."""
    return values[:, None] if isinstance(values, np.ndarray) else values


def _as_complex(points_m: np.ndarray) -> np.ndarray:
    """(N, 2) float points as an (N,) complex view ``x + 1j y`` (copies only if needed)."""
    return np.ascontiguousarray(points_m, dtype=np.float64).view(np.complex128)[:, 0]


class SightLinks(NamedTuple):
    """The links every robot senses this step: its K listed neighbours, then its own beacon.

    Rows are robots (copies stacked, as in :class:`SensorState`), columns 0..K-1 the listed
    neighbours and column K the own beacon.
    """

    origin: np.ndarray
    """(rows,) complex position of each observing robot, m."""
    target: np.ndarray
    """(rows, K + 1) complex position of each link's far end, m."""
    link: np.ndarray
    """(rows, K + 1) complex vector from the robot to the far end, m."""
    dist_m: np.ndarray
    """(rows, K + 1) true centre distance, m."""
    valid: np.ndarray
    """(rows, K + 1) bool: a neighbour is listed, or the beacon is within radio range."""
    neighbour_idx: np.ndarray
    """(rows, K) the listed neighbours as rows (-1 = padding)."""
    columns: np.ndarray
    """(rows, K + 1) each link's column in the state's link tables (:func:`_link_columns`)."""


class SensorNoise(NamedTuple):
    """One step's random numbers: fixed-size draws per copy, whatever the validity, so the
    stream depends only on N and K (each (rows, K + 1) unless noted)."""

    fading: np.ndarray
    """Standard normal draws of the RSSI fast fading."""
    ir: np.ndarray
    """Standard normal draws of the IR noise."""
    bearing: np.ndarray
    """Standard normal draws of the bearing noise."""
    dropout: np.ndarray
    """Uniform draws deciding IR dropouts."""
    outlier: np.ndarray
    """Uniform draws deciding IR outliers."""
    outlier_value: np.ndarray
    """Uniform draws placing an outlier in the valid band."""
    heading: np.ndarray
    """(rows,) standard normal draws of the magnetometer noise."""


def sight_links(
    state: SensorState,
    positions_m: np.ndarray,
    beacon_m: np.ndarray,
    neighbour_idx: np.ndarray,
    comm_range_m: float | np.ndarray,
    beacon_rx_range_m: float | np.ndarray | None = None,
) -> SightLinks:
    """The links of this step: neighbours as listed (the caller has applied the radio range),
    the own beacon if within ``comm_range_m`` and ``beacon_rx_range_m`` (floats, or (rows,) each
    robot's; None: no receiver range of its own)."""
    origin = _as_complex(positions_m)
    nbr = np.asarray(neighbour_idx, dtype=np.intp)
    k = nbr.shape[1]
    n, n_copies = state.n_robots, state.n_copies
    # Padding (-1) points at the last robot of the row's copy, as it does in a one-copy state:
    # invalid links read 0, but with the sign of their (masked) bearing, which must not depend
    # on the batch.
    nbr_rows = nbr if n_copies == 1 else np.where(nbr >= 0, nbr, state._copy_start + (n - 1))
    target = np.concatenate([origin.take(nbr_rows), _as_complex(beacon_m)[:, None]], axis=1)
    link = target - origin[:, None]
    dist = np.abs(link)
    beacon_valid = dist[:, k] <= comm_range_m
    if beacon_rx_range_m is not None and not (isinstance(beacon_rx_range_m, float) and isinstance(comm_range_m, float)
                                              and beacon_rx_range_m >= comm_range_m):
        beacon_valid &= dist[:, k] <= beacon_rx_range_m
    valid = np.concatenate([nbr >= 0, beacon_valid[:, None]], axis=1)
    return SightLinks(origin, target, link, dist, valid, nbr, _link_columns(state, nbr))


def draw_sensor_noise(rngs: Sequence[np.random.Generator], n_robots: int, n_links: int) -> SensorNoise:
    """One step's draws, copy m from ``rngs[m]`` exactly as one env draws them."""
    n, m = n_robots, len(rngs)
    n_normal = 3 * n * n_links
    if m == 1:  # one env: views of the two draws, no copy at all
        normal = rngs[0].standard_normal(n_normal + n)
        planes, uniform = normal[:n_normal].reshape(3, n, n_links), rngs[0].random((3, n, n_links))
        return SensorNoise(planes[0], planes[1], planes[2], uniform[0], uniform[1], uniform[2], normal[n_normal:])
    # Each copy draws straight into its row (``out=`` gives the stream a call with ``size=``
    # gives); one transposing copy per table then puts the planes' rows copy by copy.
    normal = np.empty((m, n_normal + n))
    uniform = np.empty((m, n_normal))
    for copy_rng, normal_row, uniform_row in zip(rngs, normal, uniform):
        copy_rng.standard_normal(out=normal_row)
        copy_rng.random(out=uniform_row)
    planes = normal[:, :n_normal].reshape(m, 3, n, n_links).transpose(1, 0, 2, 3).reshape(3, m * n, n_links)
    uniform = uniform.reshape(m, 3, n, n_links).transpose(1, 0, 2, 3).reshape(3, m * n, n_links)
    heading = normal[:, n_normal:].reshape(-1)
    return SensorNoise(planes[0], planes[1], planes[2], uniform[0], uniform[1], uniform[2], heading)


def draw_shared_sensor_noise(rng: np.random.Generator, n_rows: int, n_links: int) -> SensorNoise:
    """One step's draws for ``n_rows`` robots of any number of copies from one generator in one
    call (the ``sensing="fast"`` path), float32: the uniforms as drawn, the normals by
    :func:`box_muller_normals` from more of them.  No copy needs a call or a transposing copy of
    its own."""
    n_plane = 3 * n_rows * n_links
    n_normal = n_plane + n_rows
    half = (n_normal + 1) // 2
    uniform = rng.random(n_plane + 2 * half, dtype=np.float32)
    planes = uniform[:n_plane].reshape(3, n_rows, n_links)
    normal = box_muller_normals(uniform[n_plane:].reshape(2, half))
    links = normal[:n_plane].reshape(3, n_rows, n_links)
    return SensorNoise(links[0], links[1], links[2], planes[0], planes[1], planes[2], normal[n_plane:n_normal])


def box_muller_normals(uniform: np.ndarray) -> np.ndarray:
    """(2 H,) standard normals from (2, H) float32 uniforms in [0, 1) by the Box-Muller transform,
    float32.  numpy's float32 ``log``, ``sin`` and ``cos`` are SIMD loops: 3-4x faster than its
    float64 ziggurat (``standard_normal``) here.  The float32 uniforms cut the tails at
    ``sqrt(-2 ln 2^-24)`` = 5.77 (probability 8e-9 beyond)."""
    radius = np.sqrt(np.float32(-2.0) * np.log(np.float32(1.0) - uniform[0]))  # 1 - u in (0, 1]: log finite
    angle = np.float32(2.0 * math.pi) * uniform[1]
    normal = np.empty(uniform.shape, dtype=np.float32)
    np.multiply(radius, np.cos(angle), out=normal[0])
    np.multiply(radius, np.sin(angle), out=normal[1])
    return normal.reshape(-1)


def _link_columns(state: SensorState, neighbour_idx: np.ndarray) -> np.ndarray:
    """(rows, K + 1) column of each link in the state's link tables: the listed neighbours (rows
    of the batch, as columns of their copy; in sparse tables their slots, which this assigns:
    see :func:`_slot_columns`), then the own beacon (column W - 2)."""
    local = neighbour_idx - state._copy_start if state.n_copies > 1 else neighbour_idx
    if state.link_partner is not None:
        local = _slot_columns(state, local, neighbour_idx >= 0)
    return np.concatenate([local, state._beacon_col], axis=1)


def filtered_rssi(
    cfg: SensorConfig,
    state: SensorState,
    links: SightLinks,
    observed: np.ndarray,
    fading: np.ndarray,
    step: int | np.ndarray,
    tracked: np.ndarray | None = None,
    mean_rssi_dbm: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """RSSI range and its variance per link, through the per-link Kalman filters (eqs. 2-3).

    The links where ``observed`` (rows, K + 1) is true take this step's sample (log-distance
    model + static shadowing + fading) and update their filter in ``state``; the others write
    to the scratch column, so the update needs no boolean compaction.  Links ``tracked`` but
    not observed (the radio did not deliver their packet) report their filter's prediction,
    ``x`` with ``P + m Q`` after m steps unheard; by default ``tracked`` is ``observed``.
    ``mean_rssi_dbm`` is the links' log-distance RSSI with shadowing if the caller has it.
    Returns the distance ``D_RSSI`` by eq. (2) and its variance for the fusion, ``D^2 (ln 10 /
    (10 n))^2 (shadowing^2 + P)``.
    """
    target_col = links.columns
    flat = state._row_offset + np.where(observed, target_col, state._scratch_col)
    read = flat if tracked is None else state._row_offset + np.where(tracked, target_col, state._scratch_col)
    if mean_rssi_dbm is None:
        mean_rssi_dbm = path_loss_rssi_dbm(links.dist_m, cfg.rssi_ref_dbm, cfg.rssi_path_loss_exp)
        mean_rssi_dbm = mean_rssi_dbm + state.shadowing_db.take(read)
    rssi = mean_rssi_dbm + cfg.rssi_fading_db * fading
    estimates = state.rssi_estimate_dbm.reshape(-1)
    variances = state.rssi_variance_db2.reshape(-1)
    last_step = state.last_update_step.reshape(-1)
    # A step counter that went backwards (a caller bug) must not make a variance negative.
    unseen_steps = np.maximum(step - last_step.take(read), 0)
    prior_estimate, prior_variance = estimates.take(read), variances.take(read)
    estimate, variance, _ = kalman_update(
        prior_estimate, prior_variance, rssi, unseen_steps, cfg.kalman_process_var_db2, cfg.kalman_meas_var_db2
    )
    estimates[flat] = estimate
    variances[flat] = variance
    last_step[flat] = step
    if tracked is not None:  # unheard links predict only
        estimate = np.where(observed, estimate, prior_estimate)
        variance = np.where(observed, variance, prior_variance + cfg.kalman_process_var_db2 * unseen_steps)
    rssi_range = rssi_distance_m(estimate, cfg.rssi_ref_dbm, cfg.rssi_path_loss_exp)
    log_scale2 = (_LN10 / (10.0 * cfg.rssi_path_loss_exp)) ** 2
    rssi_var = (rssi_range * rssi_range) * (log_scale2 * (cfg.rssi_shadowing_db**2 + variance))
    return rssi_range, rssi_var


def ir_ranges(
    cfg: SensorConfig,
    state: SensorState,
    links: SightLinks,
    noise: SensorNoise,
    *,
    positions_m: np.ndarray,
    beacon_m: np.ndarray,
    occluder_idx: np.ndarray,
    robot_radius_m: float | np.ndarray,
    geometry: OcclusionGeometry,
    ir_emitting: np.ndarray | None = None,
    ir_band_m: tuple[float | np.ndarray, float | np.ndarray] | None = None,
    ir_noise_frac: float | np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """IR range (centre to centre), its variance and validity per link.

    ``robot_radius_m`` is every robot's radius or (rows,) each one's; ``ir_band_m`` (min, max),
    floats or (rows,) per receiver, replaces ``cfg``'s valid band, and ``ir_noise_frac`` (a
    float or (rows,) per receiver) ``cfg``'s noise fraction.

    The Sharp sensor reads the surface gap: fold-back -> noise -> outlier, then the valid band,
    dropout and the line of sight (robots listed in ``occluder_idx``, static circles and
    segments of ``geometry``).  With ``ir_crosstalk_per_emitter`` c > 0, ``ir_emitting`` (rows,)
    marks the robots whose emitters are on (their node is active); see :func:`crosstalk_emitters`.
    """
    rows, k = links.neighbour_idx.shape
    n, n_copies = state.n_robots, state.n_copies
    surface_offset = _link_surface_offsets_m(robot_radius_m, links.neighbour_idx)
    true_gap = links.dist_m - surface_offset
    if ir_band_m is None:
        band_low, band_high = cfg.ir_min_range_m, cfg.ir_max_range_m
    else:
        band_low, band_high = _column(ir_band_m[0]), _column(ir_band_m[1])
    gap = ir_gap_reading_m(true_gap, cfg, band_low)
    noise_frac = cfg.ir_noise_frac if ir_noise_frac is None else _column(ir_noise_frac)
    gap = gap + (noise_frac * gap) * noise.ir
    outlier = band_low + (band_high - band_low) * noise.outlier_value
    outlier_prob, dropout_prob = cfg.ir_outlier_prob, cfg.ir_dropout_prob
    if cfg.ir_crosstalk_per_emitter > 0.0 and ir_emitting is not None:
        added = cfg.ir_crosstalk_per_emitter * crosstalk_emitters(links, true_gap, ir_emitting, band_high)
        outlier_prob, dropout_prob = np.minimum(outlier_prob + added, 1.0), np.minimum(dropout_prob + added, 1.0)
    gap = np.where(noise.outlier < outlier_prob, outlier, gap)
    ir_ok = (noise.dropout >= dropout_prob) & (gap >= band_low) & (gap <= band_high)
    ir_ok &= links.valid
    if cfg.ir_occlusion:
        occluders = np.asarray(occluder_idx, dtype=np.intp).reshape(rows, -1)
        if n_copies > 1:  # padding (-1) must stay within the copy
            occluders = np.where(occluders >= 0, occluders, state._copy_start + (n - 1))
        ir_ok &= ~_line_of_sight_blocked(
            links.origin,
            links.target,
            links.link,
            np.maximum(links.dist_m * links.dist_m, _MIN_LINK_LEN2_M2),
            occluders,
            robot_radius_m,
            geometry,
            positions_m,
            beacon_m,
            considered=ir_ok,
        )
    ir_range = gap + surface_offset
    ir_var = (noise_frac * gap) ** 2
    return ir_range, ir_var, ir_ok


def crosstalk_emitters(
    links: SightLinks, true_gap_m: np.ndarray, ir_emitting: np.ndarray, ir_max_range_m: float | np.ndarray
) -> np.ndarray:
    """(rows, K + 1) the other emitters in view of each reading: the active robots among the
    receiver's sensed neighbours whose surface is within ``ir_max_range_m`` (a float, or a
    (rows, 1) column per receiver) of it, less the
    link's own target (a beacon link counts them all).  Robots beyond the sensed list are not
    counted, and the line of sight is not checked."""
    k = links.neighbour_idx.shape[1]
    in_view = links.valid[:, :k] & (true_gap_m[:, :k] <= ir_max_range_m) & ir_emitting.take(links.neighbour_idx)
    total = row_counts(in_view)[:, None]
    return total - np.concatenate([in_view, np.zeros((in_view.shape[0], 1), bool)], axis=1)


def gate_ir(
    cfg: SensorConfig,
    state: SensorState,
    links: SightLinks,
    ir: tuple[np.ndarray, np.ndarray, np.ndarray],
    rssi: tuple[np.ndarray, np.ndarray],
    step: int | np.ndarray,
    dt_s: float,
) -> np.ndarray:
    """Which IR readings enter the fusion: the gate, and the history it keeps in ``state``.

    ``ir`` is (range, variance, read) and ``rssi`` (range, variance) per link, as from
    :func:`ir_ranges` and :func:`filtered_rssi`.  A read IR reading enters if it lies within
    ``fusion_gate_sigma`` combined sigmas of the RSSI distance or, with ``fusion_gate="history"``,
    of the same link's previous IR reading taken at most ``fusion_history_s`` before, widened by
    ``fusion_history_closing_mps`` times the time between them.  RSSI carries the link's static
    shadowing, so the RSSI test alone rejects a correct reading for a whole episode wherever the
    shadowing is large; IR outliers are independent draws over the band, so two consecutive ones
    rarely agree, while correct readings of a link agree with each other whatever RSSI says.
    Every read reading becomes its link's history, entered or not.
    """
    ir_range, ir_var, ir_read = ir
    rssi_range, rssi_var = rssi
    if not cfg.fusion_gate_sigma > 0:
        return ir_read
    sigma = cfg.fusion_gate_sigma
    # rssi_var > 0 always (P > 0 after any update), so the bound never collapses to 0.
    entered = ir_read & (np.abs(ir_range - rssi_range) <= sigma * np.sqrt(ir_var + rssi_var))
    if cfg.fusion_gate is FusionGate.HISTORY:
        cols = links.columns
        flat = state._row_offset + np.where(ir_read, cols, state._scratch_col)  # unread links write to scratch
        previous_m = state.ir_last_m.take(flat)
        elapsed_s = (step - state.ir_last_step.take(flat)) * dt_s
        # Both readings have about this one's noise; the closing term covers how far they may differ.
        bound = sigma * np.sqrt(2.0 * ir_var) + cfg.fusion_history_closing_mps * elapsed_s
        agrees = (elapsed_s <= cfg.fusion_history_s) & (np.abs(ir_range - previous_m) <= bound)
        entered |= ir_read & agrees
        state.ir_last_m.reshape(-1)[flat] = ir_range
        state.ir_last_step.reshape(-1)[flat] = step
    return entered


def fuse(
    cfg: SensorConfig,
    rssi_range: np.ndarray,
    rssi_var: np.ndarray,
    ir_range: np.ndarray,
    ir_var: np.ndarray,
    ir_entered: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Eq. (1): the fused range and the RSSI weight alpha (1 where no IR reading entered, see
    :func:`gate_ir`)."""
    # rssi_var > 0 always (P > 0 after any update), so the sum never vanishes.
    alpha = ir_var / (ir_var + rssi_var) if cfg.fusion is Fusion.INVERSE_VARIANCE else cfg.fusion_alpha
    alpha = np.where(ir_entered, alpha, 1.0)
    # This form gives D_RSSI exactly where alpha = 1 (D_IR is always finite).
    fused = alpha * rssi_range + (1.0 - alpha) * ir_range
    return fused, alpha


def sense(
    cfg: SensorConfig,
    state: SensorState,
    rng: np.random.Generator | Sequence[np.random.Generator],
    *,
    positions_m: np.ndarray,
    headings_rad: np.ndarray,
    beacon_m: np.ndarray,
    neighbour_idx: np.ndarray,
    occluder_idx: np.ndarray,
    robot_radius_m: float | None = None,
    geometry: OcclusionGeometry,
    step: int | np.ndarray,
    dt_s: float,
    radio: RadioInputs | None = None,
    ir_emitting: np.ndarray | None = None,
    robots: SensingParams | None = None,
) -> Readings:
    """Sense one step: beacon and neighbour ranges and bearings, and the heading of every robot.

    Rows are robots; with a ``state`` of M copies, row ``m * N + i`` is robot i of copy m,
    ``rng`` is a sequence of M generators (copy m draws from ``rng[m]`` exactly what one env
    would) and ``step`` may be an (M,) array of each copy's step count.
    ``neighbour_idx`` (rows, K) lists the robots to sense, as rows of the same copy (-1 =
    padding; the caller has applied the radio range); ``occluder_idx`` (rows, C) lists robots
    that may block robot i's lines of sight (-1 = padding; i itself and each link's target are
    ignored).  ``state`` is updated in place: the Kalman filters of the observed links and the IR
    history advance to ``step``, which must not decrease within an episode; ``dt_s`` is the
    duration of one step, s.  ``radio`` runs the shared channel
    (:mod:`swarm_env.radio`); None is the ideal channel (every listed link heard).
    ``ir_emitting`` (rows,) marks the robots whose IR emitters are on (read only with IR
    cross-talk, ``ir_crosstalk_per_emitter`` > 0).  Each robot's body radius, IR band and
    radio range come from ``robots`` (rows as ``positions_m``, see
    :meth:`swarm_env.robots.RobotParams.sensing`), or, with ``robot_radius_m`` instead, every
    robot has that radius and ``cfg``'s ranges (give exactly one of the two).

    The stages: :func:`sight_links` -> the radio (which links are heard, and which are still in
    the table) -> :func:`draw_sensor_noise` -> :func:`filtered_rssi` (RSSI and Kalman) and
    :func:`ir_ranges` (IR and occlusion) -> :func:`gate_ir` -> :func:`fuse` -> bearings and the
    magnetometer.  The links come out in the order listed; :func:`sensed_order` sorts them.
    """
    return _readings(
        _sense_links(
            cfg, state, rng, positions_m=positions_m, headings_rad=headings_rad, beacon_m=beacon_m,
            neighbour_idx=neighbour_idx, occluder_idx=occluder_idx, robot_radius_m=robot_radius_m,
            geometry=geometry, step=step, dt_s=dt_s, radio=radio, ir_emitting=ir_emitting, robots=robots,
        )
    )


def sense_table(
    cfg: SensorConfig,
    state: SensorState,
    rng: np.random.Generator | Sequence[np.random.Generator],
    n_neighbours: int,
    **inputs: object,
) -> tuple[Readings, np.ndarray]:
    """``sensed_order(sense(cfg, state, rng, **inputs), inputs["neighbour_idx"], n_neighbours)``
    (``inputs``: the keyword arguments of :func:`sense`), bit for bit, but gathering each link
    array once: the readings of the neighbour table as the robots know it, and its indices.

    Many copies are sensed in blocks of about ``SENSE_BLOCK_ROWS`` robots: the copies are
    independent, and a block's temporaries stay in the CPU cache.
    """
    rngs = (rng,) if isinstance(rng, np.random.Generator) else tuple(rng)
    n, n_copies = state.n_robots, state.n_copies
    per_block = max(1, SENSE_BLOCK_ROWS // n)
    fast = bool(inputs.get("fast", False))
    if n_copies <= per_block or len(rngs) != (1 if fast else n_copies):  # (a mismatch raises in _sense_links)
        links = _sense_links(cfg, state, rngs, **inputs)  # type: ignore[arg-type]
        table, index = _table(links, np.asarray(inputs["neighbour_idx"]), n_neighbours, fast)
        return _readings(table, fast), index
    blocks = []
    for first in range(0, n_copies, per_block):
        stop = min(n_copies, first + per_block)
        block_inputs = _block_inputs(inputs, first, stop, n)
        # the fast path's blocks draw one after the other from its one generator
        block_rngs = rngs if fast else rngs[first:stop]
        links = _sense_links(cfg, state.copies(first, stop), block_rngs, **block_inputs)  # type: ignore[arg-type]
        table, index = _table(links, block_inputs["neighbour_idx"], n_neighbours, fast)
        # The bearings while the block is in the cache; the link vectors need not be joined.
        if table.bearing is None:
            table = table._replace(bearing=_bearings(table, fast), link=None, bearing_noise=None)
        blocks.append((table, _local_index(index, -first * n)))
    tables = [table for table, _ in blocks]
    joined = _LinkReadings(
        **{name: None if getattr(tables[0], name) is None else np.concatenate([getattr(t, name) for t in tables])
           for name in _LinkReadings._fields if name != "packets"},
        packets=tuple(np.concatenate([t.packets[i] for t in tables]) for i in range(3)),
    )
    return _readings(joined), np.concatenate([index for _, index in blocks])


SENSE_BLOCK_ROWS = 1280
"""Robots sensed per block by :func:`sense_table` (the vector env's copies, rows copy by copy)."""

_ROW_INPUTS = ("positions_m", "headings_rad", "beacon_m", "ir_emitting")
_INDEX_INPUTS = ("neighbour_idx", "occluder_idx")


def _block_inputs(inputs: dict[str, object], first: int, stop: int, n_robots: int) -> dict[str, object]:
    """The keyword inputs of :func:`sense` restricted to copies ``first .. stop - 1`` (indices local to them)."""
    start, end = first * n_robots, stop * n_robots
    block = dict(inputs)
    for name in _ROW_INPUTS:
        if block.get(name) is not None:
            block[name] = np.asarray(block[name])[start:end]
    for name in _INDEX_INPUTS:
        block[name] = _local_index(np.asarray(block[name])[start:end], start)
    step = block["step"]
    if not isinstance(step, (int, np.integer)):
        block["step"] = np.asarray(step)[first:stop]
    radio = block.get("radio")
    if radio is not None:
        block["radio"] = radio.copies(first, stop, n_robots)  # type: ignore[attr-defined]
    robots = block.get("robots")
    if robots is not None:
        block["robots"] = robots.rows(slice(start, end))  # type: ignore[attr-defined]
    return block


def _local_index(index: np.ndarray, start: int) -> np.ndarray:
    """Row indices (-1 = padding) counted from row ``start`` (padding stays -1; from row 0 they
    are already so: no pass)."""
    return np.where(index >= 0, index - start, -1) if start else index


def _table(links: _LinkReadings, candidates: np.ndarray, n_neighbours: int, fast: bool = False
           ) -> tuple[_LinkReadings, np.ndarray]:
    """The links of the table (the ``n_neighbours`` valid candidates with the shortest fused
    range, nearest first, then the beacon), and their indices (-1 = padding): see
    :func:`sensed_order`, whose stable sort this is."""
    rows, width = links.fused.shape
    k = width - 1
    if links.fused.size < _COMPACT_MIN_LINKS:  # a small batch: one gather costs more than wrapping 3 columns
        links = links._replace(bearing=_bearings(links, fast), link=None, bearing_noise=None)
    # The key over every column (the beacon's is never read): np.where on the whole contiguous
    # arrays runs one loop, on their first K columns one buffered pass per row (about 3x slower).
    key = np.where(links.valid, links.fused, np.inf)[:, :k]
    order = key.argsort(axis=1, kind="stable")[:, :n_neighbours]
    # Flat positions in the (rows, K + 1) link arrays: the kept neighbours, then the beacon.
    row_start = row_starts(rows, width)
    kept = np.concatenate([order + row_start, row_start + k], axis=1)
    # ndarray.take, not np.take: the same gather without numpy's Python-level dispatch per field
    values = [getattr(links, name) for name in _LINK_ARRAYS]
    gathered = links._replace(
        **{name: value.take(kept) for name, value in zip(_LINK_ARRAYS, values) if value is not None}
    )
    index = np.where(gathered.valid[:, :n_neighbours], candidates.take(order + row_starts(rows, k)), -1)
    return gathered, index


def _sense_links(
    cfg: SensorConfig,
    state: SensorState,
    rng: np.random.Generator | Sequence[np.random.Generator],
    *,
    positions_m: np.ndarray,
    headings_rad: np.ndarray,
    beacon_m: np.ndarray,
    neighbour_idx: np.ndarray,
    occluder_idx: np.ndarray,
    robot_radius_m: float | None = None,
    geometry: OcclusionGeometry,
    step: int | np.ndarray,
    dt_s: float,
    radio: RadioInputs | None = None,
    ir_emitting: np.ndarray | None = None,
    robots: SensingParams | None = None,
    fast: bool = False,
) -> _LinkReadings:
    """What :func:`sense` reads, per link in the order listed (one (rows, K + 1) array per field)."""
    positions = np.ascontiguousarray(positions_m, dtype=np.float64)
    beacons = np.ascontiguousarray(beacon_m, dtype=np.float64)
    heading = np.asarray(headings_rad, dtype=np.float64)
    rows, k = np.shape(neighbour_idx)
    n, n_copies = state.n_robots, state.n_copies
    rngs = (rng,) if isinstance(rng, np.random.Generator) else tuple(rng)
    if positions.shape[0] != rows or n * n_copies != rows or len(rngs) != (1 if fast else n_copies):
        raise ValueError(
            f"sense: {positions.shape[0]} positions, {rows} neighbour rows, {len(rngs)} generators and "
            f"a state of {n_copies} copies of {n} robots must agree (fast: one generator for all copies)"
        )
    if (robot_radius_m is None) == (robots is None):
        raise ValueError("sense: give either robots (each robot's SensingParams) or robot_radius_m, not both")
    if robots is None:
        robots = SensingParams(robot_radius_m, cfg.ir_min_range_m, cfg.ir_max_range_m, cfg.comm_range_m)
    beacon_rx_range_m = cfg.beacon_rx_range_m if robots.beacon_rx_range_m is None else robots.beacon_rx_range_m
    links = sight_links(state, positions, beacons, neighbour_idx, robots.comm_range_m, beacon_rx_range_m)
    if not isinstance(step, (int, np.integer)):  # one count per copy
        step = np.repeat(np.asarray(step, dtype=np.int64), n)[:, None]
    channel = None if radio is None else _radio_table(cfg, state, links, radio, step)
    if channel is not None:
        links = links._replace(valid=channel.tracked)
    wrap = wrap_angle_fast if fast else wrap_angle
    if not cfg.noise:
        return _ideal_readings(cfg, heading, links.link, links.dist_m, links.valid, channel, wrap)

    noise = draw_shared_sensor_noise(rngs[0], rows, k + 1) if fast else draw_sensor_noise(rngs, n, k + 1)
    if channel is None:
        rssi_range, rssi_var = filtered_rssi(cfg, state, links, links.valid, noise.fading, step)
    else:
        rssi_range, rssi_var = filtered_rssi(
            cfg, state, links, channel.heard, noise.fading, step, links.valid, channel.mean_rssi_dbm
        )
    ir_range, ir_var, ir_read = ir_ranges(
        cfg, state, links, noise, positions_m=positions, beacon_m=beacons, occluder_idx=occluder_idx,
        robot_radius_m=robots.radius_m, geometry=geometry, ir_emitting=ir_emitting,
        ir_band_m=(robots.ir_min_range_m, robots.ir_max_range_m), ir_noise_frac=robots.ir_noise_frac,
    )
    ir_ok = gate_ir(cfg, state, links, (ir_range, ir_var, ir_read), (rssi_range, rssi_var), step, dt_s)
    fused, alpha = fuse(cfg, rssi_range, rssi_var, ir_range, ir_var, ir_ok)
    # Invalid links read 0 everywhere (a multiply by a float mask is the cheapest way).
    valid = links.valid.astype(np.float64)
    fused *= valid
    rssi_range *= valid
    alpha *= valid
    ir_range = ir_range * ir_read

    sensed_heading = heading + cfg.heading_noise_rad * noise.heading
    if state._has_bias:
        sensed_heading += _copies_heading_bias_rad(state, positions)
    return _link_readings(
        (wrap(sensed_heading), heading), fused, (links.link, cfg.bearing_noise_rad * noise.bearing), links.valid,
        (ir_ok, ir_read, ir_range), rssi_range, alpha, channel,
    )


class _RadioTable(NamedTuple):
    """The radio's verdict on one step's links."""

    heard: np.ndarray
    """(rows, K + 1) bool: a packet arrived on the link this step."""
    tracked: np.ndarray
    """(rows, K + 1) bool: the link is in the table (listed and heard within the expiry)."""
    age_s: np.ndarray
    """(rows, K + 1) time since the link was last heard, s (0 where not tracked)."""
    packets: tuple[np.ndarray, np.ndarray, np.ndarray]
    """(rows,) packets sent, received and offered."""
    mean_rssi_dbm: np.ndarray
    """(rows, K + 1) log-distance RSSI with the static shadowing of the listed links, dBm."""


def _radio_table(
    cfg: SensorConfig, state: SensorState, links: SightLinks, radio: RadioInputs, step: int | np.ndarray
) -> _RadioTable:
    """Run the channel on this step's links; record when each link was last heard in ``state``."""
    nbr = links.neighbour_idx
    target_col = links.columns
    flat = state._row_offset + np.where(links.valid, target_col, state._scratch_col)
    mean_rssi = path_loss_rssi_dbm(links.dist_m, cfg.rssi_ref_dbm, cfg.rssi_path_loss_exp)
    mean_rssi = mean_rssi + state.shadowing_db.take(flat)
    channel = hear(radio, link_valid=links.valid, link_dist_m=links.dist_m, link_rssi_dbm=mean_rssi, neighbour_idx=nbr)
    last_heard = state.last_update_step.take(flat)
    unheard_steps = np.where(channel.heard, 0, step - last_heard)
    tracked = links.valid & (unheard_steps <= radio.expire_steps + 1e-9)
    if not cfg.noise:  # no Kalman filter records the packets: note them here
        state.last_update_step.reshape(-1)[state._row_offset + np.where(channel.heard, target_col, state._scratch_col)] = step
    age_s = np.where(tracked, unheard_steps * radio.dt_s, 0.0)
    return _RadioTable(
        channel.heard, tracked, age_s, (channel.packets_sent, channel.packets_received, channel.packets_offered),
        mean_rssi,
    )


class _LinkReadings(NamedTuple):
    """One step's readings per link, (rows, K + 1) (neighbours, then the own beacon), as
    :class:`Readings` holds them split.  The bearings are left to :func:`_readings`, which
    computes them on the links kept (their wrap is the costliest arithmetic of the stage)."""

    heading: np.ndarray
    """(rows,) magnetometer heading, rad, wrapped."""
    true_heading: np.ndarray
    """(rows,) true heading, rad (the bearing sensor's frame)."""
    link: np.ndarray
    """(rows, K + 1) complex vector to each link's far end, m."""
    bearing_noise: np.ndarray | None
    """(rows, K + 1) bearing noise, rad (None: ideal sensors)."""
    fused: np.ndarray
    valid: np.ndarray
    ir_entered: np.ndarray
    ir_read: np.ndarray
    ir_range: np.ndarray
    rssi_range: np.ndarray
    alpha: np.ndarray
    age_s: np.ndarray
    packets: tuple[np.ndarray, np.ndarray, np.ndarray]
    """(rows,) packets sent, received and offered."""
    bearing: np.ndarray | None = None
    """(rows, K + 1) the bearings once computed (:func:`_bearings`; then ``link`` may be None)."""


_LINK_ARRAYS = (
    "link", "bearing_noise", "bearing", "fused", "valid", "ir_entered", "ir_read", "ir_range", "rssi_range", "alpha",
    "age_s",
)
"""The (rows, K + 1) fields of :class:`_LinkReadings`."""


def _link_readings(
    heading: tuple[np.ndarray, np.ndarray], fused: np.ndarray, bearing: tuple[np.ndarray, np.ndarray | None],
    valid: np.ndarray, ir: tuple[np.ndarray, np.ndarray, np.ndarray], rssi_range: np.ndarray, alpha: np.ndarray,
    channel: _RadioTable | None,
) -> _LinkReadings:
    """The link arrays (``heading`` is (sensed, true), ``bearing`` (link vectors, noise), ``ir``
    (entered, read, range)) with the packet ages and counts of ``channel``; on the ideal channel
    (None) every robot sent one packet and heard every listed link, all of age 0."""
    ir_ok, ir_read, ir_range = ir
    if channel is None:
        received = row_counts(valid)
        ages = np.zeros(fused.shape)
        packets = (np.ones(heading[0].shape, dtype=np.int64), received, received)
    else:
        ages, packets = channel.age_s, channel.packets
    return _LinkReadings(*heading, *bearing, fused, valid, ir_ok, ir_read, ir_range, rssi_range, alpha, ages, packets)


def _bearings(links: _LinkReadings, fast: bool = False) -> np.ndarray:
    """Eq. (4) per link, wrapped (by arithmetic if ``fast``), 0 (signed as the wrapped bearing) where invalid."""
    link = links.link
    # np.angle's arithmetic, without its wrapper; on contiguous copies of the parts, because numpy's
    # arctan2 takes about 4x as long on the strided views (the same results, bit for bit)
    relative = np.arctan2(np.ascontiguousarray(link.imag), np.ascontiguousarray(link.real)) - links.true_heading[:, None]
    if links.bearing_noise is not None:
        relative = relative + links.bearing_noise
    return (wrap_angle_fast if fast else wrap_angle)(relative) * links.valid  # the bool mask multiplies as 0.0 / 1.0


def _readings(links: _LinkReadings, fast: bool = False) -> Readings:
    """Readings from the (rows, K + 1) link arrays: neighbours, then the beacon."""
    k = links.fused.shape[1] - 1
    bearing = _bearings(links, fast) if links.bearing is None else links.bearing
    return Readings(
        heading_rad=links.heading,
        beacon_range_m=links.fused[:, k],
        beacon_bearing_rad=bearing[:, k],
        beacon_valid=links.valid[:, k],
        beacon_ir_valid=links.ir_entered[:, k],
        beacon_ir_read=links.ir_read[:, k],
        beacon_ir_range_m=links.ir_range[:, k],
        nbr_range_m=links.fused[:, :k],
        nbr_bearing_rad=bearing[:, :k],
        nbr_valid=links.valid[:, :k],
        nbr_ir_valid=links.ir_entered[:, :k],
        nbr_ir_read=links.ir_read[:, :k],
        nbr_ir_range_m=links.ir_range[:, :k],
        nbr_rssi_range_m=links.rssi_range[:, :k],
        nbr_alpha=links.alpha[:, :k],
        nbr_age_s=links.age_s[:, :k],
        beacon_age_s=links.age_s[:, k],
        packets_sent=links.packets[0],
        packets_received=links.packets[1],
        packets_offered=links.packets[2],
    )


def _ideal_readings(
    cfg: SensorConfig,
    heading: np.ndarray,
    link: np.ndarray,
    dist: np.ndarray,
    link_valid: np.ndarray,
    channel: _RadioTable | None = None,
    wrap: Callable[[np.ndarray], np.ndarray] = wrap_angle,
) -> _LinkReadings:
    """Readings of ideal sensors (``noise=False``): exact, and no random number drawn."""
    valid = link_valid.astype(np.float64)
    exact = dist * valid
    # Both sources are exact, so any weight gives the same fused range; report a neutral one.
    alpha = (cfg.fusion_alpha if cfg.fusion is Fusion.FIXED else 0.5) * valid
    return _link_readings(
        (wrap(heading), heading), exact, (link, None), link_valid, (link_valid, link_valid, exact), exact, alpha,
        channel,
    )


def sensed_order(readings: Readings, candidate_idx: np.ndarray, n_neighbours: int) -> tuple[Readings, np.ndarray]:
    """The neighbour table as the robots know it: of the sensed candidates (``candidate_idx``,
    (rows, C) with C >= ``n_neighbours``, -1 = none), the ``n_neighbours`` valid ones with the
    shortest fused range, nearest first; returns the readings of those links and their indices.

    Sorting by the fused range, not the true distance, keeps privileged information out of the
    observation's order; links not sensed (padding, not in the radio table) go last as padding.
    The sort is stable, so exact ranges keep the true-distance order of the candidates.
    """
    key = np.where(readings.nbr_valid, readings.nbr_range_m, np.inf)
    order = np.argsort(key, axis=1, kind="stable")[:, :n_neighbours]
    rows = np.arange(order.shape[0])[:, None]

    def take(values: np.ndarray) -> np.ndarray:  # take_along_axis(values, order, axis=1), without its per-call setup
        return values[rows, order]

    per_link = {
        name: take(getattr(readings, name))
        for name in Readings.__dataclass_fields__
        if name.startswith("nbr_")
    }
    index = np.where(per_link["nbr_valid"], take(np.asarray(candidate_idx)), -1)
    return dataclasses.replace(readings, **per_link), index
