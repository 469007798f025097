"""swarm_env.proximity: the coordinate-dense query (between the small dense matrix and the k-d
trees) gives the per-copy trees' numbers bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from swarm_env import proximity

FIELDS = ("neighbour_idx", "occluder_idx", "close_pairs", "close_dist_m", "nearest_dist_m", "radio_pairs")


def _tree_result(monkeypatch, *args):
    with monkeypatch.context() as patch:
        patch.setattr(proximity, "_COORD_DENSE_MAX_ROBOTS", 0)  # every size above the small dense path: trees
        return proximity.query(*args)


@pytest.mark.parametrize("seed", range(6))
def test_coordinate_dense_query_equals_the_trees_bit_for_bit(monkeypatch, seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(proximity._DENSE_MAX_ROBOTS + 1, proximity._COORD_DENSE_MAX_ROBOTS + 1))
    copies = int(rng.integers(1, 6))
    scale = np.sqrt(n / 10)
    positions = rng.uniform(0.0, 1.0, (copies, n, 2)) * [3.2 * scale, 2.0 * scale]
    comm_range = rng.uniform(0.3, 2.0, copies * n) if seed % 2 else 1.2
    args = (positions if copies > 1 else positions[0], 9, comm_range, 0.35)
    dense, trees = proximity.query(*args), _tree_result(monkeypatch, *args)
    assert dense.close_pairs.shape[0] > 0
    for name in FIELDS:
        got, want = getattr(dense, name), getattr(trees, name)
        assert got.dtype == want.dtype and np.array_equal(got, want), name


@pytest.mark.parametrize("seed", range(4))
def test_coordinate_dense_radio_pairs_are_the_trees_pairs(monkeypatch, seed):
    # With the radio's interference pairs asked for: every other field bit for bit, and the
    # same set of pairs (the trees list them in their own order; the radio only counts them).
    # Blocks of two copies, so that rows of later blocks are numbered from their copy.
    monkeypatch.setattr(proximity, "_COORD_DENSE_BLOCK_PAIRS", 2 * proximity._COORD_DENSE_MAX_ROBOTS ** 2)
    rng = np.random.default_rng(10 + seed)
    n = int(rng.integers(proximity._DENSE_MAX_ROBOTS + 1, proximity._COORD_DENSE_MAX_ROBOTS + 1))
    copies = int(rng.integers(1, 6))
    positions = rng.uniform(0.0, 1.0, (copies, n, 2)) * [8.0, 4.0]
    if seed == 3:  # a lattice: many pairs exactly at the interference radius (2 m = 20 steps of 0.1)
        positions = np.round(positions * 10) / 10
    args = (positions if copies > 1 else positions[0], 9, 1.2, 0.35, 2.0)
    dense, trees = proximity.query(*args), _tree_result(monkeypatch, *args)
    for name in FIELDS[:-1] if seed < 3 else ("close_pairs", "close_dist_m", "nearest_dist_m"):
        got, want = getattr(dense, name), getattr(trees, name)
        assert got.dtype == want.dtype and np.array_equal(got, want), name
    got, want = (sorted(map(tuple, q.radio_pairs.tolist())) for q in (dense, trees))
    assert got == want and len(got) > copies * n  # many pairs within 2 m
    # closed form, as a tree tests a pair: its squared distance dx dx + dy dy against the radius squared
    gap = positions.reshape(-1, n, 2)[:, :, None] - positions.reshape(-1, n, 2)[:, None]
    copy, i, j = np.nonzero(gap[..., 0] * gap[..., 0] + gap[..., 1] * gap[..., 1] <= 4.0)
    assert got == sorted(zip((copy * n + i)[i < j].tolist(), (copy * n + j)[i < j].tolist()))
    assert not dense.trees and len(trees.trees) == copies  # the dense path builds no tree


def test_coordinate_dense_blocks_number_rows_copy_by_copy(monkeypatch):
    # Blocks of one copy each: the rows and pairs of copy m must still be m N + i.
    monkeypatch.setattr(proximity, "_COORD_DENSE_BLOCK_PAIRS", 1)
    rng = np.random.default_rng(7)
    positions = rng.uniform(0.0, 6.0, (3, 60, 2))
    batch = proximity.query(positions, 9, 1.5, 0.4)
    for m in range(3):
        alone = proximity.query(positions[m], 9, 1.5, 0.4)
        rows = slice(m * 60, (m + 1) * 60)
        assert np.array_equal(batch.occluder_idx[rows] - m * 60, alone.occluder_idx)
        assert np.array_equal(np.where(batch.neighbour_idx[rows] >= 0, batch.neighbour_idx[rows] - m * 60, -1),
                              alone.neighbour_idx)
        mine = batch.close_pairs[:, 0] // 60 == m
        assert np.array_equal(batch.close_pairs[mine] - m * 60, alone.close_pairs)
        assert np.array_equal(batch.close_dist_m[mine], alone.close_dist_m)


def test_close_pairs_and_candidates_in_closed_form():
    # Robots on a line 0.1 m apart, plus jitter far below the spacing: robot i's nearest are i +- 1.
    n = 60
    x = np.arange(n) * 0.1 + np.random.default_rng(0).uniform(0, 1e-6, n)
    positions = np.stack([x, np.zeros(n)], axis=1)
    prox = proximity.query(positions, 4, 10.0, 0.15)
    assert np.array_equal(prox.close_pairs, np.stack([np.arange(n - 1), np.arange(1, n)], axis=1))
    assert np.allclose(prox.close_dist_m, 0.1, atol=2e-6)
    assert set(prox.neighbour_idx[30, :2]) == {29, 31}
    assert np.allclose(prox.nearest_dist_m, 0.1, atol=2e-6)


@pytest.mark.parametrize("layout", ["scattered", "crowded", "coincident"])
def test_tree_close_pairs_are_every_pair_within_the_radius(layout):
    # The k-d tree path (more than 128 robots) reads its close pairs off the nearest-neighbour
    # candidates; a crowd with more robots within the radius than candidates, or two robots on
    # the same spot (not each other's first candidate), need the tree's own pair search.  Every
    # layout must give all pairs i < j with dx dx + dy dy <= r r, sorted, and their distances.
    rng = np.random.default_rng(5)
    n, radius = 400, 0.3
    positions = rng.uniform(0.0, 12.0, (n, 2))
    if layout == "crowded":
        positions[:40] = rng.uniform(0.0, 0.2, (40, 2))  # 40 robots within 0.3 m of each other
    if layout == "coincident":
        positions[200:240] = positions[:40]  # 40 robots doubled
    prox = proximity.query(positions, 6, 2.0, radius)
    gap = positions[:, None] - positions[None]
    i, j = np.nonzero(gap[..., 0] * gap[..., 0] + gap[..., 1] * gap[..., 1] <= radius * radius)
    want = np.stack([i[i < j], j[i < j]], axis=1)
    assert len(want) > (780 if layout == "crowded" else 10)
    assert prox.close_pairs.dtype == np.intp and np.array_equal(prox.close_pairs, want)
    assert np.array_equal(prox.close_dist_m, np.linalg.norm(positions[want[:, 0]] - positions[want[:, 1]], axis=1))
