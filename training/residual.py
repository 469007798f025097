"""The residual action transform: a learned correction on top of a reference controller.

``residual_actions`` is the one formula (training adapter, evaluations and loaded policies all
call it): ``clip(reference + scale * clip(policy, -1, 1), -1, 1)``.  :class:`ParkedGate` says
which robots get no correction: those the reference controller has parked at their slots,
except those with a sensed neighbour nearer than a clearance.  Nothing here imports torch or SB3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from swarm_env import ObsLayout

__all__ = ["ParkedGate", "check_gate_reference", "residual_actions"]


def residual_actions(
    reference_actions: np.ndarray, policy_actions: np.ndarray, scale: float, parked: np.ndarray | None = None
) -> np.ndarray:
    """``clip(reference + scale * clip(policy, -1, 1), -1, 1)`` on (rows, 2) arrays; rows where
    ``parked`` (rows,) is true keep the reference's action (no correction)."""
    correction = scale * np.clip(policy_actions, -1.0, 1.0)
    if parked is not None:
        correction = np.where(np.asarray(parked, dtype=bool)[..., None], 0.0, correction)
    return np.clip(reference_actions + correction, -1.0, 1.0)


def check_gate_reference(controller: Any, name: str) -> None:
    """Raise unless ``controller`` can say which robots it parked (``parked_now``) and reads the
    observations through a ``layout`` (the gate's clearance reads the neighbour fields with it)."""
    if not (hasattr(controller, "parked_now") and hasattr(controller, "layout")):
        raise ValueError(
            f"residual_gate_parked needs a reference controller that parks robots (has parked_now and layout); "
            f"{name!r} does not: use a scripted baseline such as 'potential-field', or gate_parked: false"
        )


@dataclass(frozen=True)
class ParkedGate:
    """Which robots a residual policy leaves uncorrected: those the reference controller has
    parked at their slots (its ``parked_now``), so that a parked robot stays put, except those
    with a sensed neighbour nearer than ``clearance_m``, which keep the correction so that the
    policy can still make room for a robot passing by."""

    clearance_m: float = 0.0
    """Fused neighbour range below which a parked robot keeps its correction, m (0: every parked robot is gated)."""

    def __post_init__(self) -> None:
        value = self.clearance_m
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise ValueError(f"gate clearance_m = {value!r} is invalid: must be a finite number of metres >= 0")

    def rows(self, parked: np.ndarray, obs: np.ndarray, layout: ObsLayout) -> np.ndarray:
        """(rows,) bool: the robots to leave uncorrected, from the reference's (rows,) ``parked``
        and the (rows, size) observations it acted on."""
        parked = np.asarray(parked, dtype=bool)
        if self.clearance_m == 0.0:
            return parked
        sensed = layout.get(obs, "nbr_valid") > 0.5
        crowded = np.any(sensed & (layout.get(obs, "nbr_range_m") < self.clearance_m), axis=1)
        return parked & ~crowded
