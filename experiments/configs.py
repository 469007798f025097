"""Experiment configs: a scenario preset with overrides given as ordered ``(field, value)`` pairs.

The form in which the CLIs collect overrides (``--activation``, ``--set``, a policy's
``@FIELD=VALUE``): later pairs win, and ``n_robots`` (not a config field) scales the preset first.
:func:`parse_assignments` reads a comma-separated ``FIELD=VALUE`` list (a policy's
``@FIELD=VALUE,...`` and its gains ``NAME[FIELD=VALUE,...]``), each item by
:func:`swarm_env.config.parse_assignment`, the one assignment parser of every command line.

Not here: the config fields themselves (:mod:`swarm_env.config`) or the presets
(:mod:`swarm_env.scenarios`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

from swarm_env import SCENARIOS, SwarmConfig, make_config
from swarm_env.scenarios import unknown_scenario_message
from swarm_env.config import ASSIGNMENT_KEY, parse_assignment, robot_count

__all__ = ["build_config", "parse_assignments"]

# a comma starts the next assignment only where KEY= follows (values such as [0, 2, 1, 3] hold commas)
_ASSIGNMENT_SPLIT = re.compile(rf",(?=\s*{ASSIGNMENT_KEY}\s*=)")


def parse_assignments(text: str) -> tuple[tuple[str, Any], ...]:
    """``"KEY=VALUE,KEY=VALUE"`` -> ``((key, value), ...)`` in the order given, each item read by
    :func:`swarm_env.config.parse_assignment` (its ``ValueError`` names the item).  A comma
    separates items only where ``KEY=`` follows, so list values keep theirs; blank items are
    skipped (an empty text gives ``()``)."""
    return tuple(parse_assignment(part) for part in _ASSIGNMENT_SPLIT.split(text) if part.strip())


def build_config(scenario: str, overrides: Sequence[tuple[str, Any]] = ()) -> SwarmConfig:
    """The scenario preset with overrides; ``n_robots`` scales the preset first.

    Later overrides win.  Raises ``ValueError`` for an unknown scenario or field.
    """
    if scenario not in SCENARIOS:
        raise ValueError(unknown_scenario_message(scenario))
    merged = dict(overrides)
    n_robots = merged.pop("n_robots", None)
    return make_config(scenario, n_robots=None if n_robots is None else robot_count(n_robots), **merged)
