"""Reset infos carry step's keys; the vector env follows Gymnasium's vector conventions."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import swarm_env
from swarm_env.vector import ResetResult, SwarmVectorEnv


def _types(infos: dict) -> dict:
    return {agent: {key: type(value) for key, value in info.items()} for agent, info in infos.items()}


@pytest.mark.parametrize("overrides", [{}, {"terminate_on_success": True, "success_bonus": 1.0, "team_mix": 0.3}])
def test_reset_infos_carry_every_step_info_key_with_the_same_types(overrides):
    env = swarm_env.parallel_env(max_cycles=5, **overrides)
    _, reset_infos = env.reset(seed=0)
    at_reset = env.episode_summary()
    _, _, _, _, step_infos = env.step({a: env.action_space(a).sample() for a in env.agents})
    assert set(reset_infos) == set(step_infos) == set(env.possible_agents)
    for agent in env.possible_agents:
        assert list(reset_infos[agent]) == list(step_infos[agent])  # same keys, same order
    assert _types(reset_infos) == _types(step_infos)
    first = reset_infos["robot_0"]
    assert all(first[k] == 0 for k in first if k.startswith("reward_"))
    assert first["near_miss_events"] == first["contacts"] == first["team_collisions"] == 0
    assert first["team_deviation_m"] == pytest.approx(np.mean([i["slot_distance_m"] for i in reset_infos.values()]))
    assert first["team_deviation_m"] == at_reset.deviation_m  # sample 0 of the ledger
    assert first["team_min_separation_m"] == at_reset.min_separation_m > 0


def test_vector_reset_info_matches_step_info_keys_dtypes_and_shapes():
    venv = swarm_env.vector_env(n_envs=3, max_cycles=4)
    obs, reset_info = venv.reset(seed=1)
    step_info = venv.step(np.zeros((3, 10, 2))).info
    assert list(reset_info) == list(step_info)
    for key in step_info:
        assert (reset_info[key].dtype, reset_info[key].shape) == (step_info[key].dtype, step_info[key].shape), key
    # a partial reset: the reset copy's rows are its reset values, the others keep the step's
    _, partial = venv.reset(copies=[1])
    assert partial["reward_formation"][1].tolist() == [0.0] * 10
    assert np.array_equal(partial["reward_formation"][[0, 2]], step_info["reward_formation"][[0, 2]])
    assert np.array_equal(partial["slot_distance_m"][1], venv.slot_distance_m[1])
    assert partial["team_deviation_m"][1] == venv.episode_summaries([1])[0].deviation_m


def test_the_vector_env_is_a_gymnasium_vector_env():
    venv = swarm_env.vector_env("one_node_4", n_envs=3, max_cycles=6)
    assert isinstance(venv, gymnasium.vector.VectorEnv)
    assert venv.num_envs == venv.n_envs == 3
    size = venv.obs_layout.size
    assert venv.single_observation_space.shape == (4, size) and venv.observation_space.shape == (3, 4, size)
    assert venv.single_action_space.shape == (4, 2) and venv.action_space.shape == (3, 4, 2)
    assert venv.robot_observation_space.shape == (size,) and venv.robot_action_space.shape == (2,)
    result = venv.reset(seed=0)
    assert isinstance(result, ResetResult) and isinstance(result, tuple)
    obs, info = result
    assert venv.observation_space.contains(obs) and isinstance(info, dict)
    assert venv.metadata["autoreset_mode"].name == "DISABLED"
    obs, rewards, terminated, truncated, info = venv.step(venv.action_space.sample())
    assert venv.observation_space.contains(obs) and rewards.shape == (3, 4)
    venv.close()
    assert venv.closed
    with pytest.raises(RuntimeError, match="closed"):
        venv.step(np.zeros((3, 4, 2)))
    with pytest.raises(RuntimeError, match="closed"):
        venv.reset()


def test_reset_mask_option_is_copies():
    a, b = swarm_env.vector_env(n_envs=3), swarm_env.vector_env(n_envs=3)
    for venv in (a, b):
        venv.reset(seed=2)
        venv.step(np.full((3, 10, 2), 0.3))
    obs_a, _ = a.reset(options={"reset_mask": np.array([False, True, False])})
    obs_b, _ = b.reset(copies=[1])
    assert np.array_equal(obs_a, obs_b) and a.step_count.tolist() == [1, 0, 1]
    with pytest.raises(ValueError, match=r"reset_mask.*shape \(num_envs,\) = \(3,\)"):
        a.reset(options={"reset_mask": [0, 1, 0]})
    with pytest.raises(ValueError, match="not both"):
        a.reset(copies=[0], options={"reset_mask": np.ones(3, dtype=bool)})
    a.reset(options={"unknown": 1})  # other option keys are ignored, as in SwarmEnv


def test_same_step_autoreset_gives_the_manual_loop_bit_for_bit():
    """Copies that end are reset within the step; final observations move to info['final_obs'];
    the numbers are those of the loop that resets ended copies itself."""
    kwargs = dict(scenario="one_node_4", terminate_on_success=True, convergence_tol_m=0.7, max_cycles=12)
    auto = SwarmVectorEnv(swarm_env.make_config(**kwargs), n_envs=3, autoreset_mode="same_step")
    manual = swarm_env.vector_env(n_envs=3, **kwargs)
    assert auto.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.SAME_STEP
    obs_a, _ = auto.reset(seed=5)
    obs_m, _ = manual.reset(seed=5)
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(30):
        actions = rng.uniform(-1, 1, (3, 4, 2))
        obs_a, rew_a, term_a, trunc_a, info_a = auto.step(actions)
        obs_m, rew_m, term_m, trunc_m, info_m = manual.step(actions)
        assert np.array_equal(rew_a, rew_m) and np.array_equal(term_a, term_m) and np.array_equal(trunc_a, trunc_m)
        ended = term_m | trunc_m
        if ended.any():
            ends += 1
            assert np.array_equal(info_a["_final_obs"], ended)
            assert np.array_equal(info_a["final_obs"][ended], obs_m[ended])
            for key, value in info_m.items():
                assert np.array_equal(info_a["final_info"][key], value), key
            obs_m, reset_info = manual.reset(copies=np.flatnonzero(ended))
            for key, value in reset_info.items():
                assert np.array_equal(info_a[key], value), key
        else:
            assert "final_obs" not in info_a
        assert np.array_equal(obs_a, obs_m)
        assert not auto.ended.any()
    assert ends >= 2


@pytest.mark.parametrize(("mode", "pattern"), [("next_step", "not supported.*lockstep"), ("sometimes", "allowed")])
def test_unsupported_autoreset_modes_are_refused(mode, pattern):
    with pytest.raises(ValueError, match=pattern):
        SwarmVectorEnv(n_envs=2, autoreset_mode=mode)
    if mode == "next_step":
        with pytest.raises(ValueError, match="not supported"):
            SwarmVectorEnv(n_envs=2, autoreset_mode=gymnasium.vector.AutoresetMode.NEXT_STEP)


def test_gymnasium_vector_wrappers_that_transform_observations_and_actions_apply():
    from gymnasium.wrappers.vector import ClipAction, DtypeObservation, TransformObservation

    venv = swarm_env.vector_env("one_node_4", n_envs=4, max_cycles=5)
    wrapped = DtypeObservation(ClipAction(venv), np.float32)
    wrapped = TransformObservation(wrapped, lambda o: o.astype(np.float64), wrapped.observation_space)
    obs, info = wrapped.reset(seed=0)
    assert obs.shape == (4, 4, venv.obs_layout.size) and obs.dtype == np.float64
    for _ in range(3):
        obs, rewards, *_ = wrapped.step(np.full((4, 4, 2), 3.0))  # clipped to 1
    assert wrapped.observation_space.contains(obs.astype(np.float32))
    assert np.allclose(venv.commands.normalised.reshape(4, 4, 2)[..., 0][venv.active_nodes[:, 0]], 1.0)
    assert np.isfinite(obs).all()
    wrapped.close()
    assert venv.closed


def test_the_old_array_use_of_reset_still_works_and_warns():
    venv = swarm_env.vector_env(n_envs=2)
    result = venv.reset(seed=0)
    with pytest.warns(DeprecationWarning, match=r"obs, info = venv.reset"):
        assert result.shape == (2, 10, venv.obs_layout.size)
    with pytest.warns(DeprecationWarning, match="np.asarray"):
        assert np.array_equal(np.asarray(result), result.observations)
    with pytest.raises(AttributeError, match="no_such_thing"):
        result.no_such_thing


def test_info_keys_and_state_size_describe_step_and_state():
    venv = swarm_env.vector_env(n_envs=2)
    _, info = venv.reset(seed=0)
    assert tuple(info) == venv.info_keys == tuple(venv.step(np.zeros((2, 10, 2))).info)
    assert venv.state().shape == (2, venv.state_size)
