"""Tests of swarm_env.arrays: the hot path's exact replacements for slow numpy reductions."""

from __future__ import annotations

import numpy as np
import pytest

from swarm_env.arrays import row_counts, row_starts


@pytest.mark.parametrize("shape", [(1, 1), (7, 10), (300, 3), (5, 0), (0, 4)])
def test_row_counts_equals_sum_over_the_rows(shape):
    mask = np.random.default_rng(shape[0] + shape[1]).random(shape) < 0.6
    counts = row_counts(mask)
    assert counts.dtype == np.int64 and counts.shape == (shape[0],)
    np.testing.assert_array_equal(counts, mask.sum(axis=1))


def test_row_counts_of_full_and_empty_rows():
    mask = np.array([[True] * 9, [False] * 9, [True, False] * 4 + [True]])
    np.testing.assert_array_equal(row_counts(mask), [9, 0, 5])


def test_row_starts_gather_within_rows_like_fancy_indexing():
    values = np.arange(24.0).reshape(4, 6) ** 2
    index = np.array([[5, 0], [1, 1], [3, 2], [0, 5]])
    gathered = np.take(values, index + row_starts(4, 6))
    np.testing.assert_array_equal(gathered, values[np.arange(4)[:, None], index])
    assert not row_starts(4, 6).flags.writeable  # shared between calls: nobody may change it
