"""Messages (issue 34 item 4) on the training faces: TorchRL specs, SB3 and RLlib adapters and a
few steps of BenchMARL's MAPPO, which see the bigger spaces and nothing else."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env

D = 4


def test_torchrl_specs_grow_by_the_message_fields():
    pytest.importorskip("torchrl")
    from torchrl.envs.utils import check_env_specs

    env = swarm_env.torchrl_env("four_nodes_10", n_envs=2, max_cycles=20, message_dim=D, radio_mac="aloha")
    base = swarm_env.obs_layout(swarm_env.make_config("four_nodes_10", radio_mac="aloha")).size
    assert env.full_action_spec["robots", "action"].shape == (2, 10, 2 + D)
    assert env.observation_spec["robots", "observation"].shape == (2, 10, base + 6 * (D + 1))
    check_env_specs(env)
    rollout = env.rollout(5)
    assert rollout["robots", "action"].shape == (2, 5, 10, 2 + D)
    env.close()


def test_sb3_adapter_slots_take_the_messages():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    from training.sb3_adapter import SwarmVecEnv

    config = swarm_env.make_config("one_node_4", max_cycles=10, message_dim=D)
    venv = SwarmVecEnv(config, n_copies=2, seed=0)
    assert venv.action_space.shape == (2 + D,)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, n_epochs=1, seed=0, device="cpu")
    model.learn(64)
    action, _ = model.predict(venv.reset(), deterministic=True)
    assert action.shape == (8, 2 + D)
    with pytest.raises(ValueError, match="motion values"):
        SwarmVecEnv(config, n_copies=2, reference="potential-field", residual_scale=0.3)


def test_rllib_robots_vector_env_slots_take_the_messages():
    pytest.importorskip("ray")
    from training.rllib_env import SwarmRobotsVectorEnv

    env = SwarmRobotsVectorEnv(swarm_env.make_config("four_nodes_10", max_cycles=20, message_dim=D), n_copies=2)
    assert env.single_action_space.shape == (2 + D,)
    env.reset(seed=[7] * 20)
    obs, *_ = env.step(np.random.default_rng(0).uniform(-1, 1, (20, 2 + D)))
    layout = env.engine.obs_layout
    assert (layout.get(obs, "nbr_message") != 0).any()


def test_benchmarl_mappo_trains_a_few_steps_with_messages_and_evaluates(tmp_path):
    pytest.importorskip("benchmarl")
    from experiments import evaluate
    from training import train as train_cli

    out = tmp_path / "mappo"
    tiny = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
            "--hp", "experiment.on_policy_n_minibatch_iters=2", "--hp", "experiment.evaluation_episodes=2",
            "--hp", "experiment.evaluation_interval=80", "--n-envs", "4", "--set", "max_cycles=20", "--no-progress",
            "--hp", "eval.freq_timesteps=500", "--hp", "eval.episodes=2"]
    assert train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "640",
                           "--seed", "0", "--out", str(out), "--set", f"message_dim={D}", *tiny]) == 0
    report = tmp_path / "eval.json"
    assert evaluate.main(["--policy", f"benchmarl:{out}", "--scenario", "one_node_4", "--episodes", "1", "--workers", "1",
                          "--set", "max_cycles=20", "--set", f"message_dim={D}", "--json", str(report)]) == 0


def test_benchmarl_qmix_trains_a_few_steps_on_the_message_alphabet_and_evaluates(tmp_path):
    """QMIX on Discrete(15 x 4): 15 table rows x a 2-value binary alphabet."""
    pytest.importorskip("benchmarl")
    from experiments import evaluate
    from training import train as train_cli

    out = tmp_path / "qmix"
    assert train_cli.main([
        "--backend", "benchmarl", "--algo", "qmix", "--out", str(out), "--scenario", "one_node_4", "--timesteps", "320",
        "--seed", "0", "--n-envs", "4", "--set", "max_cycles=20", "--set", "message_dim=2", "--no-progress", "--no-tb",
        "--hp", "experiment.evaluation_episodes=2", "--hp", "experiment.evaluation_interval=80", "--hp", "eval.episodes=2",
        "--hp", "experiment.off_policy_collected_frames_per_batch=80", "--hp", "experiment.off_policy_n_optimizer_steps=2",
        "--hp", "experiment.off_policy_train_batch_size=16", "--hp", "experiment.off_policy_memory_size=1000"]) == 0
    config = swarm_env.SwarmConfig.from_yaml((out / "config.yml").read_text())
    assert config.control.action_type == "discrete" and config.control.message_dim == 2
    report = tmp_path / "eval.json"
    assert evaluate.main(["--policy", f"benchmarl:{out}", "--scenario", "one_node_4", "--episodes", "1", "--workers", "1",
                          "--set", "max_cycles=20", "--set", "action_type=discrete", "--set", "message_dim=2",
                          "--json", str(report)]) == 0
