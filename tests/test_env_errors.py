"""Bad input gets a clear error naming what is wrong, and leaves the state unchanged."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env


def _env():
    env = swarm_env.parallel_env("one_node_4")
    env.reset(seed=0)
    env.step({a: np.array([0.3, 0.1], np.float32) for a in env.agents})
    return env


def _good(env):
    return {a: np.array([0.5, -0.5], np.float32) for a in env.agents}


@pytest.mark.parametrize(
    ("mutate", "pattern"),
    [
        (lambda acts: acts.pop("robot_2"), r"missing: \['robot_2'\]"),
        (lambda acts: acts.update(robot_9=np.zeros(2)), r"unknown: \['robot_9'\]"),
        (lambda acts: acts.update(robot_1=np.zeros(3)), r"shape \(2,\).*robot_1"),
        (lambda acts: acts.update(robot_0=np.array([np.nan, 0.0])), r"NaN or inf.*robot_0"),
        (lambda acts: acts.update(robot_3=np.array([0.0, np.inf])), r"NaN or inf.*robot_3"),
        (lambda acts: acts.update(robot_3="fast"), r"robot_3"),
    ],
)
def test_bad_actions_raise_and_leave_the_state_unchanged(mutate, pattern):
    env, reference = _env(), _env()
    actions = _good(env)
    mutate(actions)
    before_positions, before_time = env.positions_m, env.time_s
    with pytest.raises(ValueError, match=pattern):
        env.step(actions)
    assert np.array_equal(env.positions_m, before_positions) and env.time_s == before_time
    # The rejected call consumed no randomness: the next good step matches an untouched twin.
    obs, rew, *_ = env.step(_good(env))
    obs_ref, rew_ref, *_ = reference.step(_good(reference))
    for agent in env.possible_agents:
        assert np.array_equal(obs[agent], obs_ref[agent]) and rew[agent] == rew_ref[agent]


def test_actions_outside_the_box_are_clipped():
    env, twin = _env(), _env()
    env.step({a: np.array([7.0, -3.0], np.float32) for a in env.agents})
    twin.step({a: np.array([1.0, -1.0], np.float32) for a in twin.agents})
    assert np.array_equal(env.positions_m, twin.positions_m)
    assert np.all(np.abs(env.commands.normalised) <= 1.0)


def test_step_before_reset_asks_for_reset():
    with pytest.raises(RuntimeError, match="reset"):
        swarm_env.parallel_env("one_node_4").step({})


def test_non_dict_actions():
    env = _env()
    with pytest.raises(ValueError, match="dict"):
        env.step([np.zeros(2)] * 4)


@pytest.mark.parametrize("seed", [-1, 1.5, "7", True])
def test_bad_seed(seed):
    with pytest.raises(ValueError, match="seed"):
        swarm_env.parallel_env("one_node_4").reset(seed=seed)


def test_bad_render_mode():
    with pytest.raises(ValueError, match="render_mode"):
        swarm_env.parallel_env("one_node_4", render_mode="ascii")


def test_spawn_region_too_small_names_the_field():
    with pytest.raises(ValueError, match="spawn_region_m"):
        swarm_env.parallel_env("dense_20", spawn_region_m=(1.0, 1.0, 1.2, 1.2)).reset(seed=0)
