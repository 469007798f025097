"""Tests of the low-level tracking controller (``swarm_env/lowlevel.py``, paper eqs. 12-15)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swarm_env.config import ControlConfig, LowLevel, RobotConfig, SwarmConfig
from lowlevel_harness import ReferencePlant, simulate_tracking
from swarm_env.lowlevel import (
    ANGULAR,
    LINEAR,
    Disturbance,
    PlantParameters,
    RecursiveLeastSquares,
    TrackingController,
    characteristic_input,
    draw_true_parameters,
    input_limits,
    nominal_drag,
    nominal_inertia,
    saturate_wrench,
    speed_limits,
    wheel_forces,
    wrench_from_wheels,
)

ROBOT = RobotConfig()
DT = 0.025  # the default physics substep (0.1 s / 4): the controller runs once per substep


def _concat(params: list[PlantParameters]) -> PlantParameters:
    fields = [f.name for f in dataclasses.fields(PlantParameters)]
    return PlantParameters(*(np.concatenate([getattr(p, f) for p in params]) for f in fields))


def _references(rng: np.random.Generator, n: int, seconds: float, hold: int = 4):
    """Sum-of-sines speed and turn-rate commands, zero-order held like a 10 Hz policy."""
    t = np.arange(int(round(seconds / DT))) * DT
    ph = rng.uniform(0.0, 2.0 * np.pi, size=(4, n))
    v = 0.10 + 0.06 * np.sin(2 * np.pi * 0.3 * t[:, None] + ph[0])
    v = v + 0.03 * np.sin(2 * np.pi * 0.7 * t[:, None] + ph[1])
    w = 1.5 * np.sin(2 * np.pi * 0.2 * t[:, None] + ph[2])
    w = w + 0.8 * np.sin(2 * np.pi * 0.5 * t[:, None] + ph[3])
    held = (np.arange(t.size) // hold) * hold
    return v[held], w[held]


def _scenario(seed: int, n: int, uncertainty: float, frac: float, seconds: float):
    """True parameters, a precomputed disturbance and references, all from one seed."""
    control = ControlConfig(param_uncertainty=uncertainty, disturbance_frac=frac)
    rng = np.random.default_rng(seed)
    params = draw_true_parameters(ROBOT, n, uncertainty, rng, control=control)
    dist = Disturbance.from_config(control, ROBOT, n, rng)
    v, w = _references(rng, n, seconds)
    d = np.stack([dist(k * DT) for k in range(v.shape[0])])
    return params, d, v, w


def _run(mode, params, d, v, w, **overrides):
    control = ControlConfig(low_level=mode, **overrides)
    controller = TrackingController(control, ROBOT, params.n_robots, DT)
    result = simulate_tracking(controller, ReferencePlant(params, DT), v, w, d)
    return controller, result


def _physical_regressor(v_prev, v_now, dt):
    """[a, v] over one interval: finite-difference acceleration and the interval mean speed."""
    return np.stack([(v_now - v_prev) / dt, 0.5 * (v_now + v_prev)], axis=-1)


# ----------------------------------------------------------------------------------------------
# RLS (eq. 12)
# ----------------------------------------------------------------------------------------------


def _rls_for(control: ControlConfig, n: int) -> RecursiveLeastSquares:
    return RecursiveLeastSquares(
        (n, 2),
        2,
        forgetting=float(np.exp(-DT / control.rls_memory_s)),
        initial_cov=control.rls_initial_cov,
        max_cov_trace=control.rls_max_cov_trace,
        min_excitation=control.rls_min_excitation,
        theta0=1.0,
        theta_min=control.rls_param_min_frac,
        theta_max=control.rls_param_max_frac,
    )


def _synthetic_identification(
    seed: int, n: int, steps: int, noise_frac: float, meas_noise_frac: float = 0.0
):
    """Open-loop random-step inputs on the exact plant; RLS in the controller's per-unit form.

    ``noise_frac``: white process noise (a disturbance acting on the plant); ``meas_noise_frac``:
    white noise on the recorded input only; both as fractions of the characteristic input.
    """
    control = ControlConfig()
    rng = np.random.default_rng(seed)
    params = draw_true_parameters(ROBOT, n, 0.3, rng, control=control)
    plant = ReferencePlant(params, DT)
    scale = np.stack([nominal_inertia(ROBOT), nominal_drag(control)], axis=-1)  # (ch, param)
    u_char = characteristic_input(ROBOT, control)
    rls = _rls_for(control, n)
    limits = input_limits(ROBOT)
    u = np.zeros((n, 2))
    history = np.empty((steps, n, 2, 2))
    for k in range(steps):
        if k % 8 == 0:  # a new random input level every 0.2 s: persistent excitation
            u = rng.uniform(-0.1, 0.1, size=(n, 2)) * limits
        noise = noise_frac * u_char * rng.uniform(-1.0, 1.0, size=(n, 2))  # zero-mean
        before = plant.velocity.copy()
        after = plant.step(u[:, 0], u[:, 1], noise)
        phi = _physical_regressor(before, after, DT) * scale / u_char[:, None]
        measured = u + meas_noise_frac * u_char * rng.uniform(-1.0, 1.0, size=(n, 2))
        rls.update(phi, measured / u_char)
        history[k] = rls.theta
    true = np.stack([params.inertia, params.drag], axis=-1) / scale
    return rls, true, history


def test_rls_converges_to_true_parameters_on_synthetic_data() -> None:
    rls, true, *_ = _synthetic_identification(seed=1, n=6, steps=1200, noise_frac=0.0)
    assert np.all(np.abs(true - 1.0) > 0.0)  # the truth is not the initial guess
    # Exact data: only the O(dt^2) trapezoid error of the regressor remains.
    np.testing.assert_allclose(rls.theta, true, rtol=5e-3)
    # Noise of 10 % of the characteristic input on the recorded input (equation error only):
    # unbiased.  With a 5 s forgetting memory one estimate scatters (measured <= 1.8 % here,
    # <= 3.1 % over seeds 2-4); its average over the last 30 s is within 1.1 %.
    _, true_noisy, history = _synthetic_identification(
        seed=2, n=6, steps=2400, noise_frac=0.0, meas_noise_frac=0.1
    )
    np.testing.assert_allclose(history[-1], true_noisy, rtol=5e-2)
    np.testing.assert_allclose(history[-int(30 / DT) :].mean(axis=0), true_noisy, rtol=2e-2)
    # White *process* noise also enters the finite-difference acceleration (errors in variables)
    # and biases the inertia low: measured 1.7 % at 0.06 (the white part of a 30 % Disturbance),
    # 4 % at 0.1, 27 % (angular) at 0.3.  At the level the environment produces: within 3 %.
    proc, true_proc, *_ = _synthetic_identification(seed=2, n=6, steps=2400, noise_frac=0.06)
    np.testing.assert_allclose(proc.theta, true_proc, rtol=3e-2)


def test_rls_stays_put_and_covariance_bounded_without_excitation() -> None:
    rls, true, _ = _synthetic_identification(seed=3, n=4, steps=1200, noise_frac=0.0)
    theta0, cov0 = rls.theta.copy(), rls.cov.copy()
    control = ControlConfig()

    # Parked robot: zero regressor, no update at all.
    for _ in range(4000):
        assert not rls.update(np.zeros((4, 2, 2)), np.zeros((4, 2))).any()
    np.testing.assert_array_equal(rls.theta, theta0)
    np.testing.assert_array_equal(rls.cov, cov0)

    # Cruising at constant speed: only the drag direction is excited.  The covariance in the
    # inertia direction would grow as lambda^-k; the trace clamp bounds it.
    speed = np.full((4, 2), 0.5)  # half the speed limit, per unit
    phi = np.stack([np.zeros((4, 2)), speed], axis=-1)
    y = true[..., 1] * speed  # consistent data: y = b v
    unclamped = dataclasses.replace(control, rls_max_cov_trace=1e6)  # the largest a config allows
    free = _rls_for(unclamped, 4)
    free.theta, free.cov = theta0.copy(), cov0.copy()
    for _ in range(8000):  # 200 s
        rls.update(phi, y)
        free.update(phi, y)
    trace = np.trace(rls.cov, axis1=-2, axis2=-1)
    assert trace.max() <= control.rls_max_cov_trace * (1 + 1e-12)
    assert np.trace(free.cov, axis1=-2, axis2=-1).min() > 1e5  # what the clamp (10) prevents
    np.testing.assert_allclose(rls.theta, true, rtol=5e-3)  # estimates did not drift
    assert np.all(np.linalg.eigvalsh(rls.cov) > 0)  # still positive definite


def test_rls_projection_keeps_estimates_in_box() -> None:
    control = ControlConfig()
    rls = _rls_for(control, 1)
    phi = np.ones((1, 2, 2))
    for _ in range(200):
        rls.update(phi, np.full((1, 2), 100.0))  # data that would need theta = 50
    assert np.all(rls.theta == control.rls_param_max_frac)


def test_controller_rls_identifies_plant_in_closed_loop() -> None:
    params, d, v, w = _scenario(seed=4, n=6, uncertainty=0.2, frac=0.0, seconds=30.0)
    controller, _ = _run(LowLevel.ADAPTIVE, params, d, v, w)
    true = np.stack([params.inertia, params.drag], axis=-1)
    np.testing.assert_allclose(controller.theta_hat, true, rtol=1e-2)
    nominal, _ = _run(LowLevel.NOMINAL, params, d, v, w)
    np.testing.assert_array_equal(
        nominal.theta_hat[0], np.stack([nominal_inertia(ROBOT), nominal_drag(ControlConfig())], -1)
    )


@pytest.mark.parametrize("decimation", [1, 4])
def test_controller_rls_identifies_plant_in_closed_loop_per_window(decimation: int) -> None:
    # One update per window of 4 calls (the env's rls_rate="control") on the same data: the
    # window's trapezoid regression is exact to O(dt^2) too (measured <= 0.3 %).
    params, d, v, w = _scenario(seed=5, n=6, uncertainty=0.2, frac=0.0, seconds=30.0)
    control = ControlConfig(low_level=LowLevel.ADAPTIVE)
    controller = TrackingController(control, ROBOT, params.n_robots, DT, rls_decimation=decimation)
    simulate_tracking(controller, ReferencePlant(params, DT), v, w, d)
    assert controller.rls.n_updates.min() > 0.5 * len(v) / decimation  # it did update per window
    true = np.stack([params.inertia, params.drag], axis=-1)
    np.testing.assert_allclose(controller.theta_hat, true, rtol=1e-2)


def _inertia_ratio_on_smooth_motion(seed: int, decimation: int) -> float:
    """Mean estimated / true inertia after 40 s at constant (v, omega) under a 30 % Disturbance."""
    control = ControlConfig(low_level=LowLevel.ADAPTIVE, param_uncertainty=0.2, disturbance_frac=0.3)
    rng = np.random.default_rng(seed)
    params = draw_true_parameters(ROBOT, 6, 0.2, rng, control=control)
    disturbance = Disturbance.from_config(control, ROBOT, 6, rng)  # fresh noise every call
    steps = int(round(40.0 / DT))
    controller = TrackingController(control, ROBOT, 6, DT, rls_decimation=decimation)
    simulate_tracking(controller, ReferencePlant(params, DT), np.full(steps, 0.1), np.full(steps, 0.2), disturbance)
    return float(np.mean(controller.theta_hat[..., 0] / params.inertia))


def test_windowed_rls_is_not_pulled_down_by_white_process_noise() -> None:
    # On smooth motion the true acceleration is tiny, so the disturbance's white part dominates
    # the finite-difference acceleration and biases one-sample-per-call RLS low (errors in
    # variables; measured 0.51-0.56 of the truth over seeds 3-12).  A window of 4 calls averages
    # 4 noise samples per regression sample: measured 1.01-1.10 on the same seeds.
    for seed in (3, 4, 5, 6):
        assert _inertia_ratio_on_smooth_motion(seed, decimation=1) < 0.7
        assert 0.9 < _inertia_ratio_on_smooth_motion(seed, decimation=4) < 1.2


def test_rls_decimation_must_be_a_positive_integer() -> None:
    for bad in (0, -4, 2.0, True):
        with pytest.raises(ValueError, match="rls_decimation"):
            TrackingController(ControlConfig(), ROBOT, 2, DT, rls_decimation=bad)


def test_rls_learns_from_the_saturated_input_actually_applied() -> None:
    # Full-range square waves: every reversal saturates the drive (wheels at their limit).
    steps = int(round(30.0 / DT))
    square = np.sign(np.sin(2 * np.pi * 0.5 * np.arange(steps) * DT))
    params = draw_true_parameters(ROBOT, 6, 0.2, np.random.default_rng(32))
    v, w = ROBOT.max_speed_mps * square, ROBOT.max_turn_rate_radps * square
    controller, result = _run(LowLevel.ADAPTIVE, params, None, v, w)
    left, right = wheel_forces(result.wrench[..., 0], result.wrench[..., 1], ROBOT)
    wheel = np.maximum(np.abs(left), np.abs(right))
    assert np.mean(wheel >= ROBOT.max_drive_force_n / 2 * (1 - 1e-9)) > 0.02  # saturates often
    true = np.stack([params.inertia, params.drag], axis=-1)
    np.testing.assert_allclose(controller.theta_hat, true, rtol=1e-2)  # measured <= 0.2 %


# ----------------------------------------------------------------------------------------------
# Lyapunov adaptive gain (eq. 13)
# ----------------------------------------------------------------------------------------------


def test_lyapunov_solution_satisfies_equation() -> None:
    controller = TrackingController(ControlConfig(), ROBOT, 1, DT)
    a, p = controller.lyapunov_a, controller.lyapunov_p
    np.testing.assert_allclose(2 * a * p, -1.0)  # A^T P + P A = -Q with Q = 1
    assert np.all(a < 0) and np.all(p > 0)


def _steady_run(mode, seconds, seed=5, n=4, **overrides):
    params, _, _, _ = _scenario(seed=seed, n=n, uncertainty=0.2, frac=0.3, seconds=DT)
    control = ControlConfig(param_uncertainty=0.2, disturbance_frac=0.3)
    dist = Disturbance.from_config(control, ROBOT, n, np.random.default_rng(seed + 100))
    steps = int(round(seconds / DT))
    return _run(mode, params, dist, np.full(steps, 0.12), np.full(steps, 1.0), **overrides)


def test_adaptive_gain_bounded_under_persistent_disturbance() -> None:
    # NOMINAL_ADAPTIVE has no integral action, so the constant bias keeps an error alive for
    # the whole 300 s run: the gain law is driven all the time.
    k_max = ControlConfig().ll_adapt_gain_max
    controller, result = _steady_run(LowLevel.NOMINAL_ADAPTIVE, seconds=300.0)
    gain = result.gain
    assert np.all(np.isfinite(result.velocity))
    assert np.all((gain <= 0.0) & (gain >= -k_max))
    window = int(50 / DT)
    last, before = gain[-window:], gain[-2 * window : -window]
    assert last.min() > -0.5 * k_max  # settled strictly inside the box
    assert np.ptp(last, axis=0).max() < 0.25 * k_max  # breathes with the sinusoid, no more
    # no drift: the last 50 s average as the 50 s before (measured difference < 0.002 k_max)
    assert np.abs(last.mean(axis=0) - before.mean(axis=0)).max() < 0.02 * k_max
    # Without sigma-modification the same run drives the gain onto the projection bound:
    # sigma is what keeps it bounded, the projection is the backstop.
    _, no_sigma = _steady_run(LowLevel.NOMINAL_ADAPTIVE, seconds=300.0, ll_adapt_sigma_per_s=0.0)
    np.testing.assert_allclose(no_sigma.gain[-1], -k_max)
    # Full adaptive law: the sliding integral removes the bias; gain and integral stay bounded.
    adaptive, full = _steady_run(LowLevel.ADAPTIVE, seconds=300.0)
    assert np.all((full.gain <= 0.0) & (full.gain >= -k_max))
    assert np.abs(full.gain[-1]).max() < 0.1 * k_max
    lam = ControlConfig().ll_sliding_lambda_per_s
    assert np.all(np.abs(lam * adaptive.error_integral) <= adaptive.boundary_layer + 1e-12)


def test_sliding_integral_removes_constant_bias() -> None:
    n = 6
    params = draw_true_parameters(ROBOT, n, 0.2, np.random.default_rng(30))
    amplitude = 0.3 * characteristic_input(ROBOT, ControlConfig())
    bias = Disturbance(
        n, amplitude, np.random.default_rng(31), bias_share=1.0, sine_share=0.0, noise_share=0.0
    )
    steps = int(round(20.0 / DT))
    d = np.broadcast_to(bias(0.0), (steps, n, 2))
    v, w = np.full(steps, 0.12), np.full(steps, 1.0)
    steady = {}
    for mode in LowLevel:
        _, result = _run(mode, params, d, v, w)
        steady[mode] = np.abs(result.error[-int(5 / DT) :].mean(axis=0)).max(axis=0)
    # Integral action: the steady error vanishes (measured 2e-7 m/s, 3e-5 rad/s versus
    # 9e-3 m/s, 0.29 rad/s with P feedback only).
    assert np.all(steady[LowLevel.ADAPTIVE] < 1e-3 * steady[LowLevel.NOMINAL])
    # Without it the turn-rate error stays (measured 0.09 rad/s; at constant speed the RLS drag
    # estimate absorbs the force bias, so the speed error nearly vanishes there too).
    assert steady[LowLevel.NOMINAL_ADAPTIVE][ANGULAR] > 0.1 * steady[LowLevel.NOMINAL][ANGULAR]


def test_integral_anti_windup_when_blocked() -> None:
    # A robot held still (against a wall) for 5 s while told to go full speed, then released.
    n = 4
    params = draw_true_parameters(ROBOT, n, 0.2, np.random.default_rng(33))
    controller = TrackingController(ControlConfig(low_level="adaptive"), ROBOT, n, DT)
    v_ref, w_ref = 0.5 * ROBOT.max_speed_mps, 0.5 * ROBOT.max_turn_rate_radps
    for _ in range(int(5 / DT)):
        controller(v_ref, w_ref, 0.0, 0.0)
    lam = ControlConfig().ll_sliding_lambda_per_s
    assert np.all(np.abs(lam * controller.error_integral) <= controller.boundary_layer + 1e-12)
    steps = int(round(3.0 / DT))
    result = simulate_tracking(
        controller, ReferencePlant(params, DT), np.full(steps, v_ref), np.full(steps, w_ref)
    )
    over = (result.velocity - [v_ref, w_ref]) / speed_limits(ROBOT)  # per unit of the limits
    # The stored integral is at most one boundary layer: measured overshoot 0.16 / 0.14 of the
    # speed limits, above +5 % for 0.45 s.  Unclamped it stays above +5 % for the whole 3 s.
    assert np.all(over.max(axis=0) < 0.3), over.max(axis=0)
    assert np.all((over > 0.05).sum(axis=0) * DT < 1.0)
    settled = np.abs(result.velocity[-1] - [v_ref, w_ref]) / speed_limits(ROBOT)
    assert np.all(settled < 1e-2)  # and it settles


def test_anti_windup_freezes_the_integral_only_while_the_input_saturates_in_its_push_direction() -> None:
    # Linear channel of four robots, 10 calls (the integral clamp, 0.012 m, is never reached):
    #   0: held still, told full speed ahead: force saturates upwards, e < 0: frozen after call 1
    #   1: held still, told full reverse: saturates downwards, e > 0: frozen after call 1
    #   2: unsaturated, e = -0.01 m/s every call: integrates e dt every call
    #   3: saturated upwards by a reference step (call 2) while faster than the reference (e > 0
    #      from call 3): the integral pushes the input down, out of saturation, so it integrates
    weak = dataclasses.replace(ROBOT, max_drive_force_n=1.0)  # full speed from rest needs 1.6 N
    controller = TrackingController(ControlConfig(low_level="adaptive"), weak, 4, DT)
    v_max = weak.max_speed_mps
    integrals = []
    for k in range(10):
        v_ref = np.array([v_max, -v_max, 0.05, 0.0 if k == 0 else v_max])
        v_meas = np.array([0.0, 0.0, 0.04, 0.0 if k < 2 else 0.3])
        force, _ = controller(v_ref, 0.0, v_meas, 0.0)
        saturated = controller.terms["unsaturated"][:, LINEAR] - force
        if k == 1:
            assert saturated[0] > 0.1 and saturated[1] < -0.1 and saturated[3] > 0.1 and abs(saturated[2]) < 1e-12
        integrals.append(controller.error_integral[:, LINEAR].copy())
    integrals = np.array(integrals)
    np.testing.assert_allclose(integrals[:, 0], -v_max * DT, rtol=1e-12)  # one call's worth, then frozen
    np.testing.assert_allclose(integrals[:, 1], v_max * DT, rtol=1e-12)
    np.testing.assert_allclose(integrals[:, 2], -0.01 * DT * np.arange(1, 11), rtol=1e-9)
    np.testing.assert_allclose(integrals[:3, 3], [0.0, 0.0, 0.1 * DT], atol=1e-15)
    assert np.all(np.abs(integrals[:, :3]) < controller._integral_max[LINEAR])  # the clamp played no part


# ----------------------------------------------------------------------------------------------
# Tracking: adaptive versus nominal under mismatch and disturbance
# ----------------------------------------------------------------------------------------------


SEEDS = (11, 12, 13, 14, 15)
PER_SEED = 6


@pytest.fixture(scope="module")
def tracking_rms() -> dict[LowLevel, np.ndarray]:
    """RMS error per seed and channel, (seeds, 2), for every mode, after a 5 s start-up.

    20 % parameter mismatch and 30 % disturbance (the paper's figures).  All seeds run as one
    vectorised batch (robots of different seeds never interact), which
    ``test_vectorised_equals_single_robot_runs`` shows is the same as separate runs.
    """
    parts = [_scenario(s, PER_SEED, uncertainty=0.2, frac=0.3, seconds=40.0) for s in SEEDS]
    params = _concat([p[0] for p in parts])
    d = np.concatenate([p[1] for p in parts], axis=1)
    v = np.concatenate([p[2] for p in parts], axis=1)
    w = np.concatenate([p[3] for p in parts], axis=1)
    out = {}
    for mode in LowLevel:
        _, result = _run(mode, params, d, v, w)
        rms = result.rms_error(start_s=5.0)  # (robots, 2)
        out[mode] = rms.reshape(len(SEEDS), PER_SEED, 2).mean(axis=1)
    return out


def test_adaptive_tracks_better_than_nominal(tracking_rms) -> None:
    nominal = tracking_rms[LowLevel.NOMINAL]
    ratio_full = (tracking_rms[LowLevel.ADAPTIVE] / nominal).mean(axis=0)
    ratio_partial = (tracking_rms[LowLevel.NOMINAL_ADAPTIVE] / nominal).mean(axis=0)
    # Measured (5 seeds x 6 robots): full adaptive about 0.17 (speed) and 0.20 (turn rate), the
    # worst seed below 0.23.  Requiring < 0.5 ("at least halves the error") leaves a factor 2.5
    # for other seeds and numerics, yet fails if any of the three terms stops working (without the
    # sliding integral the ratio is about 0.55 / 0.77, see below).
    assert np.all(ratio_full < 0.5), ratio_full
    # RLS feedforward + adaptive gain alone, no integral action: about 0.55 / 0.77.
    assert np.all(ratio_partial < 0.9), ratio_partial
    assert np.all(ratio_full < ratio_partial)
    # Feedback at all beats pure feedforward by far.
    assert np.all(nominal < 0.5 * tracking_rms[LowLevel.NONE])


def test_adaptive_tracking_error_within_five_percent(tracking_rms) -> None:
    # The paper: tracking errors within 5 % under 20 % uncertainty and 30 % disturbance.  Relative
    # to the speed limits (0.2 m/s, 3.6 rad/s), the full adaptive law is well inside.
    speed_max = np.array([ROBOT.max_speed_mps, ROBOT.max_turn_rate_radps])
    assert np.all(tracking_rms[LowLevel.ADAPTIVE] / speed_max < 0.05)


# ----------------------------------------------------------------------------------------------
# Sliding mode (eq. 15): boundary layer versus pure sign
# ----------------------------------------------------------------------------------------------


def test_boundary_layer_bounds_input_steps_where_sign_chatters() -> None:
    smooth, res_smooth = _steady_run(LowLevel.ADAPTIVE, seconds=20.0)
    sign, res_sign = _steady_run(LowLevel.ADAPTIVE, seconds=20.0, ll_boundary_layer_frac=0.0)
    tail = int(10 / DT)  # steady state: the last 10 s
    step_smooth = np.abs(np.diff(res_smooth.wrench[-tail:], axis=0)).max(axis=(0, 1))
    step_sign = np.abs(np.diff(res_sign.wrench[-tail:], axis=0)).max(axis=(0, 1))
    eta = smooth.eta
    # Measured: boundary layer about 0.04 eta (force) and 0.10 eta (torque); sign about 3.1 eta.
    assert np.all(step_smooth < 0.25 * eta), step_smooth / eta
    assert np.all(step_sign > 1.5 * eta), step_sign / eta
    # The sign version switches u_robust from one extreme to the other again and again.
    flips = np.abs(np.diff(np.sign(res_sign.wrench[-tail:]), axis=0)) > 0
    assert np.all(flips.mean(axis=(0, 1)) > 0.1)
    # and chattering also costs tracking accuracy
    assert np.all(res_smooth.rms_error(10.0).mean(0) < res_sign.rms_error(10.0).mean(0))


# ----------------------------------------------------------------------------------------------
# Signs, saturation, wheels
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("too_fast", [True, False])
def test_every_feedback_term_pushes_error_towards_zero(too_fast: bool) -> None:
    controller = TrackingController(ControlConfig(low_level="adaptive"), ROBOT, 3, DT)
    v_ref, w_ref = np.array([0.1, 0.0, -0.1]), np.array([1.0, 0.0, -1.0])
    offset = 0.02 if too_fast else -0.02
    controller(v_ref, w_ref, v_ref, w_ref)  # settle the reference history
    for _ in range(3):
        controller(v_ref, w_ref, v_ref + offset, w_ref + 10 * offset)
    e = controller.error
    assert np.all(np.sign(e) == np.sign(offset))
    for name in ("adaptive", "robust"):
        assert np.all(controller.terms[name] * e <= 0), name
        assert np.any(controller.terms[name] * e < 0), name
    feedback = controller.terms["nominal"] - controller.theta_hat[..., 1] * np.stack(
        [v_ref, w_ref], -1
    )  # reference constant: nominal minus drag feedforward = -k_p e
    assert np.all(feedback * e < 0)
    assert np.all(controller.sliding_surface * e > 0)


def test_none_mode_is_pure_feedforward() -> None:
    controller = TrackingController(ControlConfig(low_level="none"), ROBOT, 2, DT)
    controller(0.1, 1.0, 0.0, 0.0)
    force, torque = controller(np.array([0.15, 0.15]), 1.0, np.array([0.0, 0.3]), 0.0)
    # identical commands, different measurements -> identical output: no feedback at all
    assert force[0] == force[1]
    m, b = ROBOT.mass_kg, ControlConfig().ll_drag_linear_nspm
    np.testing.assert_allclose(force, m * 0.05 / DT + b * 0.15)
    np.testing.assert_allclose(torque, ControlConfig().ll_drag_angular_nmsprad * 1.0)


finite = st.floats(-1e3, 1e3, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(force=finite, torque=finite)
def test_saturate_wrench_respects_body_and_wheel_limits(force: float, torque: float) -> None:
    f, t = saturate_wrench(np.array([force]), np.array([torque]), ROBOT)
    tol = 1e-12
    assert abs(f[0]) <= ROBOT.max_drive_force_n + tol
    assert abs(t[0]) <= ROBOT.max_drive_torque_nm + tol
    left, right = wheel_forces(f, t, ROBOT)
    assert max(abs(left[0]), abs(right[0])) <= ROBOT.max_drive_force_n / 2 + tol
    f2, t2 = saturate_wrench(f, t, ROBOT)  # idempotent
    np.testing.assert_array_equal([f2, t2], [f, t])
    # torque has priority: it is only cut by its own limit
    assert t[0] == np.clip(torque, -ROBOT.max_drive_torque_nm, ROBOT.max_drive_torque_nm)


def test_wheel_mapping_round_trip() -> None:
    rng = np.random.default_rng(0)
    force, torque = rng.normal(size=50), rng.normal(size=50) * 0.05
    left, right = wheel_forces(force, torque, ROBOT)
    np.testing.assert_allclose(left + right, force)
    np.testing.assert_allclose((right - left) * ROBOT.axle_length_m / 2, torque)
    np.testing.assert_allclose(np.stack(wrench_from_wheels(left, right, ROBOT)), [force, torque])


@pytest.mark.parametrize("mode", list(LowLevel))
def test_controller_outputs_respect_saturation(mode: LowLevel) -> None:
    rng = np.random.default_rng(7)
    n = 50
    controller = TrackingController(ControlConfig(low_level=mode), ROBOT, n, DT)
    for _ in range(200):  # wild commands and measurements, far beyond the limits
        force, torque = controller(*(rng.normal(scale=20.0, size=(4, n))))
        assert np.all(np.abs(force) <= ROBOT.max_drive_force_n + 1e-12)
        assert np.all(np.abs(torque) <= ROBOT.max_drive_torque_nm + 1e-12)
        left, right = wheel_forces(force, torque, ROBOT)
        assert np.all(np.maximum(abs(left), abs(right)) <= ROBOT.max_drive_force_n / 2 + 1e-12)
        assert np.all(np.isfinite(controller.theta_hat)) and np.all(np.isfinite(controller.gain))
    # and the limits are reached: the test would notice a controller that never saturates
    assert np.any(np.abs(torque) >= ROBOT.max_drive_torque_nm * (1 - 1e-12))
    assert np.any(np.maximum(abs(left), abs(right)) >= ROBOT.max_drive_force_n / 2 * (1 - 1e-12))


# ----------------------------------------------------------------------------------------------
# Determinism and vectorisation
# ----------------------------------------------------------------------------------------------


def _seeded_run(seed: int):
    control = ControlConfig(low_level="adaptive", param_uncertainty=0.2, disturbance_frac=0.3)
    rng = np.random.default_rng(seed)
    params = draw_true_parameters(ROBOT, 5, 0.2, rng, control=control)
    dist = Disturbance.from_config(control, ROBOT, 5, rng)
    v, w = _references(rng, 5, seconds=5.0)
    controller = TrackingController(control, ROBOT, 5, DT)
    return simulate_tracking(controller, ReferencePlant(params, DT), v, w, dist)


def test_same_seed_gives_identical_results() -> None:
    a, b, c = _seeded_run(21), _seeded_run(21), _seeded_run(22)
    for name in ("velocity", "wrench", "disturbance", "gain", "theta_hat"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert not np.array_equal(a.velocity, c.velocity)


def test_reset_restores_initial_behaviour() -> None:
    params, d, v, w = _scenario(seed=8, n=3, uncertainty=0.2, frac=0.3, seconds=3.0)
    controller, first = _run(LowLevel.ADAPTIVE, params, d, v, w)
    controller.reset()
    second = simulate_tracking(controller, ReferencePlant(params, DT), v, w, d)
    np.testing.assert_array_equal(first.wrench, second.wrench)


@pytest.mark.parametrize("mode", list(LowLevel))
def test_vectorised_equals_single_robot_runs(mode: LowLevel) -> None:
    n = 5
    params, d, v, w = _scenario(seed=9, n=n, uncertainty=0.2, frac=0.3, seconds=5.0)
    _, batch = _run(mode, params, d, v, w)
    for i in range(n):
        _, single = _run(mode, params.subset(i), d[:, i : i + 1], v[:, i : i + 1], w[:, i : i + 1])
        np.testing.assert_array_equal(single.velocity[:, 0], batch.velocity[:, i])
        np.testing.assert_array_equal(single.wrench[:, 0], batch.wrench[:, i])
        np.testing.assert_array_equal(single.theta_hat[:, 0], batch.theta_hat[:, i])


# ----------------------------------------------------------------------------------------------
# Plant, parameter draws, disturbances, configuration
# ----------------------------------------------------------------------------------------------


def test_reference_plant_is_exact_first_order_response() -> None:
    params = PlantParameters.nominal(ROBOT, ControlConfig(), 1)
    plant = ReferencePlant(params, DT)
    force, torque = 0.3, 0.004
    for _ in range(40):
        plant.step(force, torque)
    t = 40 * DT
    m, b = params.mass_kg[0], params.linear_drag_nspm[0]
    i, bw = params.moment_kgm2[0], params.angular_drag_nmsprad[0]
    np.testing.assert_allclose(plant.v, force / b * (1 - np.exp(-b * t / m)), rtol=1e-12)
    np.testing.assert_allclose(plant.omega, torque / bw * (1 - np.exp(-bw * t / i)), rtol=1e-12)


def test_draw_true_parameters_bounds_and_seed() -> None:
    control = ControlConfig()
    a = draw_true_parameters(ROBOT, 1000, 0.2, np.random.default_rng(1), control=control)
    b = draw_true_parameters(ROBOT, 1000, 0.2, np.random.default_rng(1), control=control)
    np.testing.assert_array_equal(a.inertia, b.inertia)
    nominal = PlantParameters.nominal(ROBOT, control, 1000)
    for got, nom in ((a.inertia, nominal.inertia), (a.drag, nominal.drag)):
        ratio = got / nom
        assert ratio.min() >= 0.8 and ratio.max() <= 1.2
        assert ratio.min() < 0.82 and ratio.max() > 1.18  # the whole range is used
    zero = draw_true_parameters(ROBOT, 3, 0.0, np.random.default_rng(1), control=control)
    np.testing.assert_array_equal(zero.inertia, nominal.inertia[:3])
    full = draw_true_parameters(ROBOT, 1000, 1.0, np.random.default_rng(1), control=control)
    assert full.mass_kg.min() >= 0.1 * ROBOT.mass_kg  # no massless robots at u = 1
    with pytest.raises(ValueError):
        draw_true_parameters(ROBOT, 3, 1.5, np.random.default_rng(1))


def test_disturbance_bounded_seeded_and_varying() -> None:
    control = ControlConfig(disturbance_frac=0.3)
    amplitude = 0.3 * characteristic_input(ROBOT, control)
    dist = Disturbance.from_config(control, ROBOT, 20, np.random.default_rng(4))
    again = Disturbance.from_config(control, ROBOT, 20, np.random.default_rng(4))
    samples = np.stack([dist(k * DT) for k in range(2000)])
    np.testing.assert_array_equal(samples, np.stack([again(k * DT) for k in range(2000)]))
    assert np.all(np.abs(samples) <= amplitude + 1e-15)
    assert np.abs(samples).max(axis=(0, 1)).min() > 0.5 * amplitude.min()
    assert np.all(samples.std(axis=0) > 0)  # not constant in time
    zero = Disturbance.from_config(ControlConfig(), ROBOT, 3, np.random.default_rng(4))
    assert np.all(zero(1.0) == 0.0)


@pytest.mark.parametrize(
    "field, value",
    [
        ("ll_bandwidth_radps", 0.0),
        ("ll_drag_linear_nspm", -1.0),
        ("ll_adapt_rate_per_s", -1.0),
        ("ll_boundary_layer_frac", float("nan")),
        ("rls_memory_s", 0.0),
        ("rls_param_min_frac", 1.5),
        ("rls_param_max_frac", 0.9),
        ("rls_max_cov_trace", 1.0),
    ],
)
def test_control_config_rejects_invalid_values(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=field):
        ControlConfig(**{field: value})


def test_control_fields_are_flat_overridable() -> None:
    cfg = SwarmConfig().with_overrides(ll_bandwidth_radps=8.0, rls_memory_s=2.0)
    assert cfg.control.ll_bandwidth_radps == 8.0 and cfg.control.rls_memory_s == 2.0
    assert SwarmConfig.from_dict(cfg.to_dict()) == cfg


def test_too_long_control_period_is_rejected() -> None:
    with pytest.raises(ValueError, match="substep"):
        TrackingController(ControlConfig(low_level="adaptive"), ROBOT, 4, 0.1)
    TrackingController(ControlConfig(low_level="none"), ROBOT, 4, 0.1)  # no feedback: fine


def test_channel_indices() -> None:
    assert (LINEAR, ANGULAR) == (0, 1)
    np.testing.assert_allclose(
        characteristic_input(ROBOT, ControlConfig()),
        [0.5 * ROBOT.max_speed_mps, 0.002 * ROBOT.max_turn_rate_radps],
    )
