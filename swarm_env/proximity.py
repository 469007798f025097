"""Who is near whom: one spatial query per step, shared by the sensors and the metrics.

Small swarms use a dense distance matrix (cheaper than building a tree); larger ones use
``scipy.spatial.cKDTree``, so the cost per robot stays flat as the swarm grows.  Between the two
(up to ``_COORD_DENSE_MAX_ROBOTS`` robots per copy) a dense matrix of squared distances by coordinates stands in for the per-copy trees: it does the
tree's own arithmetic (candidates ranked by ``dx dx + dy dy``, their distance its square root,
close pairs where it is at most the radius squared), so it gives the same numbers bit for bit,
in one array pass per block of copies instead of a tree, a query and a pair search per copy.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from .arrays import row_starts

# Below this many robots an (N, N) matrix beats building a k-d tree (measured with bench.py).
_DENSE_MAX_ROBOTS = 48
# Above this many robots the k-d tree is built the quick way (about twice as fast to build, as
# fast to query); up to it, as ever, so that exact ties keep their order (bit for bit).
_FAST_BUILD_MIN_ROBOTS = 4096
# Up to this many robots per copy (above _DENSE_MAX_ROBOTS) the dense squared distances by
# coordinates beat a k-d tree per copy: about 20 ns per robot pair against 4-5 us per robot
# (measured with tools/ab_speed.py at N = 100; the break-even lies near 150).
_COORD_DENSE_MAX_ROBOTS = 128
# Robot pairs per block of copies in the coordinate-dense query: its temporaries stay in the cache.
_COORD_DENSE_BLOCK_PAIRS = 1 << 17
# Extra candidates beyond the listed neighbours that may block an IR line of sight.
_EXTRA_OCCLUDERS = 4
_NO_PAIRS = np.zeros((0, 2), dtype=np.intp)
_NO_PAIRS.flags.writeable = False


@dataclass(frozen=True)
class Proximity:
    """Result of the per-step spatial query on true positions."""

    neighbour_idx: np.ndarray
    """(N, K) indices of the K nearest robots within radio range, nearest first; -1 = none (the
    candidates the sensors read; the env's snapshot replaces them by the table in sensed order)."""
    occluder_idx: np.ndarray
    """(N, C) nearest robots that may block an IR line of sight of robot i; -1 = none."""
    close_pairs: np.ndarray
    """(P, 2) robot pairs i < j closer than the pair radius (near-miss re-arm distance), unique and
    sorted by (i, j)."""
    close_dist_m: np.ndarray
    """(P,) centre distances of ``close_pairs``, m."""
    nearest_dist_m: np.ndarray
    """(N,) distance from each robot to its nearest other robot, m (inf if alone)."""
    radio_pairs: np.ndarray = field(default_factory=lambda: _NO_PAIRS)
    """(Q, 2) robot pairs i < j within the radio's interference range, copy by copy in copy
    order, in no particular order within a copy (empty unless the query was given
    ``interference_radius_m``)."""
    trees: tuple[cKDTree, ...] = ()
    """Each copy's k-d tree of the positions where the query built trees (more than
    ``_COORD_DENSE_MAX_ROBOTS`` robots per copy), else empty: for the radio's robot-beacon
    search, which would otherwise build them again."""


def query(
    positions_m: np.ndarray,
    n_neighbours: int,
    comm_range_m: float | np.ndarray,
    pair_radius_m: float,
    interference_radius_m: float | None = None,
) -> Proximity:
    """Nearest neighbours, occluder candidates and close pairs of the robots at ``positions_m``.

    ``positions_m`` is (N, 2) for one swarm or (M, N, 2) for M independent copies of it (see
    :class:`swarm_env.vector.SwarmVectorEnv`); robots never see robots of another copy.  The
    result lists the M N robots copy by copy: robot i of copy m is row ``m * N + i``, and every
    index in it is such a row.  With ``interference_radius_m`` it also lists the pairs within
    that radius (for the radio stage).  ``comm_range_m`` is every robot's radio range, or
    (M N,) each receiving robot's.
    """
    batch = np.ascontiguousarray(positions_m, dtype=np.float64).reshape(-1, *positions_m.shape[-2:])
    n_copies, n = batch.shape[:2]
    trees: tuple[cKDTree, ...] = ()
    n_rows = n_copies * n
    k_candidates = min(n - 1, n_neighbours + _EXTRA_OCCLUDERS)
    if n <= _DENSE_MAX_ROBOTS:
        points = batch.view(np.complex128)[:, :, 0]  # x + 1j y, exactly
        dist = np.abs(points[:, :, None] - points[:, None, :])
        dist.reshape(n_copies, -1)[:, :: n + 1] = np.inf
        dist_rows = dist.reshape(n_rows, n)
        order = np.argsort(dist_rows, axis=1, kind="stable")[:, :k_candidates]
        cand_dist = dist_rows.take(order + row_starts(n_rows, n))  # flat: cheaper than 2-D fancy indexing
        upper_pairs = _upper_pairs(n)
        upper_dist = dist.reshape(n_copies, -1)[:, _upper_flat(n)]  # one flat index: cheaper than (i, j) pairs
        close = upper_dist <= pair_radius_m
        radio = None if interference_radius_m is None else upper_dist <= interference_radius_m
        if n_copies == 1:
            pairs, pair_dist = upper_pairs[close[0]], upper_dist[close]
            radio_pairs = _NO_PAIRS if radio is None else upper_pairs[radio[0]]
        else:
            copy_first = _copy_first_rows(n_copies, n)  # (M, N): m N
            shifted_pairs = upper_pairs + copy_first[:, :1, None]
            pairs, pair_dist = shifted_pairs[close], upper_dist[close]
            radio_pairs = _NO_PAIRS if radio is None else shifted_pairs[radio]
            order = order + copy_first.reshape(n_rows, 1)
    elif n <= _COORD_DENSE_MAX_ROBOTS:
        cand_dist, order, pairs, pair_dist, radio_pairs = _coordinate_dense_query(
            batch, k_candidates, pair_radius_m, interference_radius_m
        )
    else:
        per_copy = [_tree_query(copy_m, k_candidates, pair_radius_m, interference_radius_m) for copy_m in batch]
        trees = tuple(c[5] for c in per_copy)
        if n_copies == 1:  # large swarms: no copies of (N, K) tables
            cand_dist, order, pairs, pair_dist, radio_pairs = per_copy[0][:5]
        else:
            cand_dist = np.concatenate([c[0] for c in per_copy])
            order = np.concatenate([c[1] + m * n for m, c in enumerate(per_copy)])
            pairs = np.concatenate([c[2] + m * n for m, c in enumerate(per_copy)])
            pair_dist = np.concatenate([c[3] for c in per_copy])
            radio_pairs = np.concatenate([c[4] + m * n for m, c in enumerate(per_copy)])
        if interference_radius_m is None:
            radio_pairs = _NO_PAIRS
    k = min(n_neighbours, k_candidates)
    in_range = cand_dist[:, :k] <= (comm_range_m[:, None] if isinstance(comm_range_m, np.ndarray) else comm_range_m)
    neighbour_idx = np.where(in_range, order[:, :k], -1)
    if k < n_neighbours:  # fewer robots than neighbour slots: pad
        pad = n_neighbours - k
        neighbour_idx = np.pad(neighbour_idx, ((0, 0), (0, pad)), constant_values=-1)
    nearest = cand_dist[:, 0] if k_candidates > 0 else np.full(n_rows, np.inf)
    return Proximity(
        neighbour_idx=neighbour_idx,
        occluder_idx=order if k_candidates > 0 else np.full((n_rows, 0), -1, dtype=np.intp),
        close_pairs=pairs,
        close_dist_m=pair_dist,
        nearest_dist_m=nearest,
        radio_pairs=radio_pairs,
        trees=trees,
    )


def _tree_query(
    positions_m: np.ndarray, k_candidates: int, pair_radius_m: float, interference_radius_m: float | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, cKDTree]:
    """k-d tree version for one copy: candidate distances and indices, close pairs and their
    distances, the pairs within the interference radius, and the tree."""
    if positions_m.shape[0] > _FAST_BUILD_MIN_ROBOTS:  # same neighbours; ties may come in another order
        tree = cKDTree(positions_m, balanced_tree=False, compact_nodes=False)
    else:
        tree = cKDTree(positions_m)
    cand_dist, order = tree.query(positions_m, k=k_candidates + 1)
    # Each robot is its own nearest, unless another one stands exactly on it (then the
    # candidates may lack that one: its pair comes from the tree's own search).
    alone = np.array_equal(order[:, 0], np.arange(order.shape[0]))
    cand_dist, order = cand_dist[:, 1:], order[:, 1:].astype(np.intp)
    pairs = _close_pairs_among_candidates(positions_m, cand_dist, order, pair_radius_m) if alone else None
    if pairs is None:  # a robot with more robots within the radius than candidates, or coincident ones
        pairs = _sorted_pairs(tree, pair_radius_m)
    pair_dist = np.linalg.norm(positions_m[pairs[:, 0]] - positions_m[pairs[:, 1]], axis=1)
    radio_pairs = (
        _NO_PAIRS if interference_radius_m is None else tree.query_pairs(interference_radius_m, output_type="ndarray").reshape(-1, 2)
    )
    return cand_dist, order, pairs, pair_dist, radio_pairs, tree


def _close_pairs_among_candidates(
    positions_m: np.ndarray, cand_dist: np.ndarray, order: np.ndarray, radius_m: float
) -> np.ndarray | None:
    """:func:`_sorted_pairs` of one copy's tree, read off its nearest-neighbour query instead of a
    second tree search: the pairs i < j within ``radius_m``, sorted by (i, j).  None when the
    candidates may not hold them all (a robot's farthest candidate within the radius).

    ``cand_dist`` and ``order`` (N, C) are each robot's C nearest others (distances, m, nearest
    first).  Where every robot's farthest candidate lies beyond the radius, each robot's
    partners within it are among its candidates, so every pair is in its lower robot's row.
    The test is the tree's own, ``dx dx + dy dy <= r r`` (its squared distance, from 0, in
    that order), so the pairs are the same; ``cand_dist <= sqrt(r r)`` only preselects them
    (the square root is monotone: it keeps every pair the test keeps).  The candidates must
    leave out the robot itself (the caller checks that no two robots coincide)."""
    radius2 = radius_m * radius_m
    bound = math.sqrt(radius2)
    if cand_dist.shape[1] == 0 or not cand_dist[:, -1].min() > bound:
        return None
    row, rank = np.nonzero(cand_dist <= bound)
    other = order[row, rank]
    lower = other > row
    row, other = row[lower], other[lower]
    step = positions_m[row] - positions_m[other]
    dx, dy = step[:, 0], step[:, 1]
    within = dx * dx + dy * dy <= radius2
    row, other = row[within], other[within]
    by_pair = np.lexsort((other, row))
    return np.stack([row[by_pair], other[by_pair]], axis=1)


def _coordinate_dense_query(
    batch: np.ndarray, k_candidates: int, pair_radius_m: float, interference_radius_m: float | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_tree_query` of every copy of ``batch`` (M, N, 2), rows and pairs numbered copy by
    copy (row ``m N + i``), from dense squared distances by coordinates.

    The same numbers as the trees bit for bit: a tree ranks by the squared distance
    ``dx dx + dy dy`` and reports its square root, and lists a pair when that square is at most
    the radius squared; here the same operations in the same order.  (Exactly tied distances
    could list in another order, as they may between two tree builds.)  The pairs within
    ``interference_radius_m`` (if given) are the trees' too, in another order (sorted by row
    here; the radio only counts them).
    """
    n_copies, n = batch.shape[:2]
    per_block = min(n_copies, max(1, _COORD_DENSE_BLOCK_PAIRS // (n * n)))
    radius2 = pair_radius_m * pair_radius_m
    xs, ys = np.ascontiguousarray(batch[:, :, 0]), np.ascontiguousarray(batch[:, :, 1])
    dist2_buf, dy_buf = _scratch_squares(per_block, n)  # reused: fresh temporaries each block cost page faults
    interference2 = None if interference_radius_m is None else interference_radius_m * interference_radius_m
    blocks, radio_blocks = [], []
    for first in range(0, n_copies, per_block):
        copies = min(per_block, n_copies - first)
        x, y = xs[first : first + copies], ys[first : first + copies]
        dist2, dy = dist2_buf[:copies], dy_buf[:copies]
        np.subtract(x[:, :, None], x[:, None, :], out=dist2)
        np.multiply(dist2, dist2, out=dist2)
        np.subtract(y[:, :, None], y[:, None, :], out=dy)
        np.multiply(dy, dy, out=dy)
        dist2 += dy
        close_pairs = _upper_pairs_within(dist2, radius2, first * n)
        if interference2 is not None:
            radio_blocks.append(_upper_pairs_within(dist2, interference2, first * n))
        flat = dist2.reshape(copies, n * n)
        flat[:, :: n + 1] = np.inf  # never one's own neighbour
        rows = copies * n
        by_row = dist2.reshape(rows, n)
        nearest = np.argpartition(by_row, k_candidates - 1, axis=1)[:, :k_candidates]
        near_dist2 = by_row.take(nearest + row_starts(rows, n))
        rank = near_dist2.argsort(axis=1, kind="stable")
        ranked = rank + row_starts(rows, k_candidates)
        order = nearest.take(ranked)
        order += _copy_first_rows(copies, n).reshape(rows, 1) + first * n
        blocks.append((np.sqrt(near_dist2.take(ranked)), order, close_pairs))
    cand_dist = np.concatenate([b[0] for b in blocks]) if len(blocks) > 1 else blocks[0][0]
    order = np.concatenate([b[1] for b in blocks]) if len(blocks) > 1 else blocks[0][1]
    pairs = np.concatenate([b[2] for b in blocks]) if len(blocks) > 1 else blocks[0][2]
    points = batch.reshape(-1, 2)
    pair_dist = np.linalg.norm(points[pairs[:, 0]] - points[pairs[:, 1]], axis=1)
    radio_pairs = _NO_PAIRS if not radio_blocks else np.concatenate(radio_blocks)
    return cand_dist, order, pairs, pair_dist, radio_pairs


def _upper_pairs_within(dist2: np.ndarray, radius2: float, first_row: int) -> np.ndarray:
    """(P, 2) rows i < j of the copies of ``dist2`` (copies, n, n; squared distances, its
    diagonal still 0) with ``dist2 <= radius2``, in row-major (copy, i, j) order (the order of
    the upper-triangle list), rows counted from ``first_row``."""
    n = dist2.shape[1]
    flat = np.flatnonzero(dist2 <= radius2)
    within = flat % (n * n)
    pair_i, pair_j = within // n, within % n
    upper = pair_j > pair_i
    copy_first = flat[upper] // (n * n) * n + first_row
    return np.stack([pair_i[upper] + copy_first, pair_j[upper] + copy_first], axis=1)


@functools.lru_cache(maxsize=4)
def _scratch_squares(copies: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Two (copies, n, n) float64 scratch arrays of :func:`_coordinate_dense_query`, kept per
    shape (overwritten on every call; nothing returned from the query points into them)."""
    return np.empty((copies, n, n)), np.empty((copies, n, n))


def _sorted_pairs(tree: cKDTree, radius_m: float) -> np.ndarray:
    """(P, 2) pairs i < j of the tree's points within ``radius_m``, sorted by (i, j)."""
    pairs = tree.query_pairs(radius_m, output_type="ndarray").astype(np.intp).reshape(-1, 2)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


@functools.lru_cache(maxsize=16)
def _upper_pairs(n: int) -> np.ndarray:
    """(n (n - 1) / 2, 2) index pairs i < j in row-major order (cached per swarm size)."""
    pairs = np.stack(np.triu_indices(n, 1), axis=1).astype(np.intp)
    pairs.flags.writeable = False
    return pairs




@functools.lru_cache(maxsize=16)
def _upper_flat(n: int) -> np.ndarray:
    """(n (n - 1) / 2,) flat index ``i n + j`` of each pair of :func:`_upper_pairs` in an (n, n) array (cached)."""
    pairs = _upper_pairs(n)
    flat = pairs[:, 0] * n + pairs[:, 1]
    flat.flags.writeable = False
    return flat


@functools.lru_cache(maxsize=16)
def _copy_first_rows(n_copies: int, n: int) -> np.ndarray:
    """(M, N) first row of each row's copy, m * N (cached per batch shape)."""
    offsets = np.repeat(np.arange(n_copies, dtype=np.intp) * n, n).reshape(n_copies, n)
    offsets.flags.writeable = False
    return offsets
