"""Study v2 (issue 33 items 3 and 6): its declared file, the warm-start methods, and the runner
that trains the runs one by one across sessions (``swarm-eval study run``), each finished run's
records written atomically and committed."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from experiments import study as study_mod
from helpers import git_repo
from experiments.seeds import seed_range_use
from experiments.study import (
    DEFAULT_STUDY,
    DEFAULT_STUDY_V2,
    RUN_RECORD,
    ablation_study,
    load_study,
    run_folder,
    train_command,
)
from experiments.study.runner import GITIGNORE, planned_runs, publish_run, run_study
from training.commits import commit_paths
from training.stopping import parse_stop_rule

# -- the declared file ---------------------------------------------------------------------------


def test_study_v2_declares_the_issue_33_protocol():
    study = load_study(DEFAULT_STUDY_V2)
    assert {m.name for m in study.methods} >= {"mappo", "ippo", "ppo", "bc_ppo", "residual"}
    assert any(m.policy_memory != "none" for m in study.methods if m.backend == "sb3")  # PPO with memory
    assert len(study.train_seeds) == 5
    assert (study.test_seeds.start, len(study.test_seeds)) == (10100, 100)  # no earlier table used these
    assert study.frontier.seeds == study.test_seeds  # the controller's frontier on the same test seeds
    assert seed_range_use(study.selection_seeds.start, study.selection_seeds.stop - 1) == "model selection"
    assert study.goal == {"deviation_m": 0.9, "near_misses": 0.7, "collisions": 0.7, "distance_m": 1.05}
    assert set(study.endpoints) == {"goal_ratios", "no_worse_zero_shot", "beyond_frontier_both_planes"}
    for track in study.tracks:
        assert track.train.config().reward.reward_preset.value == "v2"
    for method in study.methods:
        rule = parse_stop_rule(study.method_stop_rule(method))
        if method.from_scratch:
            assert rule.min_timesteps >= 20_000_000  # issue 33 item 5
        assert study.budget(method) >= rule.min_timesteps  # the cap is above the minimum
        # whole SB3 rollouts (n_steps 128-512 x 4 copies x 10 robots) and whole BenchMARL batches
        assert study.budget(method) % (512 * 4 * 10) == 0 and study.budget(method) % (6400 * 10) == 0
        assert method.tuned_from is not None  # the study waits on the declared searches
    assert not study.method("bc_ppo").from_scratch and study.method("bc_ppo").bc_steps > 0
    assert not study.method("residual").from_scratch and study.method("ppo").from_scratch


def test_every_declared_command_is_one_swarm_train_accepts():
    """The study's and the ablation's commands parse with swarm-train's own parser, and carry
    each method's switches (a misspelt flag would only fail hours into a session)."""
    from training import train as train_cli

    study = load_study(DEFAULT_STUDY_V2)
    parser = train_cli.build_parser()
    for part in (study, ablation_study(study)):
        for run in planned_runs(part)[: len(part.methods)]:
            args = parser.parse_args(train_command(part, run.track, run.method, run.seed, "R"))
            assert args.bc_steps == run.method.bc_steps and args.residual == run.method.residual
            assert (args.policy_memory or "none") == run.method.policy_memory
            assert args.tuned_from == run.method.tuned_from and args.timesteps == part.budget(run.method)
            assert dict(args.overrides)["reward_preset"] == dict(run.track.train.overrides + run.method.overrides)["reward_preset"]


def test_commit_outside_a_git_repository_is_refused_before_any_run(tmp_path, capsys):
    spec = _tiny_v2(tmp_path, {"ppo": {"backend": "sb3", "algo": "ppo"}}, [0])
    with pytest.raises(SystemExit):
        study_mod.main(["run", "--spec", str(spec), "--runs", str(tmp_path / "runs"), "--commit", "--python", "/nonexistent"])
    assert "is not inside a git repository" in capsys.readouterr().err


def test_study_v1_is_unchanged_by_the_v2_fields():
    study = load_study(DEFAULT_STUDY)
    assert study.stop_rule is None and study.ablation is None and study.endpoints == ()
    args = train_command(study, study.track("ideal"), study.method("ppo"), 0, "R")
    assert args[-1] == "--no-progress" and "--bc-steps" not in args and "eval.stop_rule" not in " ".join(args)


def test_ablation_is_the_declared_factorial():
    study = load_study(DEFAULT_STUDY_V2)
    cells = ablation_study(study)
    factors = study.ablation["factors"]
    assert len(cells.methods) == np.prod([len(v) for v in factors.values()]) == 8
    combos = {(m.robot_steps, dict(m.overrides)["reward_preset"], m.policy_memory) for m in cells.methods}
    assert combos == {(s, r, p) for s in factors["robot_steps"] for r in factors["reward_preset"]
                      for p in factors["policy_memory"]}
    assert cells.stop_rule is None and cells.train_seeds == tuple(study.ablation["seeds"])
    v1 = next(m for m in cells.methods if dict(m.overrides)["reward_preset"] == "v1")
    args = train_command(cells, cells.tracks[0], v1, 0, "R")
    # the cell's reward comes after the track's v2, so it is the one the run trains on
    assert args.index("reward_preset=v1") > args.index("reward_preset=v2")
    assert args[args.index("--timesteps") + 1] == str(v1.robot_steps)


def _method_block(goals, worse=(), beyond=None):
    block = {"goals_met": list(goals), "worse": list(worse)}
    if beyond is not None:
        block["beyond_frontier"] = beyond
    return block


def test_endpoints_read_the_best_method_and_any_method_beyond_the_frontier():
    from experiments.study.report import endpoints_met

    study = load_study(DEFAULT_STUDY_V2)
    track = study.track("ideal")
    all_goals = list(study.goal)
    both = {"deviation_vs_distance": True, "near_misses_vs_distance": True}
    one = {"deviation_vs_distance": True, "near_misses_vs_distance": False}
    block = {"best_method": "ppo", "test": {
        "four_nodes_10": {"methods": {"ppo": _method_block(all_goals, beyond=one),
                                      "mappo": _method_block(all_goals[:1], beyond=both)}},
        "dense_20": {"methods": {"ppo": _method_block([], worse=["collisions"]), "mappo": _method_block([])}},
    }}
    assert endpoints_met(study, track, block) == {"goal_ratios": True, "no_worse_zero_shot": False,
                                                  "beyond_frontier_both_planes": True}
    block["best_method"] = "mappo"  # the goals and the zero-shot check are the best method's
    assert endpoints_met(study, track, block)["goal_ratios"] is False
    assert endpoints_met(study, track, block)["no_worse_zero_shot"] is True
    for method in block["test"]["four_nodes_10"]["methods"].values():
        method["beyond_frontier"] = one  # beyond on one plane only is not enough
    assert endpoints_met(study, track, block)["beyond_frontier_both_planes"] is False
    for method in block["test"]["four_nodes_10"]["methods"].values():
        del method["beyond_frontier"]  # no frontier report: undecided, not False
    assert endpoints_met(study, track, block)["beyond_frontier_both_planes"] is None


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d["methods"]["mappo"].update(bc_steps=100, policy_memory="gru"), "methods.mappo.bc_steps"),
        (lambda d: d["methods"]["residual"].update(bc_steps=100), "methods.residual.bc_steps"),
        (lambda d: d["methods"]["ppo"].update(policy_memory="gru"), "methods.ppo.policy_memory"),
        (lambda d: d["methods"]["ppo"].update(bc_step=100), "methods.ppo has unknown key"),
        (lambda d: d["methods"]["ppo"].update(robot_steps=-1), "methods.ppo.robot_steps"),
        (lambda d: d["training"]["stop_rule"].update(window_fraction=1.5), "training.stop_rule"),
        (lambda d: d["training"]["stop_rule"].update(min_timesteps=100), "training.stop_rule.min_timesteps"),
        (lambda d: d["test"].update(endpoints=["fast"]), "test.endpoints"),
        (lambda d: d["test"].update(zero_shot="moon"), "test.zero_shot"),
        (lambda d: d["ablation"]["factors"].pop("reward_preset"), "ablation.factors"),
        (lambda d: d["ablation"]["factors"].update(reward_preset=["v9"]), "ablation: cell"),
    ],
)
def test_bad_v2_fields_are_named(tmp_path, edit, field):
    data = yaml.safe_load(DEFAULT_STUDY_V2.read_text())
    edit(data)
    path = tmp_path / "study.yml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        load_study(path)


# -- a tiny study that trains in seconds ----------------------------------------------------------

TINY_HP = {"n_copies": 2, "ppo.n_steps": 32, "ppo.batch_size": 64, "ppo.n_epochs": 1}
"""A rollout of 2 copies x 32 steps x 4 robots = 256 robot-steps, one epoch of 4 gradient steps."""


def _tiny_v2(tmp_path: Path, methods: dict, seeds: list[int]) -> Path:
    """Study v2 cut to one_node_4 episodes of 40 steps, 512 robot-steps per run, one selection
    episode, no tuned values (no search has run), the stop rule from 256 (128 warm) robot-steps."""
    data = yaml.safe_load(DEFAULT_STUDY_V2.read_text())
    data["methods"] = methods
    data["training"].update(robot_steps=512, seeds=seeds, eval_every_robot_steps=256)
    data["training"]["stop_rule"]["min_timesteps"] = {"from_scratch": 256, "warm_start": 128}
    del data["ablation"]
    data["selection"]["seeds"] = {"first": 2000, "count": 1}
    data["tracks"] = {"only": {"train": {"scenario": "one_node_4", "set": {"max_cycles": 40, "reward_preset": "v2"}},
                               "test": ["dense_20"]}}
    path = tmp_path / "study_tiny.yml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_bc_then_ppo_trains_and_its_first_policy_imitates_the_controller(tmp_path):
    """The cloned policy (``bc_model.zip``, saved before PPO changes it) plays the controller's
    actions on observations the controller meets; a policy PPO starts from scratch does not.
    A method that dropped its ``--bc-steps``, or a clone that skipped its steps, fails here."""
    methods = {"ppo": {"backend": "sb3", "algo": "ppo", "hp": TINY_HP},
               "bc_ppo": {"backend": "sb3", "algo": "ppo", "bc_steps": 300,
                          "hp": {**TINY_HP, "bc.episodes_per_copy": 10}}}
    study = load_study(_tiny_v2(tmp_path, methods, [0]))
    runs = tmp_path / "runs"
    # selectable like the other methods: --only bc_ppo trains only its runs
    assert study_mod.main(["run", "--spec", str(study.path), "--runs", str(runs), "--only", "bc_ppo",
                           "--no-progress"]) == 0
    bc_run = run_folder(runs, study.track("only"), study.method("bc_ppo"), 0)
    assert (bc_run / RUN_RECORD).is_file() and not run_folder(runs, study.track("only"), study.method("ppo"), 0).exists()
    assert yaml.safe_load((bc_run / "bc.yml").read_text())["steps"] == 300
    assert "--bc-steps 300" in (bc_run / "command.txt").read_text()

    obs, expert = _expert_pairs(study.track("only").train.config(), seed=77, steps=40)
    cloned = _sb3_actions(bc_run, "bc_", obs)
    mse_cloned = float(np.mean((cloned - expert) ** 2))
    mse_still = float(np.mean(expert**2))  # a policy that never moves
    assert mse_cloned < 0.25 * mse_still, (mse_cloned, mse_still)


TINY_BENCHMARL_HP = {"n_copies": 4, "experiment.on_policy_collected_frames_per_batch": 80,
                     "experiment.on_policy_minibatch_size": 40, "experiment.on_policy_n_minibatch_iters": 1,
                     "experiment.evaluation": False}
"""Batches of 80 frames x 4 robots = 320 robot-steps, two minibatches of one epoch each."""


def test_bc_then_mappo_trains_and_its_clone_imitates_the_controller(tmp_path):
    """BenchMARL: the cloned actor (``bc_policy.pt``, saved before the first batch) acts like the
    controller on its own observations, as the SB3 clone does; MAPPO then fine-tunes it."""
    import warnings

    import torch

    from training.benchmarl_policy import BenchmarlController

    pytest.importorskip("benchmarl")
    with warnings.catch_warnings():  # torchrl's deprecations on its first import (as test_benchmarl's collection)
        warnings.simplefilter("ignore", DeprecationWarning)
        import benchmarl.experiment  # noqa: F401

    methods = {"bc_mappo": {"backend": "benchmarl", "algo": "mappo", "bc_steps": 300, "hp": TINY_BENCHMARL_HP}}
    path = _tiny_v2(tmp_path, methods, [0])
    data = yaml.safe_load(path.read_text())
    data["training"].update(robot_steps=640, eval_every_robot_steps=320)
    path.write_text(yaml.safe_dump(data))
    study = load_study(path)
    runs = tmp_path / "runs"
    assert study_mod.main(["run", "--spec", str(path), "--runs", str(runs), "--no-progress"]) == 0
    run = run_folder(runs, study.track("only"), study.method("bc_mappo"), 0)
    assert (run / RUN_RECORD).is_file() and (run / "bc_policy.pt").is_file() and (run / "best_policy.pt").is_file()
    bc = yaml.safe_load((run / "bc.yml").read_text())
    assert bc["steps"] == 300 and bc["action_mse_last"] < bc["action_mse_first"]
    config = study.track("only").train.config()
    obs, expert = _expert_pairs(config, seed=77, steps=40)
    policy = torch.load(run / "bc_policy.pt", weights_only=False, map_location="cpu")
    cloned = BenchmarlController(policy, config.n_robots, obs.shape[1], True, "bc").act(obs)
    mse_cloned = float(np.mean((cloned - expert) ** 2))
    mse_still = float(np.mean(expert**2))
    assert mse_cloned < 0.25 * mse_still, (mse_cloned, mse_still)


def _expert_pairs(config, seed: int, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Raw observations and the controller's actions (one row per robot) along its own episodes
    in 2 env copies seeded from ``seed`` (not the clone's expert data: run seed 0 collects from 1)."""
    from training.sb3_adapter import SwarmVecEnv

    env = SwarmVecEnv([config], 2, seed=seed, reference="potential-field")
    obs = env.reset()
    observations, actions = [], []
    for _ in range(steps):
        next_obs, _, _, _, expert = env.expert_step()
        observations.append(obs)
        actions.append(expert)
        obs = next_obs
    env.close()
    return np.concatenate(observations), np.concatenate(actions)


def _sb3_actions(folder: Path, prefix: str, obs: np.ndarray) -> np.ndarray:
    """The deterministic actions of ``folder/<prefix>model.zip`` on raw ``obs``, normalised by its statistics."""
    import pickle

    from stable_baselines3 import PPO

    model = PPO.load(folder / f"{prefix}model.zip", device="cpu")
    with open(folder / f"{prefix}vecnormalize.pkl", "rb") as handle:
        stats = pickle.load(handle)
    normalised = np.clip((obs - stats.obs_rms.mean) / np.sqrt(stats.obs_rms.var + stats.epsilon),
                         -stats.clip_obs, stats.clip_obs).astype(np.float32)
    actions, _ = model.predict(normalised, deterministic=True)
    return actions


# -- the runner ----------------------------------------------------------------------------------


def _git_log(repo: Path) -> list[str]:
    return subprocess.run(["git", "-C", str(repo), "log", "--format=%s"], check=True, capture_output=True,
                          text=True).stdout.splitlines()


def _committed(repo: Path) -> set[str]:
    """The files of the last commit (not the index: a file staged elsewhere is not committed)."""
    return set(subprocess.run(["git", "-C", str(repo), "ls-tree", "-r", "--name-only", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.splitlines())


def test_runner_commits_each_finished_run_and_resumes_by_skipping_it(tmp_path, capsys):
    """A 2-run study: the first invocation's --max-hours runs out after the first run (a clock
    that says an hour passed per look), so it stops cleanly between runs with one commit; the
    second invocation skips the finished run and trains only the other, in a commit of its own."""
    repo = git_repo(tmp_path / "repo")
    spec = _tiny_v2(tmp_path, {"ppo": {"backend": "sb3", "algo": "ppo", "hp": TINY_HP}}, [0, 1])
    study = load_study(spec)
    runs = repo / "runs" / "study_tiny"
    (repo / "unrelated.txt").write_text("staged elsewhere")
    subprocess.run(["git", "-C", str(repo), "add", "unrelated.txt"], check=True)
    hours = iter(range(100))
    assert run_study(study, runs, commit=True, max_hours=1.5, progress=False,
                     clock=lambda: 3600.0 * next(hours)) == 0
    out = capsys.readouterr().out
    assert "stopping before only/ppo/seed_1 (the time is up)" in out
    first, second = (run_folder(runs, study.track("only"), study.method("ppo"), s) for s in (0, 1))
    assert (first / RUN_RECORD).is_file() and not second.exists()
    assert _git_log(repo)[0].startswith("study study_tiny run only/ppo/seed_0: finished (512 robot-steps")
    committed = _committed(repo)
    assert "runs/study_tiny/only/ppo/seed_0/run.yml" in committed and "runs/study_tiny/.gitignore" in committed
    assert "unrelated.txt" not in committed  # only the run's folder goes into its commit
    assert not any("/checkpoints/" in name or "/tb/" in name or ".work" in name for name in committed)
    record = yaml.safe_load((first / RUN_RECORD).read_text())
    assert record["run"] == "only/ppo/seed_0" and record["timesteps"] == 512
    # the study's stop rule reached the run (--hp eval.stop_rule=...), with the from-scratch minimum
    stop = yaml.safe_load((first / "status.yml").read_text())["stop"]
    assert stop["rule"] == {"min_timesteps": 256, "window_fraction": 0.2, "min_improvement": 0.05}
    assert set(record["files"]) >= {"evaluations.yml", "status.yml", "best_model.zip", "args.yml"}
    assert record["files"]["best_model.zip"] == yaml.safe_load((first / "status.yml").read_text())["files"]["best_model.zip"]
    assert (runs / ".gitignore").read_text() == GITIGNORE
    first_bytes = (first / "best_model.zip").read_bytes()

    assert study_mod.main(["run", "--spec", str(spec), "--runs", str(runs), "--commit", "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "only/ppo/seed_0: finished, skipped" in out
    assert out.count("running: ") == 1 and "--seed 1 " in out
    assert (first / "best_model.zip").read_bytes() == first_bytes  # the finished run was not touched
    log = _git_log(repo)
    assert log[0].startswith("study study_tiny run only/ppo/seed_1: finished") and log[1].startswith(
        "study study_tiny run only/ppo/seed_0")
    assert study_mod.complete_runs(study, runs)  # every run of the study is there for the report
    # a third invocation has nothing to do
    assert study_mod.main(["run", "--spec", str(spec), "--runs", str(runs), "--commit", "--no-progress"]) == 0
    assert "running: " not in capsys.readouterr().out and len(_git_log(repo)) == len(log)


def _fake_finished_run(folder: Path, timesteps: int = 64) -> None:
    folder.mkdir(parents=True)
    (folder / "status.yml").write_text(yaml.safe_dump({"state": "complete", "timesteps": timesteps}))
    (folder / "evaluations.yml").write_text("evaluations: []\n")
    (folder / "checkpoints" / "64").mkdir(parents=True)
    (folder / "checkpoints" / "64" / "model.zip").write_text("big")
    (folder / "tb").mkdir()


def test_publish_copies_a_finished_run_without_its_checkpoints_and_hashes_every_file(tmp_path):
    work, target = tmp_path / "work" / "seed_0", tmp_path / "study" / "seed_0"
    _fake_finished_run(work)
    publish_run(work, target, {"run": "x"})
    assert sorted(p.name for p in target.iterdir()) == ["evaluations.yml", RUN_RECORD, "status.yml"]
    record = yaml.safe_load((target / RUN_RECORD).read_text())
    import hashlib

    assert record["files"] == {name: hashlib.sha256((target / name).read_bytes()).hexdigest()
                               for name in ("evaluations.yml", "status.yml")}
    unfinished = tmp_path / "work" / "seed_1"
    unfinished.mkdir()
    (unfinished / "status.yml").write_text(yaml.safe_dump({"state": "training"}))
    with pytest.raises(ValueError, match="not complete"):
        publish_run(unfinished, tmp_path / "study" / "seed_1", {})
    assert not (tmp_path / "study" / "seed_1").exists()  # nothing half-written


def test_a_run_published_but_not_committed_is_committed_by_the_next_invocation(tmp_path, capsys):
    """A session that ended between writing a run's folder and committing it: the next one
    commits it without training it again."""
    repo = git_repo(tmp_path / "repo")
    spec = _tiny_v2(tmp_path, {"ppo": {"backend": "sb3", "algo": "ppo"}}, [0])
    study = load_study(spec)
    runs = repo / "runs"
    (runs).mkdir()
    (runs / ".gitignore").write_text(GITIGNORE)
    work = tmp_path / "w"
    _fake_finished_run(work)
    publish_run(work, run_folder(runs, study.track("only"), study.method("ppo"), 0), {"run": "only/ppo/seed_0"})
    python = tmp_path / "no_python"
    python.write_text("#!/bin/sh\nexit 3\n")  # any training would fail the invocation
    python.chmod(0o755)
    assert run_study(study, runs, commit=True, python=str(python), progress=False) == 0
    assert "committed now" in capsys.readouterr().out
    assert _git_log(repo)[0] == "study study_tiny run only/ppo/seed_0: finished (records)"
    assert not commit_paths([runs], "again")  # nothing new: no empty commit


def test_a_method_whose_search_has_not_run_waits(tmp_path, capsys):
    spec = _tiny_v2(tmp_path, {"ppo": {"backend": "sb3", "algo": "ppo", "tuned_from": str(tmp_path / "tune_ppo")}}, [0])
    assert study_mod.main(["run", "--spec", str(spec), "--runs", str(tmp_path / "runs"), "--dry-run",
                           "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "waits on its hyperparameter search" in out and "would run" not in out
    (tmp_path / "tune_ppo").mkdir()
    (tmp_path / "tune_ppo" / "best.yml").write_text("{}\n")
    assert study_mod.main(["run", "--spec", str(spec), "--runs", str(tmp_path / "runs"), "--dry-run",
                           "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert f"--tuned-from {tmp_path / 'tune_ppo'}" in out and "would run" in out


def test_max_hours_stops_before_a_run_its_method_has_not_time_for(tmp_path, capsys):
    """With 1 h left and a finished run of the method that took 2 h, the next run is not started."""
    spec = _tiny_v2(tmp_path, {"ppo": {"backend": "sb3", "algo": "ppo"}}, [0, 1])
    study = load_study(spec)
    runs = tmp_path / "runs"
    work = tmp_path / "w"
    _fake_finished_run(work)
    publish_run(work, run_folder(runs, study.track("only"), study.method("ppo"), 0), {"wall_s": 7200.0})
    assert run_study(study, runs, max_hours=1.0, progress=False, python="/nonexistent") == 0
    assert "the longest finished run of its method (else of the study) took 2.00 h, 1.00 h are left" in (
        capsys.readouterr().out)


def test_max_hours_reads_another_methods_run_when_its_own_has_none(tmp_path, capsys):
    spec = _tiny_v2(tmp_path, {"a": {"backend": "sb3", "algo": "ppo"}, "b": {"backend": "sb3", "algo": "ppo"}}, [0])
    study = load_study(spec)
    runs = tmp_path / "runs"
    work = tmp_path / "w"
    _fake_finished_run(work)
    publish_run(work, run_folder(runs, study.track("only"), study.method("a"), 0), {"wall_s": 5400.0})
    assert run_study(study, runs, max_hours=1.0, progress=False, python="/nonexistent") == 0
    assert "stopping before only/b/seed_0" in capsys.readouterr().out


def test_planned_runs_go_seed_by_seed_over_the_methods():
    study = load_study(DEFAULT_STUDY_V2)
    names = [r.name for r in planned_runs(study)]
    assert len(names) == len(study.methods) * len(study.train_seeds)
    assert names[: len(study.methods)] == [f"ideal/{m.name}/seed_0" for m in study.methods]


def test_max_hours_must_be_positive(tmp_path, capsys):
    with pytest.raises(SystemExit):
        study_mod.main(["run", "--spec", str(DEFAULT_STUDY_V2), "--runs", str(tmp_path), "--max-hours", "0"])
    assert "--max-hours 0: must be > 0" in capsys.readouterr().err


if __name__ == "__main__":  # pragma: no cover
    sys.exit(pytest.main([__file__, "-q"]))


# -- tools/study_hours.py ---------------------------------------------------------------------------


def _study_hours():
    import importlib.util

    path = Path(__file__).resolve().parent.parent / "tools" / "study_hours.py"
    spec = importlib.util.spec_from_file_location("study_hours", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_study_hours_add_up_the_declared_runs_in_closed_form():
    """With every method at 100 CPU s per million robot-steps, 10 s per evaluation and 36 s of
    start-up, a run of S robot-steps evaluated every E costs (S/1e6 x 100 + ceil(S/E) x 10 + 36) s."""
    tool = _study_hours()
    study = load_study(DEFAULT_STUDY_V2)
    rate = {"loop_cpu_s_per_mstep": 100.0, "eval_cpu_s": 10.0, "rest_cpu_s": 36.0}
    assert tool.run_hours(rate, 2_000_000, 1_000_000) == pytest.approx((200 + 20 + 36) / 3600)
    result = tool.estimate(study, {m.name: rate for m in study.methods})
    seeds, every = len(study.train_seeds), study.eval_every_robot_steps

    def hours(steps):
        return (steps / 1e6 * 100 + -(-steps // every) * 10 + 36) / 3600 * seeds

    by_method = {row["method"]: row for row in result["methods"]}
    assert by_method["ppo"]["hours_at_min"] == round(hours(20_480_000), 1)
    assert by_method["bc_ppo"]["hours_at_min"] == round(hours(5_120_000), 1)  # a warm start may stop sooner
    assert by_method["mappo"]["hours_at_cap"] == round(hours(study.robot_steps), 1)
    cells = ablation_study(study)
    assert result["ablation_hours"] == round(sum(tool.run_hours(rate, cells.budget(m), cells.eval_every_robot_steps)
                                                 for m in cells.methods) * len(cells.train_seeds), 1)
    # each declared search: n_trials trials of trial_timesteps, unpruned
    search = yaml.safe_load((Path(__file__).resolve().parent.parent / "training" / "searches" / "ppo.yml").read_text())
    trial = tool.run_hours(rate, search["trial_timesteps"], search["fixed"]["eval.freq_timesteps"])
    assert result["search_hours_upper"]["ppo.yml"] == round(trial * search["n_trials"], 1)


def test_hp_may_add_the_stop_rule_but_no_other_missing_key():
    """The packaged tables leave ``eval.stop_rule`` out (off); the study's runs add it with --hp."""
    from training.hyperparameters import apply_overrides

    rule = {"min_timesteps": 20_480_000, "window_fraction": 0.2, "min_improvement": 0.05}
    hp = apply_overrides({"eval": {"episodes": 3}}, [("eval.stop_rule", rule)])
    assert hp["eval"] == {"episodes": 3, "stop_rule": rule}
    with pytest.raises(ValueError, match="unknown key 'stop_rules'"):
        apply_overrides({"eval": {"episodes": 3}}, [("eval.stop_rules", rule)])
    with pytest.raises(ValueError, match="unknown key 'stop_rule'"):
        apply_overrides({"ppo": {"n_steps": 3}}, [("ppo.stop_rule", rule)])


def test_rllib_has_no_behaviour_cloning(tmp_path, capsys):
    from training import train as train_cli

    with pytest.raises(SystemExit):
        train_cli.main(["--backend", "rllib", "--bc-steps", "5", "--out", str(tmp_path / "run")])
    assert "--bc-steps: only the sb3 backend has it (--bc-steps: sb3 and benchmarl)" in capsys.readouterr().err
