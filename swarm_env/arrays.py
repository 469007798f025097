"""Small array helpers of the per-step hot path (pure numpy, exact).

numpy reduces over a short last axis (``mask.sum(axis=1)`` of an (N, 10) array) with one inner
loop per row, which costs far more than the arithmetic; these helpers give the same numbers
through faster kernels.
"""

from __future__ import annotations

import numpy as np

__all__ = ["row_counts"]


def row_counts(mask: np.ndarray) -> np.ndarray:
    """(rows,) int64 number of True entries in each row of a (rows, width) bool array:
    ``mask.sum(axis=1)``, as one matrix-vector product (exact: the sums are small integers)."""
    return (mask @ np.ones(mask.shape[1])).astype(np.int64)
