"""The environment against PettingZoo's own test utilities, plus the checks they miss."""

from __future__ import annotations

import os
import pickle
import subprocess
import sys

import numpy as np
import pytest
from pettingzoo.test import (
    api_test,
    max_cycles_test,
    parallel_api_test,
    render_test,
    seed_test,
    state_test,
)
from pettingzoo.utils.conversions import parallel_to_aec

import swarm_env


def _short(**overrides):
    return swarm_env.parallel_env("four_nodes_10", max_cycles=overrides.pop("max_cycles", 120), **overrides)


def test_parallel_api():
    parallel_api_test(_short(), num_cycles=300)


def test_aec_api_checks_observations_in_space():
    api_test(parallel_to_aec(_short()), num_cycles=300)


def test_seed_test_on_aec_form():
    seed_test(lambda: swarm_env.env("four_nodes_10", max_cycles=60), num_cycles=200)


def test_max_cycles():
    max_cycles_test(swarm_env)


def test_render_modes(monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    render_test(lambda render_mode=None: swarm_env.env("one_node_4", max_cycles=20, render_mode=render_mode))


def test_state():
    env = _short()
    state_test(parallel_to_aec(env), env)
    env.reset(seed=1)
    assert env.state_space.contains(env.state())
    assert env.state().shape == (2 * 10 + 2 * 10 + 2 * 4,)


def test_registered_with_pettingzoo():
    import pettingzoo

    if not hasattr(pettingzoo, "make"):
        pytest.skip("this PettingZoo has no registry")
    env = pettingzoo.make("parallel", swarm_env.ENV_ID, scenario="one_node_4")
    assert isinstance(env, swarm_env.SwarmEnv) and len(env.possible_agents) == 4


def _rollout(env, seed, steps, action_seed=123):
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    trace_obs = [np.stack([obs[a] for a in env.possible_agents])]
    trace_rew = []
    for _ in range(steps):
        if not env.agents:
            break
        actions = {a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents}
        obs, rew, _, _, _ = env.step(actions)
        trace_obs.append(np.stack([obs[a] for a in env.possible_agents]))
        trace_rew.append([rew[a] for a in env.possible_agents])
    return np.stack(trace_obs), np.asarray(trace_rew)


def test_strict_multi_step_determinism():
    """PettingZoo's parallel_seed_test compares only the first step; this compares 300."""
    obs_a, rew_a = _rollout(_short(max_cycles=400), seed=7, steps=300)
    obs_b, rew_b = _rollout(_short(max_cycles=400), seed=7, steps=300)
    assert obs_a.shape[0] == 301
    assert obs_a.tobytes() == obs_b.tobytes()
    assert rew_a.tobytes() == rew_b.tobytes()
    obs_c, _ = _rollout(_short(max_cycles=400), seed=8, steps=300)
    assert obs_a.tobytes() != obs_c.tobytes()


def test_determinism_across_processes():
    script = (
        "import numpy as np, swarm_env, hashlib\n"
        "env = swarm_env.parallel_env('four_nodes_10', max_cycles=400)\n"
        "rng = np.random.default_rng(123)\n"
        "obs, _ = env.reset(seed=7)\n"
        "h = hashlib.sha256()\n"
        "for _ in range(300):\n"
        "    obs, rew, *_ = env.step({a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents})\n"
        "    h.update(np.stack([obs[a] for a in env.possible_agents]).tobytes())\n"
        "    h.update(np.array([rew[a] for a in env.possible_agents]).tobytes())\n"
        "print(h.hexdigest())\n"
    )
    digests = {
        subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True).stdout.strip()
        for _ in range(2)
    }
    assert len(digests) == 1


def test_reset_without_seed_continues_the_sequence():
    env = _short()
    first, _ = env.reset(seed=3)
    second, _ = env.reset()
    again, _ = _short().reset(seed=3)
    assert not np.array_equal(first["robot_0"], second["robot_0"])
    assert np.array_equal(first["robot_0"], again["robot_0"])


def test_no_global_random_state_used():
    state = np.random.get_state()[1].copy()
    _rollout(_short(), seed=0, steps=20)
    assert np.array_equal(state, np.random.get_state()[1])


def test_pickle_round_trip_continues_identically():
    env = _short()
    env.reset(seed=5)
    actions = {a: np.array([0.5, -0.2], dtype=np.float32) for a in env.agents}
    env.step(actions)
    clone = pickle.loads(pickle.dumps(env))
    out_a = env.step(actions)
    out_b = clone.step(actions)
    for agent in env.possible_agents:
        assert np.array_equal(out_a[0][agent], out_b[0][agent])
        assert out_a[1][agent] == out_b[1][agent]


def test_spaces_are_the_same_object_every_call():
    env = _short()
    assert env.observation_space("robot_0") is env.observation_space("robot_0")
    assert env.action_space("robot_3") is env.action_space("robot_3")


def test_reset_ignores_unknown_options():
    obs, _ = _short().reset(seed=0, options={"options": 1, "whatever": True})
    assert len(obs) == 10


def test_agents_empty_after_truncation_and_step_then_raises():
    env = _short(max_cycles=5)
    env.reset(seed=0)
    for _ in range(5):
        _, _, term, trunc, _ = env.step({a: np.zeros(2, np.float32) for a in env.agents})
    assert all(trunc.values()) and not any(term.values())
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})


def test_terminate_on_success_ends_for_everyone():
    env = swarm_env.parallel_env("one_node_4", terminate_on_success=True, convergence_tol_m=10.0, success_bonus=2.0)
    env.reset(seed=0)
    _, rewards, term, trunc, _ = env.step({a: np.zeros(2, np.float32) for a in env.agents})
    assert all(term.values()) and not any(trunc.values())
    assert env.agents == []
    assert all(r > 1.0 for r in rewards.values())


def test_info_logs_every_reward_term_by_its_formula_and_they_sum_to_the_reward():
    env = _short(energy_weight=0.5)  # every term non-zero by default but energy (weight 0)
    _, reset_infos = env.reset(seed=0)
    before = env.positions_m
    _, rewards, _, _, infos = env.step({a: np.ones(2, np.float32) for a in env.agents})
    w = env.config.reward
    for i, agent in enumerate(env.possible_agents):
        info = infos[agent]
        terms = {k: v for k, v in info.items() if k.startswith("reward_")}
        assert set(terms) == {f"reward_{t}" for t in ("formation", "deviation", "distance", "energy", "near_miss", "collision", "success")}
        # each term from the step's metrics, as the rewards module's table defines it
        d0, d1 = reset_infos[agent]["slot_distance_m"], info["slot_distance_m"]
        assert d1 == pytest.approx(float(np.hypot(*(env.positions_m[i] - env.slots_m[i]))), abs=1e-12)
        assert terms["reward_formation"] == pytest.approx(w.formation_weight * (d0 - w.shaping_gamma * d1), abs=1e-12)
        assert terms["reward_deviation"] == pytest.approx(-w.deviation_weight * d1 * env.config.physics.dt_s, abs=1e-12)
        step_m = float(np.hypot(*(env.positions_m[i] - before[i])))
        assert terms["reward_distance"] == pytest.approx(-w.distance_weight * step_m, abs=1e-12) and step_m > 0
        # the energy used so far is this first step's
        assert terms["reward_energy"] == pytest.approx(-0.5 * info["energy_j"], abs=1e-12) and info["energy_j"] > 0
        assert terms["reward_near_miss"] == -w.near_miss_weight * info["near_miss_events"]
        assert terms["reward_collision"] == -w.collision_weight * info["contacts"]
        assert terms["reward_success"] == 0.0
        assert sum(terms.values()) == pytest.approx(rewards[agent])
        assert {"slot_distance_m", "team_deviation_m", "team_min_separation_m"} <= set(info)


def test_inactive_nodes_hold_position_under_alternation():
    env = swarm_env.parallel_env("four_nodes_10", noise=False, inactive_command_scale=0.0)
    env.reset(seed=0)
    before = env.positions_m
    active = env.active_nodes[env.node_of_robot]
    env.step({a: np.array([1.0, 0.0], np.float32) for a in env.agents})
    moved = np.linalg.norm(env.positions_m - before, axis=1)
    assert np.all(moved[active] > 0.01)
    # Held robots move only if something pushes them; in the open they stay put.
    assert np.median(moved[~active]) < 1e-6


def test_simultaneous_moves_everyone():
    env = swarm_env.parallel_env("four_nodes_10", activation="simultaneous", noise=False)
    env.reset(seed=0)
    before = env.positions_m
    env.step({a: np.array([1.0, 0.0], np.float32) for a in env.agents})
    env.step({a: np.array([1.0, 0.0], np.float32) for a in env.agents})
    assert np.all(np.linalg.norm(env.positions_m - before, axis=1) > 0.02)


@pytest.mark.parametrize("mode", ["rgb_array"])
def test_rgb_frame_divisible_by_16(mode, monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    env = swarm_env.parallel_env("dense_20", render_mode=mode)
    env.reset(seed=0)
    env.step({a: np.zeros(2, np.float32) for a in env.agents})
    frame = env.render()
    assert frame.shape[0] % 16 == 0 and frame.shape[1] % 16 == 0 and frame.dtype == np.uint8
    env.close()


def test_sdl_env_not_required_for_headless_rgb():
    # render works without a display and without the test setting SDL_VIDEODRIVER itself.
    env_vars = {k: v for k, v in os.environ.items() if k != "SDL_VIDEODRIVER"}
    code = (
        "import numpy as np, swarm_env\n"
        "env = swarm_env.parallel_env('one_node_4', render_mode='rgb_array')\n"
        "env.reset(seed=0)\n"
        "print(env.render().shape)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env_vars, check=True)
    assert "3)" in out.stdout
