"""A decentralised control-barrier-function (CBF) safety filter between a policy and actuation.

Each robot changes its commanded action as little as possible so that it keeps a safe distance
from the neighbours it *senses*.  It reads only its observation (the fused neighbour ranges and
body-frame bearings, by name through :class:`~swarm_env.observation.ObsLayout`) and its own
command; it never sees true positions.  Used two ways, both through :func:`cbf_filter`:

- ``safe(controller, layout, config)`` wraps any controller (``baselines``, a loaded policy);
- ``SwarmConfig.safety.safety_filter = "cbf"`` filters the actions inside the env's ``step``
  (so a learner trains inside the safe set); the step's infos then carry
  ``safety_correction`` (how far each action moved) and ``safety_relaxed``.

Model (docs/safety.md has the derivation and the sources)
---------------------------------------------------------
Unicycle ``(v, omega)``, projected a distance ``l`` ahead of the axle (the Robotarium's
single-integrator mapping): the point ``p = x + l (cos th, sin th)`` moves, in the body frame,
with ``p_dot = (v, l omega)``.  Neighbour j is sensed at range ``d_j`` and bearing ``b_j``, so
``q_j = d_j (cos b_j, sin b_j) - (l, 0)`` is its centre seen from ``p``.  Barrier
``h_j = |q_j|^2 - (D + l)^2`` (``D`` = ``cbf_safe_distance_m``, centre to centre: ``|q_j| >= D + l``
implies a centre distance ``>= D``).  Treating the neighbour as still and taking the share ``s``
(``cbf_share``) of the pair's barrier, the condition ``h_dot >= -gamma h`` becomes the linear
constraint ``2 q_j . p_dot <= s gamma h_j``.  In normalised actions ``a`` (``v = a_0 v_max``,
``omega = a_1 omega_max``) each constraint is ``G_j a <= g_j``; the box ``|a_i| <= 1`` adds four.

QP per robot: ``min |a - a_cmd|^2`` subject to those constraints.  Two variables: the optimum is
the command itself, its projection onto one constraint line, or the intersection of two; all
candidates are enumerated at once for every robot and the cheapest feasible one is kept
(:func:`solve_qp_2d`).  If the barriers cannot all hold inside the box, the smallest common
slack ``sigma`` that makes them feasible is found first (the least-violating solution,
:func:`least_violation`) and the QP is solved with ``g_j + sigma``; the robot is reported
relaxed.

Settling (opt-in, ``cbf_pair_radii`` and ``cbf_deadlock_turn``; the ``settle`` preset,
:data:`CBF_PRESETS`).  With ``cbf_pair_radii`` the barrier keeps the *projected point* at the
pair's radii plus a margin from the neighbour's centre, ``|q_j| >= r_i + r_j + m`` (the
Robotarium's barrier on the projected point; each pair's radii from the type flags in a swarm of
several types): the centres stay ``r_i + r_j + m - l`` apart (``+ l`` straight ahead), and a
robot fits between two neighbours parked in slots 0.30 m apart, which the fixed ``D = 0.16 m``
(``D + l`` on the point) forbids.  With ``cbf_deadlock_turn`` = T > 0 a robot the QP brakes to
less than ``cbf_deadlock_ratio`` of its commanded forward speed (:func:`blocked_rows`) is
commanded a right turn of at least T and its QP solved again: two robots meeting head-on
(whose rows have no turn component, so the QP only brakes) pass each other on the right
(Wang, Ames, Egerstedt 2017, section VI).

Passing (opt-in, the ``settle2`` preset).  ``cbf_speed_weight`` = w > 1 weighs a change of the
forward command w times a change of the turn in the QP's cost, so a robot steers along a barrier
rather than braking (the plain QP in the coordinates ``(sqrt(w) a_0, a_1)``).  ``cbf_slot_relax_m``
= S > 0 (with ``cbf_pair_radii``) scales the margin by ``min(1, e / S)``, e the sensed distance to
the own slot (:func:`slot_margin_scale`).

Walls and obstacles (opt-in, ``SensorConfig.ir_static_rays`` = K_s > 0): each static IR ray's
reading is a still point at the sensed range and the ray's fixed bearing; it adds one constraint
of the same form with ``D`` = ``cbf_static_safe_distance_m`` (from the robot's centre to the
point) and share 1, so the QP has K + K_s barrier constraints.
"""

from __future__ import annotations

import dataclasses
import itertools
from typing import Any, NamedTuple

import numpy as np

from .config import CBF_PRESETS, DEFAULT_ROBOT_TYPE, RobotConfig, SafetyConfig, SensorConfig
from .observation import ObsLayout

__all__ = ["CBF_PRESETS", "SAFETY_INFO_KEYS", "TypeBodies", "blocked_rows", "pair_safe_distance_m", "slot_margin_scale", "type_bodies", "with_preset", "SafetyResult", "SafeController", "barrier_constraints", "cbf_filter", "foldback_safe_range_m", "least_violation", "safe", "solve_qp_2d", "static_barrier_constraints", "binding_columns"]

FEASIBLE_TOL = 1e-9
"""Slack allowed on a constraint when testing a candidate for feasibility (floating point), 1."""

_BOX_G = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
_BOX_G.setflags(write=False)


class SafetyResult(NamedTuple):
    """One filtering of a batch of B actions."""

    actions: np.ndarray
    """(B, 2) filtered actions in [-1, 1], float32 (as a controller's actions, so the env option and the wrapper agree bit for bit)."""
    correction: np.ndarray
    """(B,) Euclidean change of each action (normalised units; the commands are clipped to the box first), 1."""
    relaxed: np.ndarray
    """(B,) bool: the barriers could not all hold within the speed limits and were relaxed."""


def _pairs(m: int) -> tuple[np.ndarray, np.ndarray]:
    pairs = np.array(list(itertools.combinations(range(m), 2)), dtype=np.intp).reshape(-1, 2)
    return pairs[:, 0], pairs[:, 1]


def _solve_2x2(a1: np.ndarray, a2: np.ndarray, r1: np.ndarray, r2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points ``u`` with ``a1 . u = r1`` and ``a2 . u = r2`` (..., 2), and a mask of the regular systems."""
    det = a1[..., 0] * a2[..., 1] - a1[..., 1] * a2[..., 0]
    scale = np.maximum(np.abs(a1).sum(-1) * np.abs(a2).sum(-1), 1e-300)
    regular = np.abs(det) > 1e-12 * scale
    safe_det = np.where(regular, det, 1.0)
    x = (r1 * a2[..., 1] - r2 * a1[..., 1]) / safe_det
    y = (a1[..., 0] * r2 - a2[..., 0] * r1) / safe_det
    return np.stack([x, y], axis=-1), regular


def _feasible(points: np.ndarray, g: np.ndarray, h: np.ndarray) -> np.ndarray:
    """(B, C) whether each candidate (B, C, 2) satisfies every constraint ``g u <= h`` (B, m, 2), (B, m)."""
    lhs = np.einsum("bcj,bmj->bcm", points, g)
    tol = FEASIBLE_TOL * (1.0 + np.abs(h))
    return (lhs <= (h + tol)[:, None, :]).all(axis=2)


def solve_qp_2d(u0: np.ndarray, g: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``argmin |u - u0|^2 s.t. g u <= h`` for a batch: u0 (B, 2), g (B, m, 2), h (B, m).

    Exact by enumeration: the unconstrained point, the projection onto each constraint line and
    each pairwise intersection; the cheapest feasible one is the optimum.  Returns the (B, 2)
    solutions and a (B,) mask of the problems that had a feasible candidate (the others get u0).
    Rows of ``g`` that are all zero are constraints ``0 <= h`` (padding when h >= 0).
    """
    b, m = h.shape
    norm2 = (g**2).sum(-1)
    usable = norm2 > 0
    excess = np.einsum("bmj,bj->bm", g, u0) - h
    step = np.where(usable, excess / np.where(usable, norm2, 1.0), 0.0)
    projections = u0[:, None, :] - step[..., None] * g
    first, second = _pairs(m)
    vertices, regular = _solve_2x2(g[:, first], g[:, second], h[:, first], h[:, second])
    candidates = np.concatenate([u0[:, None, :], projections, vertices], axis=1)
    defined = np.concatenate([np.ones((b, 1), bool), usable, regular], axis=1)
    ok = _feasible(candidates, g, h) & defined
    cost = np.where(ok, ((candidates - u0[:, None, :]) ** 2).sum(-1), np.inf)
    best = np.argmin(cost, axis=1)
    solved = ok[np.arange(b), best]
    u = np.where(solved[:, None], candidates[np.arange(b), best], u0)
    return u, solved


def least_violation(g: np.ndarray, h: np.ndarray, lo: float = -1.0, hi: float = 1.0) -> np.ndarray:
    """(B,) ``min over the box [lo, hi]^2 of max_j (g_j u - h_j)``: the smallest common slack that
    makes the constraints (B, m, 2), (B, m) feasible in the box (negative if they already are).

    The maximum of affine functions is convex and piecewise linear, so its minimum over the box
    lies at a vertex of its pieces: a box corner, a point of a box edge where two pieces are
    equal, or a point where three are.  All are enumerated and evaluated.
    """
    b, m = h.shape
    corners = np.array([[lo, lo], [lo, hi], [hi, lo], [hi, hi]], dtype=np.float64)
    parts = [np.broadcast_to(corners, (b, 4, 2))]
    if m >= 2:
        first, second = _pairs(m)
        diff_g = g[:, first] - g[:, second]  # (B, P, 2): pieces i and j equal on diff_g u = diff_h
        diff_h = h[:, first] - h[:, second]
        for axis, value in ((0, lo), (0, hi), (1, lo), (1, hi)):
            edge = np.zeros(2)
            edge[axis] = 1.0
            points, regular = _solve_2x2(diff_g, np.broadcast_to(edge, diff_g.shape), diff_h, np.full(diff_h.shape, value))
            parts.append(np.where(regular[..., None], points, corners[0]))
    if m >= 3:
        triples = np.array(list(itertools.combinations(range(m), 3)), dtype=np.intp)
        i, j, k = triples.T
        points, regular = _solve_2x2(g[:, i] - g[:, j], g[:, i] - g[:, k], h[:, i] - h[:, j], h[:, i] - h[:, k])
        parts.append(np.where(regular[..., None], points, corners[0]))
    candidates = np.concatenate(parts, axis=1)
    margin = 1e-12 * (hi - lo)
    inside = ((candidates >= lo - margin) & (candidates <= hi + margin)).all(-1)
    value = (np.einsum("bcj,bmj->bcm", candidates, g) - h[:, None, :]).max(-1)
    return np.where(inside, value, np.inf).min(axis=1)


def barrier_constraints(
    range_m: np.ndarray,
    bearing_sin: np.ndarray,
    bearing_cos: np.ndarray,
    valid: np.ndarray,
    params: SafetyConfig,
    robot: RobotConfig,
    *,
    safe_distance_m: float | np.ndarray | None = None,
    share: float | None = None,
    max_speed_mps: np.ndarray | None = None,
    max_turn_radps: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(B, K, 2) rows ``G`` and (B, K) bounds ``g`` of the neighbour barriers ``G a <= g`` in
    normalised actions, from the sensed ranges (B, K) m and bearings; invalid slots give ``0 <= 1``.

    ``safe_distance_m`` (m; a float or (B, K) per pair) and ``share`` (1) replace ``params``'
    neighbour values (a static point keeps ``cbf_static_safe_distance_m`` and takes the whole
    barrier: it does not filter); ``max_speed_mps`` and ``max_turn_radps`` (B,) replace
    ``robot``'s limits row by row (a swarm of several types)."""
    look = params.cbf_lookahead_m
    distance = params.cbf_safe_distance_m if safe_distance_m is None else safe_distance_m
    qx = range_m * bearing_cos - look
    qy = range_m * bearing_sin
    barrier = qx**2 + qy**2 - (distance + look) ** 2
    speed = robot.max_speed_mps if max_speed_mps is None else max_speed_mps[:, None]
    turn = robot.max_turn_rate_radps if max_turn_radps is None else max_turn_radps[:, None]
    rows = np.stack([2.0 * qx * speed, 2.0 * qy * look * turn], axis=-1)
    bound = (params.cbf_share if share is None else share) * params.cbf_gamma_per_s * barrier
    on = valid > 0
    return np.where(on[..., None], rows, 0.0), np.where(on, bound, 1.0)


def static_barrier_constraints(layout: ObsLayout, obs: np.ndarray, params: SafetyConfig, robot: RobotConfig, *,
                               max_speed_mps: np.ndarray | None = None, max_turn_radps: np.ndarray | None = None
                               ) -> tuple[np.ndarray, np.ndarray]:
    """(B, K_s, 2) rows and (B, K_s) bounds of the barriers of the wall and obstacle points the
    static IR rays sense (``static_range_m`` at the fixed bearings ``layout.static_bearings_rad``);
    rays without a reading give ``0 <= 1``.  Each point is taken as still and kept at
    ``cbf_static_safe_distance_m`` from the robot's centre, with the whole barrier (share 1);
    ``max_speed_mps`` and ``max_turn_radps`` (B,) are each row's own limits (several types)."""
    bearings = layout.static_bearings_rad
    ranges = layout.get(obs, "static_range_m").astype(np.float64)
    return barrier_constraints(
        ranges, np.broadcast_to(np.sin(bearings), ranges.shape), np.broadcast_to(np.cos(bearings), ranges.shape),
        layout.get(obs, "static_valid"), params, robot, safe_distance_m=params.cbf_static_safe_distance_m, share=1.0,
        max_speed_mps=max_speed_mps, max_turn_radps=max_turn_radps,
    )


def binding_columns(g: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The constraints (B, m, 2), (B, m) with those no action in the box ``|a_i| <= 1`` can break
    (``|G_0| + |G_1| <= g``) moved last and cut to the most any row has left: the same feasible set
    and optimum, fewer columns for the QP's enumeration (its cost grows with m^3).

    For the static rays this is their safety range: with the default gains a point straight
    ahead binds only when closer than about 0.36 m."""
    can_bind = np.abs(g).sum(-1) > h
    width = int(can_bind.sum(axis=1).max(initial=0))
    if width == g.shape[1]:
        return g, h
    order = np.argsort(~can_bind, axis=1, kind="stable")[:, :width]
    return np.take_along_axis(g, order[..., None], axis=1), np.take_along_axis(h, order, axis=1)


def foldback_safe_range_m(range_m: np.ndarray, band_m: float, robot: RobotConfig, sensors: SensorConfig, *,
                          bodies_m: np.ndarray | None = None, ir_min_range_m: np.ndarray | None = None) -> np.ndarray:
    """Sensed centre ranges (m) with the IR fold-back band read at its nearer preimage.

    Below the fold point ``d_f = r_i + r_j + ir_min`` the IR gap reading ``min^2 / gap`` reads
    *far*, so a reading ``z`` in ``[d_f, d_f + band_m]`` may come from ``r_i + r_j + ir_min^2 /
    (z - r_i - r_j)`` (nearer); the barrier takes the nearer one.  ``band_m = 0`` leaves the
    ranges as they are.  ``bodies_m`` (B, K) ``r_i + r_j`` per pair and ``ir_min_range_m`` (B,)
    each receiver's own sensor replace ``robot``'s diameter and ``sensors``' minimum (several types).
    """
    if band_m <= 0 or not sensors.ir_foldback:
        return range_m
    body = 2.0 * robot.radius_m if bodies_m is None else bodies_m
    ir_min = sensors.ir_min_range_m if ir_min_range_m is None else ir_min_range_m[:, None]
    fold = body + ir_min
    gap = np.maximum(range_m - body, 1e-9)
    preimage = body + ir_min**2 / gap
    return np.where((range_m >= fold) & (range_m <= fold + band_m), np.minimum(range_m, preimage), range_m)


class TypeBodies(NamedTuple):
    """Each observed robot type's body and limits (index = ``layout.robot_types``)."""

    radius_m: np.ndarray
    """(T,) body radius of each type, m."""
    max_speed_mps: np.ndarray
    """(T,) speed limit of each type (a normalised forward command of 1), m/s."""
    max_turn_radps: np.ndarray
    """(T,) turn-rate limit of each type (a normalised turn command of 1), rad/s."""
    ir_min_range_m: np.ndarray
    """(T,) shortest valid IR reading of each type's sensor (where its fold-back starts), m."""


def type_bodies(layout: ObsLayout, robot: RobotConfig, sensors: SensorConfig) -> TypeBodies | None:
    """The bodies of the types ``layout`` observes, from ``robot`` (the base robot, its ``types``
    declared) and ``sensors`` (the base sensors); None for a swarm of one type (no type flags:
    every robot is ``robot``)."""
    if not layout.robot_types:
        return None
    declared = {t.name: t for t in robot.types}
    base = dataclasses.replace(robot, types=())
    bodies, ir_min = [], []
    for name in layout.robot_types:  # over the few types, not the robots
        if name != DEFAULT_ROBOT_TYPE and name not in declared:
            raise ValueError(f"robot type {name!r} of the observation is not declared in RobotConfig.types "
                             f"(declared: {', '.join(sorted(declared)) or 'none'})")
        own = declared.get(name) if name != DEFAULT_ROBOT_TYPE else None
        bodies.append(base if own is None else dataclasses.replace(base, **own.changes("robot")))
        ir_min.append(sensors.ir_min_range_m if own is None else own.changes("sensors").get("ir_min_range_m", sensors.ir_min_range_m))
    return TypeBodies(np.array([b.radius_m for b in bodies]), np.array([b.max_speed_mps for b in bodies]),
                      np.array([b.max_turn_rate_radps for b in bodies]), np.array(ir_min, dtype=np.float64))


def _row_types(layout: ObsLayout, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(B,) own and (B, K) neighbour type indices from the ``type_*`` flags (neighbour -1: no flag
    set, e.g. an invalid slot or a robot whose packets have not told its type)."""
    own = np.stack([layout.get(obs, f"type_{name}") for name in layout.robot_types], axis=-1) > 0.5
    nbr = np.stack([layout.get(obs, f"nbr_type_{name}") for name in layout.robot_types], axis=-1) > 0.5
    own_type = np.where(own.any(axis=-1), np.argmax(own, axis=-1), 0)
    nbr_type = np.where(nbr.any(axis=-1) & (layout.get(obs, "nbr_valid") > 0), np.argmax(nbr, axis=-1), -1)
    return own_type, nbr_type


def pair_safe_distance_m(params: SafetyConfig, own_radius_m: float | np.ndarray, nbr_radius_m: float | np.ndarray,
                         margin_scale: np.ndarray | None = None) -> float | np.ndarray:
    """The ``D`` of each robot's barrier with each neighbour, m: ``cbf_safe_distance_m`` (the
    centre-to-centre distance kept: the barrier keeps the point ``l`` ahead of the axle at
    ``D + l``), or with ``cbf_pair_radii`` ``r_i + r_j + cbf_radius_margin_m - l``: the point ahead
    is kept at the pair's radii plus the margin (the Robotarium's barrier on the projected point),
    so the centres stay at least ``r_i + r_j + margin - l`` apart, ``+ l`` straight ahead (own
    radius (B,) or a float, neighbours' (B, K) or a float).  ``margin_scale`` (B,) in [0, 1], with
    ``cbf_pair_radii``: each robot's margin times it (:func:`slot_margin_scale`; None = 1)."""
    if not params.cbf_pair_radii:
        return params.cbf_safe_distance_m
    own = own_radius_m[:, None] if isinstance(own_radius_m, np.ndarray) else own_radius_m
    margin = params.cbf_radius_margin_m if margin_scale is None else params.cbf_radius_margin_m * margin_scale[:, None]
    return own + nbr_radius_m + margin - params.cbf_lookahead_m


def slot_margin_scale(slot_distance_m: np.ndarray, beacon_valid: np.ndarray, relax_m: float) -> np.ndarray:
    """(B,) the factor in [0, 1] of each robot's pair-radii margin: its sensed distance to its own
    slot (B,) m over ``relax_m`` (m), capped at 1, and 1 where the robot has no slot estimate
    (``beacon_valid`` (B,) 0: its slot vector reads 0, which is not "at the slot").  Monotone
    non-decreasing in the distance: a robot settling into its slot lets its neighbours nearer, a
    robot on its way keeps the full margin."""
    scale = np.minimum(slot_distance_m / relax_m, 1.0)
    return np.where(beacon_valid > 0, scale, 1.0)


def blocked_rows(commanded: np.ndarray, filtered: np.ndarray, ratio: float, min_forward: float = 0.1) -> np.ndarray:
    """(B,) bool: the robots whose command drives (``|a_0| >= min_forward``) but whose filtered
    action keeps less than ``ratio`` of that forward speed (B, 2 normalised actions): the
    braking that deadlocks two robots meeting head-on."""
    forward = commanded[:, 0]
    return (np.abs(forward) >= min_forward) & (filtered[:, 0] * np.sign(forward) < ratio * np.abs(forward))


def _solve_rows(u0: np.ndarray, g_nbr: np.ndarray, h_nbr: np.ndarray, speed_weight: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The filtered actions (R, 2) of commands ``u0`` (R, 2) under the barrier rows (R, m, 2), (R, m)
    and the box, and (R,) whether each had to relax (infeasible: least common slack, then the QP).

    ``speed_weight`` w: the cost is ``w (a_0 - u0_0)^2 + (a_1 - u0_1)^2``, solved as the plain QP in
    the coordinates ``(sqrt(w) a_0, a_1)`` (the constraints' first column divided by sqrt(w)); the
    least common slack does not depend on the coordinates, so it is found in the plain ones."""
    k = g_nbr.shape[1]
    g_all = np.concatenate([g_nbr, np.broadcast_to(_BOX_G, (u0.shape[0], 4, 2))], axis=1)
    h_all = np.concatenate([h_nbr, np.ones((u0.shape[0], 4))], axis=1)
    if speed_weight != 1.0:  # opt-in; w = 1 keeps the plain QP's arithmetic bit for bit
        stretch = np.array([np.sqrt(speed_weight), 1.0])
        g_qp, u_qp = g_all / stretch, u0 * stretch
    else:
        stretch, g_qp, u_qp = None, g_all, u0
    u, solved = solve_qp_2d(u_qp, g_qp, h_all)
    if not solved.all():  # rare: relax those robots' barriers by their least common slack and solve again
        stuck = np.flatnonzero(~solved)
        sigma = np.maximum(least_violation(g_all[stuck, :k], h_all[stuck, :k]), 0.0)
        # plus a hair, so that the vertex the slack defines passes the feasibility test
        h_all[stuck, :k] += (sigma + 1e-9 * (1.0 + sigma))[:, None]
        u[stuck] = solve_qp_2d(u_qp[stuck], g_qp[stuck], h_all[stuck])[0]
    if stretch is not None:
        u = u / stretch
    return np.minimum(np.maximum(u, -1.0), 1.0), ~solved


def with_preset(params: SafetyConfig, preset: str) -> SafetyConfig:
    """``params`` with the named filter setting (:data:`CBF_PRESETS`) applied; ValueError listing
    the known presets for an unknown name."""
    return dataclasses.replace(params, cbf_preset=preset)


def cbf_filter(
    layout: ObsLayout, obs: np.ndarray, actions: np.ndarray, params: SafetyConfig, robot: RobotConfig, sensors: SensorConfig
) -> SafetyResult:
    """Filter (B, 2) ``actions`` of the robots whose (B, obs_size) observations are ``obs``.

    The commands are clipped to [-1, 1] (what actuation does anyway), then each robot's QP keeps
    the barrier of every sensed neighbour (see the module docstring), and of every wall or
    obstacle point the static IR rays sense when the layout has them (``ir_static_rays`` > 0).  ``robot`` and ``sensors``
    are what every robot knows of itself: its size and speed limits, its IR ranger's band (in a
    swarm of several types, ``robot.types`` and the observation's type flags give each robot's
    own limits and, with ``cbf_pair_radii``, each neighbour's radius).  With
    ``cbf_deadlock_turn`` > 0 a robot the QP blocks (:func:`blocked_rows`) gets that right-hand
    turn added to its command and its QP solved again (Wang, Ames, Egerstedt 2017, section VI).
    """
    obs = np.asarray(obs)
    commanded = np.minimum(np.maximum(np.asarray(actions, dtype=np.float64).reshape(-1, 2), -1.0), 1.0)
    ranges = layout.get(obs, "nbr_range_m").astype(np.float64)
    bodies = type_bodies(layout, robot, sensors)
    pair_bodies_m = ir_min = None  # one type: robot's diameter and sensors' minimum
    if bodies is None:
        own_radius, nbr_radius, speed, turn = robot.radius_m, robot.radius_m, None, None
    else:
        own_type, nbr_type = _row_types(layout, obs)
        own_radius = bodies.radius_m[own_type]
        # a neighbour of unknown type is taken as the largest
        nbr_radius = np.where(nbr_type >= 0, bodies.radius_m[np.maximum(nbr_type, 0)], bodies.radius_m.max())
        speed, turn = bodies.max_speed_mps[own_type], bodies.max_turn_radps[own_type]
        pair_bodies_m, ir_min = own_radius[:, None] + nbr_radius, bodies.ir_min_range_m[own_type]
    margin_scale = None
    if params.cbf_slot_relax_m > 0:  # opt-in: the margin shrinks as the robot settles into its slot
        slot_distance = np.hypot(layout.get(obs, "slot_body_x_m").astype(np.float64), layout.get(obs, "slot_body_y_m").astype(np.float64))
        margin_scale = slot_margin_scale(slot_distance, layout.get(obs, "beacon_valid"), params.cbf_slot_relax_m)
    g_nbr, h_nbr = barrier_constraints(
        foldback_safe_range_m(ranges, params.cbf_foldback_band_m, robot, sensors, bodies_m=pair_bodies_m, ir_min_range_m=ir_min),
        layout.get(obs, "nbr_bearing_sin").astype(np.float64),
        layout.get(obs, "nbr_bearing_cos").astype(np.float64),
        layout.get(obs, "nbr_valid"),
        params,
        robot,
        safe_distance_m=pair_safe_distance_m(params, own_radius, nbr_radius, margin_scale),
        max_speed_mps=speed,
        max_turn_radps=turn,
    )
    if layout.n_static_rays:  # opt-in: the sensed wall and obstacle points join the same QP
        g_static, h_static = binding_columns(*static_barrier_constraints(layout, obs, params, robot, max_speed_mps=speed,
                                                                         max_turn_radps=turn))
        g_nbr, h_nbr = np.concatenate([g_nbr, g_static], axis=1), np.concatenate([h_nbr, h_static], axis=1)
    n = commanded.shape[0]
    # Only robots whose command breaks a barrier need the QP (most rows, most steps, do not).
    violated = np.flatnonzero((np.einsum("bkj,bj->bk", g_nbr, commanded) > h_nbr).any(axis=1))
    filtered = commanded.copy()
    relaxed = np.zeros(n, dtype=bool)
    if violated.size:
        u0 = commanded[violated]
        u, relaxed_rows = _solve_rows(u0, g_nbr[violated], h_nbr[violated], params.cbf_speed_weight)
        if params.cbf_deadlock_turn > 0:  # opt-in: break the head-on deadlock by a turn to the right
            blocked = np.flatnonzero(blocked_rows(u0, u, params.cbf_deadlock_ratio))
            if blocked.size:
                biased = u0[blocked].copy()
                # at least this right turn, whatever the policy's own turn: a policy that steers
                # back at its goal (through the neighbour) would otherwise cancel an added bias
                biased[:, 1] = np.minimum(biased[:, 1], -params.cbf_deadlock_turn)
                u[blocked], relaxed_rows[blocked] = _solve_rows(biased, g_nbr[violated[blocked]], h_nbr[violated[blocked]],
                                                                 params.cbf_speed_weight)
        filtered[violated] = u
        relaxed[violated] = relaxed_rows
    correction = np.sqrt(((filtered - commanded) ** 2).sum(-1))
    return SafetyResult(filtered.astype(np.float32), correction, relaxed)


class SafeController:
    """``controller`` with :func:`cbf_filter` between its actions and the env (see :func:`safe`)."""

    def __init__(self, controller: Any, layout: ObsLayout, robot: RobotConfig, sensors: SensorConfig, params: SafetyConfig) -> None:
        self.inner = controller
        self.layout = layout
        self.robot = robot
        self.sensors = sensors
        self.params = params
        self.name = f"{getattr(controller, 'name', type(controller).__name__)}+cbf"
        self.last: SafetyResult | None = None
        """The latest filtering (correction and relaxed flags per robot), or None before the first."""

    @property
    def rows_independent(self) -> bool:
        """As the wrapped controller's: the filter itself acts on each row alone."""
        return bool(getattr(self.inner, "rows_independent", False))

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.inner.reset(n_robots, seed)
        self.last = None

    def reset_rows(self, rows: slice) -> None:
        self.inner.reset_rows(rows)

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.atleast_2d(obs)
        self.last = cbf_filter(self.layout, obs, self.inner.act(obs), self.params, self.robot, self.sensors)
        return self.last.actions


SAFETY_INFO_KEYS = ("safety_correction", "safety_relaxed")
"""The info keys of an env with the filter on (declared with their dtypes in :data:`swarm_env.infos.SAFETY_KEYS`)."""


def safety_info(result: SafetyResult | None, shape: tuple[int, int]) -> dict[str, np.ndarray]:
    """The step info's safety keys (M, N) from a filtering of the M N robots; zeros for ``None`` (reset)."""
    if result is None:
        return {"safety_correction": np.zeros(shape), "safety_relaxed": np.zeros(shape, dtype=bool)}
    return {"safety_correction": result.correction.reshape(shape), "safety_relaxed": result.relaxed.reshape(shape)}


def safe(controller: Any, layout: ObsLayout, config: Any, params: SafetyConfig | None = None) -> SafeController:
    """Wrap ``controller`` (the :class:`baselines.base.Controller` interface) with the CBF filter
    for ``layout`` and the robots of ``config`` (a :class:`~swarm_env.SwarmConfig`); the gains are
    ``params``, else ``config.safety`` (its ``safety_filter`` switch is ignored here: the wrapper
    always filters)."""
    return SafeController(controller, layout, config.robot, config.sensors, params if params is not None else config.safety)
