"""Experiment configs: a scenario preset with overrides given as ordered ``(field, value)`` pairs.

The form in which the CLIs collect overrides (``--activation``, ``--set``, a policy's
``@FIELD=VALUE``): later pairs win, and ``n_robots`` (not a config field) scales the preset first.

Not here: the config fields themselves (:mod:`swarm_env.config`) or the presets
(:mod:`swarm_env.scenarios`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from swarm_env import SCENARIOS, SwarmConfig, make_config
from swarm_env.config import robot_count

__all__ = ["build_config"]


def build_config(scenario: str, overrides: Sequence[tuple[str, Any]] = ()) -> SwarmConfig:
    """The scenario preset with overrides; ``n_robots`` scales the preset first.

    Later overrides win.  Raises ``ValueError`` for an unknown scenario or field.
    """
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; valid names: {', '.join(sorted(SCENARIOS))}")
    merged = dict(overrides)
    n_robots = merged.pop("n_robots", None)
    return make_config(scenario, n_robots=None if n_robots is None else robot_count(n_robots), **merged)
