"""The CBF filter's opt-in passing rules (issue 31, docs/safety.md "The settle2 preset"): the speed
weight of the QP's cost (``cbf_speed_weight``) and the margin that shrinks near the own slot
(``cbf_slot_relax_m``); their validation, and the old presets keeping their values."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import swarm_env
from swarm_env.config import CBF_PRESETS, SafetyConfig
from swarm_env.observation import obs_layout
from swarm_env.safety import barrier_constraints, cbf_filter, least_violation, pair_safe_distance_m, slot_margin_scale

quadprog = pytest.importorskip("quadprog")

CONFIG = swarm_env.make_config("four_nodes_10")
LAYOUT = obs_layout(CONFIG)
ROBOT = CONFIG.robot
SETTLE = SafetyConfig(cbf_preset="settle")
BOX_G = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])


def _observations(range_m: np.ndarray, bearing_rad: np.ndarray, valid: np.ndarray, slot_xy: np.ndarray | None = None,
                  beacon_valid: np.ndarray | None = None) -> np.ndarray:
    """(B, size) observations with the given neighbour fields (B, K), slot vector (B, 2) m and beacon flag (B,)."""
    obs = np.zeros((range_m.shape[0], LAYOUT.size), dtype=np.float32)
    for name, value in (("nbr_range_m", range_m), ("nbr_bearing_sin", np.sin(bearing_rad) * valid),
                        ("nbr_bearing_cos", np.cos(bearing_rad) * valid), ("nbr_valid", valid)):
        obs[:, LAYOUT.slices[name]] = value
    if slot_xy is not None:
        obs[:, LAYOUT.slices["slot_body_x_m"]] = slot_xy[:, :1]
        obs[:, LAYOUT.slices["slot_body_y_m"]] = slot_xy[:, 1:]
    if beacon_valid is not None:
        obs[:, LAYOUT.slices["beacon_valid"]] = beacon_valid[:, None]
    return obs


def _random_scenes(seed: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    k = LAYOUT.n_neighbours
    valid = (rng.uniform(size=(n, k)) < 0.6).astype(np.float64)
    obs = _observations(rng.uniform(0.09, 0.45, (n, k)), rng.uniform(-np.pi, np.pi, (n, k)), valid,
                        rng.uniform(-0.4, 0.4, (n, 2)), (rng.uniform(size=n) < 0.8).astype(np.float64))
    return obs, rng.uniform(-1, 1, (n, 2))


def _constraints(obs: np.ndarray, params: SafetyConfig) -> tuple[np.ndarray, np.ndarray]:
    """The barrier rows of ``obs`` under ``params`` built from the public pieces (a second path to the filter's)."""
    scale = None
    if params.cbf_slot_relax_m > 0:
        distance = np.hypot(LAYOUT.get(obs, "slot_body_x_m"), LAYOUT.get(obs, "slot_body_y_m")).astype(np.float64)
        scale = slot_margin_scale(distance, LAYOUT.get(obs, "beacon_valid"), params.cbf_slot_relax_m)
    return barrier_constraints(LAYOUT.get(obs, "nbr_range_m").astype(np.float64), LAYOUT.get(obs, "nbr_bearing_sin").astype(np.float64),
                               LAYOUT.get(obs, "nbr_bearing_cos").astype(np.float64), LAYOUT.get(obs, "nbr_valid"), params, ROBOT,
                               safe_distance_m=pair_safe_distance_m(params, ROBOT.radius_m, ROBOT.radius_m, scale))


@pytest.mark.parametrize("weight", [4.0, 16.0, 0.25])
def test_weighted_qp_matches_quadprog_and_keeps_every_barrier(weight: float) -> None:
    # no deadlock turn: the filter's output is then the weighted QP's optimum itself
    params = dataclasses.replace(SETTLE, cbf_preset="", cbf_deadlock_turn=0.0, cbf_speed_weight=weight, cbf_slot_relax_m=0.15)
    obs, actions = _random_scenes(7, 600)
    out = cbf_filter(LAYOUT, obs, actions, params, ROBOT, CONFIG.sensors)
    g, h = _constraints(obs, params)
    cost = np.diag([weight, 1.0])
    compared = relaxed_checked = 0
    for i in range(len(actions)):  # the reference solver, one instance at a time (a test, not the hot path)
        if out.relaxed[i]:
            # the least-violating barriers hold (with the least common slack)
            sigma = least_violation(g[i : i + 1], h[i : i + 1])[0]
            assert (g[i] @ out.actions[i].astype(np.float64) <= h[i] + sigma + 1e-5).all()
            relaxed_checked += 1
            continue
        g_all, h_all = np.vstack([g[i], BOX_G]), np.concatenate([h[i], np.ones(4)])
        reference = quadprog.solve_qp(cost, cost @ actions[i], -g_all.T, -h_all)[0]
        np.testing.assert_allclose(out.actions[i], reference, atol=1e-6)
        assert (g_all @ out.actions[i].astype(np.float64) <= h_all + 1e-6).all()
        compared += 1
    changed = (out.correction > 1e-6).sum()
    assert compared > 400 and changed > 100 and relaxed_checked > 0, (compared, changed, relaxed_checked)


def test_speed_weight_trades_braking_for_turning_in_closed_form() -> None:
    # one neighbour ahead-left: the constraint G a <= g; the weighted projection moves along W^-1 G
    params = dataclasses.replace(SETTLE, cbf_preset="", cbf_deadlock_turn=0.0)
    obs = _observations(np.array([[0.2] + [0.0] * (LAYOUT.n_neighbours - 1)]), np.array([[0.6] + [0.0] * (LAYOUT.n_neighbours - 1)]),
                        np.array([[1.0] + [0.0] * (LAYOUT.n_neighbours - 1)]))
    command = np.array([[1.0, 0.0]])
    g, h = _constraints(obs, params)
    row, bound = g[0, 0], h[0, 0]
    excess = row @ command[0] - bound
    assert excess > 0
    braking = []
    for weight in (1.0, 4.0, 16.0):
        out = cbf_filter(LAYOUT, obs, command, dataclasses.replace(params, cbf_speed_weight=weight), ROBOT, CONFIG.sensors).actions[0]
        inverse = np.array([1.0 / weight, 1.0])
        expected = command[0] - excess * inverse * row / (row @ (inverse * row))
        np.testing.assert_allclose(out, expected, rtol=1e-5, atol=1e-6)
        braking.append(1.0 - out[0])
    assert braking[0] > braking[1] > braking[2] > 0  # a heavier weight brakes less, turns more


def test_slot_margin_scale_is_monotone_and_bounded() -> None:
    distance = np.linspace(0.0, 0.5, 101)
    scale = slot_margin_scale(distance, np.ones_like(distance), 0.15)
    assert scale[0] == 0.0 and (np.diff(scale) >= 0).all() and scale.max() == 1.0
    np.testing.assert_allclose(scale[distance <= 0.15], distance[distance <= 0.15] / 0.15)
    assert (scale[distance >= 0.15] == 1.0).all()
    # no beacon reading: the slot vector reads 0, which is not "at the slot": the full margin
    assert (slot_margin_scale(distance, np.zeros_like(distance), 0.15) == 1.0).all()


def test_slot_relaxed_barrier_in_closed_form_and_shrinking_with_the_slot_error() -> None:
    params = dataclasses.replace(SETTLE, cbf_preset="", cbf_deadlock_turn=0.0, cbf_slot_relax_m=0.15)
    k = LAYOUT.n_neighbours
    errors = np.array([0.0, 0.03, 0.075, 0.15, 0.3])
    n = len(errors)
    # a neighbour straight ahead at 0.2 m, full speed toward it; the slot straight to the left at each error
    obs = _observations(np.tile([0.2] + [0.0] * (k - 1), (n, 1)), np.zeros((n, k)), np.tile([1.0] + [0.0] * (k - 1), (n, 1)),
                        np.stack([np.zeros(n), errors], axis=1), np.ones(n))
    out = cbf_filter(LAYOUT, obs, np.tile([1.0, 0.0], (n, 1)), params, ROBOT, CONFIG.sensors).actions[:, 0].astype(np.float64)
    look = params.cbf_lookahead_m
    q = 0.2 - look
    radius = 2 * ROBOT.radius_m + params.cbf_radius_margin_m * np.minimum(errors / 0.15, 1.0)
    expected = params.cbf_share * params.cbf_gamma_per_s * (q**2 - radius**2) / (2 * q * ROBOT.max_speed_mps)
    np.testing.assert_allclose(out, np.minimum(expected, 1.0), rtol=1e-5)
    assert (np.diff(out) <= 0).all() and out[0] > out[-1]  # nearer the slot, a nearer barrier: more speed allowed
    # off (0): every row keeps the full margin, exactly settle's filter
    plain = cbf_filter(LAYOUT, obs, np.tile([1.0, 0.0], (n, 1)), dataclasses.replace(params, cbf_slot_relax_m=0.0), ROBOT, CONFIG.sensors)
    np.testing.assert_allclose(plain.actions[:, 0], expected[-1], rtol=1e-5)


@pytest.mark.parametrize("field, value, message", [
    ("cbf_speed_weight", 0.0, "positive"), ("cbf_speed_weight", -2.0, "positive"), ("cbf_speed_weight", math.nan, "finite"),
    ("cbf_slot_relax_m", -0.1, ""), ("cbf_slot_relax_m", math.inf, "finite"),
])
def test_bad_values_name_the_field(field: str, value: float, message: str) -> None:
    with pytest.raises(ValueError, match=f"{field}.*{message}"):
        SafetyConfig(**{field: value})
    with pytest.raises(ValueError, match=field):
        swarm_env.make_config("four_nodes_10", **{field: value})


def test_slot_relax_needs_the_pair_radii_barrier() -> None:
    with pytest.raises(ValueError, match="cbf_slot_relax_m.*needs cbf_pair_radii=true"):
        SafetyConfig(cbf_slot_relax_m=0.1)
    assert SafetyConfig(cbf_slot_relax_m=0.1, cbf_pair_radii=True).cbf_slot_relax_m == 0.1
    assert SafetyConfig(cbf_preset="settle", cbf_slot_relax_m=0.1).cbf_slot_relax_m == 0.1


def test_old_settings_keep_their_values_and_their_filter() -> None:
    assert CBF_PRESETS["settle"] == {"cbf_pair_radii": True, "cbf_lookahead_m": 0.045, "cbf_radius_margin_m": 0.02, "cbf_deadlock_turn": 0.5}
    for params in (SafetyConfig(), SETTLE):
        assert params.cbf_speed_weight == 1.0 and params.cbf_slot_relax_m == 0.0
    # the new fields at their defaults are the old arithmetic bit for bit (weight 1: no change of coordinates)
    obs, actions = _random_scenes(3, 400)
    for params in (SafetyConfig(), SETTLE):
        out = cbf_filter(LAYOUT, obs, actions, params, ROBOT, CONFIG.sensors)
        near_one = cbf_filter(LAYOUT, obs, actions, dataclasses.replace(params, cbf_speed_weight=1.0 + 1e-12), ROBOT, CONFIG.sensors)
        np.testing.assert_allclose(out.actions, near_one.actions, atol=1e-6)
        assert (out.correction > 0).sum() > 50


def test_settle2_is_settle_with_the_speed_weight_and_validates() -> None:
    settle2 = SafetyConfig(cbf_preset="settle2")
    assert CBF_PRESETS["settle2"] == {**CBF_PRESETS["settle"], "cbf_speed_weight": 16.0}
    assert dataclasses.replace(settle2, cbf_preset="", cbf_speed_weight=1.0) == dataclasses.replace(SETTLE, cbf_preset="")
    # every preset's values pass the field checks when set by hand (a preset cannot smuggle a bad value)
    for name, fields in CBF_PRESETS.items():
        assert dataclasses.replace(SafetyConfig(**fields), cbf_preset=name) == SafetyConfig(cbf_preset=name)
    with pytest.raises(ValueError, match="cbf_speed_weight.*conflicts with cbf_preset='settle2'"):
        SafetyConfig(cbf_preset="settle2", cbf_speed_weight=4.0)
    from experiments.policies import make_policy
    env = swarm_env.SwarmEnv(CONFIG)
    assert make_policy("potential-field+cbf@settle2", env).params == settle2
    env.close()
