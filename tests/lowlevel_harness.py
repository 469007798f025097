"""Test harness of the low-level controller: an exact first-order plant and a closed loop.

:class:`ReferencePlant` integrates the plant of :mod:`swarm_env.lowlevel` exactly for inputs
held over a step (zero-order hold), without pymunk, so the controller's tests can check
convergence, adaptation and robustness against a known truth; :func:`simulate_tracking` closes
the loop with a :class:`~swarm_env.lowlevel.TrackingController`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from swarm_env.lowlevel import ANGULAR, LINEAR, Disturbance, PlantParameters, TrackingController


class ReferencePlant:
    """Vectorised first-order plant per robot and channel, integrated exactly under ZOH.

    ``x+ = x e^{-b dt / J} + (1 - e^{-b dt / J}) (u + d) / b``: exact when the input and the
    disturbance are constant over the step.  State ``velocity`` (N, 2): forward speed (m/s),
    turn rate (rad/s).
    """

    def __init__(
        self,
        params: PlantParameters,
        dt_s: float,
        v0_mps: np.ndarray | float = 0.0,
        omega0_radps: np.ndarray | float = 0.0,
    ) -> None:
        if not dt_s > 0:
            raise ValueError(f"dt_s = {dt_s!r} must be > 0")
        self.params = params
        self.dt_s = float(dt_s)
        rate = params.drag * self.dt_s / params.inertia
        self._decay = np.exp(-rate)
        self._input_gain = -np.expm1(-rate) / params.drag
        n = params.n_robots
        self.velocity = np.stack(
            [np.broadcast_to(v0_mps, (n,)), np.broadcast_to(omega0_radps, (n,))], axis=-1
        ).astype(float)

    @property
    def v(self) -> np.ndarray:
        """(N,) forward speeds, m/s."""
        return self.velocity[:, LINEAR].copy()

    @property
    def omega(self) -> np.ndarray:
        """(N,) turn rates, rad/s."""
        return self.velocity[:, ANGULAR].copy()

    def step(
        self,
        force_n: np.ndarray,
        torque_nm: np.ndarray,
        disturbance: np.ndarray | None = None,
    ) -> np.ndarray:
        """Advance one step with (N,) force and torque and an optional (N, 2) disturbance."""
        u = np.stack(np.broadcast_arrays(force_n, torque_nm), axis=-1).astype(float)
        if disturbance is not None:
            u = u + disturbance
        self.velocity = self._decay * self.velocity + self._input_gain * u
        return self.velocity.copy()


@dataclass(frozen=True)
class TrackingResult:
    """A closed-loop run of :func:`simulate_tracking`; T steps, N robots, channel axis last."""

    dt_s: float
    """Step, s."""
    reference: np.ndarray
    """(T, N, 2) commands (m/s, rad/s)."""
    velocity: np.ndarray
    """(T + 1, N, 2) plant velocities, starting with the initial state."""
    wrench: np.ndarray
    """(T, N, 2) applied force (N) and torque (N m)."""
    disturbance: np.ndarray
    """(T, N, 2) disturbance force and torque."""
    gain: np.ndarray
    """(T, N, 2) per-unit adaptive gain after each step."""
    theta_hat: np.ndarray
    """(T, N, 2, 2) feedforward parameters after each step (SI units)."""

    @property
    def error(self) -> np.ndarray:
        """(T, N, 2) tracking error x_{k+1} - r_k: where the robot got versus what it was told."""
        return self.velocity[1:] - self.reference

    def rms_error(self, start_s: float = 0.0) -> np.ndarray:
        """(N, 2) RMS tracking error from ``start_s`` on, m/s and rad/s."""
        k0 = int(round(start_s / self.dt_s))
        return np.sqrt(np.mean(self.error[k0:] ** 2, axis=0))


def simulate_tracking(
    controller: TrackingController,
    plant: ReferencePlant,
    v_ref: np.ndarray,
    omega_ref: np.ndarray,
    disturbance: Disturbance | Callable[[float], np.ndarray] | np.ndarray | None = None,
) -> TrackingResult:
    """Run controller and plant in closed loop over T steps of ``plant.dt_s``.

    ``v_ref`` and ``omega_ref`` are (T,) or (T, N).  ``disturbance`` is a callable of the time
    (a :class:`Disturbance`), a precomputed (T, N, 2) array, or None.  The controller is not reset.
    """
    n = plant.params.n_robots
    if controller.n_robots != n:
        raise ValueError(f"controller has {controller.n_robots} robots, plant {n}")
    v_ref = np.asarray(v_ref, dtype=float)
    n_steps = v_ref.shape[0]
    ref = np.stack(
        [
            np.broadcast_to(v_ref.reshape(n_steps, -1), (n_steps, n)),
            np.broadcast_to(np.asarray(omega_ref, dtype=float).reshape(n_steps, -1), (n_steps, n)),
        ],
        axis=-1,
    )
    velocity = np.empty((n_steps + 1, n, 2))
    wrench = np.empty((n_steps, n, 2))
    dist = np.zeros((n_steps, n, 2))
    gain = np.empty((n_steps, n, 2))
    theta = np.empty((n_steps, n, 2, 2))
    velocity[0] = plant.velocity
    for k in range(n_steps):
        force, torque = controller(
            ref[k, :, 0], ref[k, :, 1], plant.velocity[:, 0], plant.velocity[:, 1]
        )
        if disturbance is None:
            d = None
        elif callable(disturbance):
            d = dist[k] = disturbance(k * plant.dt_s)
        else:
            d = dist[k] = disturbance[k]
        velocity[k + 1] = plant.step(force, torque, d)
        wrench[k, :, 0] = force
        wrench[k, :, 1] = torque
        gain[k] = controller.gain
        theta[k] = controller.theta_hat
    return TrackingResult(plant.dt_s, ref, velocity, wrench, dist, gain, theta)
