"""A registered task (docs/tasks.md's hold-heading example) trains a few steps on each backend:
SB3 PPO through the training VecEnv, BenchMARL MAPPO through the TorchRL env (both registered
in this process with ``register_task``), RLlib PPO through swarm-train with its env runner in a
Ray worker process (there the task comes from an entry point of an installed package)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import swarm_env
from swarm_env import tasks as tasks_module

DOC = Path(__file__).resolve().parents[1] / "docs" / "tasks.md"
BIN = Path(sys.executable).parent
SCENARIO = "one_node_4"


def example_source() -> str:
    """The docs' example task: its first python block (the class and its registration)."""
    return re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)[0]


@pytest.fixture
def hold_heading():
    """The example registered in this process; the registry restored afterwards."""
    saved = dict(tasks_module._REGISTRY)
    exec(compile(example_source(), str(DOC), "exec"), {})
    yield swarm_env.make_config(SCENARIO, task="hold_heading", max_cycles=20)
    tasks_module._REGISTRY.clear()
    tasks_module._REGISTRY.update(saved)


def test_sb3_ppo_trains_on_a_task(hold_heading):
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    from training.sb3_adapter import SwarmVecEnv

    venv = SwarmVecEnv(hold_heading, n_copies=2, seed=0, full_infos=True)
    size = swarm_env.obs_layout(hold_heading).size
    assert venv.observation_space.shape == (size,)
    model = PPO("MlpPolicy", venv, seed=0, n_steps=16, batch_size=32, n_epochs=1, device="cpu")
    model.learn(64)
    assert model.num_timesteps >= 64 and model.policy.observation_space.shape == (size,)
    venv.reset()
    _, _, _, infos = venv.step(np.zeros((venv.num_envs, 2), dtype=np.float32))
    assert all(info["reward_heading"] <= 0.0 for info in infos)
    venv.close()


def test_benchmarl_mappo_trains_on_a_task_through_the_torchrl_env(hold_heading, tmp_path):
    pytest.importorskip("benchmarl")
    from training import train as train_cli
    from training.benchmarl_tasks import task_for

    task = task_for(SCENARIO, {"swarm_config": hold_heading.to_dict()})
    env = task.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")()
    size = swarm_env.obs_layout(hold_heading).size
    assert task.observation_spec(env)["robots", "observation"].shape == (4, size)
    assert "reward_heading" in task.info_spec(env)["robots", "info"].keys()
    out = tmp_path / "mappo"
    tiny = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
            "--hp", "experiment.on_policy_n_minibatch_iters=1", "--hp", "experiment.evaluation_episodes=1",
            "--hp", "experiment.evaluation_interval=80", "--hp", "eval.episodes=1", "--n-envs", "4", "--no-progress"]
    assert train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--scenario", SCENARIO, "--timesteps", "320",
                           "--seed", "0", "--out", str(out), "--set", "task=hold_heading", "--set", "max_cycles=20",
                           *tiny]) == 0
    assert yaml.safe_load((out / "status.yml").read_text())["state"] == "complete"
    assert yaml.safe_load((out / "config.yml").read_text())["task"] == {"task": "hold_heading"}


def test_rllib_ppo_trains_on_an_entry_point_task_in_its_env_runner_process(tmp_path):
    pytest.importorskip("ray.rllib")
    package = tmp_path / "site"
    package.mkdir()
    (package / "hold_heading_task.py").write_text(example_source())
    info = package / "hold_heading_task-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: hold-heading-task\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[swarm_env.tasks]\nhold_heading = hold_heading_task:HoldHeading\n")
    out = tmp_path / "ppo"
    path = os.pathsep.join(p for p in (str(package), os.environ.get("PYTHONPATH", "")) if p)
    env = {**os.environ, "PYTHONPATH": path, "RAY_USAGE_STATS_ENABLED": "0", "RAY_AUTH_MODE": "disabled"}
    tiny = ["--hp", "ppo.train_batch_size_per_learner=160", "--hp", "ppo.minibatch_size=80", "--hp", "ppo.num_epochs=1",
            "--hp", "eval.episodes=1", "--env-runners", "1", "--n-envs", "2"]
    result = subprocess.run([str(BIN / "swarm-train"), "--backend", "rllib", "--scenario", SCENARIO, "--timesteps", "160",
                             "--seed", "0", "--out", str(out), "--set", "task=hold_heading", "--set", "max_cycles=20",
                             *tiny], capture_output=True, text=True, timeout=900, env=env)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "env runner(s) on 1 node(s)" in result.stdout  # the env ran in a worker process
    assert yaml.safe_load((out / "status.yml").read_text())["state"] == "complete"
    assert yaml.safe_load((out / "config.yml").read_text())["task"] == {"task": "hold_heading"}
