"""The per-agent info dicts of ``SwarmEnv`` are exactly a straightforward per-robot construction
from the engine's info arrays: same agents, keys in schema order, values bit for bit, Python types."""

from __future__ import annotations

import importlib
from typing import Any

import numpy as np
import pytest

import swarm_env
from swarm_env.config import RewardConfig
from swarm_env.infos import info_schema

env_module = importlib.import_module("swarm_env.env")  # the module (``swarm_env.env`` is the AEC factory)


def reference_infos(agents: list[str], info: dict[str, np.ndarray], schema: tuple) -> dict[str, dict[str, Any]]:
    """Robot by robot, key by key: the robot's own value of a per-robot key, its copy's of a
    per-copy key, each as the Python number ``.item()`` gives."""
    return {
        agent: {key.name: (info[key.name][0, i] if key.per_robot else info[key.name][0]).item() for key in schema}
        for i, agent in enumerate(agents)
    }


def assert_identical_infos(actual: dict[str, dict[str, Any]], expected: dict[str, dict[str, Any]]) -> None:
    """Same agents in the same order, each dict its own object with the same keys in the same
    order, every value of the same type and the same bits (``repr`` tells -0.0 from 0.0 and
    shows NaN)."""
    assert list(actual) == list(expected)
    assert len({id(d) for d in actual.values()}) == len(actual)  # one dict per agent, not shared
    for agent, expected_info in expected.items():
        got = actual[agent]
        assert type(got) is dict, agent
        assert list(got) == list(expected_info), agent
        for name, value in expected_info.items():
            assert type(got[name]) is type(value), (agent, name, type(got[name]), type(value))
            assert repr(got[name]) == repr(value), (agent, name, got[name], value)


def run_and_compare(env: swarm_env.SwarmEnv, steps: int, seed: int) -> list[str]:
    """Reset and step ``env`` under random actions, comparing every reset's and step's infos
    with :func:`reference_infos`; returns the per-robot keys that took the sparse path at least
    once (few robots differing from robot 0) on a swarm of at least ``SPARSE_MIN_ROBOTS``."""
    engine = env._engine
    schema = engine.info_schema
    _, infos = env.reset(seed=seed)
    assert_identical_infos(infos, reference_infos(env.agents, engine._info_arrays, schema))
    rng = np.random.default_rng(seed)
    space = env.action_space(env.possible_agents[0])
    sparse_keys = set()
    for _ in range(steps):
        agents = list(env.agents)
        actions = {agent: rng.uniform(space.low, space.high).astype(space.dtype) for agent in agents}
        *_, infos = env.step(actions)
        arrays = engine._info_arrays
        assert_identical_infos(infos, reference_infos(agents, arrays, schema))
        for key in schema:
            if key.per_robot:
                n_differing = np.count_nonzero(env_module._differs_from_first(arrays[key.name][0]))
                if n_differing <= env_module.SPARSE_MAX_FRACTION * len(agents):
                    sparse_keys.add(key.name)
        if not env.agents:
            env.reset(seed=seed + 1)
    return sorted(sparse_keys)


@pytest.mark.parametrize("scenario, n_robots, overrides", [
    ("four_nodes_10", 10, {"radio_mac": "aloha", "radio_slots_per_step": 4}),
    ("four_nodes_10", 150, {}),
    ("hetero_10", None, {}),
])
def test_agent_infos_equal_a_robot_by_robot_construction(scenario, n_robots, overrides):
    env = swarm_env.parallel_env(scenario, n_robots=n_robots, max_cycles=6, **overrides)
    sparse_keys = run_and_compare(env, steps=8, seed=4)
    if env.config.n_robots >= env_module.SPARSE_MIN_ROBOTS:
        # both paths ran: some keys sparse (e.g. the zero near-miss events), some written densely
        assert sparse_keys and "slot_distance_m" not in sparse_keys


def test_agent_infos_with_the_safety_filter_keep_the_flags_python_bools():
    env = swarm_env.parallel_env("four_nodes_10", n_robots=12, max_cycles=4, safety_filter="cbf")
    run_and_compare(env, steps=3, seed=2)
    *_, infos = env.step({agent: np.array([1.0, 0.0], np.float32) for agent in env.agents})
    assert all(type(info["safety_relaxed"]) is bool for info in infos.values())


@pytest.mark.parametrize("n_robots", [5, 100])  # below and above SPARSE_MIN_ROBOTS
def test_agent_infos_keep_the_bits_of_signed_zeros_nans_and_lone_differing_robots(n_robots):
    schema = info_schema(RewardConfig(), safety_filter=True)
    assert env_module.SPARSE_MIN_ROBOTS > 5 and env_module.SPARSE_MIN_ROBOTS <= 100
    agents = [f"robot_{i}" for i in range(n_robots)]
    info = {key.name: np.zeros((1, n_robots) if key.per_robot else 1, dtype=key.dtype) for key in schema}
    info["slot_distance_m"][0, 3] = -0.0  # equal to 0.0 but not the same bits
    info["energy_j"][0] = np.nan
    info["energy_j"][0, 1] = -np.nan
    info["contacts"][0, n_robots - 1] = 2
    info["safety_relaxed"][0, 2] = True
    info["battery_frac"][0] = np.linspace(0.0, 1.0, n_robots)
    info["team_deviation_m"][0] = 0.25
    infos = env_module._agent_infos(agents, info, schema)
    assert_identical_infos(infos, reference_infos(agents, info, schema))
    assert repr(infos["robot_3"]["slot_distance_m"]) == "-0.0" and repr(infos["robot_4"]["slot_distance_m"]) == "0.0"
    assert infos[agents[-1]]["contacts"] == 2 and infos[agents[0]]["contacts"] == 0
    assert infos["robot_2"]["safety_relaxed"] is True and infos["robot_0"]["safety_relaxed"] is False


def plant(infos: dict[str, dict[str, Any]], change: str) -> dict[str, dict[str, Any]]:
    """A copy of ``infos`` with one planted change in the last agent's dict."""
    planted = {agent: dict(info) for agent, info in infos.items()}
    last = planted[list(planted)[-1]]
    if change == "wrong value":
        last["slot_distance_m"] += 1e-12
    elif change == "signed zero":
        last["reward_energy"] = -last["reward_energy"] if last["reward_energy"] == 0.0 else 0.0
    elif change == "missing key":
        del last["contacts"]
    elif change == "key order":
        last["slot_distance_m"] = last.pop("slot_distance_m")
    elif change == "numpy float":
        last["energy_j"] = np.float64(last["energy_j"])
    elif change == "float for int":
        last["contacts"] = float(last["contacts"])
    elif change == "numpy int":
        last["packets_sent"] = np.int64(last["packets_sent"])
    elif change == "shared dict":
        planted[list(planted)[-1]] = planted[list(planted)[0]]
    return planted


@pytest.mark.parametrize("change", ["wrong value", "signed zero", "missing key", "key order", "numpy float",
                                    "float for int", "numpy int", "shared dict"])
def test_the_comparison_catches_a_planted_change(change):
    env = swarm_env.parallel_env("four_nodes_10", n_robots=10, max_cycles=4)
    env.reset(seed=1)
    *_, infos = env.step({agent: np.array([0.5, 0.5], np.float32) for agent in env.agents})
    expected = reference_infos(env.possible_agents, env._engine._info_arrays, env._engine.info_schema)
    assert_identical_infos(infos, expected)
    with pytest.raises(AssertionError):
        assert_identical_infos(plant(infos, change), expected)


def test_differs_from_first_compares_every_float_width_by_bits():
    """A signed zero differs from zero and a NaN equals a NaN of the same bits, in float32 as in
    float64 (a float32 -0.0 compared by value would be written as the template's 0.0)."""
    from swarm_env.env import _differs_from_first

    for dtype in (np.float32, np.float64):
        column = np.array([0.0, -0.0, 0.0, 1.0], dtype=dtype)
        assert _differs_from_first(column).tolist() == [False, True, False, True]
        nan = np.array([np.nan, np.nan, 0.0], dtype=dtype)
        assert _differs_from_first(nan).tolist() == [False, False, True]
    assert _differs_from_first(np.array([3, 3, 4])).tolist() == [False, False, True]
