"""Minimum-distance assignment of points to targets, for swarms of any size.

Up to ``DENSE_ASSIGNMENT_MAX_POINTS`` points the callers run the Hungarian method on the full
N x N distance matrix (exact; its memory and time grow as N^2 and up to N^3: about a minute and
0.8 GB at 10,000 robots spread at random).  Above, :func:`blocked_assignment` splits both sets
the same way into spatial blocks of at most ``ASSIGNMENT_BLOCK_POINTS`` points and runs the
Hungarian method inside each block: optimal within each block, not across the cuts between
them, and O(N B^2) at worst.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

DENSE_ASSIGNMENT_MAX_POINTS = 4096
"""Largest assignment solved exactly on the full distance matrix (the sensors' dense bound too)."""
ASSIGNMENT_BLOCK_POINTS = 512
"""Most points in one block of :func:`blocked_assignment`."""


def blocked_assignment(points: np.ndarray, targets: np.ndarray, block: int = ASSIGNMENT_BLOCK_POINTS) -> np.ndarray:
    """(N,) the target assigned to each point, blockwise (see the module docstring).

    ``points`` and ``targets`` are (N, 2).  Both sets are cut at the same count h: along the
    axis over which the two together spread the most, the h points and the h targets with the
    smallest coordinate form one side, the rest the other, recursively, until a block holds at
    most ``block`` of each.  h is where the sorted targets have their widest gap among the
    middle half of the counts (a cut between rows or clusters of slots, not through one).
    Equal counts on both sides of every cut make the result a permutation whatever the layout.
    """
    points = np.asarray(points, dtype=np.float64)
    targets = np.asarray(targets, dtype=np.float64)
    if points.shape != targets.shape or points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"blocked_assignment: points {points.shape} and targets {targets.shape} must both be (N, 2)")
    if block < 1:
        raise ValueError(f"blocked_assignment: block = {block!r} must be >= 1")
    target_of = np.empty(points.shape[0], dtype=np.intp)
    # An explicit stack of (point indices, target indices) blocks: about 2 N / block of them.
    pending = [(np.arange(points.shape[0]), np.arange(points.shape[0]))]
    while pending:
        point_idx, target_idx = pending.pop()
        if point_idx.size <= block:
            p, t = points[point_idx], targets[target_idx]
            # x x + y y by coordinates: the same sums as squaring (B, B, 2) and summing its short
            # last axis, without one inner loop per pair
            dx = p[:, None, 0] - t[None, :, 0]
            dy = p[:, None, 1] - t[None, :, 1]
            cost = np.sqrt(dx * dx + dy * dy)
            rows, cols = linear_sum_assignment(cost)
            target_of[point_idx[rows]] = target_idx[cols]
            continue
        both = np.concatenate([points[point_idx], targets[target_idx]])
        axis = int(np.argmax(both.max(axis=0) - both.min(axis=0)))
        point_order = np.argsort(points[point_idx, axis], kind="stable")
        target_order = np.argsort(targets[target_idx, axis], kind="stable")
        size = point_idx.size
        coordinate = targets[target_idx[target_order], axis]
        low, high = size // 4, size - size // 4  # both sides keep at least a quarter
        half = low + int(np.argmax(coordinate[low:high] - coordinate[low - 1 : high - 1]))
        pending.append((point_idx[point_order[:half]], target_idx[target_order[:half]]))
        pending.append((point_idx[point_order[half:]], target_idx[target_order[half:]]))
    return target_of


ANY_TYPE = -1
"""A target's type index where it takes a point of any type (a slot of type ``"any"``)."""


def _assign_block(points: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """(P,) the target of each point for equal counts: exact up to ``DENSE_ASSIGNMENT_MAX_POINTS``,
    blockwise above."""
    if points.shape[0] > DENSE_ASSIGNMENT_MAX_POINTS:
        return blocked_assignment(points, targets)
    dx = points[:, None, 0] - targets[None, :, 0]
    dy = points[:, None, 1] - targets[None, :, 1]
    _, cols = linear_sum_assignment(np.sqrt(dx * dx + dy * dy))
    return cols


def typed_assignment(points: np.ndarray, targets: np.ndarray, point_type: np.ndarray, target_type: np.ndarray) -> np.ndarray:
    """(N,) the target assigned to each point, minimising the total distance with every point
    on a target of its own type or of :data:`ANY_TYPE`.

    ``points`` and ``targets`` are (N, 2); ``point_type`` (N,) type indices >= 0 and
    ``target_type`` (N,) the type each target asks for (``ANY_TYPE``: any).  The caller
    guarantees a feasible assignment (at most as many targets ask for a type as points have it;
    :class:`swarm_env.config.SwarmConfig` checks).  Every target typed: one assignment per type
    block (each block exact as :func:`_assign_block`), which is the joint optimum since no
    point may cross blocks.  Some of any type, up to ``DENSE_ASSIGNMENT_MAX_POINTS``: one exact
    assignment with the forbidden pairs at infinite cost.  Above: the typed targets first, type
    by type (each point of the type a candidate), then the targets of any type among the points
    left, each stage optimal on its own but not jointly.
    """
    points = np.asarray(points, dtype=np.float64)
    targets = np.asarray(targets, dtype=np.float64)
    point_type = np.asarray(point_type, dtype=np.intp)
    target_type = np.asarray(target_type, dtype=np.intp)
    n = points.shape[0]
    if points.shape != targets.shape or points.ndim != 2 or point_type.shape != (n,) or target_type.shape != (n,):
        raise ValueError(f"typed_assignment: points {points.shape}, targets {targets.shape} must be (N, 2) and "
                         f"point_type {point_type.shape}, target_type {target_type.shape} (N,)")
    target_of = np.empty(n, dtype=np.intp)
    untyped = target_type == ANY_TYPE
    if not untyped.any():
        for kind in np.unique(target_type).tolist():  # a few types: one block each
            rows, cols = np.flatnonzero(point_type == kind), np.flatnonzero(target_type == kind)
            if rows.size != cols.size:
                raise ValueError(f"typed_assignment: {cols.size} targets ask for type {kind} but {rows.size} points have it")
            target_of[rows] = cols[_assign_block(points[rows], targets[cols])]
        return target_of
    if n <= DENSE_ASSIGNMENT_MAX_POINTS:
        dx = points[:, None, 0] - targets[None, :, 0]
        dy = points[:, None, 1] - targets[None, :, 1]
        allowed = untyped[None, :] | (target_type[None, :] == point_type[:, None])
        _, cols = linear_sum_assignment(np.where(allowed, np.sqrt(dx * dx + dy * dy), np.inf))
        return cols
    free = np.ones(n, dtype=bool)
    for kind in np.unique(target_type[~untyped]).tolist():
        rows, cols = np.flatnonzero(point_type == kind), np.flatnonzero(target_type == kind)
        cost = np.linalg.norm(points[rows][:, None, :] - targets[cols][None, :, :], axis=2)
        chosen, slot = linear_sum_assignment(cost)  # rectangular: each typed target gets a point
        target_of[rows[chosen]] = cols[slot]
        free[rows[chosen]] = False
    rows, cols = np.flatnonzero(free), np.flatnonzero(untyped)
    target_of[rows] = cols[_assign_block(points[rows], targets[cols])]
    return target_of
