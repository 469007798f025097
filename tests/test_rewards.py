"""Reward terms pinned by closed forms (the contract in ``swarm_env/rewards.py`` and ``env.py``).

Each term's sign, unit and ``dt`` scaling on chosen numbers; ``team_mix`` as an exact
interpolation; a scripted two-robot episode whose every reward is recomputed by hand from the
true positions (independently of the engine's metrics and reward code); the potential-based
shaping telescoping over an episode to ``w (d_0 - gamma^T d_T)``; and the previous-distance
state right after full and partial resets of the vector engine.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import by_hand_distances, line_config

import swarm_env
from swarm_env.config import RewardConfig
from swarm_env.rewards import reward_terms, total_reward

WEIGHTS = RewardConfig(
    formation_weight=10.0, deviation_weight=2.0, distance_weight=0.5, near_miss_weight=3.0,
    collision_weight=7.0, team_mix=0.0, shaping_gamma=0.9, success_bonus=4.0, energy_weight=0.25,
)


def _terms(dt_s: float = 0.1, config: RewardConfig = WEIGHTS) -> dict[str, np.ndarray]:
    return reward_terms(
        config,
        slot_distance_before_m=np.array([0.5, 0.2, 0.3]),
        slot_distance_m=np.array([0.4, 0.25, 0.3]),
        path_increment_m=np.array([0.02, 0.0, 0.01]),
        near_miss_events=np.array([1, 0, 2]),
        contacts=np.array([0, 1, 3]),
        success=np.array([False, True, True]),
        dt_s=dt_s,
        energy_j=np.array([0.4, 0.0, 1.2]),
    )


def test_each_term_has_the_documented_sign_unit_and_dt_scaling():
    terms = _terms()
    assert list(terms) == ["formation", "deviation", "distance", "energy", "near_miss", "collision", "success"]
    # formation: w (gamma Phi(s') - Phi(s)), Phi = -d: approaching pays, receding costs
    np.testing.assert_allclose(terms["formation"], 10.0 * (np.array([0.5, 0.2, 0.3]) - 0.9 * np.array([0.4, 0.25, 0.3])),
                               rtol=0, atol=1e-12)
    assert terms["formation"][0] > 0 > terms["formation"][1]
    # deviation: -w d dt, per metre per second
    np.testing.assert_allclose(terms["deviation"], -2.0 * np.array([0.4, 0.25, 0.3]) * 0.1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(_terms(dt_s=0.25)["deviation"], 2.5 * terms["deviation"], rtol=1e-12)
    np.testing.assert_array_equal(_terms(dt_s=0.25)["formation"], terms["formation"])  # shaping has no dt
    np.testing.assert_allclose(terms["distance"], [-0.01, 0.0, -0.005], rtol=0, atol=1e-12)
    np.testing.assert_allclose(terms["energy"], [-0.1, 0.0, -0.3], rtol=0, atol=1e-12)  # per joule, no dt
    np.testing.assert_array_equal(terms["near_miss"], [-3.0, 0.0, -6.0])
    np.testing.assert_array_equal(terms["collision"], [0.0, -7.0, -21.0])
    np.testing.assert_array_equal(terms["success"], [0.0, 4.0, 4.0])


def test_shaping_is_zero_for_a_robot_that_holds_its_slot_only_without_discount():
    held = dict(slot_distance_before_m=np.array([0.3]), slot_distance_m=np.array([0.3]), path_increment_m=np.zeros(1),
                near_miss_events=np.zeros(1), contacts=np.zeros(1), success=np.zeros(1, bool), dt_s=0.1)
    undiscounted = RewardConfig(shaping_gamma=1.0, formation_weight=10.0)
    assert reward_terms(undiscounted, **held)["formation"][0] == 0.0
    # with gamma < 1, standing off the slot still pays a little: w (1 - gamma) d
    assert reward_terms(WEIGHTS, **held)["formation"][0] == pytest.approx(10.0 * 0.1 * 0.3, abs=1e-12)


def test_without_an_energy_input_the_energy_term_is_zero():
    # a caller that models no energy (energy_j omitted) is charged nothing, whatever the weight
    held = dict(slot_distance_before_m=np.array([0.3, 0.1]), slot_distance_m=np.array([0.3, 0.1]),
                path_increment_m=np.zeros(2), near_miss_events=np.zeros(2), contacts=np.zeros(2),
                success=np.zeros(2, bool), dt_s=0.1)
    terms = reward_terms(WEIGHTS, **held)
    assert np.all(terms["energy"] == 0.0)
    np.testing.assert_array_equal(total_reward(WEIGHTS, terms, team_size=2), terms["formation"] + terms["deviation"])


@pytest.mark.parametrize("mix", [0.0, 0.25, 1.0])
def test_team_mix_interpolates_exactly_between_own_and_team_mean(mix):
    terms = {"a": np.array([1.0, 3.0, -2.0, 6.0]), "b": np.array([0.5, 0.5, 0.0, 0.0])}
    own = np.array([1.5, 3.5, -2.0, 6.0])
    team_mean = np.array([2.5, 2.5, 2.0, 2.0])  # teams of two: rows (0, 1) and (2, 3)
    got = total_reward(RewardConfig(team_mix=mix), terms, team_size=2)
    np.testing.assert_allclose(got, (1.0 - mix) * own + mix * team_mean, rtol=0, atol=1e-12)


def _hand_rewards(cfg, d_before, d_after, step_m, mix):
    """(N,) total rewards by the contract, from plain floats (no near-misses, no contacts)."""
    r = cfg.reward
    own = [
        r.formation_weight * (db - r.shaping_gamma * da) - r.deviation_weight * da * cfg.physics.dt_s - r.distance_weight * s
        for db, da, s in zip(d_before, d_after, step_m)
    ]
    mean = sum(own) / len(own)
    return [(1.0 - mix) * o + mix * mean for o in own]


def test_a_scripted_two_robot_episode_pays_the_rewards_computed_by_hand():
    cfg = line_config(team_mix=0.3, shaping_gamma=0.9, max_cycles=25, activation="simultaneous")
    env = swarm_env.SwarmEnv(cfg)
    _, infos = env.reset(seed=4)
    positions, slots = env.positions_m, env.slots_m
    before = by_hand_distances(positions, slots)
    assert [infos[a]["slot_distance_m"] for a in env.possible_agents] == pytest.approx(before, abs=1e-12)
    actions = {"robot_0": np.array([0.8, 0.3]), "robot_1": np.array([-0.5, -0.6])}
    steps = 0
    while env.agents:
        _, rewards, _, _, infos = env.step(actions)
        after = by_hand_distances(env.positions_m, env.slots_m)
        moved = [math.hypot(*(p - q)) for p, q in zip(env.positions_m, positions)]
        assert all(infos[a]["near_miss_events"] == 0 and infos[a]["contacts"] == 0 for a in env.possible_agents)
        want = _hand_rewards(cfg, before, after, moved, 0.3)
        assert [rewards[a] for a in env.possible_agents] == pytest.approx(want, rel=1e-9, abs=1e-12), steps
        for i, agent in enumerate(env.possible_agents):
            info = infos[agent]
            assert info["reward_formation"] == pytest.approx(10.0 * (before[i] - 0.9 * after[i]), abs=1e-12)
            assert info["reward_deviation"] == pytest.approx(-1.0 * after[i] * 0.1, abs=1e-12)
            assert info["reward_distance"] == pytest.approx(-0.5 * moved[i], abs=1e-12)
        positions, before = env.positions_m, after
        steps += 1
    assert steps == 25 and max(moved) > 0.01  # the robots did move: the terms were not all zero


@pytest.mark.parametrize("gamma", [0.9, 1.0])
def test_shaping_telescopes_to_the_discounted_potential_difference(gamma):
    # sum_t gamma^t (gamma Phi_{t+1} - Phi_t) = gamma^T Phi_T - Phi_0, Phi = -(slot distance)
    cfg = line_config(2, 3, shaping_gamma=gamma, max_cycles=40, noise=True)
    env = swarm_env.SwarmEnv(cfg)
    _, infos = env.reset(seed=9)
    d0 = np.array([infos[a]["slot_distance_m"] for a in env.possible_agents])
    rng = np.random.default_rng(0)
    discounted = np.zeros(cfg.n_robots)
    t = 0
    while env.agents:
        _, _, _, _, infos = env.step({a: rng.uniform(-1, 1, 2) for a in env.agents})
        discounted += gamma**t * np.array([infos[a]["reward_formation"] for a in env.possible_agents])
        t += 1
    d_end = np.array(by_hand_distances(env.positions_m, env.slots_m))
    np.testing.assert_allclose(discounted, 10.0 * (d0 - gamma**t * d_end), rtol=0, atol=1e-9)
    assert np.all(np.abs(d_end - d0) > 1e-3)  # the potentials moved: the identity is not 0 = 0


def _formation_by_hand(cfg, before_m, positions_m, slots_m):
    after = np.array([by_hand_distances(p, s) for p, s in zip(positions_m, slots_m)])
    return cfg.reward.formation_weight * (before_m - cfg.reward.shaping_gamma * after), after


def test_the_previous_distance_restarts_with_each_copy_after_full_and_partial_resets():
    cfg = line_config(1, 3, max_cycles=6, shaping_gamma=0.9)
    venv = swarm_env.SwarmVectorEnv(cfg, n_envs=3)
    venv.reset(seed=2)
    before = np.array([by_hand_distances(p, s) for p, s in zip(venv.positions_m, venv.slots_m)])
    rng = np.random.default_rng(1)
    checked_restarts = 0
    for t in range(20):
        restart: list[int] = np.flatnonzero(venv.ended).tolist()
        if t in (3, 11):
            restart = sorted(set(restart) | {1})  # copy 1 restarted mid-episode
        if t == 15:
            venv.reset(seed=[5, 6, 7])  # all copies at once
            restart = [0, 1, 2]
        elif restart:
            venv.reset(copies=restart)
        for k in restart:  # the distance after the reset is the reference of the next step
            before[k] = by_hand_distances(venv.positions_m[k], venv.slots_m[k])
            checked_restarts += 1
        out = venv.step(rng.uniform(-1, 1, (3, cfg.n_robots, 2)))
        want, after = _formation_by_hand(cfg, before, venv.positions_m, venv.slots_m)
        np.testing.assert_allclose(out.info["reward_formation"], want, rtol=0, atol=1e-12, err_msg=f"step {t}")
        before = after
    assert checked_restarts >= 8
