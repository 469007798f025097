"""RLlib: the robots-as-sub-environments vector env, a short swarm-train run on a local Ray
instance (started and stopped by the run) and the loader round trip through swarm-eval."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import swarm_env
import training.ray_cluster  # noqa: F401 - before ray: Ray's environment variables
from training.rllib_env import SwarmRobotsVectorEnv, env_creator

BIN = Path(sys.executable).parent


def _ray_processes() -> set[int]:
    out = subprocess.run(["ps", "-eo", "pid,args"], capture_output=True, text=True).stdout
    return {int(line.split()[0]) for line in out.splitlines()[1:] if "raylet" in line or "gcs_server" in line}


def test_the_robots_vector_env_gives_the_single_env_episodes_with_next_step_autoreset():
    config = swarm_env.make_config("one_node_4", max_cycles=5)
    env = SwarmRobotsVectorEnv(config, n_copies=2)
    assert env.num_envs == 8 and env.single_observation_space.shape == (env.obs_layout.size,)
    assert env.metadata["autoreset_mode"].name == "NEXT_STEP"
    single = [swarm_env.SwarmEnv(config) for _ in range(2)]
    obs, _ = env.reset(seed=3)
    seeds = swarm_env.vector.copy_seeds(3, 2)
    for k, s in enumerate(seeds):
        first, _ = single[k].reset(seed=s)
        assert np.array_equal(obs[4 * k: 4 * k + 4], np.stack(list(first.values())))
    rng = np.random.default_rng(0)
    for t in range(5):
        actions = rng.uniform(-1, 1, (8, 2)).astype(np.float32)
        obs, rewards, terminated, truncated, info = env.step(actions)
        for k in range(2):
            o, r, *_ = single[k].step(dict(zip(single[k].agents, actions[4 * k: 4 * k + 4])))
            assert np.array_equal(obs[4 * k: 4 * k + 4], np.stack(list(o.values())))
            assert np.array_equal(rewards[4 * k: 4 * k + 4], np.float32(list(r.values())))
    assert truncated.all() and not terminated.any() and info["_team_deviation_m"].all()
    # the next step restarts both copies (actions ignored), reward 0 and no done flag
    obs, rewards, terminated, truncated, info = env.step(np.full((8, 2), 0.7, dtype=np.float32))
    assert not (terminated.any() or truncated.any()) and not rewards.any() and info == {}
    for k in range(2):
        again, _ = single[k].reset()
        assert np.array_equal(obs[4 * k: 4 * k + 4], np.stack(list(again.values())))


def test_copies_of_one_env_end_together():
    config = swarm_env.make_config("one_node_4", max_cycles=40, terminate_on_success=True, convergence_tol_m=0.8)
    env = SwarmRobotsVectorEnv(config, n_copies=3)
    env.reset(seed=1)
    for _ in range(40):
        _, _, terminated, truncated, _ = env.step(np.zeros((12, 2), dtype=np.float32))
        done = terminated | truncated
        if done.any():
            assert done.all() and terminated.any()
            assert not (terminated & truncated).any()
            break
    else:
        pytest.fail("no copy terminated on success")


def test_env_creator_needs_a_multiple_of_the_robot_count():
    config = swarm_env.make_config("one_node_4")
    assert env_creator({"swarm_config": config.to_dict(), "num_envs": 8}).n_copies == 2
    with pytest.raises(ValueError, match="multiple of the robot count 4"):
        env_creator({"swarm_config": config.to_dict(), "num_envs": 6})


TINY = ["--hp", "ppo.train_batch_size_per_learner=160", "--hp", "ppo.minibatch_size=80", "--hp", "ppo.num_epochs=1",
        "--hp", "eval.episodes=1", "--set", "max_cycles=20", "--env-runners", "1", "--n-envs", "2"]


@pytest.fixture(scope="module")
def rllib_run(tmp_path_factory) -> Path:
    pytest.importorskip("ray.rllib")
    out = tmp_path_factory.mktemp("rllib") / "ppo"
    before = _ray_processes()
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0", "RAY_AUTH_MODE": "disabled"}
    result = subprocess.run([str(BIN / "swarm-train"), "--backend", "rllib", "--scenario", "one_node_4", "--timesteps",
                             "320", "--seed", "0", "--out", str(out), *TINY], capture_output=True, text=True,
                            timeout=900, env=env)  # a hang guard: Ray's start-up takes minutes on a loaded 2-core machine
    assert result.returncode == 0, result.stderr[-3000:]
    assert "env runner(s) on 1 node(s)" in result.stdout
    assert _ray_processes() <= before, "the run left Ray processes behind"
    return out


def test_rllib_run_writes_the_common_records(rllib_run):
    for name in ("config.yml", "args.yml", "command.txt", "hyperparams.yml", "policy.yml", "timing.yml",
                 "evaluations.yml"):
        assert (rllib_run / name).is_file(), name
    assert (rllib_run / "checkpoint" / "learner_group" / "learner" / "rl_module" / "default_policy").is_dir()
    assert any((rllib_run / "tb").rglob("events.out.tfevents.*"))
    timing = yaml.safe_load((rllib_run / "timing.yml").read_text())
    assert timing["backend"] == "rllib" and timing["agent_steps"] >= 320 and timing["env_steps"] * 4 == timing["agent_steps"]
    assert len(timing["env_runners"]) == 1 and timing["env_runners"][0]["env_steps"] == timing["env_steps"]
    assert sum(timing["env_steps_by_node"].values()) == timing["env_steps"]
    assert yaml.safe_load((rllib_run / "policy.yml").read_text())["backend"] == "rllib"
    # evaluations.yml in every backend's format (training.selection): rule, budget, the final policy's row, best
    from training.selection import BEST_RULE, row_key

    log = yaml.safe_load((rllib_run / "evaluations.yml").read_text())
    assert log["rule"] == BEST_RULE and log["budget"]["source"] == "potential-field"
    (row,) = log["evaluations"]
    assert row["timesteps"] == timing["agent_steps"] and row["best"] is True
    assert row_key(row)[2] == row["deviation_m"] >= 0.0
    from training.run_folder import check_model_belongs

    status = yaml.safe_load((rllib_run / "status.yml").read_text())
    assert status["state"] == "complete" and status["timesteps"] == timing["agent_steps"]
    assert list(status["files"]) == ["checkpoint"]
    check_model_belongs(rllib_run / "checkpoint")  # the folder's hash, as saved
    assert not [p.name for p in rllib_run.iterdir() if p.name.startswith(".")]  # no temporary left


def test_rllib_hyperparameters_are_checked_key_by_key():
    from training.rllib_backend import HYPERPARAMS_FILE, load_hyperparams

    hp = load_hyperparams(HYPERPARAMS_FILE, "four_nodes_10", [("ppo.lr", 1.0e-4)])
    assert hp["ppo"]["lr"] == 1.0e-4 and hp["env_runners"] == 2
    for override, message in ((("ppo.gamma", 2), "ppo.gamma = 2 is invalid"),
                              (("env_runners", -1), "env_runners = -1 is invalid"),
                              (("model.fcnet_activation", "sigmoid"), "model.fcnet_activation = 'sigmoid' is invalid"),
                              (("ppo.lrr", 1), "unknown key 'lrr'")):
        with pytest.raises(ValueError, match=message):
            load_hyperparams(HYPERPARAMS_FILE, "four_nodes_10", [override])


def test_resume_of_a_folder_without_a_run_is_refused(tmp_path, capsys):
    from training import train as train_cli

    with pytest.raises(SystemExit):
        train_cli.main(["--backend", "rllib", "--resume", "--out", str(tmp_path / "run")])
    assert "no args.yml there, so no run to resume" in capsys.readouterr().err


def test_swarm_eval_loads_the_rllib_run_deterministically(rllib_run, tmp_path, capsys):
    from experiments.policies import make_policy
    from training.run_folder import PolicyLayoutError

    env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20))
    controller = make_policy(f"rllib:{rllib_run}", env)
    obs, _ = env.reset(seed=0)
    rows = np.stack([obs[a] for a in env.possible_agents])
    assert np.array_equal(controller.act(rows), controller.act(rows)) and controller.act(rows).shape == (4, 2)
    assert np.array_equal(controller.act(np.concatenate([rows, rows]))[:4], controller.act(rows))
    with pytest.raises(PolicyLayoutError, match="n_neighbours"):
        make_policy(f"rllib:{rllib_run}", swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", n_neighbours=3)))
    from experiments import evaluate

    out = tmp_path / "eval.json"
    assert evaluate.main(["--policy", "potential-field", "--policy", f"rllib:{rllib_run}", "--scenario", "one_node_4",
                          "--episodes", "2", "--workers", "1", "--set", "max_cycles=20", "--json", str(out)]) == 0
    assert f"rllib:{rllib_run}" in capsys.readouterr().out and out.is_file()
