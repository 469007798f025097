"""Discrete actions (issue 34 item 1): the action table, its validation, the lookup, every face."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test

import swarm_env
from swarm_env.actuation import default_action_fractions, discrete_actions, nearest_entries

DISCRETE = {"action_type": "discrete"}
TABLE = ((0.0, 0.0), (0.1, 0.0), (0.05, -1.8), (-0.2, 3.6))


def _limits(config) -> np.ndarray:
    return np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])


# -- the table ------------------------------------------------------------------------------


def test_default_table_is_at_most_15_commands_within_the_limits_with_stop():
    config = swarm_env.make_config("four_nodes_10", **DISCRETE)
    table = swarm_env.action_table(config)
    assert table.shape == (15, 2) and table.dtype == np.float64
    assert np.all(np.abs(table) <= _limits(config) + 1e-12)
    assert (table == 0.0).all(axis=1).sum() == 1  # exactly one stop row
    np.testing.assert_allclose(table, default_action_fractions() * _limits(config))
    assert len({tuple(row) for row in table.tolist()}) == 15


def test_default_table_follows_the_robot_limits():
    config = swarm_env.make_config("four_nodes_10", max_speed_mps=0.1, max_turn_rate_radps=2.0)
    np.testing.assert_allclose(swarm_env.action_table(config), default_action_fractions() * [0.1, 2.0])


def test_a_configured_table_is_read_as_given_and_round_trips():
    config = swarm_env.make_config("four_nodes_10", action_type="discrete", action_table=[list(r) for r in TABLE])
    np.testing.assert_array_equal(swarm_env.action_table(config), np.array(TABLE))
    again = swarm_env.SwarmConfig.from_yaml(config.to_yaml())
    assert again == config and again.control.action_type == "discrete"


@pytest.mark.parametrize(
    ("overrides", "words"),
    [
        ({"action_type": "multi"}, ["action_type", "'continuous', 'discrete'"]),
        ({"action_table": [[0.1, float("nan")]]}, ["action_table", "finite"]),
        ({"action_table": [[0.1, 0.0, 1.0]]}, ["action_table", "pairs"]),
        ({"action_table": [[0.1, 0.0], [0.1, 0.0]]}, ["action_table", "twice"]),
        ({"action_table": [[0.0, 0.0], [0.25, 0.0]]}, ["action_table", "row 1", "max_speed_mps = 0.2"]),
        ({"action_table": [[0.0, -4.0]]}, ["action_table", "row 0", "max_turn_rate_radps = 3.6"]),
    ],
)
def test_bad_tables_and_types_are_refused_naming_the_field(overrides, words):
    with pytest.raises(ValueError) as error:
        swarm_env.make_config("four_nodes_10", **overrides)
    for word in words:
        assert word in str(error.value)


def test_the_default_stays_continuous():
    env = swarm_env.parallel_env("four_nodes_10")
    assert env.config.control.action_type == "continuous"
    assert isinstance(env.action_space("robot_0"), gymnasium.spaces.Box)


# -- the lookup -----------------------------------------------------------------------------


def test_lookup_is_the_table_over_each_robots_limits():
    table = np.array(TABLE)
    limits = np.array([[0.2, 3.6], [0.1, 1.8]])
    np.testing.assert_allclose(discrete_actions(np.array([3, 2]), table, limits), [[-1.0, 1.0], [0.5, -1.0]])


def test_nearest_entry_maps_each_row_to_itself_and_measures_in_fractions():
    table = np.array(TABLE)
    limits = np.array([0.2, 3.6])
    np.testing.assert_array_equal(nearest_entries(table / limits, table, limits), np.arange(len(table)))
    # (0.3, -0.4) in fractions: row 2 is (0.25, -0.5) at distance 0.11, row 1 (0.5, 0) at 0.45;
    # in SI units row 1 would be nearer in speed (a planted SI metric picks it: 0.04 m/s vs 0.36 rad/s)
    assert nearest_entries(np.array([[0.3, -0.4]]), table, limits).tolist() == [2]
    # clipped to [-1, 1] first: (-5, 5) is (-1, 1), row 3 exactly
    assert nearest_entries(np.array([[-5.0, 5.0]]), table, limits).tolist() == [3]
    # a tie goes to the lower index: (0.25, 0) is 0.25 from row 0 and from row 1
    assert nearest_entries(np.array([[0.25, 0.0]]), table, limits).tolist() == [0]


def test_each_index_commands_its_table_row():
    env = swarm_env.parallel_env("four_nodes_10", activation="simultaneous", max_cycles=20, **DISCRETE)
    table = swarm_env.action_table(env.config)
    env.reset(seed=3)
    indices = np.arange(env.num_agents_total) % len(table)
    env.step({a: int(k) for a, k in zip(env.agents, indices)})
    np.testing.assert_allclose(env.commands.speed_mps, table[indices, 0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(env.commands.turn_rate_radps, table[indices, 1], rtol=0, atol=1e-15)


def test_discrete_mode_is_the_continuous_engine_fed_the_table_rows_bit_for_bit():
    disc = swarm_env.vector_env("four_nodes_10", n_envs=2, max_cycles=30, **DISCRETE)
    cont = swarm_env.vector_env("four_nodes_10", n_envs=2, max_cycles=30)
    table = disc.action_table
    obs_d, _ = disc.reset(seed=5)
    obs_c, _ = cont.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(25):
        indices = rng.integers(0, len(table), size=(2, disc.n_robots))
        out_d = disc.step(indices)
        out_c = cont.step(table[indices] / _limits(disc.config))
        np.testing.assert_array_equal(out_d.observations, out_c.observations)
        np.testing.assert_array_equal(out_d.rewards, out_c.rewards)


# -- bad actions ----------------------------------------------------------------------------


@pytest.mark.parametrize("bad", [3.0, np.float32(1.0), 15, -1, True, np.array([1]), "a", None])
def test_bad_index_names_the_agent_and_range_and_leaves_the_state(bad):
    env = swarm_env.parallel_env("four_nodes_10", max_cycles=20, **DISCRETE)
    env.reset(seed=1)
    before = env.positions_m.copy(), env.time_s
    with pytest.raises(ValueError, match=r"robot_3 must be an integer index into the action table, 0\.\.14"):
        env.step({**{a: 0 for a in env.agents}, "robot_3": bad})
    np.testing.assert_array_equal(env.positions_m, before[0])
    assert env.time_s == before[1]
    env.step({a: 7 for a in env.agents})  # still usable


def test_vector_env_takes_an_integer_array_and_names_bad_entries():
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, max_cycles=20, **DISCRETE)
    assert venv.single_action_space == gymnasium.spaces.MultiDiscrete([15] * 10)
    assert venv.action_space.shape == (2, 10) and venv.action_space.dtype.kind == "i"
    venv.reset(seed=0)
    venv.step(venv.action_space.sample())
    steps = venv.step_count.copy()
    with pytest.raises(ValueError, match="dtype float64"):
        venv.step(np.zeros((2, 10)))
    bad = np.zeros((2, 10), dtype=np.int64)
    bad[1, 4] = 15
    with pytest.raises(ValueError, match=r"0\.\.14.*\(1, 4, 15\)"):
        venv.step(bad)
    with pytest.raises(ValueError, match=r"expected \(n_envs, n_robots\) = \(2, 10\)"):
        venv.step(np.zeros((2, 10, 2), dtype=np.int64))
    np.testing.assert_array_equal(venv.step_count, steps)


# -- PettingZoo, AEC, TorchRL ---------------------------------------------------------------


def test_parallel_api_test_in_discrete_mode():
    parallel_api_test(swarm_env.parallel_env("four_nodes_10", max_cycles=60, **DISCRETE), num_cycles=100)


def test_aec_api_test_in_discrete_mode_and_bad_actions_refused_at_once():
    api_test(swarm_env.env("four_nodes_10", max_cycles=60, **DISCRETE), num_cycles=100)
    aec = swarm_env.env("four_nodes_10", max_cycles=60, **DISCRETE)
    aec.reset(seed=0)
    assert aec.action_space(aec.agent_selection) == gymnasium.spaces.Discrete(15)
    with pytest.raises(ValueError, match=r"robot_0 must be an integer index .* 0\.\.14, got 0\.5"):
        aec.step(0.5)
    aec.step(2)
    assert aec.agent_selection == "robot_1"


@pytest.mark.parametrize("categorical", [True, False])
def test_torchrl_discrete_specs_pass_check_env_specs(categorical):
    pytest.importorskip("torchrl")
    from torchrl.data import Categorical, OneHot
    from torchrl.envs.utils import check_env_specs

    env = swarm_env.torchrl_env("four_nodes_10", n_envs=2, max_cycles=20, categorical_actions=categorical, **DISCRETE)
    spec = env.full_action_spec["robots", "action"]
    assert isinstance(spec, Categorical if categorical else OneHot)
    assert spec.shape == ((2, 10) if categorical else (2, 10, 15))
    check_env_specs(env)
    rollout = env.rollout(5)
    assert rollout["robots", "action"].shape == ((2, 5, 10) if categorical else (2, 5, 10, 15))
    env.close()


# -- the +discrete policy suffix (item 3) ----------------------------------------------------


def test_discrete_suffix_chains_in_the_cbf_grammar():
    from experiments.policies import join_suffixes, split_suffixes

    assert split_suffixes("potential-field+cbf+discrete") == ("potential-field", ("cbf", "discrete"))
    assert split_suffixes("potential-field[k_theta=0.4]+discrete") == ("potential-field[k_theta=0.4]", ("discrete",))
    assert join_suffixes("ppo:runs/a+b/model.zip", "discrete") == "ppo:runs/a++b/model.zip+discrete"
    with pytest.raises(ValueError, match=r"unknown suffix '\+discret'.*\+discrete"):
        split_suffixes("potential-field+discret")


def test_discrete_suffix_snaps_every_command_to_its_nearest_table_row():
    from experiments.policies import make_policy

    env = swarm_env.parallel_env("four_nodes_10", max_cycles=40)
    plain, snapped = make_policy("potential-field", env), make_policy("potential-field+discrete", env)
    table = swarm_env.action_table(env.config)
    obs, _ = env.reset(seed=11)
    plain.reset(10, seed=0)
    snapped.reset(10, seed=0)
    for _ in range(30):
        batch = np.stack([obs[a] for a in env.agents])
        continuous, rows = plain.act(batch), snapped.act(batch)
        fractions = table / _limits(env.config)
        # each output is a table row, and no row is nearer to the continuous command than it
        distance = ((np.clip(continuous, -1, 1)[:, None, :] - fractions[None]) ** 2).sum(-1)
        chosen = ((rows[:, None, :] - fractions[None]) ** 2).sum(-1).argmin(axis=1)
        np.testing.assert_array_equal(rows, fractions[chosen])
        np.testing.assert_allclose(distance[np.arange(10), chosen], distance.min(axis=1))
        obs, *_ = env.step(dict(zip(env.agents, rows)))


def test_discrete_suffix_in_a_discrete_env_gives_indices_and_the_same_episode():
    from experiments.policies import run_episode, run_episodes

    cont = swarm_env.make_config("four_nodes_10", max_cycles=50)
    disc = cont.with_overrides(action_type="discrete")
    a = run_episode(cont, "potential-field+discrete", seed=4)
    b = run_episode(disc, "potential-field+discrete", seed=4)
    np.testing.assert_array_equal(a.positions_m, b.positions_m)
    np.testing.assert_array_equal(a.commands, b.commands)
    batched = run_episodes(disc, "potential-field+discrete", [4, 5])  # the vector path takes (M N,) indices
    np.testing.assert_array_equal(batched[0].positions_m, b.positions_m)


# -- SB3 and RLlib: each robot slot a Discrete(K) ---------------------------------------------


def _reference_run(config, seed, indices_per_step):
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=[s for s in seed])
    return [venv.step(indices.reshape(2, -1)).observations.reshape(20, -1) for indices in indices_per_step]


def test_sb3_adapter_slots_are_discrete_and_step_the_engine():
    pytest.importorskip("stable_baselines3")
    from training.sb3_adapter import SwarmVecEnv
    from swarm_env.vector import copy_seeds

    config = swarm_env.make_config("four_nodes_10", max_cycles=20, **DISCRETE)
    venv = SwarmVecEnv(config, n_copies=2, seed=3)
    assert venv.action_space == gymnasium.spaces.Discrete(15) and venv.num_envs == 20
    venv.reset()
    rng = np.random.default_rng(1)
    steps = [rng.integers(0, 15, size=20) for _ in range(5)]
    for indices, expected in zip(steps, _reference_run(config, copy_seeds(3, 2), steps)):
        obs, *_ = venv.step(indices)
        np.testing.assert_array_equal(obs, expected.astype(np.float32))
    with pytest.raises(ValueError, match=r"actions must have shape \(20,\)"):
        venv.step_async(np.zeros((20, 2)))
    with pytest.raises(ValueError, match="residual and expert modes"):
        SwarmVecEnv(config, n_copies=2, reference="potential-field", residual_scale=0.3)


def test_sb3_ppo_learns_a_few_steps_on_discrete_slots():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    from training.sb3_adapter import SwarmVecEnv

    venv = SwarmVecEnv(swarm_env.make_config("one_node_4", max_cycles=10, **DISCRETE), n_copies=2, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, n_epochs=1, seed=0, device="cpu")
    model.learn(64)
    action, _ = model.predict(venv.reset(), deterministic=True)
    assert action.shape == (8,) and action.dtype.kind == "i" and ((action >= 0) & (action < 15)).all()


def test_rllib_robots_vector_env_slots_are_discrete():
    pytest.importorskip("ray")
    from training.rllib_env import SwarmRobotsVectorEnv

    config = swarm_env.make_config("four_nodes_10", max_cycles=20, **DISCRETE)
    env = SwarmRobotsVectorEnv(config, n_copies=2)
    assert env.single_action_space == gymnasium.spaces.Discrete(15)
    env.reset(seed=[7] * 20)
    rng = np.random.default_rng(2)
    steps = [rng.integers(0, 15, size=20) for _ in range(4)]
    for indices, expected in zip(steps, _reference_run(config, [7, 7], steps)):
        obs, *_ = env.step(indices)
        np.testing.assert_array_equal(obs, expected)
    with pytest.raises(ValueError, match=r"0\.\.14"):
        env.step(np.full(20, 99))


def test_worker_processes_refuse_discrete_actions_clearly():
    with pytest.raises(ValueError, match="n_workers = 2: worker processes take continuous actions only"):
        swarm_env.vector_env("four_nodes_10", n_envs=2, n_workers=2, **DISCRETE)
