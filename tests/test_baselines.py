"""Tests of the scripted baselines: registry, interface contract, decentralisation, and that each
non-trivial controller actually forms the formation on the env (with default sensor noise).

Evaluation uses env truth only (``positions_m``, ``slots_m``); the controllers see observations.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import swarm_env
from baselines import REGISTRY, make_controller, perception
from baselines.behavior_based import BehaviorBasedController, BehaviorBasedGains
from baselines.perception import Odometry, SlotTracker, unpack
from baselines.potential_field import PotentialFieldController, PotentialFieldGains

SCRIPTED = ("potential-field", "behavior-based", "leader-follower")
SEEDS = (0, 1, 2)  # tuning used seeds 1000-1019 and the report's table 2000-2019


def _episode(name: str, scenario: str, seed: int, max_cycles: int = 600) -> tuple[float, float]:
    """(initial, final) fixed-assignment deviation of one episode; final = mean of the last 1 s."""
    env = swarm_env.parallel_env(scenario, max_cycles=max_cycles)
    controller = make_controller(name, env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    agents = env.possible_agents
    controller.reset(len(agents), seed)
    initial = swarm_env.metrics.deviation_fixed(env.positions_m, env.slots_m)
    tail = []
    while env.agents:
        actions = controller.act(np.stack([obs[a] for a in agents]))
        obs, _, _, _, _ = env.step(dict(zip(agents, actions)))
        tail = (tail + [swarm_env.metrics.deviation_fixed(env.positions_m, env.slots_m)])[-10:]
    return initial, float(np.mean(tail))


@functools.lru_cache(maxsize=None)
def _deviations(name: str, scenario: str) -> tuple[tuple[float, float], ...]:
    return tuple(_episode(name, scenario, seed) for seed in SEEDS)


def _env_batches(scenario: str = "four_nodes_10", steps: int = 25, seed: int = 5):
    """Observation batches of a short episode driven by the potential-field controller."""
    env = swarm_env.parallel_env(scenario)
    driver = PotentialFieldController(env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    agents = env.possible_agents
    driver.reset(len(agents), seed)
    batches = []
    for _ in range(steps):
        batch = np.stack([obs[a] for a in agents])
        batches.append(batch)
        obs, _, _, _, _ = env.step(dict(zip(agents, driver.act(batch))))
    return env, batches


# ----------------------------------------------------------------------------------------------
# Registry
# ----------------------------------------------------------------------------------------------


def test_cautious_variant_only_slows_the_paper_controller_near_neighbours():
    env, batches = _env_batches("dense_20", steps=60)
    plain = make_controller("potential-field", env.obs_layout, env.config)
    cautious = make_controller("potential-field-cautious", env.obs_layout, env.config)
    assert cautious.name == "potential-field-cautious" and cautious.gains.caution_start_m == 0.35
    plain.reset(env.num_agents_total)
    cautious.reset(env.num_agents_total)
    slowed = 0
    for batch in batches:
        a, b = plain.act(batch), cautious.act(batch)
        assert np.array_equal(a[:, 1], b[:, 1])  # same state, same turn commands
        assert np.all(b[:, 0] <= a[:, 0]) and np.all(b[:, 0] >= 0.3 * a[:, 0] - 1e-7)
        slowed += int(np.sum(b[:, 0] < a[:, 0]))
    assert slowed > 0


@pytest.mark.parametrize(
    "fields, match",
    [
        ({"caution_start_m": -0.1}, "caution_start_m"),
        ({"caution_start_m": 0.2, "caution_stop_m": 0.3}, "caution_stop_m < caution_start_m"),
        ({"caution_floor": 1.5}, "caution_floor"),
    ],
)
def test_caution_gains_are_validated(fields, match):
    with pytest.raises(ValueError, match=match):
        PotentialFieldGains(**fields)


def test_registry_lists_the_scripted_controllers():
    assert set(SCRIPTED) | {"zero", "random"} <= set(REGISTRY)
    env = swarm_env.parallel_env("one_node_4")
    for name in SCRIPTED:
        controller = make_controller(name, env.obs_layout, env.config)
        assert controller.name == name


def test_unknown_name_lists_valid_names():
    env = swarm_env.parallel_env("one_node_4")
    with pytest.raises(ValueError) as info:
        make_controller("potential_field", env.obs_layout, env.config)
    for name in SCRIPTED:
        assert name in str(info.value)


# ----------------------------------------------------------------------------------------------
# They form the formation (default noise, alternating activation, 60 s episodes)
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("scenario", ["one_node_4", "four_nodes_10"])
@pytest.mark.parametrize("name", SCRIPTED)
def test_controller_reduces_deviation(name, scenario):
    for initial, final in _deviations(name, scenario):
        assert final < 0.35 * initial, (name, scenario, initial, final)


def test_potential_field_settles_one_node():
    finals = [final for _, final in _deviations("potential-field", "one_node_4")]
    assert max(finals) < 0.05, finals


def test_zero_controller_does_not():
    initial, final = _episode("zero", "one_node_4", SEEDS[0], max_cycles=50)
    assert final == pytest.approx(initial, rel=0.02)


# ----------------------------------------------------------------------------------------------
# Interface contract
# ----------------------------------------------------------------------------------------------

_ENV = swarm_env.parallel_env("four_nodes_10")
_LAYOUT = _ENV.obs_layout
_LOW, _HIGH = _LAYOUT.bounds
_FLAGS = [_LAYOUT.slices[f] for f in ("node_active", "beacon_valid", "nbr_valid", "nbr_same_node")]


def _observations(unit: np.ndarray, beacon_valid: bool, neighbours: int) -> np.ndarray:
    """Observations inside the space from a (B, size) array in [0, 1], with chosen edge cases."""
    obs = (_LOW + (_HIGH - _LOW) * unit).astype(np.float32)
    for sl in _FLAGS:
        obs[:, sl] = np.round(obs[:, sl])
    obs[:, _LAYOUT.slices["beacon_valid"]] = float(beacon_valid)
    valid = _LAYOUT.slices["nbr_valid"]
    obs[:, valid] = 0.0
    obs[:, valid.start : valid.start + neighbours] = 1.0
    return obs


@settings(max_examples=40, deadline=None)
@given(
    unit=arrays(np.float64, (2, 3, _LAYOUT.size), elements=st.floats(0.0, 1.0)),
    beacon_valid=st.booleans(),
    neighbours=st.integers(0, _LAYOUT.n_neighbours),
    name=st.sampled_from(SCRIPTED),
)
def test_actions_stay_in_the_box(unit, beacon_valid, neighbours, name):
    controller = make_controller(name, _LAYOUT, _ENV.config)
    controller.reset(3, seed=0)
    for step in unit:  # two consecutive steps: the per-robot state is exercised too
        actions = controller.act(_observations(step, beacon_valid, neighbours))
        assert actions.shape == (3, 2) and actions.dtype == np.float32
        assert np.all(np.isfinite(actions))
        assert np.all(np.abs(actions) <= 1.0)


def test_degenerate_observations():
    """All zeros (no beacon, no neighbours, zero heading vector) and NaNs must not crash."""
    for name in SCRIPTED:
        controller = make_controller(name, _LAYOUT, _ENV.config)
        controller.reset(2)
        zeros = np.zeros((2, _LAYOUT.size), dtype=np.float32)
        nans = np.full((2, _LAYOUT.size), np.nan, dtype=np.float32)
        for obs in (zeros, nans):
            actions = controller.act(obs)
            assert np.all(np.isfinite(actions)) and np.all(np.abs(actions) <= 1.0)
        # No beacon and no neighbour: nothing to go for, so stand still.
        assert np.all(controller.act(zeros) == 0.0)


def _set(obs: np.ndarray, name: str, value) -> None:
    obs[:, _LAYOUT.slices[name]] = value


def _single(slot_xy, neighbour=None) -> np.ndarray:
    """One robot heading east, beacon valid with the slot at ``slot_xy`` (body frame)."""
    obs = np.zeros((1, _LAYOUT.size), dtype=np.float32)
    _set(obs, "heading_cos", 1.0)
    _set(obs, "beacon_valid", 1.0)
    _set(obs, "beacon_range_m", float(np.hypot(*slot_xy)))
    _set(obs, "beacon_bearing_cos", float(slot_xy[0] / np.hypot(*slot_xy)))
    _set(obs, "beacon_bearing_sin", float(slot_xy[1] / np.hypot(*slot_xy)))
    _set(obs, "slot_body_x_m", slot_xy[0])
    _set(obs, "slot_body_y_m", slot_xy[1])
    if neighbour is not None:
        rng, bearing = neighbour
        k = _LAYOUT.slices["nbr_range_m"].start
        obs[0, k] = rng
        obs[0, _LAYOUT.slices["nbr_bearing_cos"].start] = np.cos(bearing)
        obs[0, _LAYOUT.slices["nbr_bearing_sin"].start] = np.sin(bearing)
        obs[0, _LAYOUT.slices["nbr_valid"].start] = 1.0
    return obs


@pytest.mark.parametrize("name", SCRIPTED)
def test_drives_to_the_slot_and_parks(name):
    controller = make_controller(name, _LAYOUT, _ENV.config)
    controller.reset(1)
    far = controller.act(_single((1.0, 0.0)))
    assert far[0, 0] > 0.2  # slot straight ahead: drive
    controller.reset(1)
    assert np.all(controller.act(_single((0.01, 0.0))) == 0.0)  # inside the band: park
    controller.reset(1)
    left = controller.act(_single((0.0, 1.0)))
    assert left[0, 1] > 0.0  # slot on the left: turn counter-clockwise


@pytest.mark.parametrize("name", SCRIPTED)
def test_collision_guard_stops_before_a_robot_ahead(name):
    controller = make_controller(name, _LAYOUT, _ENV.config)
    controller.reset(1)
    blocked = controller.act(_single((1.0, 0.0), neighbour=(0.14, 0.0)))
    assert blocked[0, 0] == 0.0
    controller.reset(1)
    beside = controller.act(_single((1.0, 0.0), neighbour=(0.3, np.pi / 2)))
    assert beside[0, 0] > 0.0


def test_potential_field_ignores_the_neighbour_order():
    """By design every neighbour term is a sum, max or any over the K entries."""
    env, batches = _env_batches()
    layout = env.obs_layout
    perm = np.random.default_rng(0).permutation(layout.n_neighbours)
    plain = PotentialFieldController(layout, env.config)
    permuted = PotentialFieldController(layout, env.config)
    n = batches[0].shape[0]
    plain.reset(n)
    permuted.reset(n)
    for batch in batches:
        shuffled = batch.copy()
        for name in layout.names:
            if name.startswith("nbr_"):
                sl = layout.slices[name]
                shuffled[:, sl] = batch[:, sl][:, perm]
        np.testing.assert_allclose(plain.act(batch), permuted.act(shuffled), atol=1e-5)


@pytest.mark.parametrize("name", SCRIPTED)
def test_batch_equals_row_by_row(name):
    """Decentralised and vectorised: acting on the batch equals each robot acting alone."""
    env, batches = _env_batches(steps=15)
    n = batches[0].shape[0]
    gains = {"gains": BehaviorBasedGains(noise_gain=0.0)} if name == "behavior-based" else {}
    factory = REGISTRY[name]
    team = factory(env.obs_layout, env.config, **gains)
    team.reset(n)
    alone = [factory(env.obs_layout, env.config, **gains) for _ in range(n)]
    for c in alone:
        c.reset(1)
    for batch in batches:
        together = team.act(batch)
        rows = np.concatenate([c.act(batch[i : i + 1]) for i, c in enumerate(alone)])
        np.testing.assert_allclose(together, rows, atol=1e-6)


@pytest.mark.parametrize("name", [n for n in SCRIPTED if REGISTRY[n].rows_independent])
def test_one_instance_over_two_copies_with_row_resets_equals_two_instances(name):
    """How the SB3 adapter shares one controller between env copies: copy A's rows are reset
    mid-run (its episode ended) while copy B's keep their state."""
    env, episode_a = _env_batches(steps=30, seed=5)
    _, episode_b = _env_batches(steps=30, seed=6)
    n = episode_a[0].shape[0]
    factory = REGISTRY[name]
    shared = factory(env.obs_layout, env.config)
    shared.reset(2 * n)
    alone_a, alone_b = factory(env.obs_layout, env.config), factory(env.obs_layout, env.config)
    alone_a.reset(n)
    alone_b.reset(n)
    for step, (a, b) in enumerate(zip(episode_a, episode_b)):
        if step == 12:
            shared.reset_rows(slice(0, n))
            alone_a.reset(n)
        together = shared.act(np.concatenate([a, b]))
        assert np.array_equal(together, np.concatenate([alone_a.act(a), alone_b.act(b)]))


def test_row_resets_are_refused_where_rows_share_a_noise_stream():
    env, _ = _env_batches(steps=1)
    controller = BehaviorBasedController(env.obs_layout, env.config)
    controller.reset(8)
    with pytest.raises(TypeError, match="random stream"):
        controller.reset_rows(slice(0, 4))


def test_behavior_based_noise_is_seeded():
    env, batches = _env_batches(steps=5)
    n = batches[0].shape[0]
    a, b, c = (BehaviorBasedController(env.obs_layout, env.config) for _ in range(3))
    a.reset(n, seed=3)
    b.reset(n, seed=3)
    c.reset(n, seed=4)
    same = [np.array_equal(a.act(x), b.act(x)) for x in batches]
    differ = [not np.array_equal(a.act(x), c.act(x)) for x in batches]
    assert all(same) and any(differ)


def test_alternating_and_simultaneous_differ_only_in_the_schedule():
    alternating = swarm_env.make_config("four_nodes_10", activation="alternating")
    simultaneous = swarm_env.make_config("four_nodes_10", activation="simultaneous")
    assert alternating.with_overrides(activation="simultaneous") == simultaneous
    env, batches = _env_batches(steps=15)
    a = PotentialFieldController(env.obs_layout, alternating)
    s = PotentialFieldController(env.obs_layout, simultaneous)
    assert type(a) is type(s) and a.gains == s.gains == PotentialFieldGains()
    n = batches[0].shape[0]
    a.reset(n)
    s.reset(n)
    for batch in batches:  # same observations, same actions: the controller never reads the schedule
        np.testing.assert_array_equal(a.act(batch), s.act(batch))


def test_slot_tracker_rejects_an_outlier():
    layout, config = _LAYOUT, _ENV.config
    tracker = SlotTracker(weight=0.3, gate_m=0.06, reacquire_steps=5)
    odometry = Odometry(config.robot.max_speed_mps * config.physics.dt_s)
    tracker.reset(1)
    odometry.reset(1)
    good = _single((0.3, 0.1))
    for _ in range(3):
        s = unpack(layout, good)
        slot, _, known = tracker.update(s, odometry.update(s))
    assert known[0]
    np.testing.assert_allclose(slot[0], [0.3, 0.1], atol=1e-6)
    s = unpack(layout, _single((0.6, 0.1)))  # a 0.3 m jump: rejected
    slot, _, _ = tracker.update(s, odometry.update(s))
    np.testing.assert_allclose(slot[0], [0.3, 0.1], atol=1e-6)
    for _ in range(5):  # ... until it persists: re-acquired
        slot, _, _ = tracker.update(s, odometry.update(s))
    np.testing.assert_allclose(slot[0], [0.6, 0.1], atol=1e-6)


def _full_sweep_avoid_heading(obstacles, desired, side, clearance_m, lookahead_m):
    """Reference for avoid_heading: every candidate heading of every robot, chosen by the rules."""
    sweep = np.radians(np.arange(0.0, 180.0 + 1e-9, 5.0))
    headings = np.concatenate([desired[:, None] + sweep, desired[:, None] - sweep, np.zeros((len(desired), 1))], axis=1)
    blocked = perception._blocked(obstacles, np.cos(headings), np.sin(headings), clearance_m, lookahead_m)
    m = sweep.size
    left_free, right_free = ~blocked[:, :m], ~blocked[:, m : 2 * m]
    chosen, new_side = desired.copy(), np.zeros_like(side)
    for i in range(len(desired)):
        if left_free[i, 0]:
            continue
        any_left, any_right = left_free[i].any(), right_free[i].any()
        first_left = np.argmax(left_free[i]) if any_left else m
        first_right = np.argmax(right_free[i]) if any_right else m
        s = side[i] if side[i] != 0 else (1 if first_left <= first_right else -1)
        if s == 1 and not any_left and any_right:
            s = -1
        elif s == -1 and not any_right and any_left:
            s = 1
        new_side[i] = s
        if s == 1 and any_left:
            chosen[i] = desired[i] + sweep[first_left]
        elif s == -1 and any_right:
            chosen[i] = desired[i] - sweep[first_right]
    return chosen, ~blocked[:, -1], new_side


def _random_obstacles(rng, n=12, k=8):
    valid = rng.random((n, k)) < 0.6
    bearing = rng.uniform(-np.pi, np.pi, (n, k))
    return perception.Obstacles(
        range_m=np.where(valid, rng.uniform(0.05, 0.6, (n, k)), np.inf),
        cos=np.where(valid, np.cos(bearing), 0.0),
        sin=np.where(valid, np.sin(bearing), 0.0),
        valid=valid,
    )


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_avoid_heading_sweeps_in_chunks_exactly_as_in_one_pass(seed):
    rng = np.random.default_rng(seed)
    obstacles = _random_obstacles(rng, n=40)
    desired = rng.uniform(-np.pi, np.pi, 40)
    side = rng.integers(-1, 2, 40)
    results = []
    saved = perception._CHUNKED_SWEEP_MIN_ROWS
    try:
        for min_rows in (0, 10**9):  # always in chunks, never
            perception._CHUNKED_SWEEP_MIN_ROWS = min_rows
            results.append(perception.avoid_heading(obstacles, desired, side, 0.15, 0.3))
    finally:
        perception._CHUNKED_SWEEP_MIN_ROWS = saved
    for chunked, one_pass in zip(*results):
        assert chunked.tobytes() == one_pass.tobytes()


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_avoid_heading_matches_a_full_sweep(seed):
    rng = np.random.default_rng(seed)
    n, k = 12, 8
    valid = rng.random((n, k)) < 0.6
    bearing = rng.uniform(-np.pi, np.pi, (n, k))
    obstacles = perception.Obstacles(
        range_m=np.where(valid, rng.uniform(0.05, 0.6, (n, k)), np.inf),
        cos=np.where(valid, np.cos(bearing), 0.0),
        sin=np.where(valid, np.sin(bearing), 0.0),
        valid=valid,
    )
    desired = rng.uniform(-np.pi, np.pi, n)
    side = rng.integers(-1, 2, n)
    got = perception.avoid_heading(obstacles, desired, side, 0.15, 0.3)
    want = _full_sweep_avoid_heading(obstacles, desired, side, 0.15, 0.3)
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=0, atol=1e-12)
