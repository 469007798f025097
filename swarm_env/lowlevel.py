"""Low-level velocity tracking for the dynamic motion model (paper, section 2.4, eqs. 12-15).

Contract: in ``dynamics="dynamic"`` the policy's per-robot command (forward speed ``v_ref``, m/s;
turn rate ``omega_ref``, rad/s) goes to :class:`TrackingController`, called once per physics
substep (``dt_s = PhysicsConfig.substep_s``), which returns the forward force ``F`` (N) and
torque ``tau`` (N m) the world applies.  Pure numpy, vectorised over robots, no randomness in
the controller; the plant draws (:func:`draw_true_parameters`) and disturbances
(:class:`Disturbance`) take an explicit ``np.random.Generator``.  The derivations, sign
conventions, anti-wind-up details and known limits are in ``docs/lowlevel.md``.

Plant (per robot, two decoupled first-order channels; true parameters drawn per episode as
nominal x U[1 - u, 1 + u], ``u = param_uncertainty``)::

    m v'     = F   - b_v v     + d_F        (linear channel,  index 0)
    I omega' = tau - b_w omega + d_tau      (angular channel, index 1)

with ``|d| <= disturbance_frac x U_c`` and the characteristic input ``U_c = b_nom x speed limit``.

Wheels: ``F = F_l + F_r``, ``tau = (F_r - F_l) L / 2`` (:func:`wheel_forces`); :func:`saturate_wrench`
bounds the torque first, then the force with what is left of each wheel's limit.

Control law (eq. 14), per channel, tracking error ``e = x - r_prev``:

- ``u_nominal = J_hat (r_k - r_prev) / dt + b_hat r_k - k_p e``, ``k_p = J_nom x ll_bandwidth_radps``;
- RLS (eq. 12): ``theta(k) = theta(k-1) + P(k) phi(k) [y(k) - phi(k)^T theta(k-1)]``, regressor
  ``phi = [a, v]``, forgetting ``lambda = exp(-T / rls_memory_s)`` (:class:`RecursiveLeastSquares`);
- Lyapunov adaptive gain (eq. 13): ``dK/dt = -Gamma eps (eps P B) - sigma K`` with
  ``A^T P + P A = -Q``, ``u_adaptive = U_max K eps``, ``K`` in ``[-ll_adapt_gain_max, 0]``;
- sliding mode (eq. 15): ``s = e + lambda_s int(e)``, ``u_robust = -eta sat(s / phi_b)``.

Modes (``ControlConfig.low_level``): ``none`` = nominal feedforward only; ``nominal`` = plus P
feedback; ``nominal+adaptive`` = RLS parameters + P feedback + adaptive gain; ``adaptive`` = all
three terms of eq. 14.  The constructor raises ``ValueError`` when the worst-case discrete loop
gain would be unstable (the substep is too long for the gains).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.linalg import solve_continuous_lyapunov

from .config import ControlConfig, LowLevel, RobotConfig
from .robots import RobotParams

__all__ = [
    "ANGULAR",
    "LINEAR",
    "Disturbance",
    "PlantParameters",
    "RecursiveLeastSquares",
    "TrackingController",
    "characteristic_input",
    "draw_true_parameters",
    "input_limits",
    "motor_commands",
    "nominal_drag",
    "nominal_inertia",
    "saturate_wrench",
    "speed_limits",
    "wheel_forces",
    "wrench_from_wheels",
]

LINEAR = 0
"""Index of the linear channel (forward speed, force) on every channel axis."""
ANGULAR = 1
"""Index of the angular channel (turn rate, torque) on every channel axis."""

_MIN_PARAM_FACTOR = 0.1  # floor of the per-episode parameter factor (u = 1 would allow 0)
_STABLE_LOOP_GAIN = 2.0  # explicit discrete loop: pole 1 - g dt / T_acc must stay above -1


# ----------------------------------------------------------------------------------------------
# Nominal quantities per channel: arrays of shape (2,) = (linear, angular)
# ----------------------------------------------------------------------------------------------


def nominal_inertia(robot: RobotConfig) -> np.ndarray:
    """(2,) nominal mass (kg) and moment of inertia (kg m^2)."""
    return np.array([robot.mass_kg, robot.moment_kgm2])


def nominal_drag(control: ControlConfig) -> np.ndarray:
    """(2,) nominal linear (N s/m) and angular (N m s/rad) drag coefficients."""
    return np.array([control.ll_drag_linear_nspm, control.ll_drag_angular_nmsprad])


def speed_limits(robot: RobotConfig) -> np.ndarray:
    """(2,) largest forward speed (m/s) and turn rate (rad/s)."""
    return np.array([robot.max_speed_mps, robot.max_turn_rate_radps])


def input_limits(robot: RobotConfig) -> np.ndarray:
    """(2,) largest force (N) and torque (N m) the drive can exert (body and wheel limits)."""
    wheel_torque_limit = robot.max_drive_force_n * robot.axle_length_m / 2.0
    return np.array([robot.max_drive_force_n, min(robot.max_drive_torque_nm, wheel_torque_limit)])


class NominalRobots(NamedTuple):
    """The nominal model of N robots per channel: (2,) arrays when every robot is alike (the
    functions above), else (N, 2), one row per robot (the same numbers where they agree)."""

    inertia: np.ndarray
    """Mass (kg) and moment of inertia (kg m^2)."""
    speed_max: np.ndarray
    """Largest forward speed (m/s) and turn rate (rad/s)."""
    input_max: np.ndarray
    """Largest force (N) and torque (N m), body and wheel limits."""
    drive_limits: tuple[float | np.ndarray, float | np.ndarray, float]
    """:func:`_saturate`'s torque limit (N m), force limit (N) and axle length (m)."""


def nominal_robots(robot: RobotConfig, robots: RobotParams | None = None) -> NominalRobots:
    """The nominal model of ``robots`` (each robot's parameters; None: ``robot`` for all).
    The axle length is ``robot``'s."""
    axle = robot.axle_length_m
    alike = robots is None or all(
        isinstance(robots.value(name), float)
        for name in ("mass_kg", "moment_kgm2", "max_speed_mps", "max_turn_rate_radps",
                     "max_drive_force_n", "max_drive_torque_nm")
    )
    if alike:
        if robots is not None:  # the one robot of the arrays
            robot = dataclasses.replace(
                robot, mass_kg=robots.value("mass_kg"), max_speed_mps=robots.value("max_speed_mps"),
                max_turn_rate_radps=robots.value("max_turn_rate_radps"),
                max_drive_force_n=robots.value("max_drive_force_n"),
                max_drive_torque_nm=robots.value("max_drive_torque_nm"),
            )
            inertia = np.array([robot.mass_kg, robots.value("moment_kgm2")])
        else:
            inertia = nominal_inertia(robot)
        return NominalRobots(inertia, speed_limits(robot), input_limits(robot),
                             (_torque_limit_nm(robot), robot.max_drive_force_n, axle))
    force = robots.max_drive_force_n
    torque = np.minimum(robots.max_drive_torque_nm, force * axle / 2.0)
    return NominalRobots(
        np.stack([robots.mass_kg, robots.moment_kgm2], axis=-1),
        np.stack([robots.max_speed_mps, robots.max_turn_rate_radps], axis=-1),
        np.stack([force, torque], axis=-1),
        (torque, force, axle),
    )


def characteristic_input(robot: RobotConfig, control: ControlConfig) -> np.ndarray:
    """(2,) input that holds full speed under the nominal model, b_nom x speed limit (N, N m).

    The scale of the disturbances (``disturbance_frac`` of it) and of the RLS per-unit system.
    """
    return nominal_drag(control) * speed_limits(robot)


# ----------------------------------------------------------------------------------------------
# Wheels and saturation
# ----------------------------------------------------------------------------------------------


def saturate_wrench(
    force_n: np.ndarray, torque_nm: np.ndarray, robot: RobotConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Bound (F, tau) by the drive: torque first, then the force within the wheels' headroom.

    ``|tau| <= min(max_drive_torque_nm, max_drive_force_n L / 2)`` and ``|F| <=
    max_drive_force_n - 2 |tau| / L``, so each wheel force ``F/2 +- tau/L`` stays within
    ``max_drive_force_n / 2``.
    """
    return _saturate(force_n, torque_nm, _torque_limit_nm(robot), robot.max_drive_force_n, robot.axle_length_m)


def _torque_limit_nm(robot: RobotConfig) -> float:
    return min(robot.max_drive_torque_nm, robot.max_drive_force_n * robot.axle_length_m / 2.0)


def _saturate(
    force_n: np.ndarray, torque_nm: np.ndarray, torque_limit_nm: float, max_force_n: float, axle_m: float
) -> tuple[np.ndarray, np.ndarray]:
    # Scalar limits and min/max rather than input_limits and np.clip: this runs every substep.
    torque = np.minimum(np.maximum(torque_nm, -torque_limit_nm), torque_limit_nm)
    force_room = np.maximum(max_force_n - 2.0 * np.abs(torque) / axle_m, 0.0)
    force = np.minimum(np.maximum(force_n, -force_room), force_room)
    return force, torque


def wheel_forces(
    force_n: np.ndarray, torque_nm: np.ndarray, robot: RobotConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Left and right wheel forces (N) giving forward force F and torque tau (no saturation)."""
    half_force = 0.5 * np.asarray(force_n, dtype=float)
    differential = np.asarray(torque_nm, dtype=float) / robot.axle_length_m
    return half_force - differential, half_force + differential


def wrench_from_wheels(
    left_n: np.ndarray, right_n: np.ndarray, robot: RobotConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Forward force (N) and torque (N m) of the wheel forces: inverse of :func:`wheel_forces`."""
    left = np.asarray(left_n, dtype=float)
    right = np.asarray(right_n, dtype=float)
    return left + right, (right - left) * robot.axle_length_m / 2.0


def motor_commands(
    force_n: np.ndarray, torque_nm: np.ndarray, robot: RobotConfig
) -> tuple[np.ndarray, np.ndarray]:
    """Left and right motor commands (units) = wheel force / ``motor_gain_n_per_unit``."""
    left, right = wheel_forces(force_n, torque_nm, robot)
    return left / robot.motor_gain_n_per_unit, right / robot.motor_gain_n_per_unit


# ----------------------------------------------------------------------------------------------
# The plant: true parameters, disturbances and an exact reference integrator
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PlantParameters:
    """True per-robot plant parameters, each an (N,) array."""

    mass_kg: np.ndarray
    """Mass, kg."""
    moment_kgm2: np.ndarray
    """Moment of inertia about the centre, kg m^2."""
    linear_drag_nspm: np.ndarray
    """Linear drag coefficient b_v, N s/m."""
    angular_drag_nmsprad: np.ndarray
    """Angular drag coefficient b_w, N m s/rad."""

    @property
    def n_robots(self) -> int:
        """Number of robots."""
        return int(np.shape(self.mass_kg)[0])

    @property
    def inertia(self) -> np.ndarray:
        """(N, 2) mass and moment of inertia per channel."""
        return np.stack([self.mass_kg, self.moment_kgm2], axis=-1)

    @property
    def drag(self) -> np.ndarray:
        """(N, 2) linear and angular drag per channel."""
        return np.stack([self.linear_drag_nspm, self.angular_drag_nmsprad], axis=-1)

    def subset(self, index: np.ndarray | slice | int) -> PlantParameters:
        """Parameters of some robots (``index`` as for a numpy array; an int keeps one robot)."""
        if isinstance(index, (int, np.integer)):
            index = slice(int(index), int(index) + 1)
        return PlantParameters(
            self.mass_kg[index],
            self.moment_kgm2[index],
            self.linear_drag_nspm[index],
            self.angular_drag_nmsprad[index],
        )

    @classmethod
    def nominal(
        cls, robot: RobotConfig, control: ControlConfig, n_robots: int, robots: RobotParams | None = None
    ) -> PlantParameters:
        """Every robot at the nominal values (``robots``: each robot's mass and moment)."""
        inertia, drag = _robot_inertia(robot, robots), nominal_drag(control)
        ones = np.ones(n_robots)
        return cls(ones * inertia[..., 0], ones * inertia[..., 1], ones * drag[0], ones * drag[1])


def _robot_inertia(robot: RobotConfig, robots: RobotParams | None) -> np.ndarray:
    """(2,) nominal mass and moment, or (N, 2) each robot's from ``robots``."""
    if robots is None:
        return nominal_inertia(robot)
    return np.stack([robots.mass_kg, robots.moment_kgm2], axis=-1)


def draw_true_parameters(
    robot: RobotConfig,
    n: int,
    uncertainty: float,
    rng: np.random.Generator,
    *,
    control: ControlConfig | None = None,
    robots: RobotParams | None = None,
) -> PlantParameters:
    """Draw per-robot m, I, b_v, b_w as nominal x U[1 - u, 1 + u] (factors floored at 0.1).

    ``control`` supplies the nominal drag (default ``ControlConfig()``), ``robots`` each robot's
    nominal mass and moment (default ``robot``'s for all).  The four factors are
    independent; the draw order is fixed (mass, moment, linear drag, angular drag).
    """
    if not 0.0 <= uncertainty <= 1.0:
        raise ValueError(f"uncertainty = {uncertainty!r} is invalid: must lie in [0, 1]")
    control = ControlConfig() if control is None else control
    factors = rng.uniform(1.0 - uncertainty, 1.0 + uncertainty, size=(4, n))
    factors = np.maximum(factors, _MIN_PARAM_FACTOR)
    inertia, drag = _robot_inertia(robot, robots), nominal_drag(control)
    return PlantParameters(
        mass_kg=inertia[..., 0] * factors[0],
        moment_kgm2=inertia[..., 1] * factors[1],
        linear_drag_nspm=drag[0] * factors[2],
        angular_drag_nmsprad=drag[1] * factors[3],
    )


class Disturbance:
    """External force and torque per robot: constant bias + slow sinusoid + bounded noise.

    Per robot and channel: ``d(t) = bias + A_s sin(2 pi f t + phase) + noise``, with ``bias ~
    U[-1, 1] x bias_share x amplitude``, ``A_s = sine_share x amplitude``, ``f ~
    U[freq_range_hz]``, ``phase ~ U[0, 2 pi)``, all drawn once at construction, and ``noise ~
    U[-1, 1] x noise_share x amplitude`` drawn at every call.  The shares sum to at most 1, so
    ``|d| <= amplitude`` always.  All randomness comes from ``rng``.
    """

    def __init__(
        self,
        n_robots: int,
        amplitude: np.ndarray | tuple[float, float],
        rng: np.random.Generator,
        *,
        bias_share: float = 0.5,
        sine_share: float = 0.3,
        noise_share: float = 0.2,
        freq_range_hz: tuple[float, float] = (0.05, 0.5),
    ) -> None:
        shares = (bias_share, sine_share, noise_share)
        if min(shares) < 0 or sum(shares) > 1.0 + 1e-12:
            raise ValueError(f"shares {shares} must be >= 0 and sum to at most 1")
        if not 0.0 <= freq_range_hz[0] <= freq_range_hz[1]:
            raise ValueError(f"freq_range_hz = {freq_range_hz!r} must be 0 <= low <= high")
        self.amplitude = np.broadcast_to(np.asarray(amplitude, dtype=float), (n_robots, 2)).copy()
        """(N, 2) bound on |d_F| (N) and |d_tau| (N m)."""
        if np.any(self.amplitude < 0):
            raise ValueError("amplitude must be >= 0")
        self._rng = rng
        shape = (n_robots, 2)
        self.bias = self.amplitude * bias_share * rng.uniform(-1.0, 1.0, size=shape)
        """(N, 2) constant part, N and N m."""
        self.sine_amplitude = self.amplitude * sine_share
        """(N, 2) amplitude of the sinusoid, N and N m."""
        self.frequency_hz = rng.uniform(freq_range_hz[0], freq_range_hz[1], size=shape)
        """(N, 2) frequency of the sinusoid, Hz."""
        self.phase_rad = rng.uniform(0.0, 2.0 * math.pi, size=shape)
        """(N, 2) phase of the sinusoid, rad."""
        self._angular_frequency_radps = 2.0 * math.pi * self.frequency_hz
        self.noise_amplitude = self.amplitude * noise_share
        """(N, 2) half-width of the uniform noise, N and N m."""

    @classmethod
    def from_config(
        cls,
        control: ControlConfig,
        robot: RobotConfig,
        n_robots: int,
        rng: np.random.Generator,
        robots: RobotParams | None = None,
        **kwargs: float,
    ) -> Disturbance:
        """Amplitude ``disturbance_frac x characteristic_input`` (see the module docstring), of
        each robot's speed limits with ``robots``."""
        characteristic = nominal_drag(control) * nominal_robots(robot, robots).speed_max
        amplitude = control.disturbance_frac * characteristic
        return cls(n_robots, amplitude, rng, **kwargs)

    def __call__(self, t_s: float) -> np.ndarray:
        """(N, 2) disturbance force (N) and torque (N m) at time ``t_s``; draws fresh noise."""
        angle = self._angular_frequency_radps * t_s + self.phase_rad
        sine = self.sine_amplitude * np.sin(angle)
        noise = self.noise_amplitude * self._rng.uniform(-1.0, 1.0, size=self.amplitude.shape)
        return self.bias + sine + noise


# ----------------------------------------------------------------------------------------------
# Recursive least squares (eq. 12)
# ----------------------------------------------------------------------------------------------


class RecursiveLeastSquares:
    """Vectorised RLS with forgetting, excitation gating, trace clamp and box projection.

    Estimates ``theta`` (..., n) of ``y = phi^T theta`` from samples ``phi`` (..., n), ``y``
    (...), independently for every leading index.  ``cov`` is (..., n, n).  Arithmetic is
    elementwise, so a batch gives bitwise the same numbers as its members run one by one.
    """

    def __init__(
        self,
        shape: tuple[int, ...],
        n_params: int,
        *,
        forgetting: float,
        initial_cov: float,
        max_cov_trace: float,
        min_excitation: float,
        theta0: np.ndarray | float = 0.0,
        theta_min: np.ndarray | float = -np.inf,
        theta_max: np.ndarray | float = np.inf,
    ) -> None:
        if not 0.0 < forgetting <= 1.0:
            raise ValueError(f"forgetting = {forgetting!r} must lie in (0, 1]")
        if not (initial_cov > 0 and max_cov_trace >= n_params * initial_cov):
            raise ValueError("need initial_cov > 0 and max_cov_trace >= n_params x initial_cov")
        self.shape = tuple(shape)
        self.n_params = int(n_params)
        self.forgetting = float(forgetting)
        self.initial_cov = float(initial_cov)
        self.max_cov_trace = float(max_cov_trace)
        self.min_excitation = float(min_excitation)
        full = (*self.shape, self.n_params)
        self._theta0 = np.broadcast_to(np.asarray(theta0, dtype=float), full).copy()
        self.theta_min = np.broadcast_to(np.asarray(theta_min, dtype=float), full).copy()
        self.theta_max = np.broadcast_to(np.asarray(theta_max, dtype=float), full).copy()
        self.theta = np.empty(full)
        self.cov = np.empty((*full, self.n_params))
        self.n_updates = np.zeros(self.shape, dtype=np.int64)
        """Number of accepted updates per estimator."""
        self.reset()

    def reset(self) -> None:
        """Back to ``theta0`` and ``initial_cov x I``."""
        self.theta[...] = np.clip(self._theta0, self.theta_min, self.theta_max)
        self.cov[...] = self.initial_cov * np.eye(self.n_params)
        self.n_updates[...] = 0

    def update(self, phi: np.ndarray, y: np.ndarray) -> np.ndarray:
        """One step of eq. 12 where ``|phi| >= min_excitation``; returns the (...) update mask."""
        phi = np.asarray(phi, dtype=float)
        y = np.asarray(y, dtype=float)
        excited = np.sqrt((phi * phi).sum(axis=-1)) >= self.min_excitation
        cov_phi = (self.cov * phi[..., None, :]).sum(axis=-1)
        denom = self.forgetting + (phi * cov_phi).sum(axis=-1)
        gain = cov_phi / denom[..., None]  # = P(k) phi(k)
        residual = y - (phi * self.theta).sum(axis=-1)
        theta = np.minimum(np.maximum(self.theta + gain * residual[..., None], self.theta_min), self.theta_max)
        cov = (self.cov - gain[..., :, None] * cov_phi[..., None, :]) / self.forgetting
        cov = 0.5 * (cov + np.swapaxes(cov, -1, -2))
        trace = np.diagonal(cov, axis1=-2, axis2=-1).sum(axis=-1)
        cov = cov * np.minimum(1.0, self.max_cov_trace / trace)[..., None, None]
        if excited.all():  # the usual case while the robots move: no masking needed
            self.theta, self.cov = theta, cov
        else:
            self.theta = np.where(excited[..., None], theta, self.theta)
            self.cov = np.where(excited[..., None, None], cov, self.cov)
        self.n_updates += excited
        return excited


# ----------------------------------------------------------------------------------------------
# The tracking controller (eqs. 12-15)
# ----------------------------------------------------------------------------------------------


class TrackingController:
    """Velocity-tracking low level for N robots: ``(v_ref, omega_ref, v, omega) -> (F, tau)``.

    Channel axis last everywhere: index 0 (:data:`LINEAR`) = speed / force, 1 (:data:`ANGULAR`) =
    turn rate / torque.  Diagnostics after each call:

    - :attr:`theta_hat` (N, 2, 2): ``[robot, channel, (inertia, drag)]`` in SI units (kg, N s/m |
      kg m^2, N m s/rad): the parameters the feedforward uses (nominal unless adaptive).
    - :attr:`gain` (N, 2): per-unit adaptive gain K (<= 0); :attr:`gain_physical` in SI units.
    - :attr:`sliding_surface` (N, 2): last ``s`` (m/s, rad/s); :attr:`error` (N, 2): last ``e``.
    - :attr:`terms`: the last ``u_nominal``, ``u_adaptive``, ``u_robust`` and unsaturated ``u``
      (each (N, 2), N and N m).
    - :attr:`rls`: the :class:`RecursiveLeastSquares` (per-unit ``theta``, ``cov`` (N, 2, 2, 2)).
    - :attr:`lyapunov_p`, :attr:`lyapunov_a`, :attr:`lyapunov_b` (2,): the per-unit eq. 13 system.
    """

    def __init__(
        self,
        control: ControlConfig,
        robot: RobotConfig,
        n_robots: int,
        dt_s: float,
        *,
        rls_decimation: int = 1,
        robots: RobotParams | None = None,
    ) -> None:
        """``robots`` gives each robot its own nominal model (mass, moment, speed and drive
        limits; default ``robot``'s for all): the per-channel arrays are then (N, 2)."""
        for name, value in (("n_robots", n_robots), ("rls_decimation", rls_decimation)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
                raise ValueError(f"{name} = {value!r} must be an integer >= 1")
        if not (isinstance(dt_s, (int, float)) and math.isfinite(dt_s) and dt_s > 0):
            raise ValueError(f"dt_s = {dt_s!r} must be a finite number > 0")
        self.control = control
        self.robot = robot
        self.mode = LowLevel(control.low_level)
        self.n_robots = int(n_robots)
        self.dt_s = float(dt_s)
        self.rls_decimation = int(rls_decimation)
        """Controller calls per RLS update: the estimator sees the mean input and motion of that
        many calls (the env passes its substeps per step for ``rls_rate="control"``)."""

        if robots is not None and robots.n_robots != self.n_robots:
            raise ValueError(f"TrackingController: robots holds {robots.n_robots} robots, n_robots = {n_robots}")
        nominal = nominal_robots(robot, robots)
        self.inertia_nom = nominal.inertia
        self.drag_nom = nominal_drag(control)
        self.speed_max = nominal.speed_max
        self.input_max = nominal.input_max
        self.input_char = self.drag_nom * self.speed_max  # characteristic_input, per robot if need be
        # (channel, param): nominal [[m, b_v], [I, b_w]]
        self._theta_nominal = np.stack(np.broadcast_arrays(self.inertia_nom, self.drag_nom), axis=-1)
        self.kp = self.inertia_nom * control.ll_bandwidth_radps
        """(2,) proportional feedback gains, N s/m and N m s/rad."""

        # eq. 13 in per-unit form: eps' = A eps + B mu, P from A^T P + P A = -Q (Q = 1)
        self.lyapunov_a = -(self.drag_nom + self.kp) / self.inertia_nom
        self.lyapunov_b = self.input_max / (self.inertia_nom * self.speed_max)
        # One solve per distinct value (two channels when every robot is alike).
        distinct, where = np.unique(self.lyapunov_a, return_inverse=True)
        solved = np.array([solve_continuous_lyapunov(np.array([[a]]), np.array([[-1.0]]))[0, 0] for a in distinct])
        self.lyapunov_p = solved[where].reshape(self.lyapunov_a.shape)
        self._gain_rate = control.ll_adapt_rate_per_s * self.lyapunov_p * self.lyapunov_b
        self.eta = control.ll_robust_gain_frac * self.input_max
        """(2,) sliding-mode gain, N and N m."""
        self.boundary_layer = control.ll_boundary_layer_frac * self.speed_max
        """(2,) boundary-layer half-width, m/s and rad/s (0 = pure sign)."""
        lam_s = control.ll_sliding_lambda_per_s
        self._integral_max = (
            np.maximum(self.boundary_layer, 0.05 * self.speed_max) / lam_s
            if lam_s > 0
            else np.zeros(np.shape(self.speed_max))
        )
        self._check_discrete_stability()
        self._drive_limits = nominal.drive_limits
        # Negations and the mode test, precomputed for the per-substep call.
        self._adaptive = self.mode in (LowLevel.NOMINAL_ADAPTIVE, LowLevel.ADAPTIVE)
        self._neg_gain_rate = -self._gain_rate
        self._neg_eta = -self.eta
        self._neg_integral_max = -self._integral_max

        self.rls = RecursiveLeastSquares(
            (self.n_robots, 2),
            2,
            forgetting=math.exp(-self.rls_decimation * self.dt_s / control.rls_memory_s),
            initial_cov=control.rls_initial_cov,
            max_cov_trace=control.rls_max_cov_trace,
            min_excitation=control.rls_min_excitation,
            theta0=1.0,
            theta_min=control.rls_param_min_frac,
            theta_max=control.rls_param_max_frac,
        )
        shape = (self.n_robots, 2)
        self.gain = np.zeros(shape)
        self.error = np.zeros(shape)
        self.error_integral = np.zeros(shape)
        self.sliding_surface = np.zeros(shape)
        self.terms: dict[str, np.ndarray] = {}
        self._zeros = np.zeros(shape)
        self._zeros.flags.writeable = False  # shared by the terms that a mode leaves out
        self._r_prev: np.ndarray | None = None
        self._u_prev = np.zeros(shape)
        self._u_unsat_prev = np.zeros(shape)
        # The estimation window: motion at its start, sums of the inputs applied and of the
        # motion at its inner calls, and how many calls it spans so far.
        self._window_x0: np.ndarray | None = None
        self._window_u_sum = np.zeros(shape)
        self._window_x_sum = np.zeros(shape)
        self._window_calls = 0
        self._feedforward_source: np.ndarray | None = None
        self._feedforward_theta = self._theta_nominal
        self.reset()

    # -- set-up ----------------------------------------------------------------------------

    def _check_discrete_stability(self) -> None:
        """Raise if the worst-case explicit loop gain per step could be unstable."""
        if self.mode is LowLevel.NONE:
            return
        c = self.control
        loop = (self.drag_nom + self.kp) * self.speed_max / self.input_max  # per-unit P + drag
        if self.mode in (LowLevel.NOMINAL_ADAPTIVE, LowLevel.ADAPTIVE):
            loop = loop + c.ll_adapt_gain_max
        if self.mode is LowLevel.ADAPTIVE and c.ll_boundary_layer_frac > 0:
            loop = loop + c.ll_robust_gain_frac / c.ll_boundary_layer_frac
        t_acc = self.inertia_nom * self.speed_max / self.input_max  # full input to full speed
        worst = loop * self.dt_s / t_acc
        if np.any(worst >= _STABLE_LOOP_GAIN):
            dt_max = float(np.min(_STABLE_LOOP_GAIN * t_acc / loop))
            raise ValueError(
                f"dt_s = {self.dt_s} is too long for the low-level gains (discrete loop gain "
                f"{worst.max():.2f} >= {_STABLE_LOOP_GAIN}); call the controller once per physics "
                f"substep with dt_s < {dt_max:.4f} s or lower the ll_* gains"
            )

    def reset(self) -> None:
        """Forget everything: nominal estimates, zero gain, integral and history."""
        self.rls.reset()
        self.gain[...] = 0.0
        self.error[...] = 0.0
        self.error_integral[...] = 0.0
        self.sliding_surface[...] = 0.0
        self._r_prev = None
        self._u_prev[...] = 0.0
        self._u_unsat_prev[...] = 0.0
        self._window_x0 = None
        self._window_u_sum[...] = 0.0
        self._window_x_sum[...] = 0.0
        self._window_calls = 0
        self._feedforward_source = None  # rls.reset() rewrote its estimates in place
        zeros = self._zeros
        self.terms = {"nominal": zeros, "adaptive": zeros, "robust": zeros, "unsaturated": zeros}

    # -- diagnostics -----------------------------------------------------------------------

    @property
    def adaptive(self) -> bool:
        """Whether the RLS estimates and the adaptive gain are in use."""
        return self._adaptive

    @property
    def theta_hat(self) -> np.ndarray:
        """(N, 2, 2) feedforward parameters ``[robot, channel, (inertia, drag)]``, SI units."""
        if not self.adaptive:
            return np.broadcast_to(self._theta_nominal, (self.n_robots, 2, 2)).copy()
        return self.rls.theta * self._theta_nominal

    @property
    def gain_physical(self) -> np.ndarray:
        """(N, 2) adaptive gain K in SI units: N s/m and N m s/rad (<= 0)."""
        return self.gain * self.input_max / self.speed_max

    # -- the control law -------------------------------------------------------------------

    def _feedforward_parameters(self) -> np.ndarray:
        """(N, 2, 2) SI parameters of the feedforward: the RLS estimates (kept until they change)
        or the nominal ones."""
        if not self._adaptive:
            return self._theta_nominal
        if self._feedforward_source is not self.rls.theta:  # RLS replaces its array on update
            self._feedforward_source = self.rls.theta
            self._feedforward_theta = self.rls.theta * self._theta_nominal
        return self._feedforward_theta

    def _estimate(self, x: np.ndarray) -> None:
        """Advance the estimation window by this call's motion ``x``; update RLS when it is full.

        Over a window of D calls of ``dt`` the plant gives ``J (x_end - x_start) / (D dt) + b
        mean(x) = mean(u)`` (ZOH inputs; the trapezoid mean of the motion is exact to O(dt^2)),
        so the regressor is ``[J_nom a, b_nom v] / U_c`` with that finite-difference ``a`` and
        trapezoid ``v``, and ``y = mean(u) / U_c``.  D = 1 is one sample per call.
        """
        if self._window_x0 is None:  # the first call opens the first window
            self._window_x0 = x
            return
        self._window_calls += 1
        self._window_u_sum += self._u_prev  # the input applied over the interval just ended
        calls = self._window_calls
        if calls < self.rls_decimation:
            self._window_x_sum += x
            return
        x0 = self._window_x0
        accel_and_speed = np.empty((*x.shape, 2))
        accel, v_mean = accel_and_speed[..., 0], accel_and_speed[..., 1]
        np.divide(np.subtract(x, x0, out=accel), calls * self.dt_s, out=accel)
        np.multiply(np.add(x, x0, out=v_mean), 0.5, out=v_mean)
        v_mean += self._window_x_sum
        v_mean /= calls
        phi = np.multiply(accel_and_speed, self._theta_nominal, out=accel_and_speed)
        phi /= self.input_char[..., None]
        self.rls.update(phi, self._window_u_sum / calls / self.input_char)
        self._window_x0 = x
        self._window_u_sum[...] = 0.0
        self._window_x_sum[...] = 0.0
        self._window_calls = 0

    def __call__(
        self,
        v_ref: np.ndarray | float,
        omega_ref: np.ndarray | float,
        v_meas: np.ndarray | float,
        omega_meas: np.ndarray | float,
    ) -> tuple[np.ndarray, np.ndarray]:
        """One control step: (N,) force (N) and torque (N m), saturated by the drive limits."""
        # This runs every physics substep: preallocate and fill rather than np.stack/np.clip.
        shape = (self.n_robots, 2)
        r = np.empty(shape)
        r[:, LINEAR], r[:, ANGULAR] = v_ref, omega_ref
        x = np.empty(shape)
        x[:, LINEAR], x[:, ANGULAR] = v_meas, omega_meas
        r_prev = r if self._r_prev is None else self._r_prev
        dt = self.dt_s

        if self._adaptive:
            self._estimate(x)

        theta = self._feedforward_parameters()
        e = x - r_prev
        u_nominal = theta[..., 0] * (r - r_prev) / dt + theta[..., 1] * r
        u_adaptive = u_robust = self._zeros
        if self.mode is not LowLevel.NONE:
            u_nominal = u_nominal - self.kp * e
        if self._adaptive:
            eps = e / self.speed_max
            dgain = self._neg_gain_rate * eps * eps - self.control.ll_adapt_sigma_per_s * self.gain
            self.gain = np.minimum(np.maximum(self.gain + dt * dgain, -self.control.ll_adapt_gain_max), 0.0)
            u_adaptive = self.input_max * self.gain * eps
        if self.mode is LowLevel.ADAPTIVE:
            # conditional integration: freeze where the last output saturated in the direction
            # the integral pushes (its push on u has the sign of -e)
            pushing_into_limit = (self._u_unsat_prev - self._u_prev) * e < 0
            integral = np.where(
                pushing_into_limit, self.error_integral, self.error_integral + e * dt
            )
            self.error_integral = np.minimum(np.maximum(integral, self._neg_integral_max), self._integral_max)
            s = e + self.control.ll_sliding_lambda_per_s * self.error_integral
            if self.control.ll_boundary_layer_frac > 0:
                u_robust = self._neg_eta * np.minimum(np.maximum(s / self.boundary_layer, -1.0), 1.0)
            else:
                u_robust = -self.eta * np.sign(s)
            self.sliding_surface = s
        else:
            self.sliding_surface = e.copy()

        u = u_nominal + u_adaptive + u_robust
        force, torque = _saturate(u[:, LINEAR], u[:, ANGULAR], *self._drive_limits)
        applied = np.empty(shape)
        applied[:, LINEAR], applied[:, ANGULAR] = force, torque

        self.error = e
        self.terms = {
            "nominal": u_nominal,
            "adaptive": u_adaptive,
            "robust": u_robust,
            "unsaturated": u,
        }
        self._r_prev = r
        self._u_prev = applied
        self._u_unsat_prev = u
        return force, torque
