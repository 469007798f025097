"""The TorchRL faces: the native batched EnvBase, and TorchRL's PettingZooWrapper over SwarmEnv."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.vector import copy_seeds

torch = pytest.importorskip("torch")
pytest.importorskip("torchrl")

from torchrl.envs.utils import check_env_specs  # noqa: E402


def test_check_env_specs_passes_and_the_specs_are_batched_per_copy():
    env = swarm_env.torchrl_env(n_envs=3, max_cycles=8)
    check_env_specs(env)
    n, size = env.n_robots, env.obs_layout.size
    assert env.batch_size == torch.Size([3])
    assert env.observation_spec["robots", "observation"].shape == (3, n, size)
    assert env.full_action_spec["robots", "action"].shape == (3, n, 2)
    assert env.full_reward_spec["robots", "reward"].shape == (3, n, 1)
    assert env.observation_spec["state"].shape == (3, env.engine.state_size)
    assert set(env.done_keys) == {"done", "terminated", "truncated"}
    assert env.group_map == {"robots": [f"robot_{i}" for i in range(n)]}


def test_a_rollout_autoresets_and_is_the_vector_env_bit_for_bit():
    """TorchRL's partial resets restart the ended copies; every number equals the vector env's."""
    kwargs = dict(scenario="one_node_4", max_cycles=7, terminate_on_success=True, convergence_tol_m=0.8)
    env = swarm_env.torchrl_env(n_envs=3, **kwargs)
    env.set_seed(11)
    rollout = env.rollout(20, break_when_any_done=False)
    assert rollout.batch_size == torch.Size([3, 20])
    assert rollout["next", "done"].sum() >= 6  # every copy ended at least twice
    venv = swarm_env.vector_env(n_envs=3, **kwargs)
    obs, _ = venv.reset(seed=11)
    for t in range(20):
        assert np.array_equal(rollout["robots", "observation"][:, t].numpy(), obs), t
        actions = rollout["robots", "action"][:, t].numpy()
        obs, rewards, terminated, truncated, info = venv.step(actions)
        assert np.array_equal(rollout["next", "robots", "observation"][:, t].numpy(), obs)
        assert np.array_equal(rollout["next", "robots", "reward"][:, t, :, 0].numpy(), rewards.astype(np.float32))
        assert np.array_equal(rollout["next", "terminated"][:, t, 0].numpy(), terminated)
        assert np.array_equal(rollout["next", "truncated"][:, t, 0].numpy(), truncated)
        assert np.array_equal(rollout["next", "state"][:, t].numpy(), venv.state())
        assert np.array_equal(rollout["next", "info", "team_deviation_m"][:, t].numpy(),
                              info["team_deviation_m"].astype(np.float32))
        ended = terminated | truncated
        if ended.any():
            obs, _ = venv.reset(copies=np.flatnonzero(ended))


def test_set_seed_seeds_the_copies_with_copy_seeds():
    env = swarm_env.torchrl_env(n_envs=2, max_cycles=5)
    env.set_seed(4)
    first = env.reset()
    single, _ = swarm_env.parallel_env(max_cycles=5).reset(seed=copy_seeds(4, 2)[1])
    assert np.array_equal(first["robots", "observation"][1].numpy(), np.stack(list(single.values())))
    env.set_seed(4)
    assert torch.equal(env.reset()["robots", "observation"], first["robots", "observation"])


def test_bad_arguments_name_the_field():
    with pytest.raises(ValueError, match="n_envs"):
        swarm_env.torchrl_env(n_envs=0)
    env = swarm_env.torchrl_env(n_envs=1)
    with pytest.raises(ValueError, match="seed = -1"):
        env.set_seed(-1)


def test_pettingzoo_wrapper_over_the_parallel_env_passes_check_env_specs():
    """The issue's failure: reset infos lacked step's keys, so the wrapper's info spec broke."""
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    env = PettingZooWrapper(swarm_env.parallel_env(max_cycles=6), use_mask=False, return_state=True)
    check_env_specs(env)
    rollout = env.rollout(10, break_when_any_done=False)
    assert rollout["next", "robot", "info", "team_deviation_m"].shape[:2] == (10, 10)
