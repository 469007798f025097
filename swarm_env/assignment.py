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
