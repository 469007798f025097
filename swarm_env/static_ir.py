"""IR rays to the walls and obstacles: an opt-in sensor (``SensorConfig.ir_static_rays`` = K > 0).

Each robot carries K IR rangers at fixed body-frame bearings ``2 pi k / K`` (k = 0 looks straight
ahead, then counter-clockwise).  Ray k reads the distance from the robot's centre to the first
wall or obstacle surface along it, through the project's IR model (as the neighbour IR readings
of :func:`swarm_env.sensors.ir_ranges`): the Sharp sensor sits on the body's rim and measures the
surface gap ``g = t - r`` (t the centre-to-surface distance along the ray, r the body radius);
fold-back below ``ir_min_range_m`` (``min^2 / g``), multiplicative noise ``g (1 + frac N(0, 1))``,
uniform outliers over the valid band, dropouts, and readings outside
``[ir_min_range_m, ir_max_range_m]`` invalid.  The reading is reported centre to surface again
(reading + r).  With ``noise=False`` the rays are ideal: exact ranges wherever the gap is at most
``ir_max_range_m`` (no fold-back, no lower band limit), and no random number is drawn.

No reading (nothing within the band, a dropout, an out-of-band outlier): ``static_range_m = 0``
and ``static_valid = 0``, the neighbour fields' convention for an empty slot.

Other robots are transparent to these rays (they are sensed through the neighbour links);
IR cross-talk does not act on them.  The geometry is static and comes from the config, in closed
form (no physics-engine query): the arena's inner faces (the rectangle (0, 0)-(width, height)),
circles and rotated boxes of ``ArenaConfig.obstacles``; vectorised over robots x rays x obstacles.

The noise comes from a stream of its own (:func:`static_ir_seed_sequence`), so switching the rays
on leaves every other random number of an episode, and so every trajectory under a policy that
ignores the new fields, unchanged.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .config import ArenaConfig, ObstacleKind, SensorConfig
from .sensors import MIN_IR_GAP_M

__all__ = [
    "STATIC_IR_STREAM_KEY",
    "StaticIrNoise",
    "StaticScene",
    "draw_static_ir_noise",
    "ray_bearings_rad",
    "ray_ranges_m",
    "static_ir_readings",
    "static_ir_seed_sequence",
    "static_scene",
]

STATIC_IR_STREAM_KEY = 0x57A71C
"""Last spawn-key word of the static-IR noise stream under a copy's sensor stream (spawned
children count up from 0, so this never equals one of them), 1."""

_PARALLEL = 1e-12
"""Direction components below this are taken as parallel to a box's slab (no crossing), 1."""


@functools.lru_cache(maxsize=16)
def ray_bearings_rad(n_rays: int) -> np.ndarray:
    """(K,) body-frame bearings of the K rays, ``2 pi k / K`` wrapped to (-pi, pi], rad (read-only)."""
    bearings = np.angle(np.exp(2j * np.pi * np.arange(n_rays) / n_rays)) if n_rays else np.zeros(0)
    bearings.setflags(write=False)
    return bearings


@dataclass(frozen=True, eq=False)
class StaticScene:
    """The static surfaces the rays can hit, from an :class:`~swarm_env.config.ArenaConfig`."""

    width_m: float
    """Arena width: the inner faces of the walls are x = 0 and x = width, m."""
    height_m: float
    """Arena height: the inner faces are y = 0 and y = height, m."""
    circles: np.ndarray
    """(C, 3) x, y, radius of the circular obstacles, m."""
    boxes: np.ndarray
    """(B, 5) centre x, y, half sizes x, y (m) and rotation (rad) of the box obstacles."""
    _box_cos: np.ndarray = field(init=False, repr=False)
    _box_sin: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        circles = np.asarray(self.circles, dtype=np.float64).reshape(-1, 3)
        boxes = np.asarray(self.boxes, dtype=np.float64).reshape(-1, 5)
        derived = {"circles": circles, "boxes": boxes, "_box_cos": np.cos(boxes[:, 4]), "_box_sin": np.sin(boxes[:, 4])}
        for name, value in derived.items():
            value.setflags(write=False)
            object.__setattr__(self, name, value)


def static_scene(arena: ArenaConfig) -> StaticScene:
    """The walls and obstacles of ``arena`` as the rays see them."""
    circles = [(*o.center_xy_m, o.radius_m) for o in arena.obstacles if o.kind is ObstacleKind.CIRCLE]
    boxes = [
        (*o.center_xy_m, o.size_xy_m[0] / 2.0, o.size_xy_m[1] / 2.0, o.angle_rad)
        for o in arena.obstacles
        if o.kind is ObstacleKind.BOX
    ]
    return StaticScene(arena.width_m, arena.height_m, np.array(circles).reshape(-1, 3), np.array(boxes).reshape(-1, 5))


def _wall_hits_m(x: np.ndarray, y: np.ndarray, dx: np.ndarray, dy: np.ndarray, width: float, height: float) -> np.ndarray:
    """Distance along unit rays from (x, y) inside the rectangle to its border (inf if none)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.where(dx > 0, (width - x) / dx, np.where(dx < 0, -x / dx, np.inf))
        ty = np.where(dy > 0, (height - y) / dy, np.where(dy < 0, -y / dy, np.inf))
    return np.maximum(np.minimum(tx, ty), 0.0)  # a centre past a face (overlap) reads 0


def _circle_hits_m(x: np.ndarray, y: np.ndarray, dx: np.ndarray, dy: np.ndarray, circles: np.ndarray) -> np.ndarray:
    """(..., C) distance along unit rays to the first point of each circle (0 inside, inf if missed)."""
    wx = x[..., None] - circles[:, 0]
    wy = y[..., None] - circles[:, 1]
    along = wx * dx[..., None] + wy * dy[..., None]  # b in t^2 + 2 b t + c = 0
    c = wx * wx + wy * wy - circles[:, 2] ** 2
    disc = along * along - c
    root = np.sqrt(np.maximum(disc, 0.0))
    hit = (disc >= 0.0) & (-along + root >= 0.0)  # the far intersection is ahead
    return np.where(hit, np.maximum(-along - root, 0.0), np.inf)


def _box_hits_m(x: np.ndarray, y: np.ndarray, dx: np.ndarray, dy: np.ndarray, scene: StaticScene) -> np.ndarray:
    """(..., B) distance along unit rays to each box (slab method in the box frame; 0 inside, inf if missed)."""
    boxes, c, s = scene.boxes, scene._box_cos, scene._box_sin
    rx, ry = x[..., None] - boxes[:, 0], y[..., None] - boxes[:, 1]
    ox, oy = c * rx + s * ry, -s * rx + c * ry  # origin and direction rotated into the box frame
    ux, uy = c * dx[..., None] + s * dy[..., None], -s * dx[..., None] + c * dy[..., None]
    near, far = [], []
    for origin, direction, half in ((ox, ux, boxes[:, 2]), (oy, uy, boxes[:, 3])):
        parallel = np.abs(direction) < _PARALLEL
        safe = np.where(parallel, 1.0, direction)
        t1, t2 = (-half - origin) / safe, (half - origin) / safe
        inside_slab = np.abs(origin) <= half
        # A ray parallel to the slab is inside it for every t, or for none.
        near.append(np.where(parallel, np.where(inside_slab, -np.inf, np.inf), np.minimum(t1, t2)))
        far.append(np.where(parallel, np.where(inside_slab, np.inf, -np.inf), np.maximum(t1, t2)))
    t_near, t_far = np.maximum(near[0], near[1]), np.minimum(far[0], far[1])
    hit = (t_far >= np.maximum(t_near, 0.0))
    return np.where(hit, np.maximum(t_near, 0.0), np.inf)


def ray_ranges_m(scene: StaticScene, positions_m: np.ndarray, headings_rad: np.ndarray, n_rays: int) -> np.ndarray:
    """(R, K) true distance from each robot's centre (R, 2) to the first wall or obstacle surface
    along each of its K rays (bearings :func:`ray_bearings_rad` from its heading (R,)), m."""
    angle = np.asarray(headings_rad, dtype=np.float64)[:, None] + ray_bearings_rad(n_rays)
    dx, dy = np.cos(angle), np.sin(angle)
    x = np.broadcast_to(np.asarray(positions_m, dtype=np.float64)[:, 0:1], angle.shape)
    y = np.broadcast_to(np.asarray(positions_m, dtype=np.float64)[:, 1:2], angle.shape)
    ranges = _wall_hits_m(x, y, dx, dy, scene.width_m, scene.height_m)
    if scene.circles.shape[0]:
        ranges = np.minimum(ranges, _circle_hits_m(x, y, dx, dy, scene.circles).min(axis=-1))
    if scene.boxes.shape[0]:
        ranges = np.minimum(ranges, _box_hits_m(x, y, dx, dy, scene).min(axis=-1))
    return ranges


class StaticIrNoise(NamedTuple):
    """One step's draws for the rays, each (R, K): fixed-size per copy, whatever the readings."""

    ir: np.ndarray
    """Standard normal draws of the multiplicative IR noise."""
    dropout: np.ndarray
    """Uniform draws deciding dropouts."""
    outlier: np.ndarray
    """Uniform draws deciding outliers."""
    outlier_value: np.ndarray
    """Uniform draws placing an outlier in the valid band."""


def static_ir_seed_sequence(sensor_seq: np.random.SeedSequence) -> np.random.SeedSequence:
    """The rays' noise stream of a copy whose sensor stream is ``sensor_seq``: a key of its own
    under it, built without spawning (so ``sensor_seq``'s own children are untouched)."""
    return np.random.SeedSequence(
        entropy=sensor_seq.entropy, spawn_key=(*sensor_seq.spawn_key, STATIC_IR_STREAM_KEY), pool_size=sensor_seq.pool_size
    )


def draw_static_ir_noise(rngs: Sequence[np.random.Generator], n_robots: int, n_rays: int) -> StaticIrNoise:
    """One step's draws, copy m from ``rngs[m]`` (rows copy by copy), as one env draws them."""
    normal = np.empty((len(rngs), n_robots * n_rays))
    uniform = np.empty((len(rngs), 3, n_robots * n_rays))
    for copy_rng, normal_row, uniform_row in zip(rngs, normal, uniform):  # one generator per copy
        copy_rng.standard_normal(out=normal_row)
        copy_rng.random(out=uniform_row)
    shape = (len(rngs) * n_robots, n_rays)
    planes = uniform.transpose(1, 0, 2).reshape(3, *shape)
    return StaticIrNoise(normal.reshape(shape), planes[0], planes[1], planes[2])


def _column(value: float | np.ndarray) -> float | np.ndarray:
    return value[:, None] if isinstance(value, np.ndarray) else value


def static_ir_readings(
    cfg: SensorConfig,
    true_range_m: np.ndarray,
    noise: StaticIrNoise | None,
    *,
    radius_m: float | np.ndarray,
    ir_min_range_m: float | np.ndarray,
    ir_max_range_m: float | np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """(R, K) sensed centre-to-surface ranges (m; 0 where no reading) and validity flags (float 0 / 1).

    ``radius_m`` and the band are every robot's or (R,) each one's.  ``noise`` None (or
    ``cfg.noise`` False) gives the ideal rays.  The order of the model is that of the
    neighbour IR: fold-back -> noise -> outlier, then the band and the dropout.
    """
    radius, low, high = _column(radius_m), _column(ir_min_range_m), _column(ir_max_range_m)
    true_gap = true_range_m - radius
    if not cfg.noise or noise is None:
        valid = true_gap <= high
        return np.where(valid, true_range_m, 0.0), valid.astype(np.float64)
    gap = true_gap
    if cfg.ir_foldback:
        gap = np.where(true_gap < low, low * low / np.maximum(true_gap, MIN_IR_GAP_M), true_gap)
    gap = gap + (cfg.ir_noise_frac * gap) * noise.ir
    gap = np.where(noise.outlier < cfg.ir_outlier_prob, low + (high - low) * noise.outlier_value, gap)
    valid = (noise.dropout >= cfg.ir_dropout_prob) & (gap >= low) & (gap <= high)
    return np.where(valid, gap + radius, 0.0), valid.astype(np.float64)

