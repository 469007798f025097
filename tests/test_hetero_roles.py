"""Roles in heterogeneous swarms: typed slots (``NodeSpec.slot_types``) and the assignment within
each type, the controllers' clearances and limits per robot type, the metrics by type and the
presets ``hetero_10`` and ``hetero_dense_20``."""

from __future__ import annotations

import math

import numpy as np
import pytest

import swarm_env
from baselines import REGISTRY
from baselines.perception import CloseRangeMemory, Odometry, RowLimits, Sensed, avoid_heading, type_table, unpack
from swarm_env import assignment
from swarm_env.assignment import ANY_TYPE, typed_assignment
from swarm_env.config import SwarmConfig
from swarm_env.formations import slot_offsets
from swarm_env.metrics import EPISODE_METRICS, EpisodeLedger, deviation_optimal, episode_metrics, typed_episode_metrics
from swarm_env.robots import robot_type_of, slot_type_of

# ----------------------------------------------------------------------------------------------
# Typed assignment
# ----------------------------------------------------------------------------------------------

# Two robots of type 0 on the left, two of type 1 on the right; the slots of type 1 on the left,
# those of type 0 on the right: the untyped optimum keeps everyone where they are (cost 0.4),
# the typed one must swap the sides.
POINTS = np.array([[0.0, 0.0], [1.0, 0.0], [10.0, 0.0], [11.0, 0.0]])
TARGETS = np.array([[0.0, 0.1], [1.0, 0.1], [10.0, 0.1], [11.0, 0.1]])
POINT_TYPE = np.array([0, 0, 1, 1])
TARGET_TYPE = np.array([1, 1, 0, 0])


def test_typed_assignment_keeps_each_point_on_a_target_of_its_type():
    target_of = typed_assignment(POINTS, TARGETS, POINT_TYPE, TARGET_TYPE)
    np.testing.assert_array_equal(target_of, [2, 3, 0, 1])  # in order along x on both sides: the optimum
    # closed form: each robot travels 10 m along x and 0.1 m along y
    assert deviation_optimal(POINTS, TARGETS, POINT_TYPE, TARGET_TYPE) == pytest.approx(math.hypot(10.0, 0.1))
    assert deviation_optimal(POINTS, TARGETS) == pytest.approx(0.1)  # untyped: nobody moves sideways


def test_a_target_of_any_type_takes_whichever_point_is_left_cheapest():
    target_type = np.array([ANY_TYPE, 0, 0, 1])  # slot 0 (x = 0) takes any robot
    target_of = typed_assignment(POINTS, TARGETS, POINT_TYPE, target_type)
    # type 0 (x = 0, 1) must fill the slots at x = 1 and 10: 0 -> 1, 1 -> 2 (1 m + 9 m); type 1
    # (x = 10, 11) the slot at 11 and the free one at 0: robot 3 stays, robot 2 crosses (10 m, not 1 + 11 m)
    np.testing.assert_array_equal(target_of, [1, 2, 0, 3])
    assert sorted(target_of) == [0, 1, 2, 3]


@pytest.mark.parametrize("dense_max", [4096, 3])
def test_typed_assignment_is_a_type_respecting_permutation(monkeypatch, dense_max):
    # dense_max = 3: the large-swarm path (typed targets first, then any-type ones among the rest)
    monkeypatch.setattr(assignment, "DENSE_ASSIGNMENT_MAX_POINTS", dense_max)
    rng = np.random.default_rng(5)
    n = 40
    points, targets = rng.uniform(0, 3, (n, 2)), rng.uniform(0, 3, (n, 2))
    point_type = rng.permutation(np.repeat([0, 1, 2], [20, 12, 8]))
    target_type = rng.permutation(np.repeat([0, 1, 2, ANY_TYPE], [15, 12, 5, 8]))
    target_of = typed_assignment(points, targets, point_type, target_type)
    assert sorted(target_of.tolist()) == list(range(n))
    asked = target_type[target_of]
    assert np.all((asked == ANY_TYPE) | (asked == point_type))


def test_typed_assignment_is_optimal_against_brute_force():
    from itertools import permutations

    rng = np.random.default_rng(11)
    points, targets = rng.uniform(0, 1, (6, 2)), rng.uniform(0, 1, (6, 2))
    point_type, target_type = np.array([0, 0, 0, 1, 1, 1]), np.array([1, ANY_TYPE, 0, 0, 1, ANY_TYPE])
    cost = np.linalg.norm(points[:, None] - targets[None], axis=2)
    best = min(cost[np.arange(6), list(p)].sum() for p in permutations(range(6))
               if all(target_type[t] in (ANY_TYPE, point_type[i]) for i, t in enumerate(p)))
    target_of = typed_assignment(points, targets, point_type, target_type)
    assert cost[np.arange(6), target_of].sum() == pytest.approx(best)


# ----------------------------------------------------------------------------------------------
# Config: slot types
# ----------------------------------------------------------------------------------------------


def test_unknown_slot_types_name_it_and_the_known_types_and_leave_the_config_unchanged():
    config = swarm_env.make_config("hetero_10")
    before = config.to_dict()
    nodes = before["formation"]["nodes"]
    bad = [dict(node) for node in nodes]
    bad[1]["slot_types"] = ["small", "larg", "small"]
    with pytest.raises(ValueError, match=r"nodes\[1\]\.slot_types.*unknown robot type 'larg' \(did you mean 'large'.*\?\); "
                                         r"known types: default, large, small, leader.*'any'"):
        config.with_overrides(formation={"nodes": bad})
    assert config.to_dict() == before and config == swarm_env.make_config("hetero_10")


@pytest.mark.parametrize(
    ("slot_types", "message"),
    [
        (["large", "small"], r"lists 2 slot types; it must list one per slot, n_robots = 3"),
        ([3, "small", "small"], r"must be a sequence of type names"),
        ("large", r"slot_types = 'large' is invalid: expected a list"),
    ],
)
def test_slot_types_are_one_name_per_slot(slot_types, message):
    config = swarm_env.make_config("hetero_10")
    nodes = [dict(node) for node in config.to_dict()["formation"]["nodes"]]
    nodes[0]["slot_types"] = slot_types
    with pytest.raises(ValueError, match=message):
        config.with_overrides(formation={"nodes": nodes})


def test_more_slots_of_a_type_than_robots_of_it_is_rejected():
    config = swarm_env.make_config("hetero_10")
    nodes = [dict(node) for node in config.to_dict()["formation"]["nodes"]]
    nodes[0]["slot_types"] = ["large", "large", "small"]  # 4 large slots, 3 large robots
    with pytest.raises(ValueError, match=r"4 slots ask for robot type 'large' but the nodes' robot_types hold only 3"):
        config.with_overrides(formation={"nodes": nodes})


def test_index_assignment_needs_each_slot_to_hold_a_robot_of_its_type():
    config = swarm_env.make_config("hetero_10")
    nodes = [dict(node) for node in config.to_dict()["formation"]["nodes"]]
    nodes[0]["slot_types"] = ["small", "large", "small"]  # robot 0 is large, robot 1 small
    with pytest.raises(ValueError, match=r"'index' puts robot 0 \(type 'large'\) in slot 0, which asks for type 'small'"):
        config.with_overrides(formation={"nodes": nodes, "assignment": "index"})
    config.with_overrides(formation={"nodes": nodes})  # Hungarian: fine, robots take the slots of their type


def test_any_is_not_a_type_name():
    with pytest.raises(ValueError, match=r"RobotType.name = 'any'"):
        swarm_env.make_config("one_node_4").with_overrides(types=[{"name": "any"}])


def test_slot_types_round_trip_and_stay_out_of_default_dicts():
    config = swarm_env.make_config("hetero_dense_20")
    assert SwarmConfig.from_yaml(config.to_yaml()) == config
    assert config.to_dict()["formation"]["nodes"][0]["slot_types"] == ["large", "any", "large", "any", "any"]
    assert all("slot_types" not in node for node in swarm_env.make_config("dense_20").to_dict()["formation"]["nodes"])
    assert slot_type_of(swarm_env.make_config("dense_20")) is None


# ----------------------------------------------------------------------------------------------
# Presets
# ----------------------------------------------------------------------------------------------


def _slot_types_by_position(config: SwarmConfig) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) every slot at t = 0 and (N,) the type index it asks for."""
    slots = np.concatenate([np.asarray(node.beacon_xy_m) + slot_offsets(node) for node in config.formation.nodes])
    return slots, slot_type_of(config)


@pytest.mark.parametrize("name", ["hetero_10", "hetero_dense_20"])
def test_presets_put_every_robot_on_a_slot_of_its_type(name):
    config = swarm_env.make_config(name)
    assert config.scenario == name and name in swarm_env.SCENARIOS
    env = swarm_env.SwarmVectorEnv(config, n_envs=3)
    env.reset(seed=[1, 2, 3])
    slots, asked = _slot_types_by_position(config)
    robot_type = robot_type_of(config)
    for copy in range(3):
        where = np.argmin(np.linalg.norm(env.slots_m[copy][:, None] - slots[None], axis=2), axis=1)
        assert sorted(where.tolist()) == list(range(config.n_robots))  # each slot held once
        assert np.all((asked[where] == ANY_TYPE) | (asked[where] == robot_type))
    env.close()


def test_hetero_10_roles():
    config = swarm_env.make_config("hetero_10")
    names = swarm_env.config.robot_type_names(config)
    counts = {names[k]: int(c) for k, c in zip(*np.unique(robot_type_of(config), return_counts=True))}
    assert counts == {"large": 3, "small": 6, "leader": 1}
    params = swarm_env.robot_params(config)
    kinds = robot_type_of(config)
    large, small, leader = (kinds == names.index(name) for name in ("large", "small", "leader"))
    assert params.radius_m[large].min() > params.radius_m[leader].max() > params.radius_m[small].max()
    assert params.max_speed_mps[small].min() > params.max_speed_mps[leader].max() > params.max_speed_mps[large].max()
    assert params.ir_max_range_m[leader].min() > params.ir_max_range_m[~leader].max()
    # the large robots sit on the three outer corners of the big triangle: farthest from its centre
    slots, asked = _slot_types_by_position(config)
    from_centre = np.linalg.norm(slots - slots.mean(axis=0), axis=1)
    assert set(np.argsort(from_centre)[-3:].tolist()) == set(np.flatnonzero(asked == names.index("large")).tolist())


# ----------------------------------------------------------------------------------------------
# Metrics by type
# ----------------------------------------------------------------------------------------------


def test_metrics_by_type_are_absent_with_one_type():
    assert episode_metrics(()) == EPISODE_METRICS and episode_metrics(("default",)) == EPISODE_METRICS
    env = swarm_env.SwarmVectorEnv(swarm_env.make_config("four_nodes_10"), n_envs=1)
    env.reset(seed=[0])
    env.step(np.zeros((1, 10, 2), dtype=np.float32))
    assert env.episode_summaries()[0].by_type == ()
    env.close()


def test_ledger_counts_contacts_by_type_pair_and_energy_by_type():
    # robots 0, 1 of type a, robot 2 of type b; two copies (rows 0-2 and 3-5)
    ledger = EpisodeLedger(2, 3, 1, 0.1, 0.05, robot_type=np.array([0, 0, 1]), type_names=("a", "b"))
    zeros = np.zeros((2, 3))
    ledger.start([0, 1], np.zeros((2, 3, 2)), np.zeros((2, 3, 2)), zeros, zeros + 1.0)
    pairs = np.array([[0, 1], [2, 0], [3, 5], [4, 5], [5, 4]])
    energy = np.array([1.0, 2.0, 4.0, 8.0, 16.0, 32.0])
    for _ in range(2):
        ledger.record(np.zeros((2, 3, 2)), np.zeros((2, 3, 2)), zeros, zeros, np.zeros(2, int), np.zeros(2, int), zeros + 1.0,
                      contact_pairs=pairs, robot_energy_j=energy)
    first, second = (ledger.summary(c).typed() for c in (0, 1))
    assert first == {"collisions_type_a_a": 2.0, "collisions_type_a_b": 2.0, "collisions_type_b_b": 0.0,
                     "energy_j_type_a": 6.0, "energy_j_type_b": 8.0,
                     "success_rate_type_a": 1.0, "success_rate_type_b": 1.0}  # every robot on its slot: settled
    assert second == {"collisions_type_a_a": 0.0, "collisions_type_a_b": 6.0, "collisions_type_b_b": 0.0,
                      "energy_j_type_a": 48.0, "energy_j_type_b": 64.0,
                      "success_rate_type_a": 1.0, "success_rate_type_b": 1.0}
    metric = typed_episode_metrics(("a", "b"))["energy_j_type_b"]
    assert metric.value(ledger.summary(1)) == 64.0 and metric.unit == "J"


@pytest.mark.parametrize("physics", ["exact", "shared"])
def test_metrics_by_type_add_up_to_the_team_metrics(physics):
    config = swarm_env.make_config("hetero_dense_20").with_overrides(max_cycles=120)
    env = swarm_env.SwarmVectorEnv(config, n_envs=2, physics=physics)
    env.reset(seed=[7, 8])
    rng = np.random.default_rng(0)
    for _ in range(120):
        env.step(rng.uniform(-1, 1, (2, 20, 2)).astype(np.float32))
    for summary in env.episode_summaries():
        typed = summary.typed()
        assert list(typed) == list(typed_episode_metrics(("large", "small")))
        assert sum(v for k, v in typed.items() if k.startswith("collisions_type_")) == summary.collisions
        assert summary.collisions > 0  # random driving in a packed start: the sum is not 0 = 0
        assert sum(v for k, v in typed.items() if k.startswith("energy_j_type_")) == pytest.approx(summary.energy_j, rel=1e-12)
    env.close()


# ----------------------------------------------------------------------------------------------
# Controllers: clearances r_i + r_j + margin, each robot's own limits
# ----------------------------------------------------------------------------------------------


def _limits(radius: float, nbr_radius: float, base_radius: float = 0.055) -> RowLimits:
    one = np.ones(1)
    return RowLimits(radius_m=radius * one, nbr_radius_m=np.full((1, 1), nbr_radius), largest_radius_m=0.08,
                     base_radius_m=base_radius, max_speed_mps=0.2 * one, max_turn_radps=3.6 * one,
                     ir_min_m=0.1 * one, speed_scale=one)


def _sensed_ahead(range_m: float) -> Sensed:
    one = np.ones(1)
    return Sensed(heading_cos=one, heading_sin=0 * one, speed_applied=0 * one, beacon_body_m=np.zeros((1, 2)),
                  beacon_valid=np.zeros(1, bool), slot_body_m=np.zeros((1, 2)), nbr_range_m=np.full((1, 1), range_m),
                  nbr_cos=np.ones((1, 1)), nbr_sin=np.zeros((1, 1)), nbr_valid=np.ones((1, 1), bool),
                  nbr_same_node=np.zeros((1, 1), bool), own_type=np.zeros(1, int), nbr_type=np.zeros((1, 1), int))


@pytest.mark.parametrize(("radius", "nbr_radius", "blocked"), [
    (0.055, 0.055, False),  # two base robots: clearance 0.12 m < 0.13 m, the way ahead is free
    (0.08, 0.045, True),    # large and small: r_i + r_j + (0.12 - 0.11) = 0.135 m > 0.13 m
    (0.045, 0.045, False),  # two small robots: 0.10 m
])
def test_clearance_between_two_robots_is_their_radii_plus_the_margin(radius, nbr_radius, blocked):
    # a neighbour straight ahead whose closest approach along the 0.05 m lookahead is 0.13 m
    memory = CloseRangeMemory(size=0, hold_steps=0, band_m=0.0, keep_m=0.3, merge_m=0.04, fold_m=0.11, ir_min_m=0.1)
    s = _sensed_ahead(0.18)
    obstacles = memory.update(s, np.zeros((1, 2)), _limits(radius, nbr_radius))
    np.testing.assert_allclose(obstacles.excess_m, [[radius + nbr_radius - 0.11]])
    _, forward_free, _ = avoid_heading(obstacles, np.zeros(1), np.zeros(1, int), 0.12, 0.05)
    assert bool(forward_free[0]) is not blocked


def test_fold_back_point_of_a_pair_is_their_radii_plus_the_own_minimum():
    # a reading 0.03 m above the fold point is read at its nearer preimage r_i + r_j + ir_min^2 / (z - r_i - r_j)
    memory = CloseRangeMemory(size=0, hold_steps=0, band_m=0.04, keep_m=0.3, merge_m=0.04, fold_m=0.11, ir_min_m=0.1)
    limits = _limits(0.08, 0.045)
    z = 0.08 + 0.045 + 0.1 + 0.03
    expected = 0.125 + 0.1**2 / (z - 0.125)
    assert memory.interpret(_sensed_ahead(z), limits=limits)[0, 0] == pytest.approx(expected)
    assert memory.interpret(_sensed_ahead(z))[0, 0] == z  # the base pair's fold point is 0.21 m: z is outside its band


def test_odometry_moves_each_robot_by_its_own_speed_limit():
    odometry = Odometry(0.2 * 0.1, 0.1)
    odometry.reset(2)
    s = _sensed_ahead(1.0)
    s = Sensed(**{**s.__dict__, "speed_applied": np.ones(2), "heading_cos": np.ones(2), "heading_sin": np.zeros(2)})
    limits = RowLimits(np.full(2, 0.05), np.zeros((2, 1)), 0.05, 0.055, np.array([0.1, 0.3]), np.ones(2), np.ones(2), np.ones(2))
    odometry.update(s, limits)  # the first observation: no motion known yet
    # a full speed command moves each robot by its own v_max dt (not the base robot's 0.02 m)
    np.testing.assert_allclose(odometry.update(s, limits)[:, 0], [0.01, 0.03])


@pytest.mark.parametrize("name", ["potential-field", "behavior-based", "leader-follower"])
def test_controllers_read_each_robots_type_from_its_observation(name):
    config = swarm_env.make_config("hetero_10")
    env = swarm_env.SwarmEnv(config)
    obs, _ = env.reset(seed=3)
    controller = REGISTRY[name](env.obs_layout, config)
    batch = np.stack([obs[a] for a in env.agents])
    actions = controller.act(batch)
    params = swarm_env.robot_params(config)
    np.testing.assert_array_equal(controller.limits.radius_m, params.radius_m)
    np.testing.assert_array_equal(controller.limits.max_speed_mps, params.max_speed_mps)
    np.testing.assert_array_equal(controller.limits.max_turn_radps, params.max_turn_rate_radps)
    assert actions.shape == (10, 2) and np.all(np.abs(actions) <= 1.0)
    env.close()


def test_one_type_controllers_keep_the_config_robot():
    config = swarm_env.make_config("four_nodes_10")
    env = swarm_env.SwarmEnv(config)
    obs, _ = env.reset(seed=3)
    controller = REGISTRY["potential-field"](env.obs_layout, config)
    controller.act(np.stack([obs[a] for a in env.agents]))
    assert type_table(env.obs_layout, config) is None and controller.limits is None
    assert unpack(env.obs_layout, np.stack([obs[a] for a in env.agents])).own_type is None
    env.close()


def test_swarm_eval_reports_the_metrics_by_type_only_for_several_types():
    from experiments.evaluate import PolicyEntry, aggregate, evaluate, format_table

    entry = PolicyEntry(label="potential-field", policy="potential-field")
    typed = typed_episode_metrics(("large", "small", "leader"))
    for scenario, expected in (("hetero_10", list(typed)), ("four_nodes_10", [])):
        results = evaluate([entry], scenario, episodes=2, seed=1000, overrides=[("max_cycles", 30)], progress=False)
        block = aggregate(results["potential-field"])
        assert [name for name in block if name not in EPISODE_METRICS] == expected
        table = format_table({"potential-field": block})
        assert all(name in table for name in expected) and ("collisions_type_" in table) == bool(expected)
        if expected:  # the mean over episodes of each episode's value
            values = [r.summary.typed()["energy_j_type_small"] for r in results["potential-field"]]
            assert block["energy_j_type_small"]["mean"] == pytest.approx(np.mean(values))
