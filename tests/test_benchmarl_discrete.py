"""BenchMARL's value-based family (QMIX, VDN, IQL) and the discrete MAPPO on the action table
(issue 34 item 2): each trains a few steps through swarm-train and evaluates through swarm-eval."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

import swarm_env

pytest.importorskip("benchmarl")

from training import train as train_cli  # noqa: E402
from training.benchmarl_backend import HYPERPARAMS_FILE, load_hyperparams  # noqa: E402
from training.benchmarl_tasks import task_for  # noqa: E402

TINY = ["--scenario", "one_node_4", "--timesteps", "320", "--seed", "0", "--n-envs", "4", "--set", "max_cycles=20",
        "--no-progress", "--no-tb", "--hp", "experiment.evaluation_episodes=2", "--hp", "experiment.evaluation_interval=80",
        "--hp", "eval.episodes=2"]
OFF_POLICY = ["--hp", "experiment.off_policy_collected_frames_per_batch=80", "--hp", "experiment.off_policy_n_optimizer_steps=2",
              "--hp", "experiment.off_policy_train_batch_size=16", "--hp", "experiment.off_policy_memory_size=1000"]
ON_POLICY = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
             "--hp", "experiment.on_policy_n_minibatch_iters=1", "--set", "action_type=discrete"]


def test_the_task_supports_the_action_type_of_its_config():
    continuous = task_for("one_node_4")
    discrete = task_for("one_node_4", {"action_type": "discrete"})
    assert continuous.supports_continuous_actions() and not continuous.supports_discrete_actions()
    assert discrete.supports_discrete_actions() and not discrete.supports_continuous_actions()
    env = discrete.get_env_fun(num_envs=2, continuous_actions=False, seed=0, device="cpu")()
    assert discrete.action_spec(env)["robots", "action"].shape == (4,)
    with pytest.raises(ValueError, match="continuous actions asked for, but the config has action_type = 'discrete'"):
        discrete.get_env_fun(num_envs=2, continuous_actions=True, seed=0, device="cpu")


def test_the_table_holds_the_value_based_algorithms_and_checks_their_keys():
    for algo, key in (("qmix", "mixing_embed_dim"), ("vdn", "delay_value"), ("iql", "loss_function")):
        assert key in load_hyperparams(HYPERPARAMS_FILE, "one_node_4", algo)["algorithm"]
    with pytest.raises(ValueError, match="algorithm.loss_function = 'l3' is invalid"):
        load_hyperparams(HYPERPARAMS_FILE, "one_node_4", "qmix", [("algorithm.loss_function", "l3")])


@pytest.mark.parametrize(("algo", "extra"), [("qmix", OFF_POLICY), ("vdn", OFF_POLICY), ("iql", OFF_POLICY),
                                             ("mappo", ON_POLICY)])
def test_each_discrete_algorithm_trains_and_swarm_eval_evaluates_it(algo, extra, tmp_path, capsys):
    from experiments import evaluate
    from experiments.policies import make_policy

    out = tmp_path / algo
    assert train_cli.main(["--backend", "benchmarl", "--algo", algo, "--out", str(out), *TINY, *extra]) == 0
    config = swarm_env.SwarmConfig.from_yaml((out / "config.yml").read_text())
    assert config.control.action_type == "discrete"  # qmix, vdn, iql switch it on; mappo was given it
    assert yaml.safe_load((out / "status.yml").read_text())["state"] == "complete"
    # the policy picks indices: in a discrete env it returns them, in a continuous one their table rows
    table = swarm_env.action_table(config)
    discrete_env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20, action_type="discrete"))
    continuous_env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20))
    obs, _ = discrete_env.reset(seed=0)
    rows = np.stack([obs[a] for a in discrete_env.possible_agents])
    indices = make_policy(f"benchmarl:{out}", discrete_env).act(rows)
    assert indices.shape == (4,) and indices.dtype == np.int64 and ((indices >= 0) & (indices < len(table))).all()
    limits = np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])
    np.testing.assert_array_equal(make_policy(f"benchmarl:{out}", continuous_env).act(rows), table[indices] / limits)
    report = tmp_path / "eval.json"
    assert evaluate.main(["--policy", f"benchmarl:{out}", "--policy", f"benchmarl:{out}@action_type=discrete",
                          "--scenario", "one_node_4", "--episodes", "2", "--seed", "2000", "--set", "max_cycles=20",
                          "--workers", "1", "--no-progress", "--json", str(report)]) == 0
    capsys.readouterr()
    policies = json.loads(report.read_text())["policies"]
    deviations = [block["deviation_m"]["mean"] for block in policies.values()]
    assert len(deviations) == 2 and deviations[0] == deviations[1]  # the same commands either way
    # the selection evaluated the same policy on the same seeds (2000, 2001) in the training config
    selected = yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"][-1]
    assert selected["deviation_m"] == pytest.approx(deviations[0], rel=1e-12)


@pytest.mark.parametrize("backend", ["sb3", "rllib"])
def test_the_continuous_backends_refuse_a_discrete_config_before_training(backend, tmp_path, capsys):
    with pytest.raises(SystemExit):
        train_cli.main(["--backend", backend, "--scenario", "one_node_4", "--timesteps", "64", "--out",
                        str(tmp_path / backend), "--set", "action_type=discrete", "--no-progress"])
    assert f"the {backend} backend of swarm-train trains continuous actions" in capsys.readouterr().err
    assert not (tmp_path / backend).exists()
