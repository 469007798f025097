"""Reward preset ``v2`` (issue 33, item 1): each added term pinned by its closed form, the v1
preset left as it was, the terms as the engine pays them, and a short check that v2 ranks
standing still and the jittering controller below the controller (docs/training.md, "Reward v2").
"""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.config import RewardConfig, RewardPreset, SwarmConfig
from swarm_env.infos import reward_term_names
from swarm_env.rewards import reward_terms, total_reward

V1_TERMS = ["formation", "deviation", "distance", "energy", "near_miss", "collision", "success"]
V2 = RewardConfig(reward_preset="v2", settled_bonus=2.0, settled_speed_mps=0.01, in_slot_distance_weight=30.0,
                  final_deviation_weight=40.0)


def _terms(config: RewardConfig, episode_end=(False, False, True, False), dt_s: float = 0.1) -> dict[str, np.ndarray]:
    # robot 0: in the slot and still; 1: in the slot, moving; 2: out of the slot, still, episode ends;
    # 3: exactly at the tolerance (not inside) and still
    return reward_terms(
        config,
        slot_distance_before_m=np.array([0.02, 0.03, 0.3, 0.05]),
        slot_distance_m=np.array([0.02, 0.04, 0.3, 0.05]),
        path_increment_m=np.array([0.0005, 0.004, 0.0, 0.0]),
        near_miss_events=np.zeros(4),
        contacts=np.zeros(4),
        success=np.zeros(4, bool),
        dt_s=dt_s,
        episode_end=np.array(episode_end),
        slot_tolerance_m=0.05,
    )


def test_v1_is_the_default_and_pays_exactly_the_old_terms():
    assert RewardConfig().reward_preset is RewardPreset.V1
    assert list(_terms(RewardConfig())) == V1_TERMS
    assert list(reward_term_names(RewardConfig())) == V1_TERMS
    # the v2-only weights change nothing under v1
    changed = RewardConfig(settled_bonus=9.0, in_slot_distance_weight=9.0, final_deviation_weight=9.0)
    for name, value in _terms(changed).items():
        np.testing.assert_array_equal(value, _terms(RewardConfig())[name])


def test_v2_adds_its_terms_after_v1s_and_keeps_v1s_values():
    terms = _terms(V2)
    assert list(terms) == [*V1_TERMS, "settled", "in_slot_distance", "final_deviation"]
    assert list(reward_term_names(V2)) == list(terms)
    v1 = _terms(RewardConfig(**{**V2.__dict__, "reward_preset": "v1"}))
    for name in V1_TERMS:
        np.testing.assert_array_equal(terms[name], v1[name])


def test_settled_pays_per_second_inside_the_tolerance_below_the_speed():
    # still = path < 0.01 m/s * 0.1 s = 0.001 m: robot 0 only (robot 3 sits at the tolerance, not inside)
    np.testing.assert_allclose(_terms(V2)["settled"], [2.0 * 0.1, 0.0, 0.0, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(_terms(V2, dt_s=0.2)["settled"][0], 2.0 * 0.2, rtol=1e-15)  # per second


def test_in_slot_distance_charges_the_path_only_inside_the_tolerance():
    np.testing.assert_allclose(_terms(V2)["in_slot_distance"], [-30.0 * 0.0005, -30.0 * 0.004, 0.0, 0.0],
                               rtol=1e-15, atol=0)


def test_final_deviation_charges_the_slot_distance_on_the_last_step_only():
    np.testing.assert_allclose(_terms(V2)["final_deviation"], [0.0, 0.0, -40.0 * 0.3, 0.0], rtol=1e-15, atol=0)
    ends = _terms(V2, episode_end=(True, True, True, True))["final_deviation"]
    np.testing.assert_allclose(ends, -40.0 * np.array([0.02, 0.04, 0.3, 0.05]), rtol=1e-15, atol=0)
    assert np.all(_terms(V2, episode_end=(False,) * 4)["final_deviation"] == 0.0)


def test_v2_total_is_the_sum_of_all_ten_terms():
    terms = _terms(V2)
    np.testing.assert_allclose(total_reward(V2, terms, team_size=4), sum(np.broadcast_to(value, (4,)) for value in terms.values()),
                               rtol=0, atol=1e-12)


def test_jittering_in_the_slot_costs_more_than_stopping_there():
    # one step in the slot: stopped earns the settled bonus, moving 1 cm pays distance and loses it
    config = RewardConfig(reward_preset="v2")
    stopped = _terms(config, episode_end=(False,) * 4)
    moving = reward_terms(config, slot_distance_before_m=np.array([0.02]), slot_distance_m=np.array([0.02]),
                          path_increment_m=np.array([0.01]), near_miss_events=np.zeros(1), contacts=np.zeros(1),
                          success=np.zeros(1, bool), dt_s=0.1, slot_tolerance_m=0.05)
    assert total_reward(config, moving, 1)[0] < total_reward(config, stopped, 4)[0]  # robot 0 of _terms: 2 cm off, still


@pytest.mark.parametrize("bad", [{"reward_preset": "v3"}, {"settled_bonus": -1.0}, {"final_deviation_weight": -0.1},
                                 {"in_slot_distance_weight": -2.0}, {"settled_speed_mps": -0.01}])
def test_bad_v2_fields_are_refused_naming_the_field(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        RewardConfig(**bad)


def test_preset_round_trips_through_the_config_dict():
    config = swarm_env.scenario_config("four_nodes_10").with_overrides(reward_preset="v2")
    assert config.reward.reward_preset is RewardPreset.V2
    assert SwarmConfig.from_dict(config.to_dict()) == config
    # a saved config without the field (written before v2 existed) loads as v1
    old = config.to_dict()
    for name in ("reward_preset", "settled_bonus", "settled_speed_mps", "in_slot_distance_weight",
                 "final_deviation_weight"):
        del old["reward"][name]
    assert SwarmConfig.from_dict(old).reward == RewardConfig()


def test_the_engine_pays_the_final_deviation_on_the_horizon_step_only():
    config = swarm_env.scenario_config("four_nodes_10").with_overrides(reward_preset="v2", max_cycles=3)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=[5, 6])
    actions = np.zeros((2, config.n_robots, 2))
    for step in range(3):
        _, rewards, _, truncated, info = venv.step(actions)
        expected = -config.reward.final_deviation_weight * info["slot_distance_m"] if step == 2 else 0.0
        np.testing.assert_array_equal(info["reward_final_deviation"], np.zeros_like(rewards) + expected)
        assert truncated.all() == (step == 2)
    # standing still off the slot earns no settled bonus and pays no in-slot distance
    assert np.all(info["slot_distance_m"] > 0.05) and np.all(info["reward_settled"] == 0.0)


def _consistency_tool():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "tools" / "reward_consistency.py"
    spec = importlib.util.spec_from_file_location("reward_consistency", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_tools_scores_rank_by_key_and_tau_is_one_for_the_same_order():
    tool = _consistency_tool()
    budget = {"collisions": 2.0, "near_miss_events": 3.0, "distance_travelled_m": 12.0}
    rows = {  # a: within budget, low deviation; b: within, higher; c: over distance; d: over safety
        "a": {"deviation_m": 0.02, "distance_travelled_m": 10.0, "collisions": 1.0, "near_miss_events": 3.0},
        "b": {"deviation_m": 0.30, "distance_travelled_m": 5.0, "collisions": 0.0, "near_miss_events": 0.0},
        "c": {"deviation_m": 0.01, "distance_travelled_m": 20.0, "collisions": 0.0, "near_miss_events": 0.0},
        "d": {"deviation_m": 0.01, "distance_travelled_m": 9.0, "collisions": 5.0, "near_miss_events": 3.0},
    }
    selection = [tool.selection_key(rows[name], budget) for name in "abcd"]
    np.testing.assert_array_equal(tool.key_ranks(selection), [1, 2, 3, 4])
    by_budget = [tool.budget_key(rows[name], budget) for name in "abcd"]
    np.testing.assert_array_equal(tool.key_ranks(by_budget), [2, 3, 4, 1])  # safety does not count there
    assert tool.tau_of([4.0, 3.0, 2.0, 1.0], selection) == pytest.approx(1.0)
    assert tool.tau_of([1.0, 2.0, 3.0, 4.0], selection) == pytest.approx(-1.0)


def test_v2_ranks_standing_still_and_the_jittering_controller_below_the_controller():
    # one full episode (the controller settles late: at a shortened horizon nobody is in the slot yet)
    tool = _consistency_tool()
    seeds = [1000]  # a tuning seed
    config = swarm_env.scenario_config("four_nodes_10").with_overrides(reward_preset="v2")
    returns = {spec: tool.mean_return(tool.run_policy(config, spec, seeds))
               for spec in ("potential-field", "zero", "potential-field+noise0.3")}
    assert returns["zero"] < returns["potential-field"]
    assert returns["potential-field+noise0.3"] < returns["potential-field"]


def test_settled_needs_a_speed_strictly_below_the_bound():
    config = RewardConfig(reward_preset="v2", settled_speed_mps=0.01)
    at_bound = config.settled_speed_mps * 0.1  # the path of a robot at exactly the speed bound for one step
    terms = reward_terms(config, slot_distance_before_m=np.array([0.01, 0.01]), slot_distance_m=np.array([0.01, 0.01]),
                         path_increment_m=np.array([at_bound, np.nextafter(at_bound, 0.0)]),
                         near_miss_events=np.zeros(2), contacts=np.zeros(2), success=np.zeros(2, bool), dt_s=0.1,
                         slot_tolerance_m=0.05)
    np.testing.assert_array_equal(terms["settled"], [0.0, config.settled_bonus * 0.1])


def test_the_engine_reads_the_metrics_tolerance_and_pays_the_final_term_on_success_too():
    # a tolerance wider than the arena: every robot is in its slot, so standing still is settled, and
    # the episode terminates on success at the first step, which ends it
    config = swarm_env.scenario_config("four_nodes_10").with_overrides(
        reward_preset="v2", convergence_tol_m=10.0, terminate_on_success=True)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=[5, 6])
    _, _, terminated, truncated, info = venv.step(np.zeros((2, config.n_robots, 2)))
    assert terminated.all() and not truncated.any()
    bonus = config.reward.settled_bonus * config.physics.dt_s
    np.testing.assert_array_equal(info["reward_settled"], np.full((2, config.n_robots), bonus))
    np.testing.assert_array_equal(info["reward_final_deviation"],
                                  -config.reward.final_deviation_weight * info["slot_distance_m"])


def _rollout(config: SwarmConfig, steps: int = 20) -> list:
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=[11, 12])
    actions = np.random.default_rng(3).uniform(-1.0, 1.0, size=(steps, 2, config.n_robots, 2))
    return [venv.step(a) for a in actions]


def test_v1_episodes_are_bit_identical_whatever_the_v2_weights_and_v2_only_adds_terms():
    base = swarm_env.scenario_config("four_nodes_10")
    v1 = _rollout(base)
    v1_other_weights = _rollout(base.with_overrides(settled_bonus=7.0, in_slot_distance_weight=3.0,
                                                    final_deviation_weight=1.0, settled_speed_mps=0.2))
    v2 = _rollout(base.with_overrides(reward_preset="v2"))
    for one, other, new in zip(v1, v1_other_weights, v2):
        np.testing.assert_array_equal(one.rewards, other.rewards)
        assert list(one.info) == list(other.info)
        np.testing.assert_array_equal(one.observations, new.observations)  # the reward does not steer the physics
        for name in V1_TERMS:
            np.testing.assert_array_equal(one.info[f"reward_{name}"], new.info[f"reward_{name}"])
        added = sum(new.info[f"reward_{name}"] for name in ("settled", "in_slot_distance", "final_deviation"))
        np.testing.assert_allclose(new.rewards, one.rewards + added, rtol=0, atol=1e-12)
