"""The declared stopping rule of ``swarm-train`` (issue 33 item 5): a run stops once the last
``window_fraction`` of its robot-steps improved its best selection-seed deviation by less than
``min_improvement`` (relative), but not before ``min_timesteps`` robot-steps; else at its cap,
``--timesteps``.  Off unless the hyperparameters' ``eval.stop_rule`` is a mapping.

The rule reads the rows of ``evaluations.yml`` (:mod:`training.selection`): ``timesteps`` and
``deviation_m`` (the team's end deviation on the selection seeds, m; a mix's mean over its
configs).  With ``T`` the last row's robot-steps and ``W = T - window_fraction * T`` the start of
the window, ``best(W)`` is the lowest deviation among the rows at or before ``W`` and ``best(T)``
the lowest of all rows; the run stops when ``T >= min_timesteps``, some row lies at or before
``W``, and ``best(W) - best(T) < min_improvement * best(W)``.  Pure: no torch, no files.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["STOP_RULE_KEYS", "StopRule", "StopRuleMet", "parse_stop_rule", "stop_verdict"]

STOP_RULE_KEYS = ("min_timesteps", "window_fraction", "min_improvement")
"""The keys of ``eval.stop_rule`` (all optional; :class:`StopRule`'s defaults)."""


@dataclass(frozen=True)
class StopRule:
    """The parameters of the stopping rule."""

    min_timesteps: int = 0
    """Robot-steps a run trains at least before the rule may stop it (the study: 20M for from-scratch methods)."""
    window_fraction: float = 0.2
    """Fraction of the run's robot-steps so far that the improvement is measured over, in (0, 1)."""
    min_improvement: float = 0.05
    """Relative improvement of the best deviation over the window below which the run stops, in [0, 1)."""

    def record(self) -> dict[str, Any]:
        return {"min_timesteps": self.min_timesteps, "window_fraction": self.window_fraction,
                "min_improvement": self.min_improvement}


class StopRuleMet(Exception):
    """Raised by the selection when the rule stops the run; ``verdict`` is :func:`stop_verdict`'s."""

    def __init__(self, verdict: dict[str, Any]) -> None:
        super().__init__(f"stop rule met at {verdict['at_timesteps']} robot-steps")
        self.verdict = verdict


def parse_stop_rule(value: Any) -> StopRule | None:
    """``eval.stop_rule`` as a :class:`StopRule` (None: null, the rule is off); ValueError naming
    the key and what it may be otherwise."""
    if value is None:
        return None
    if not isinstance(value, Mapping):
        raise ValueError(f"eval.stop_rule = {value!r} is invalid: must be null or a mapping with keys "
                         f"{', '.join(STOP_RULE_KEYS)}")
    unknown = sorted(set(value) - set(STOP_RULE_KEYS))
    if unknown:
        raise ValueError(f"eval.stop_rule: unknown key(s) {', '.join(map(str, unknown))}; known: {', '.join(STOP_RULE_KEYS)}")
    minimum = value.get("min_timesteps", 0)
    if isinstance(minimum, bool) or not isinstance(minimum, int) or minimum < 0:
        raise ValueError(f"eval.stop_rule.min_timesteps = {minimum!r} is invalid: must be an integer >= 0 (robot-steps)")
    fraction = value.get("window_fraction", 0.2)
    if isinstance(fraction, bool) or not isinstance(fraction, (int, float)) or not 0.0 < fraction < 1.0:
        raise ValueError(f"eval.stop_rule.window_fraction = {fraction!r} is invalid: must be a number in (0, 1)")
    improvement = value.get("min_improvement", 0.05)
    if isinstance(improvement, bool) or not isinstance(improvement, (int, float)) or not 0.0 <= improvement < 1.0:
        raise ValueError(f"eval.stop_rule.min_improvement = {improvement!r} is invalid: must be a number in [0, 1)")
    return StopRule(int(minimum), float(fraction), float(improvement))


def stop_verdict(timesteps: Sequence[int], deviations: Sequence[float], rule: StopRule) -> dict[str, Any] | None:
    """Whether ``rule`` stops a run whose evaluations so far were at ``timesteps`` (robot-steps,
    increasing) with ``deviations`` (m): None to go on, else the record of why (``status.yml``'s
    ``stop``: the window, both best deviations and the relative improvement)."""
    if len(timesteps) != len(deviations):
        raise ValueError(f"{len(timesteps)} timesteps but {len(deviations)} deviations: one each per evaluation")
    if not timesteps:
        return None
    last = int(timesteps[-1])
    if last < rule.min_timesteps:
        return None
    window_start = last - rule.window_fraction * last
    before = [d for t, d in zip(timesteps, deviations) if t <= window_start]
    if not before:  # no evaluation old enough to measure the window against
        return None
    best_before, best_now = min(before), min(deviations)
    improvement = (best_before - best_now) / best_before if best_before > 0 else 0.0
    if improvement >= rule.min_improvement or not math.isfinite(improvement):
        return None
    return {"reason": "stop_rule", "at_timesteps": last, "window_from_timesteps": window_start,
            "best_deviation_m_at_window_start": float(best_before), "best_deviation_m": float(best_now),
            "improvement": round(float(improvement), 6), "rule": rule.record()}
