"""Actuation: normalised actions to robot commands.

An action is ``Box(-1, 1, (2,))`` per robot: (forward speed, turn rate) as fractions of the
robot's limits.  Out-of-box actions are clipped (PettingZoo / Gymnasium convention).  Robots of
inactive nodes have their commands scaled by ``inactive_command_scale``.  In the dynamic motion
model the low-level tracking controller (``lowlevel.py``) turns these commands into wheel forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ControlConfig, PhysicsConfig, RlsRate, RobotConfig
from .lowlevel import (
    Disturbance,
    PlantParameters,
    TrackingController,
    draw_true_parameters,
)
from .world import BodyState


@dataclass(frozen=True)
class Commands:
    """What each robot is told to do this step."""

    normalised: np.ndarray
    """(N, 2) applied (speed, turn rate) as fractions of the limits, in [-1, 1]."""
    speed_mps: np.ndarray
    """(N,) commanded forward speed, m/s."""
    turn_rate_radps: np.ndarray
    """(N,) commanded turn rate, rad/s."""

    def rows(self, rows: slice) -> Commands:
        """The commands of robots ``rows`` (views)."""
        return Commands(self.normalised[rows], self.speed_mps[rows], self.turn_rate_radps[rows])

    def with_rows(self, rows: slice, part: Commands) -> Commands:
        """A copy with robots ``rows`` replaced by ``part``."""
        replaced = []
        for mine, theirs in zip(
            (self.normalised, self.speed_mps, self.turn_rate_radps),
            (part.normalised, part.speed_mps, part.turn_rate_radps),
        ):
            values = mine.copy()
            values[rows] = theirs
            replaced.append(values)
        return Commands(*replaced)


def commands_from_actions(
    actions: np.ndarray, robot: RobotConfig, active_robot: np.ndarray, inactive_scale: float
) -> Commands:
    """Clip the (N, 2) actions, scale inactive robots, map to SI limits."""
    normalised = np.minimum(np.maximum(actions, -1.0), 1.0)  # np.clip, without its call overhead
    normalised = normalised * np.where(active_robot, 1.0, inactive_scale)[:, None]
    return Commands(
        normalised=normalised,
        speed_mps=normalised[:, 0] * robot.max_speed_mps,
        turn_rate_radps=normalised[:, 1] * robot.max_turn_rate_radps,
    )


class DynamicDrive:
    """The dynamic motion model's drive: low-level tracking control, true plant, disturbances.

    Each physics substep turns the commanded (v, omega) into a forward force and a torque with
    the :class:`~swarm_env.lowlevel.TrackingController` (eq. 14), then adds what the controller
    does not know: the true robots' drag (parameters drawn per episode as nominal x U[1 - u,
    1 + u]) and external disturbances up to ``disturbance_frac`` of the control input.
    """

    def __init__(self, control: ControlConfig, robot: RobotConfig, n_robots: int, physics: PhysicsConfig) -> None:
        self._control = control
        self._robot = robot
        self._n = n_robots
        # Built here so that a substep too long for the low-level gains fails at construction.
        self.tracker = TrackingController(
            control,
            robot,
            n_robots,
            physics.substep_s,
            rls_decimation=physics.substeps if control.rls_rate is RlsRate.CONTROL else 1,
        )
        self.plant = PlantParameters.nominal(robot, control, n_robots)
        self._disturbance: Disturbance | None = None

    def reset(self, rng: np.random.Generator) -> PlantParameters:
        """Draw this episode's true parameters and disturbances; returns the parameters."""
        self.tracker.reset()
        self.plant = draw_true_parameters(
            self._robot, self._n, self._control.param_uncertainty, rng, control=self._control
        )
        self._disturbance = Disturbance.from_config(self._control, self._robot, self._n, rng)
        return self.plant

    def wrench(self, commands: Commands, body: BodyState, time_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(N,) force along the heading (N) and (N,) torque (N m) acting on each robot body."""
        assert self._disturbance is not None, "reset() first"
        forward_speed = body.forward_speed_mps
        turn_rate = body.turn_rates_radps
        force, torque = self.tracker(commands.speed_mps, commands.turn_rate_radps, forward_speed, turn_rate)
        disturbance = self._disturbance(time_s)
        force = force + disturbance[:, 0] - self.plant.linear_drag_nspm * forward_speed
        torque = torque + disturbance[:, 1] - self.plant.angular_drag_nmsprad * turn_rate
        return force, torque
