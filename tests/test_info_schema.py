"""The info schema (swarm_env.infos) is what every consumer of the infos uses: a key added in
one place only (the engine's arrays, SwarmEnv's dicts, the TorchRL specs) fails here."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.config import RewardConfig
from swarm_env.infos import METRIC_KEYS, info_schema, reward_term_names
from swarm_env.rewards import reward_terms

RADIOS = [{}, {"radio_mac": "aloha", "radio_slots_per_step": 4}]


def _crowded_actions(venv: swarm_env.SwarmVectorEnv) -> np.ndarray:
    """Every robot drives at full speed towards the swarm's centre: contacts and near misses."""
    centre = venv.positions_m.mean(axis=1, keepdims=True)
    bearing = np.arctan2(*(centre - venv.positions_m).transpose(2, 0, 1)[::-1]) - venv.headings_rad
    turn = np.clip(np.angle(np.exp(1j * bearing)) * 2.0, -1.0, 1.0)
    return np.stack([np.ones_like(turn), turn], axis=2)


def test_the_schema_lists_the_reward_terms_then_the_metric_keys_once_each():
    schema = info_schema(RewardConfig())
    names = [key.name for key in schema]
    terms = reward_terms(RewardConfig(), slot_distance_before_m=np.zeros(2), slot_distance_m=np.zeros(2),
                         path_increment_m=np.zeros(2), near_miss_events=np.zeros(2), contacts=np.zeros(2),
                         success=np.zeros(2, dtype=bool), dt_s=0.1)
    assert names == [f"reward_{name}" for name in terms] + [key.name for key in METRIC_KEYS]
    assert reward_term_names(RewardConfig()) == tuple(terms)
    assert len(set(names)) == len(names)
    # the team_* naming convention is the per-copy flag (the docs and the TorchRL groups say so)
    assert all(key.per_robot == (not key.name.startswith("team_")) for key in schema)
    assert all(key.on_reset in ("zero", "measured") and key.dtype in (np.float64, np.int64) for key in schema)


@pytest.mark.parametrize("radio", RADIOS, ids=["ideal", "aloha"])
def test_step_and_reset_infos_are_the_schema_in_order_with_its_dtypes_and_shapes(radio):
    m = 3
    venv = swarm_env.vector_env(n_envs=m, scenario="four_nodes_10", max_cycles=50, **radio)
    n = venv.n_robots
    schema = venv.info_schema
    assert venv.info_keys == tuple(key.name for key in schema)
    _, reset_info = venv.reset(seed=4)
    infos = [reset_info]
    for _ in range(12):
        infos.append(venv.step(_crowded_actions(venv)).info)
    infos.append(venv.reset(copies=[1])[1])
    for info in infos:
        assert list(info) == list(venv.info_keys)
        for key in schema:
            assert info[key.name].dtype == key.dtype, key.name
            assert info[key.name].shape == ((m, n) if key.per_robot else (m,)), key.name


@pytest.mark.parametrize("radio", RADIOS, ids=["ideal", "aloha"])
def test_a_reset_zeroes_exactly_the_schemas_zero_keys_and_measures_the_others(radio):
    m = 3
    venv = swarm_env.vector_env(n_envs=m, scenario="four_nodes_10", max_cycles=50, **radio)
    venv.reset(seed=2)
    counted = {key.name: 0 for key in venv.info_schema}
    for _ in range(15):
        info = venv.step(_crowded_actions(venv)).info
        for name in counted:
            counted[name] += int(np.count_nonzero(info[name]))
    zero_keys = {key.name for key in venv.info_schema if key.on_reset == "zero"}
    # the crowd makes every zeroed key nonzero somewhere, so zeroing it is observable
    assert all(counted[name] > 0 for name in zero_keys - {"reward_success", "reward_energy"})
    before = {name: value.copy() for name, value in info.items()}
    _, reset_info = venv.reset(copies=[0, 2])
    for key in venv.info_schema:
        value = reset_info[key.name]
        assert np.array_equal(value[1], before[key.name][1]), key.name  # the copy not reset keeps its row
        if key.on_reset == "zero":
            assert not value[[0, 2]].any(), key.name
    assert np.array_equal(reset_info["slot_distance_m"][[0, 2]], venv.slot_distance_m[[0, 2]])
    assert not reset_info["energy_j"][[0, 2]].any() and not reset_info["team_energy_j"][[0, 2]].any()
    assert np.array_equal(reset_info["battery_frac"][[0, 2]], np.ones((2, venv.n_robots)))
    summaries = venv.episode_summaries([0, 2])
    # a new episode has its sample 0 only: its summary is that sample's team metrics
    assert reset_info["team_deviation_m"][[0, 2]].tolist() == [s.deviation_m for s in summaries]
    assert reset_info["team_min_separation_m"][[0, 2]].tolist() == [s.min_separation_m for s in summaries]
    measured = {key.name for key in venv.info_schema if key.on_reset == "measured"}
    assert zero_keys | measured == set(venv.info_keys) and not zero_keys & measured


def test_swarm_env_agent_infos_are_the_schema_per_robot_and_per_copy():
    env = swarm_env.parallel_env(scenario="four_nodes_10", max_cycles=20, radio_mac="aloha", radio_slots_per_step=4)
    _, infos = env.reset(seed=3)
    schema = env._engine.info_schema
    for _ in range(5):
        _, _, _, _, infos = env.step({agent: np.array([1.0, 0.3]) for agent in env.agents})
    arrays = env._engine._info_arrays
    for i, agent in enumerate(env.agents):
        assert list(infos[agent]) == [key.name for key in schema]
        for key in schema:
            expected = arrays[key.name][0, i] if key.per_robot else arrays[key.name][0]
            value = infos[agent][key.name]
            assert type(value) is (float if key.dtype is np.float64 else int), key.name
            assert value == expected.item(), key.name
    assert len({id(d) for d in infos.values()}) == len(infos)  # one dict per agent, not shared


def test_the_torchrl_info_specs_are_the_schemas_keys_grouped_per_robot_and_per_copy():
    torch = pytest.importorskip("torch")
    pytest.importorskip("torchrl")
    env = swarm_env.torchrl_env(n_envs=2, scenario="four_nodes_10", max_cycles=5)
    schema = env.engine.info_schema
    robot_spec = env.observation_spec["robots", "info"]
    team_spec = env.observation_spec["info"]
    assert list(robot_spec.keys()) == [key.name for key in schema if key.per_robot]
    assert list(team_spec.keys()) == [key.name for key in schema if not key.per_robot]
    n = env.n_robots
    assert all(spec.dtype == torch.float32 and spec.shape == (2, n) for spec in robot_spec.values())
    assert all(spec.dtype == torch.float32 and spec.shape == (2,) for spec in team_spec.values())


def test_a_reset_listing_every_copy_out_of_order_puts_each_copys_team_metrics_in_its_row():
    venv = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10")
    venv.reset(seed=0)
    _, info = venv.reset(copies=[1, 0], seed=[5, 6])
    summaries = venv.episode_summaries()
    assert info["team_deviation_m"].tolist() == [s.deviation_m for s in summaries]
    assert info["team_min_separation_m"].tolist() == [s.min_separation_m for s in summaries]
    assert summaries[0].deviation_m != summaries[1].deviation_m  # the rows are told apart
