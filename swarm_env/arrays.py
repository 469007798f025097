"""Small array helpers of the per-step hot path (pure numpy, exact).

numpy reduces over a short last axis (``mask.sum(axis=1)`` of an (N, 10) array) with one inner
loop per row, which costs far more than the arithmetic; these helpers give the same numbers
through faster kernels.
"""

from __future__ import annotations

import functools

import numpy as np

__all__ = ["row_counts", "row_starts"]


def row_counts(mask: np.ndarray) -> np.ndarray:
    """(rows,) int64 number of True entries in each row of a (rows, width) bool array:
    ``mask.sum(axis=1)``, as one matrix-vector product (exact: the sums are small integers)."""
    return (mask @ _ones(mask.shape[1])).astype(np.int64)


@functools.lru_cache(maxsize=32)
def _ones(width: int) -> np.ndarray:
    """(width,) float64 ones, read-only (cached: row_counts runs several times a step)."""
    ones = np.ones(width)
    ones.flags.writeable = False
    return ones


@functools.lru_cache(maxsize=32)
def row_starts(rows: int, width: int) -> np.ndarray:
    """(rows, 1) flat index of each row's first entry in a C-ordered (rows, width) array
    (read-only, cached per shape): ``np.take(values, index + row_starts(...))`` gathers within
    rows faster than ``values[np.arange(rows)[:, None], index]``."""
    starts = np.arange(rows, dtype=np.intp)[:, None] * width
    starts.flags.writeable = False
    return starts
