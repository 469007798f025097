"""What each seed range is for (written at the top of docs/results.md): a seed used to make a
choice is never used to report the result of that choice."""

from __future__ import annotations

SEED_RANGES: tuple[tuple[int, int | None, str], ...] = (
    (1000, 1999, "tuning"),
    (2000, 2999, "model selection"),
    (10000, None, "reported test set"),
)
"""(first, last or None for open-ended, use) of every reserved range."""


def seed_range_use(first: int, last: int) -> str:
    """The use of the reserved range that holds seeds ``first .. last``, or ``"unreserved seeds"``
    when they are not all inside one range."""
    for low, high, use in SEED_RANGES:
        if first >= low and (high is None or last <= high):
            return use
    return "unreserved seeds"
