"""Who is near whom: one spatial query per step, shared by the sensors and the metrics.

Small swarms use a dense distance matrix (cheaper than building a tree); larger ones use
``scipy.spatial.cKDTree``, so the cost per robot stays flat as the swarm grows.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

# Below this many robots an (N, N) matrix beats building a k-d tree (measured with bench.py).
_DENSE_MAX_ROBOTS = 48
# Extra candidates beyond the listed neighbours that may block an IR line of sight.
_EXTRA_OCCLUDERS = 4


@dataclass(frozen=True)
class Proximity:
    """Result of the per-step spatial query on true positions."""

    neighbour_idx: np.ndarray
    """(N, K) indices of the K nearest robots within radio range, nearest first; -1 = none."""
    neighbour_dist_m: np.ndarray
    """(N, K) true centre distances to those neighbours, m (inf where none)."""
    occluder_idx: np.ndarray
    """(N, C) nearest robots that may block an IR line of sight of robot i; -1 = none."""
    close_pairs: np.ndarray
    """(P, 2) robot pairs i < j closer than the pair radius (near-miss re-arm distance), unique and
    sorted by (i, j)."""
    close_dist_m: np.ndarray
    """(P,) centre distances of ``close_pairs``, m."""
    nearest_dist_m: np.ndarray
    """(N,) distance from each robot to its nearest other robot, m (inf if alone)."""


def query(
    positions_m: np.ndarray, n_neighbours: int, comm_range_m: float, pair_radius_m: float
) -> Proximity:
    """Nearest neighbours, occluder candidates and close pairs of the robots at ``positions_m``."""
    n = positions_m.shape[0]
    k_candidates = min(n - 1, n_neighbours + _EXTRA_OCCLUDERS)
    if n <= _DENSE_MAX_ROBOTS:
        points = positions_m[:, 0] + 1j * positions_m[:, 1]
        dist = np.abs(points[:, None] - points[None, :])
        dist.flat[:: n + 1] = np.inf
        order = np.argsort(dist, axis=1, kind="stable")[:, :k_candidates]
        cand_dist = dist[_row_index(n), order]
        upper_pairs = _upper_pairs(n)
        upper_dist = dist[upper_pairs[:, 0], upper_pairs[:, 1]]
        close = upper_dist <= pair_radius_m
        pairs, pair_dist = upper_pairs[close], upper_dist[close]
    else:
        tree = cKDTree(positions_m)
        cand_dist, order = tree.query(positions_m, k=k_candidates + 1)
        cand_dist, order = cand_dist[:, 1:], order[:, 1:].astype(np.intp)
        pairs = tree.query_pairs(pair_radius_m, output_type="ndarray").astype(np.intp).reshape(-1, 2)
        pairs = pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]
        pair_dist = np.linalg.norm(positions_m[pairs[:, 0]] - positions_m[pairs[:, 1]], axis=1)
    k = min(n_neighbours, k_candidates)
    in_range = cand_dist[:, :k] <= comm_range_m
    neighbour_idx = np.where(in_range, order[:, :k], -1)
    neighbour_dist = np.where(in_range, cand_dist[:, :k], np.inf)
    if k < n_neighbours:  # fewer robots than neighbour slots: pad
        pad = n_neighbours - k
        neighbour_idx = np.pad(neighbour_idx, ((0, 0), (0, pad)), constant_values=-1)
        neighbour_dist = np.pad(neighbour_dist, ((0, 0), (0, pad)), constant_values=np.inf)
    nearest = cand_dist[:, 0] if k_candidates > 0 else np.full(n, np.inf)
    return Proximity(
        neighbour_idx=neighbour_idx,
        neighbour_dist_m=neighbour_dist,
        occluder_idx=order if k_candidates > 0 else np.full((n, 0), -1, dtype=np.intp),
        close_pairs=pairs,
        close_dist_m=pair_dist,
        nearest_dist_m=nearest,
    )


@functools.lru_cache(maxsize=16)
def _upper_pairs(n: int) -> np.ndarray:
    """(n (n - 1) / 2, 2) index pairs i < j in row-major order (cached per swarm size)."""
    pairs = np.stack(np.triu_indices(n, 1), axis=1).astype(np.intp)
    pairs.flags.writeable = False
    return pairs


@functools.lru_cache(maxsize=16)
def _row_index(n: int) -> np.ndarray:
    rows = np.arange(n, dtype=np.intp)[:, None]
    rows.flags.writeable = False
    return rows
