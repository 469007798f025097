"""BenchMARL: the task family, a short MAPPO run through swarm-train, its checkpoint selection, the
loader, IPPO."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

import swarm_env

pytest.importorskip("benchmarl")

from training import train as train_cli  # noqa: E402
from training.benchmarl_tasks import EVAL_SEED_OFFSET, SwarmTask, task_for  # noqa: E402

TINY = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
        "--hp", "experiment.on_policy_n_minibatch_iters=2", "--hp", "experiment.evaluation_episodes=2",
        "--hp", "experiment.evaluation_interval=80", "--n-envs", "4", "--set", "max_cycles=20", "--no-progress"]


SELECTION = ["--hp", "eval.freq_timesteps=500", "--hp", "eval.episodes=2"]
"""Batches of 80 frames x 4 robots = 320 robot-steps: evaluations at 640 (the first batch past
500) and 960 (the end), on seeds 2000 and 2001."""


@pytest.fixture(scope="module")
def mappo_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bm") / "mappo"
    assert train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "960",
                           "--seed", "0", "--out", str(out), *TINY, *SELECTION]) == 0
    return out


def test_one_task_per_scenario_and_specs_from_the_batched_env():
    assert {t.name.lower() for t in SwarmTask} == set(swarm_env.SCENARIOS)
    task = SwarmTask.ONE_NODE_4.get_task(config={"max_cycles": 30})
    env = task.get_env_fun(num_envs=3, continuous_actions=True, seed=1, device="cpu")()
    assert env.batch_size == (3,) and task.max_steps(env) == 30
    assert task.group_map(env) == {"robots": [f"robot_{i}" for i in range(4)]}
    assert set(task.observation_spec(env)["robots"].keys()) == {"observation"}
    assert "reward_formation" in task.info_spec(env)["robots", "info"].keys()
    assert task.state_spec(env)["state"].shape == (env.engine.state_size,)
    assert task.action_spec(env)["robots", "action"].shape == (4, 2)
    assert not task.supports_discrete_actions()
    with pytest.raises(ValueError, match="discrete actions asked for, but the config has action_type = 'continuous'"):
        task.get_env_fun(num_envs=1, continuous_actions=False, seed=0, device="cpu")
    with pytest.raises(ValueError, match="scenario = 'nowhere'"):
        task_for("nowhere")
    assert EVAL_SEED_OFFSET > 0


def test_mappo_run_writes_the_common_records(mappo_run):
    for name in ("config.yml", "args.yml", "command.txt", "hyperparams.yml", "policy.yml", "timing.yml", "policy.pt"):
        assert (mappo_run / name).is_file(), name
    assert any((mappo_run / "tb").rglob("events.out.tfevents.*"))
    assert (mappo_run / "command.txt").read_text().startswith("swarm-train --backend benchmarl --algo mappo")
    timing = yaml.safe_load((mappo_run / "timing.yml").read_text())
    assert timing["backend"] == "benchmarl" and timing["env_steps"] == 240  # 960 robot-steps / 4 robots
    assert timing["agent_steps"] == 960 and 0 < timing["env_fraction"] < 1 and timing["eval_time_s"] > 0
    hp = yaml.safe_load((mappo_run / "hyperparams.yml").read_text())
    assert hp["n_copies"] == 4 and hp["experiment"]["on_policy_minibatch_size"] == 40
    policy = yaml.safe_load((mappo_run / "policy.yml").read_text())
    assert policy["backend"] == "benchmarl" and policy["algo"] == "mappo"


def test_the_run_selects_its_checkpoint_by_the_sb3_rule(mappo_run):
    from training.benchmarl_backend import load_policy
    from training.run_folder import check_model_belongs
    from training.selection import BEST_RULE, checkpoint_key, policy_scores

    log = yaml.safe_load((mappo_run / "evaluations.yml").read_text())
    assert log["rule"] == BEST_RULE and log["budget"]["source"] == "potential-field"
    rows = log["evaluations"]
    assert [row["timesteps"] for row in rows] == [640, 960]  # whole batches past 500, then the end
    keys = [checkpoint_key(row, log["budget"]) for row in rows]
    for k, (row, key) in enumerate(zip(rows, keys)):
        assert key[:2] == (row["excess_safety_events"], row["excess_distance_m"])
        assert row["best"] == all(key < earlier for earlier in keys[:k])
    best = rows[keys.index(min(keys))]
    assert best["best"] and [row for row in rows if row["best"]][-1] is best
    status = yaml.safe_load((mappo_run / "status.yml").read_text())
    assert set(status["files"]) == {"best_policy.pt", "policy.pt"}
    check_model_belongs(mappo_run / "best_policy.pt")
    # the loader picks best_policy.pt, which plays the best row again on the selection seeds; policy.pt the last
    config = swarm_env.SwarmConfig.from_yaml((mappo_run / "config.yml").read_text())
    env = swarm_env.SwarmEnv(config)
    selected = load_policy(mappo_run, env)
    assert selected.name == f"benchmarl:{mappo_run / 'best_policy.pt'}"
    names = ("deviation_m", "near_miss_events", "collisions", "distance_travelled_m", "min_separation_m")
    for controller, row in ((selected, best), (load_policy(mappo_run / "policy.pt", env), rows[-1])):
        assert policy_scores(config, controller, [2000, 2001], "benchmarl") == {name: row[name] for name in names}
    timing = yaml.safe_load((mappo_run / "timing.yml").read_text())
    assert timing["selection_evaluations"] == 2 and timing["selection_eval_time_s"] > 0
    assert timing["eval_time_s"] == pytest.approx(timing["benchmarl_eval_time_s"] + timing["selection_eval_time_s"],
                                                  abs=2e-3)
    hp = yaml.safe_load((mappo_run / "hyperparams.yml").read_text())
    assert hp["eval"] == {"freq_timesteps": 500, "episodes": 2, "seed": 2000, "budget_from": None}


def test_the_loader_is_deterministic_and_checks_the_layout(mappo_run):
    from experiments.policies import make_policy, run_episodes
    from training.run_folder import PolicyLayoutError

    env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20))
    controller = make_policy(f"benchmarl:{mappo_run}", env)
    obs, _ = env.reset(seed=0)
    rows = np.stack([obs[a] for a in env.possible_agents])
    first = controller.act(rows)
    assert first.shape == (4, 2) and np.all(np.abs(first) <= 1) and np.array_equal(first, controller.act(rows))
    # shared parameters: rows are independent, so any grouping (here 6 rows, padded) acts alike
    assert np.array_equal(controller.act(np.concatenate([rows, rows[:2]]))[:4], first)
    episodes = run_episodes(env.config, f"benchmarl:{mappo_run}", [0, 1])
    assert len(episodes) == 2 and np.isfinite(episodes[0].summary.deviation_m)
    with pytest.raises(PolicyLayoutError, match="n_neighbours"):
        make_policy(f"benchmarl:{mappo_run}", swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", n_neighbours=3)))


def test_swarm_eval_loads_the_benchmarl_run(mappo_run, tmp_path, capsys):
    from experiments import evaluate

    out = tmp_path / "eval.json"
    assert evaluate.main(["--policy", "potential-field", "--policy", f"benchmarl:{mappo_run}", "--scenario", "one_node_4",
                          "--episodes", "2", "--workers", "1", "--set", "max_cycles=20", "--json", str(out)]) == 0
    assert f"benchmarl:{mappo_run}" in capsys.readouterr().out


def test_ippo_run_follows_the_run_folder_rules(tmp_path, capsys):
    from experiments.policies import make_policy
    from training.run_folder import RunFolderError, check_model_belongs

    out = tmp_path / "ippo"
    args = ["--backend", "benchmarl", "--algo", "ippo", "--scenario", "one_node_4", "--timesteps", "320", "--out", str(out),
            "--no-tb", *TINY]
    assert train_cli.main(args) == 0
    assert yaml.safe_load((out / "timing.yml").read_text())["algo"] == "ippo"
    status = yaml.safe_load((out / "status.yml").read_text())
    assert status["state"] == "complete" and status["timesteps"] == 320
    assert list(status["files"]) == ["best_policy.pt", "policy.pt"]  # the one (final) evaluation's, then the last
    assert [row["timesteps"] for row in yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"]] == [320]
    check_model_belongs(out / "policy.pt")
    capsys.readouterr()
    for extra, message in (([], "is not empty"), (["--resume"], "names no checkpoint to resume from")):
        with pytest.raises(SystemExit):
            train_cli.main([*args, *extra])
        assert message in capsys.readouterr().err
    assert yaml.safe_load((out / "status.yml").read_text()) == status  # nothing written by the refused runs
    assert train_cli.main([*args, "--overwrite"]) == 0
    replaced = yaml.safe_load((out / "status.yml").read_text())
    assert replaced["state"] == "complete" and replaced["run_id"] != status["run_id"]
    env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20))
    for name in ("best_policy.pt", "policy.pt"):
        (out / name).write_bytes((out / name).read_bytes()[:-10])  # truncated after the run saved it
        with pytest.raises(RunFolderError, match="contents differ"):
            make_policy(f"benchmarl:{out / name}", env)
    with pytest.raises(RunFolderError, match="best_policy.pt: its contents differ"):
        make_policy(f"benchmarl:{out}", env)  # the folder means its best_policy.pt


@pytest.mark.parametrize(("extra", "message"), [
    (["--algo", "ppo"], "benchmarl backend offers mappo"),
    (["--algo", "mappo", "--residual"], "--residual: only the sb3 backend"),
    (["--algo", "masac", "--bc-steps", "5"], "--bc-steps: the benchmarl backend clones the controller into a feed-forward"),
    (["--algo", "mappo", "--bc-steps", "5", "--policy-memory", "gru"], "(not mappo, --policy-memory gru"),
    (["--algo", "mappo", "--hp", "experiment.nope=1"], "unknown key 'nope'"),
    (["--algo", "mappo", "--set", "max_cycles=-3"], "max_cycles"),
    (["--algo", "mappo", "--hp", "experiment.lr=2.0"], "experiment.lr = 2.0 is invalid: must be a number in (0, 1]"),
    (["--algo", "ippo", "--hp", "algorithm.lmbda=1.5"], "algorithm.lmbda = 1.5 is invalid"),
    (["--algo", "mappo", "--hp", "model.num_cells=[64, 0]"], "model.num_cells = [64, 0] is invalid"),
    (["--algo", "mappo", "--n-envs", "3"], "must be a multiple of the env copies"),
    (["--algo", "mappo", "--hp", "eval.nope=1"], "--hp eval.nope: unknown key 'nope'"),
    (["--algo", "ippo", "--hp", "eval.episodes=0"], "eval.episodes = 0 is invalid: must be an integer >= 1"),
    (["--algo", "mappo", "--hp", "eval.seed=-1"], "eval.seed = -1 is invalid"),
    (["--algo", "mappo", "--hp", "eval.budget_from=nowhere"], "eval.budget_from = 'nowhere' is not in baselines.REGISTRY"),
])
def test_bad_options_fail_before_training(tmp_path, capsys, extra, message):
    with pytest.raises(SystemExit):
        train_cli.main(["--backend", "benchmarl", "--out", str(tmp_path / "run"), *extra])
    assert message in capsys.readouterr().err


@pytest.mark.parametrize(("section", "message"), [
    ({"freq_timesteps": 100, "episodes": 2, "seed": 2000, "budget_from": None, "episods": 3},
     "eval.episods: unknown key of the eval section"),
    ({"freq_timesteps": 100, "seed": 2000, "budget_from": None}, "eval.episodes: missing key of the eval section"),
    ({"freq_timesteps": 0.5, "episodes": 2, "seed": 2000, "budget_from": None}, "eval.freq_timesteps = 0.5 is invalid"),
])
def test_a_hyperparameter_file_with_a_bad_eval_section_is_refused(tmp_path, capsys, section, message):
    from training.benchmarl_backend import HYPERPARAMS_FILE

    table = yaml.safe_load(HYPERPARAMS_FILE.read_text())
    table["default"]["eval"] = section
    path = tmp_path / "benchmarl.yml"
    path.write_text(yaml.safe_dump(table))
    with pytest.raises(SystemExit):
        train_cli.main(["--backend", "benchmarl", "--algo", "mappo", "--hyperparams", str(path),
                        "--out", str(tmp_path / "run")])
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run").exists()
