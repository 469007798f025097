"""What each seed range is for (written at the top of docs/results.md): a seed used to make a
choice is never used to report the result of that choice.

The ranges are the CLIs' defaults: swarm-train evaluates its checkpoints (and keeps the best) on
the model-selection range (``eval.seed: 2000`` in ``training/hyperparams/*.yml``); the reporting
CLIs (``swarm-eval``, ``swarm-eval paper``, ``swarm-eval mechanisms``, ``swarm-tracking``) start
at the reported test set (10000), ``swarm-eval frontier`` and ``swarm-eval study`` take their
seeds from the study file (selection 2000-2009, test 10000-10099), and all record the range of
their seeds (``seed_range`` in their JSON).
"""

from __future__ import annotations

from typing import Any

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


def seeds_block(block: Any, where: str, min_count: int = 1) -> range:
    """The seeds of a grid or study file's ``{first: INT, count: INT}`` entry; ``ValueError``
    naming ``where`` (the file and key) and what is allowed."""
    if not (isinstance(block, dict) and set(block) == {"first", "count"}
            and all(isinstance(block[k], int) and not isinstance(block[k], bool) for k in block)
            and block["first"] >= 0 and block["count"] >= min_count):
        raise ValueError(f"{where} must be {{first: INT >= 0, count: INT >= {min_count}}}, got {block!r}")
    return range(block["first"], block["first"] + block["count"])


def first_seed(use: str) -> int:
    """First seed of the reserved range for ``use`` (``"model selection"``, ...); ``KeyError``
    naming the uses there are."""
    for low, _, name in SEED_RANGES:
        if name == use:
            return low
    raise KeyError(f"no seed range for {use!r}; the ranges are for {[name for _, _, name in SEED_RANGES]}")


def seed_ranges_help() -> str:
    """The reserved ranges and their uses in one line, for the CLIs' --help."""
    return "; ".join(f"{low} and up {use}" if high is None else f"{low}-{high} {use}" for low, high, use in SEED_RANGES)
