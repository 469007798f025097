"""The CBF safety filter (swarm_env/safety.py): the batch QP against quadprog, the barrier's
properties on synthetic observations, the env option, the ``+cbf`` policy suffix and its grammar."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.config import SafetyConfig, SwarmConfig
from swarm_env.observation import obs_layout
from swarm_env.safety import SAFETY_INFO_KEYS, barrier_constraints, cbf_filter, least_violation, safe, solve_qp_2d

quadprog = pytest.importorskip("quadprog")

BOX_G = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])


def _random_problems(seed: int, n: int, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    u0 = rng.uniform(-2.0, 2.0, (n, 2))
    g = np.concatenate([rng.normal(size=(n, m, 2)), np.broadcast_to(BOX_G, (n, 4, 2))], axis=1)
    h = np.concatenate([rng.uniform(-0.6, 1.5, (n, m)), np.ones((n, 4))], axis=1)
    return u0, g, h


def _quadprog(u0: np.ndarray, g: np.ndarray, h: np.ndarray) -> np.ndarray | None:
    """min |u - u0|^2 s.t. g u <= h by quadprog (C^T x >= b form); None if it finds no solution."""
    try:
        return quadprog.solve_qp(np.eye(2), u0, -g.T, -h)[0]
    except ValueError:  # "constraints are inconsistent, no solution"
        return None


@pytest.mark.parametrize("m", [1, 3, 6])
def test_batch_qp_matches_quadprog_on_random_instances(m: int) -> None:
    u0, g, h = _random_problems(31 + m, 400, m)
    u, solved = solve_qp_2d(u0, g, h)
    agree = 0
    for i in range(len(u0)):
        reference = _quadprog(u0[i], g[i], h[i])
        if reference is None:
            assert not solved[i], f"instance {i}: quadprog finds it infeasible, the batch QP solved it"
            continue
        assert solved[i], f"instance {i}: quadprog solved it, the batch QP found it infeasible"
        np.testing.assert_allclose(u[i], reference, atol=1e-7)
        agree += 1
    assert agree > 100  # the instances exercise the feasible case, not only infeasible ones


def test_least_violation_is_the_lp_optimum() -> None:
    linprog = pytest.importorskip("scipy.optimize").linprog
    rng = np.random.default_rng(5)
    g = rng.normal(size=(150, 6, 2))
    h = rng.uniform(-2.0, 0.5, (150, 6))
    sigma = least_violation(g, h)
    for i in range(len(h)):
        lp = linprog([0, 0, 1], A_ub=np.hstack([g[i], -np.ones((6, 1))]), b_ub=h[i], bounds=[(-1, 1), (-1, 1), (None, None)])
        assert sigma[i] == pytest.approx(lp.fun, abs=1e-9)


def test_relaxed_solution_matches_quadprog_with_the_least_slack() -> None:
    rng = np.random.default_rng(8)
    g = rng.normal(size=(200, 5, 2))
    h = rng.uniform(-3.0, -0.5, (200, 5))  # mostly infeasible inside the box
    u0 = rng.uniform(-1, 1, (200, 2))
    sigma = least_violation(g, h)
    assert (sigma > 0).sum() > 50
    compared = 0
    for i in np.flatnonzero(sigma > 0):
        g_all = np.vstack([g[i], BOX_G])
        # the least slack plus a margin: the feasible set is then a small polygon, not a point
        h_all = np.concatenate([h[i] + sigma[i] + 1e-3, np.ones(4)])
        u, solved = solve_qp_2d(u0[i : i + 1], g_all[None], h_all[None])
        assert solved[0]
        reference = _quadprog(u0[i], g_all, h_all)
        assert reference is not None
        np.testing.assert_allclose(u[0], reference, atol=1e-7)
        compared += 1
        # with less slack than the least, nothing is feasible
        tight = np.concatenate([h[i] + sigma[i] - 1e-3, np.ones(4)])
        assert not solve_qp_2d(u0[i : i + 1], g_all[None], tight[None])[1][0]
    assert compared > 50


# -- the filter on synthetic observations -----------------------------------------------------

CONFIG = swarm_env.make_config("four_nodes_10")
LAYOUT = obs_layout(CONFIG)
PARAMS = SafetyConfig()


def _observations(range_m: np.ndarray, bearing_rad: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """(B, size) observations with the given neighbour fields (B, K) and zeros elsewhere."""
    obs = np.zeros((range_m.shape[0], LAYOUT.size), dtype=np.float32)
    for name, value in (("nbr_range_m", range_m), ("nbr_bearing_sin", np.sin(bearing_rad) * valid),
                        ("nbr_bearing_cos", np.cos(bearing_rad) * valid), ("nbr_valid", valid)):
        obs[:, LAYOUT.slices[name]] = value
    return obs


def _approach_rate(obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """(B, K) rate at which the constrained point closes on each sensed neighbour, m/s (> 0: closer)."""
    look = PARAMS.cbf_lookahead_m
    rng = LAYOUT.get(obs, "nbr_range_m").astype(np.float64)
    qx = rng * LAYOUT.get(obs, "nbr_bearing_cos") - look
    qy = rng * LAYOUT.get(obs, "nbr_bearing_sin")
    vel_x = actions[:, 0] * CONFIG.robot.max_speed_mps
    vel_y = actions[:, 1] * CONFIG.robot.max_turn_rate_radps * look
    return (qx * vel_x[:, None] + qy * vel_y[:, None]) / np.hypot(qx, qy)


def test_safe_actions_are_left_unchanged() -> None:
    rng = np.random.default_rng(2)
    k = LAYOUT.n_neighbours
    obs = _observations(rng.uniform(1.0, 2.0, (300, k)), rng.uniform(-np.pi, np.pi, (300, k)), np.ones((300, k)))
    actions = rng.uniform(-1, 1, (300, 2)).astype(np.float32)
    result = cbf_filter(LAYOUT, obs, actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    np.testing.assert_array_equal(result.actions, actions)
    assert not result.correction.any() and not result.relaxed.any()


def test_invalid_neighbour_slots_are_ignored() -> None:
    k = LAYOUT.n_neighbours
    obs = _observations(np.full((1, k), 0.05), np.zeros((1, k)), np.zeros((1, k)))  # a "neighbour" touching, but invalid
    result = cbf_filter(LAYOUT, obs, np.array([[1.0, 0.0]]), PARAMS, CONFIG.robot, CONFIG.sensors)
    np.testing.assert_array_equal(result.actions, [[1.0, 0.0]])


def test_never_approaches_a_neighbour_inside_the_safe_distance() -> None:
    """Property on random scenes: toward every sensed neighbour closer than the safe distance the
    filtered action moves away (when the QP did not relax), and slower toward it than the command."""
    rng = np.random.default_rng(3)
    b, k = 2000, LAYOUT.n_neighbours
    valid = (rng.random((b, k)) < 0.6).astype(np.float32)
    ranges = rng.uniform(0.10, 0.6, (b, k)).astype(np.float32)
    obs = _observations(ranges, rng.uniform(-np.pi, np.pi, (b, k)), valid)
    actions = rng.uniform(-1.2, 1.2, (b, 2))
    result = cbf_filter(LAYOUT, obs, actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    commanded = np.clip(actions, -1, 1)
    before, after = _approach_rate(obs, commanded), _approach_rate(obs, result.actions)
    look = PARAMS.cbf_lookahead_m
    qx = LAYOUT.get(obs, "nbr_range_m") * LAYOUT.get(obs, "nbr_bearing_cos") - look
    qy = LAYOUT.get(obs, "nbr_range_m") * LAYOUT.get(obs, "nbr_bearing_sin")
    inside = (np.hypot(qx, qy) < PARAMS.cbf_safe_distance_m + look) & (valid > 0)
    checked = inside & ~result.relaxed[:, None]
    assert checked.sum() > 300
    assert (after[checked] < 0).all()
    approaching = checked & (before > 0)
    assert (after[approaching] < before[approaching]).all()
    assert np.all(np.abs(result.actions) <= 1.0)  # the speed limits hold, relaxed or not


def test_barrier_of_a_head_on_neighbour_in_closed_form() -> None:
    # neighbour straight ahead at 0.5 m: q = (0.5 - l, 0), h = q^2 - (D + l)^2, row (2 q v_max, 0)
    params = SafetyConfig(cbf_safe_distance_m=0.2, cbf_lookahead_m=0.05, cbf_gamma_per_s=2.0, cbf_share=0.5)
    g, h = barrier_constraints(np.array([[0.5]]), np.array([[0.0]]), np.array([[1.0]]), np.array([[1.0]]), params, CONFIG.robot)
    np.testing.assert_allclose(g[0, 0], [2 * 0.45 * CONFIG.robot.max_speed_mps, 0.0])
    assert h[0, 0] == pytest.approx(0.5 * 2.0 * (0.45**2 - 0.25**2))
    # full speed ahead breaks it; the filter keeps exactly the barrier's speed
    obs = _observations(np.array([[0.5] + [0.0] * 5]), np.zeros((1, 6)), np.array([[1.0] + [0.0] * 5]))
    out = cbf_filter(LAYOUT, obs, np.array([[1.0, 0.0]]), params, CONFIG.robot, CONFIG.sensors)
    assert out.actions[0, 0] == pytest.approx(h[0, 0] / g[0, 0, 0])
    assert out.actions[0, 1] == pytest.approx(0.0)
    assert out.correction[0] == pytest.approx(1.0 - h[0, 0] / g[0, 0, 0])


def test_hemmed_in_robot_relaxes_and_says_so() -> None:
    k = LAYOUT.n_neighbours
    bearings = np.linspace(-np.pi, np.pi, k, endpoint=False)[None]
    obs = _observations(np.full((1, k), 0.11), bearings, np.ones((1, k)))  # touching on every side
    out = cbf_filter(LAYOUT, obs, np.array([[0.5, 0.5]]), PARAMS, CONFIG.robot, CONFIG.sensors)
    assert out.relaxed[0] and out.correction[0] > 0
    assert np.all(np.abs(out.actions) <= 1.0)


# -- the env option and the wrapper -----------------------------------------------------------


def test_env_option_carries_the_correction_and_matches_the_wrapper() -> None:
    from baselines import make_controller
    from swarm_env.episodes import record_episode

    cfg_on = CONFIG.with_overrides(safety_filter="cbf", max_cycles=40)
    cfg_off = CONFIG.with_overrides(max_cycles=40)
    # every node active, so actuation applies the filtered actions unscaled (no inactive mode)
    venv = swarm_env.SwarmVectorEnv(cfg_on.with_overrides(activation="simultaneous"), n_envs=2)
    obs, info = venv.reset(seed=4)
    assert set(SAFETY_INFO_KEYS) <= set(info) and set(SAFETY_INFO_KEYS) <= set(venv.info_keys)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (2, venv.n_robots, 2))
    expected = cbf_filter(venv.obs_layout, obs.reshape(-1, venv.obs_layout.size), actions.reshape(-1, 2), cfg_on.safety, cfg_on.robot, cfg_on.sensors)
    step = venv.step(actions)
    np.testing.assert_array_equal(step[4]["safety_correction"], expected.correction.reshape(2, -1))
    np.testing.assert_array_equal(step[4]["safety_relaxed"], expected.relaxed.reshape(2, -1))
    np.testing.assert_array_equal(venv.commands.normalised, expected.actions.astype(np.float64))
    assert step[4]["safety_correction"].any()
    from swarm_env.infos import info_schema  # the filter's keys are the schema's, with its dtypes, last
    schema = info_schema(cfg_on.reward, safety_filter=True)
    assert venv.info_keys == tuple(key.name for key in schema) and venv.info_keys[-2:] == SAFETY_INFO_KEYS
    assert all(step[4][key.name].dtype == key.dtype for key in schema)
    _, reset_info = venv.reset(copies=[0])  # a reset copy's rows read zero, the other copy keeps its step's values
    assert not reset_info["safety_correction"][0].any() and not reset_info["safety_relaxed"][0].any()
    np.testing.assert_array_equal(reset_info["safety_correction"][1], expected.correction.reshape(2, -1)[1])
    off = swarm_env.SwarmVectorEnv(cfg_off, n_envs=1)
    off.reset(seed=4)
    assert not set(SAFETY_INFO_KEYS) & set(off.step(np.zeros((1, off.n_robots, 2)))[4])
    # the same function behind both: wrapper on the plain env == plain controller on the filtering env
    env_off, env_on = swarm_env.SwarmEnv(cfg_off), swarm_env.SwarmEnv(cfg_on)
    wrapped = safe(make_controller("potential-field", env_off.obs_layout, cfg_off), env_off.obs_layout, cfg_off)
    plain = make_controller("potential-field", env_on.obs_layout, cfg_on)
    a = record_episode(cfg_off, wrapped, 11, label="w", env=env_off)
    b = record_episode(cfg_on, plain, 11, label="p", env=env_on)
    np.testing.assert_array_equal(a.positions_m, b.positions_m)


def test_bad_gains_get_clear_errors() -> None:
    with pytest.raises(ValueError, match="cbf_share"):
        SafetyConfig(cbf_share=1.5)
    with pytest.raises(ValueError, match="cbf_gamma_per_s"):
        CONFIG.with_overrides(cbf_gamma_per_s=-1.0)
    with pytest.raises(ValueError, match="cbf_safe_distance_m"):
        CONFIG.with_overrides(cbf_safe_distance_m=float("nan"))
    with pytest.raises(ValueError, match="cbf_lookahead_m"):
        SafetyConfig(cbf_lookahead_m=-0.01)
    with pytest.raises(ValueError, match="safety_filter"):
        CONFIG.with_overrides(safety_filter="barrier")
    assert SwarmConfig.from_dict(CONFIG.with_overrides(safety_filter="cbf").to_dict()).safety.safety_filter.value == "cbf"


# -- the policy-spec suffix -------------------------------------------------------------------


def test_suffix_grammar() -> None:
    from experiments.policies import join_suffixes, split_suffixes, validate_policy_spec

    assert split_suffixes("potential-field") == ("potential-field", ())
    assert split_suffixes("potential-field+cbf") == ("potential-field", ("cbf",))
    assert split_suffixes("random+cbf+cbf") == ("random", ("cbf", "cbf"))
    assert split_suffixes("ppo:runs/a++b/model.zip+cbf") == ("ppo:runs/a+b/model.zip", ("cbf",))
    assert split_suffixes("ppo:runs/a++b/model.zip") == ("ppo:runs/a+b/model.zip", ())
    # a '+' inside NAME[...] belongs to a value
    assert split_suffixes("potential-field[clearance_m=1e+1]+cbf") == ("potential-field[clearance_m=1e+1]", ("cbf",))
    for base, suffixes in (("ppo:x+y/m.zip", ("cbf",)), ("potential-field[clearance_m=1e+1]", ()), ("zero", ("cbf", "cbf"))):
        assert split_suffixes(join_suffixes(base, *suffixes)) == (base, suffixes)
    with pytest.raises(ValueError, match=r"unknown suffix '\+bogus'; known suffixes: \+cbf"):
        split_suffixes("potential-field+bogus")
    with pytest.raises(ValueError, match="unknown suffix"):
        split_suffixes("ppo:runs/a+b/model.zip")  # an unescaped '+' in a path is read as a suffix
    with pytest.raises(ValueError, match="names no policy"):
        split_suffixes("+cbf")
    validate_policy_spec("potential-field+cbf")
    validate_policy_spec("potential-field[clearance_m=0.15]+cbf")


def test_cbf_suffix_wraps_the_controller() -> None:
    from experiments.policies import make_policy

    env = swarm_env.SwarmEnv(CONFIG)
    policy = make_policy("random+cbf+cbf", env)
    assert policy.name == "random+cbf+cbf" and policy.inner.inner.name == "random"
    policy.reset(CONFIG.n_robots, seed=0)
    venv = swarm_env.SwarmVectorEnv(CONFIG, n_envs=1)
    obs, _ = venv.reset(seed=1)
    out = policy.act(obs[0])
    assert out.dtype == np.float32 and out.shape == (CONFIG.n_robots, 2)
    assert policy.last is not None and policy.last.correction.shape == (CONFIG.n_robots,)


def test_foldback_band_reads_the_nearer_preimage() -> None:
    from swarm_env.safety import foldback_safe_range_m

    # r = 0.055, ir_min = 0.10: fold point 0.21 m; a reading of 0.31 m (gap 0.20) may be a gap of
    # 0.01 / 0.20 = 0.05 m, i.e. a centre distance of 0.16 m
    ranges = np.array([0.15, 0.21, 0.31, 0.40, 0.45])
    out = foldback_safe_range_m(ranges, 0.20, CONFIG.robot, CONFIG.sensors)
    body = CONFIG.robot.diameter_m
    np.testing.assert_allclose(out, [0.15, 0.21, body + 0.01 / 0.20, body + 0.01 / (0.40 - body), 0.45])
    np.testing.assert_array_equal(foldback_safe_range_m(ranges, 0.0, CONFIG.robot, CONFIG.sensors), ranges)
