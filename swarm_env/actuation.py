"""Actuation: normalised actions to robot commands.

An action is ``Box(-1, 1, (2,))`` per robot: (forward speed, turn rate) as fractions of the
robot's limits.  Out-of-box actions are clipped (PettingZoo / Gymnasium convention).  Robots of
inactive nodes have their commands scaled by ``inactive_command_scale``.  In the dynamic motion
model the low-level tracking controller (``lowlevel.py``) turns these commands into wheel forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import RobotConfig


@dataclass(frozen=True)
class Commands:
    """What each robot is told to do this step."""

    normalised: np.ndarray
    """(N, 2) applied (speed, turn rate) as fractions of the limits, in [-1, 1]."""
    speed_mps: np.ndarray
    """(N,) commanded forward speed, m/s."""
    turn_rate_radps: np.ndarray
    """(N,) commanded turn rate, rad/s."""


def commands_from_actions(
    actions: np.ndarray, robot: RobotConfig, active_robot: np.ndarray, inactive_scale: float
) -> Commands:
    """Clip the (N, 2) actions, scale inactive robots, map to SI limits."""
    normalised = np.clip(actions, -1.0, 1.0)
    normalised = normalised * np.where(active_robot, 1.0, inactive_scale)[:, None]
    return Commands(
        normalised=normalised,
        speed_mps=normalised[:, 0] * robot.max_speed_mps,
        turn_rate_radps=normalised[:, 1] * robot.max_turn_rate_radps,
    )
