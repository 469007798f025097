"""``swarm-tune`` (training/tuning.py): a declared search of tiny trials runs, prunes, resumes
without repeating finished trials, stays on the tuning seeds and writes ``best.yml``; the loader
names the bad field; ``swarm-train --tuned-from`` trains with the chosen values and records them."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest
import yaml

pytest.importorskip("optuna")
pytest.importorskip("stable_baselines3")

import optuna  # noqa: E402
from optuna.trial import TrialState  # noqa: E402

from swarm_env.config import parse_assignment  # noqa: E402
from training import selection, train, tuned, tuning  # noqa: E402

TINY = {
    "method": "tiny",
    "backend": "sb3",
    "scenario": "one_node_4",
    "train_args": ["--set", "max_cycles=40", "--n-envs", "1"],
    "trial_timesteps": 640,
    "n_trials": 3,
    "sampler": {"seed": 0, "n_startup_trials": 1},
    "pruner": {"name": "none"},
    "evaluation": {"seed": 1000, "episodes": 1},
    "fixed": {"eval.freq_timesteps": 320, "ppo.n_epochs": 1, "ppo.n_steps": 40, "ppo.batch_size": 160},
    "space": {
        "ppo.learning_rate": {"type": "float", "low": 1.0e-5, "high": 1.0e-3, "log": True},
        "policy.net_arch": {"type": "categorical", "choices": {"small": [16], "big": [32, 32]}},
    },
}


def write_search(folder: Path, **changes) -> Path:
    path = folder / "search.yml"
    path.write_text(yaml.safe_dump({**TINY, **changes}, sort_keys=False))
    return path


def trials_of(out: Path) -> list:
    study = optuna.load_study(study_name="tiny", storage=f"sqlite:///{out / tuning.STUDY_FILE}")
    return study.get_trials(deepcopy=True)


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """An uninterrupted 3-trial search: its folder and best.yml."""
    folder = tmp_path_factory.mktemp("search")
    path = write_search(folder)
    out = folder / "out"
    best = tuning.run_search(path, out, progress=False)
    return path, out, best


def test_best_yml_holds_the_best_trial_its_score_and_where_it_came_from(finished):
    path, out, best = finished
    assert best == yaml.safe_load((out / tuned.BEST_FILE).read_text())
    trials = trials_of(out)
    assert [t.state for t in trials] == [TrialState.COMPLETE] * 3
    winner = min(trials, key=lambda t: t.value)
    assert best["best_trial"] == winner.number and best["score"] == winner.value
    # the score is the selection score of the trial's best checkpoint, read back from its records
    rows = yaml.safe_load((out / best["run_folder"] / "evaluations.yml").read_text())["evaluations"]
    assert best["score"] == selection.selection_score([r for r in rows if r["best"]][-1])
    assert best["search_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    assert (best["n_trials"], best["n_pruned"], best["trials"]) == (3, 0, {"complete": 3, "pruned": 0, "failed": 0,
                                                                          "interrupted": 0})
    # the chosen values: the fixed overrides and the trial's, named choices mapped to their values
    arch = TINY["space"]["policy.net_arch"]["choices"][winner.params["policy.net_arch"]]
    fixed = {k: v for k, v in TINY["fixed"].items() if not k.startswith("eval.")}  # the run keeps its own eval
    assert best["hyperparams"] == {**fixed, "ppo.learning_rate": winner.params["ppo.learning_rate"],
                                   "policy.net_arch": arch}
    assert "eval.seed" not in best["hyperparams"]  # the tuning seeds do not travel to the run
    # the --hp line reads back as the same values
    words = best["hp_args"].replace("'", "").split(" ")
    assert dict(parse_assignment(w) for w in words[1::2]) == best["hyperparams"]
    # every trial was evaluated on the tuning seeds only
    for trial in trials:
        args = yaml.safe_load((out / trial.user_attrs["run_folder"] / "args.yml").read_text())
        assert dict(args["hp_overrides"])["eval.seed"] == 1000 and dict(args["hp_overrides"])["eval.episodes"] == 1


def test_the_selection_score_orders_as_the_best_checkpoint_rule():
    rows = [{"excess_safety_events": s, "excess_distance_m": d, "deviation_m": v, "near_miss_events": 0.0}
            for s, d, v in [(0, 0, 0.5), (0, 0, 0.2), (0, 0.3, 0.01), (1, 0, 0.0), (0, 2.0, 0.1), (2, 0, 0.0)]]
    assert sorted(rows, key=selection.selection_score) == sorted(rows, key=selection.row_key)


def test_a_forced_pruner_stops_every_trial_at_its_first_evaluation(tmp_path):
    path = write_search(tmp_path, pruner={"name": "threshold", "upper": -1.0})  # every score is >= 0
    with pytest.raises(tuning.SearchFileError, match="none of its 3 trials completed"):
        tuning.run_search(path, tmp_path / "out", progress=False)
    trials = trials_of(tmp_path / "out")
    assert [t.state for t in trials] == [TrialState.PRUNED] * 3
    for trial in trials:
        assert list(trial.intermediate_values) == [320]  # reported at the first evaluation, then stopped
        rows = yaml.safe_load((tmp_path / "out" / trial.user_attrs["run_folder"] / "evaluations.yml").read_text())
        assert [r["timesteps"] for r in rows["evaluations"]] == [320]
        assert trial.intermediate_values[320] == selection.selection_score(rows["evaluations"][0])
    assert not (tmp_path / "out" / tuned.BEST_FILE).exists()


class Killed(BaseException):
    """Stands for SIGKILL: nothing after it runs, the trial stays RUNNING in the storage."""


def test_a_killed_search_resumes_the_remaining_trials_and_samples_as_the_uninterrupted_one(tmp_path, monkeypatch,
                                                                                            finished):
    path = write_search(tmp_path)
    out = tmp_path / "out"
    real_main, calls = train.main, []

    def killed_at_second(argv):
        calls.append(argv)
        if len(calls) == 2:
            raise Killed
        return real_main(argv)

    monkeypatch.setattr(train, "main", killed_at_second)
    with pytest.raises(Killed):
        tuning.run_search(path, out, progress=False)
    assert [t.state for t in trials_of(out)] == [TrialState.COMPLETE, TrialState.RUNNING]

    monkeypatch.setattr(train, "main", lambda argv: calls.append(argv) or real_main(argv))
    best = tuning.run_search(path, out, progress=False)
    assert len(calls) == 4  # trial 0 was not trained again: two more trials after the killed one
    trials = trials_of(out)
    assert [t.state for t in trials] == [TrialState.COMPLETE, TrialState.FAIL, TrialState.COMPLETE, TrialState.COMPLETE]
    assert trials[1].user_attrs["interrupted"] is True
    assert best["trials"] == {"complete": 3, "pruned": 0, "failed": 0, "interrupted": 1}
    # the finished trials are those of the uninterrupted search, values and scores
    uninterrupted = trials_of(finished[1])
    done = [t for t in trials if t.state == TrialState.COMPLETE]
    assert [t.params for t in done] == [t.params for t in uninterrupted]
    assert [t.value for t in done] == [t.value for t in uninterrupted]
    assert best["hyperparams"] == finished[2]["hyperparams"]


def test_max_hours_stops_between_trials_and_the_same_out_resumes(tmp_path, monkeypatch, capsys, finished):
    """A clock that says an hour passed per look: with 2.5 h the search trains trial 0, then trial
    1 (1.5 h left, and the longest trial so far took seconds), then stops before trial 2 (the time
    is up): exit status 0, nothing interrupted; the same --out then runs only trial 2, and the
    finished trials are the uninterrupted search's."""
    path = write_search(tmp_path)
    out = tmp_path / "out"
    hours = iter(range(100))
    assert tuning.run_search(path, out, progress=False, max_hours=2.5, clock=lambda: 3600.0 * next(hours)) is None
    assert "stopping before trial 2 (the time is up); 2 of 3 trials finished" in capsys.readouterr().out
    trials = trials_of(out)
    assert [t.state for t in trials] == [TrialState.COMPLETE, TrialState.COMPLETE]
    assert all(0 < t.user_attrs["wall_s"] < 3600 for t in trials)
    # a trial longer than what is left is not started (the longest trial took 2 h here)
    monkeypatch.setattr(tuning, "_longest_trial_s", lambda study, out: 7200.0)
    assert tuning.run_search(path, out, progress=False, max_hours=1.0) is None
    assert "the longest trial so far took 2.00 h, 1.00 h are left" in capsys.readouterr().out
    monkeypatch.undo()
    best = tuning.run_search(path, out, progress=False)
    done = trials_of(out)
    assert len(done) == 3 and [t.params for t in done] == [t.params for t in trials_of(finished[1])]
    assert best["trials"] == {"complete": 3, "pruned": 0, "failed": 0, "interrupted": 0}
    with pytest.raises(tuning.SearchFileError, match="--max-hours 0: must be > 0"):
        tuning.run_search(path, out, progress=False, max_hours=0)


def test_ctrl_c_in_a_trial_marks_it_interrupted_and_ends_resumable(tmp_path, monkeypatch):
    path = write_search(tmp_path, n_trials=1)

    def interrupted(argv):
        raise SystemExit(130)  # what swarm-train does on Ctrl-C

    monkeypatch.setattr(train, "main", interrupted)
    with pytest.raises(SystemExit) as exc:
        tuning.main([str(path), "--out", str(tmp_path / "out")])
    assert exc.value.code == 130
    (trial,) = trials_of(tmp_path / "out")
    assert trial.state == TrialState.FAIL and trial.user_attrs["interrupted"] is True


def test_commit_on_resume_commits_the_records_of_an_interrupted_trial_and_leaves_no_stray_file(tmp_path, monkeypatch):
    import subprocess

    from helpers import git_repo

    repo = git_repo(tmp_path / "repo")
    path = write_search(tmp_path, n_trials=1)
    out = repo / "tune"
    real_main = train.main

    def interrupted(argv):
        real_main([*argv[: argv.index("--timesteps") + 1], "64", *argv[argv.index("--timesteps") + 2 :]])
        raise SystemExit(130)  # Ctrl-C after the trial wrote its records

    monkeypatch.setattr(train, "main", interrupted)
    with pytest.raises(KeyboardInterrupt):
        tuning.run_search(path, out, progress=False, commit=True)
    monkeypatch.setattr(train, "main", real_main)
    tuning.run_search(path, out, progress=False, commit=True)
    git = lambda *args: subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, check=True).stdout
    subjects = git("log", "--format=%s").splitlines()
    message = "search tiny: the records of trials an earlier session left interrupted (not counted; their values are tried again)"
    assert message in subjects
    committed = git("show", "--name-only", "--format=", f"HEAD~{subjects.index(message)}")
    assert "tune/trials/trial_0000/args.yml" in committed.split()
    assert git("status", "--porcelain", "--", "tune") == ""  # nothing of the search left untracked
    trials = trials_of(out)
    assert [t.state for t in trials] == [TrialState.FAIL, TrialState.COMPLETE] and trials[0].params == trials[1].params


def test_a_changed_search_file_is_refused_on_the_same_folder(tmp_path, monkeypatch):
    monkeypatch.setattr(train, "main", lambda argv: (_ for _ in ()).throw(SystemExit(130)))
    path = write_search(tmp_path, n_trials=1)
    with pytest.raises(KeyboardInterrupt):
        tuning.run_search(path, tmp_path / "out", progress=False)
    path = write_search(tmp_path, n_trials=2)
    with pytest.raises(tuning.SearchFileError, match="not changed once it ran"):
        tuning.run_search(path, tmp_path / "out", progress=False)


@pytest.mark.parametrize("evaluation, seeds", [({"seed": 2000, "episodes": 3}, "2000-2002"),
                                               ({"seed": 1995, "episodes": 10}, "1995-2004"),
                                               ({"seed": 999, "episodes": 2}, "999-1000"),
                                               ({"seed": 10000, "episodes": 1}, "10000-10000")])
def test_seeds_outside_the_tuning_range_are_refused(tmp_path, evaluation, seeds):
    with pytest.raises(tuning.SearchFileError, match=f"evaluation: seeds {seeds} leave the tuning range 1000-1999"):
        tuning.load_search(write_search(tmp_path, evaluation=evaluation))
    assert tuning.check_evaluation("e", {"seed": 1990, "episodes": 10}) == range(1990, 2000)  # the edge is in


@pytest.mark.parametrize("changes, field", [
    ({"n_trials": 0}, "n_trials: must be an integer >= 1"),
    ({"trial_timesteps": "1e6"}, "trial_timesteps: must be an integer"),
    ({"backend": "keras"}, "backend: 'keras' is not one of"),
    ({"pruner": {"name": "hyperband"}}, "pruner.name: must be one of"),
    ({"pruner": {"name": "median", "min_resource": 3}}, "pruner.min_resource: the median pruner takes"),
    ({"pruner": {"name": "median", "n_warmup_steps": 1.5}}, "pruner.n_warmup_steps: must be an integer"),
    ({"sampler": {"seed": "zero"}}, "sampler: must be"),
    ({"space": {"ppo.learning_rate": {"type": "float", "low": 1e-3, "high": 1e-5}}}, "space.ppo.learning_rate: low"),
    ({"space": {"ppo.learning_rate": {"type": "float", "low": 0.0, "high": 1e-3, "log": True}}},
     "space.ppo.learning_rate.low: a log scale needs low > 0"),
    ({"space": {"ppo.n_epochs": {"type": "int", "low": 1.5, "high": 4}}}, "space.ppo.n_epochs.low: must be an integer"),
    ({"space": {"ppo.batch_size": {"type": "categorical", "choices": [[1, 2]]}}}, "space.ppo.batch_size.choices"),
    ({"space": {"ppo.batch_size": {"type": "uniform"}}}, "space.ppo.batch_size: must be a mapping with type"),
    ({"space": {"ppo.batch_size": {"type": "int", "low": 1, "high": 9, "q": 2}}}, r"space.ppo.batch_size: unknown keys \['q'\]"),
    ({"fixed": {"eval.seed": 2000}}, "eval.seed: the evaluation seeds and episodes are the search's evaluation"),
    ({"fixed": {"ppo.learning_rate": 1e-4}}, r"fixed: \['ppo.learning_rate'\] are also in space"),
    ({"evaluation": {"seed": 1000}}, "evaluation.episodes: must be an integer >= 1"),
    ({"budget": 3}, r"unknown fields \['budget'\]"),
])
def test_the_loader_names_the_bad_field(tmp_path, changes, field):
    with pytest.raises(tuning.SearchFileError, match=field):
        tuning.load_search(write_search(tmp_path, **changes))


def test_a_missing_field_is_named(tmp_path):
    path = tmp_path / "search.yml"
    path.write_text(yaml.safe_dump({k: v for k, v in TINY.items() if k != "space"}))
    with pytest.raises(tuning.SearchFileError, match="space: missing"):
        tuning.load_search(path)


def _ends_of(spec):
    """The two ends of one parameter's range (categorical: first and last choice's value)."""
    if spec["type"] == "categorical":
        choices = spec["choices"]
        values = list(choices.values()) if isinstance(choices, dict) else choices
        return values[0], values[-1]
    return spec["low"], spec["high"]


@pytest.mark.parametrize("name, backend", [("ppo", "sb3"), ("mappo", "benchmarl"), ("ippo", "benchmarl")])
def test_the_packaged_searches_stay_on_the_tuning_seeds_and_their_backend_takes_every_value(name, backend):
    search = tuning.load_search(Path(tuning.__file__).with_name("searches") / f"{name}.yml")
    assert (search["backend"], search["algo"], search["pruner"]["name"]) == (backend, name, "median")
    seeds = tuning.check_evaluation("e", search["evaluation"])
    assert 1000 <= seeds[0] and seeds[-1] <= 1999
    for end in (0, 1):  # both ends of every range pass the backend's own hyperparameter checks
        overrides = [*search["fixed"].items(), *((k, _ends_of(v)[end]) for k, v in search["space"].items())]
        if backend == "sb3":
            from training.hyperparameters import HYPERPARAMS_FILE, load_hyperparams

            load_hyperparams(HYPERPARAMS_FILE, search["scenario"], overrides)
        else:
            import warnings

            pytest.importorskip("benchmarl")
            with warnings.catch_warnings():  # torchrl's import-time deprecation (test_benchmarl imports it at collection)
                warnings.simplefilter("ignore", DeprecationWarning)
                import benchmarl.algorithms  # noqa: F401
            from training import benchmarl_backend

            benchmarl_backend.load_hyperparams(benchmarl_backend.HYPERPARAMS_FILE, search["scenario"], name, overrides)


def test_swarm_train_tuned_from_trains_with_the_chosen_values_and_records_them(finished, tmp_path):
    _, out, best = finished
    run = tmp_path / "run"
    argv = ["--scenario", "one_node_4", "--set", "max_cycles=40", "--n-envs", "1", "--timesteps", "160", "--out",
            str(run), "--no-progress", "--no-tb", "--hp", "eval.freq_timesteps=160", "--hp", "eval.episodes=1",
            "--hp", "ppo.n_epochs=2", "--tuned-from", str(out)]
    assert train.main(argv) == 0
    args = yaml.safe_load((run / "args.yml").read_text())
    assert args["tuned_from"] == str(out.resolve())
    assert args["tuned_from_sha256"] == hashlib.sha256((out / tuned.BEST_FILE).read_bytes()).hexdigest()
    hp = yaml.safe_load((run / "hyperparams.yml").read_text())
    assert hp["ppo"]["learning_rate"] == best["hyperparams"]["ppo.learning_rate"]
    assert hp["policy"]["net_arch"] == best["hyperparams"]["policy.net_arch"]
    assert hp["ppo"]["n_epochs"] == 2  # an explicit --hp wins over the search's
    assert hp["eval"]["seed"] == 2000  # the run selects on its own range, not the tuning seeds
    with pytest.raises(SystemExit):
        train.main([*argv[:-2], "--scenario", "four_nodes_10", "--overwrite", "--tuned-from", str(out)])


def test_commit_commits_each_finished_trial_and_best_yml_and_leaves_the_models_out(tmp_path, finished):
    """``--commit``: one commit per finished trial (study.db and the trial's records, no model),
    then best.yml; a search folder that git ignores is refused before any trial runs."""
    import subprocess

    from helpers import git_repo

    def git(*args):
        return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, check=True).stdout

    repo = git_repo(tmp_path / "repo")
    path = write_search(tmp_path)
    out = repo / "runs" / "tune_tiny"
    (repo / "staged.txt").write_text("not mine")
    git("add", "staged.txt")  # something else staged: it stays out of the search's commits
    best = tuning.run_search(path, out, progress=False, commit=True)
    subjects = git("log", "--format=%s").splitlines()
    assert subjects[4:] == ["root"]  # a new search: nothing "finished earlier" to commit
    scores = [f"{t.value:.4f}" for t in trials_of(out)]
    assert subjects[:4] == [f"search tiny: finished, best trial {best['best_trial']} (score {best['score']:.4f}): best.yml",
                        *(f"search tiny: trial {k} finished, score {scores[k]} (records)" for k in (2, 1, 0))]
    committed = set(git("ls-tree", "-r", "--name-only", "HEAD").splitlines())
    assert {"runs/tune_tiny/study.db", "runs/tune_tiny/best.yml", "runs/tune_tiny/.gitignore",
            "runs/tune_tiny/trials/trial_0000/evaluations.yml", "runs/tune_tiny/trials/trial_0002/args.yml"} <= committed
    assert (out / "trials" / "trial_0000" / "model.zip").is_file()
    assert not any(name.endswith((".zip", ".pt", ".pkl")) for name in committed)
    assert "staged.txt" not in committed and git("diff", "--cached", "--name-only").split() == ["staged.txt"]
    assert best["hyperparams"] == finished[2]["hyperparams"]  # committing changes nothing in the search
    # an ignored folder: refused, naming the rule to add, before anything runs
    (repo / ".gitignore").write_text("/ignored/\n")
    with pytest.raises(tuning.SearchFileError, match=r"git ignores .*ignored.*'!/ignored/tune/' .*another --out"):
        tuning.run_search(path, repo / "ignored" / "tune", progress=False, commit=True)
    assert not (repo / "ignored" / "tune" / tuning.STUDY_FILE).exists()


def test_commit_on_resume_first_commits_what_an_earlier_session_finished(tmp_path):
    import subprocess

    from helpers import git_repo

    repo = git_repo(tmp_path / "repo")
    path = write_search(tmp_path, n_trials=2)
    out = repo / "tune"
    hours = iter(range(100))  # one hour per look: trial 0 runs, then the time is up
    assert tuning.run_search(path, out, progress=False, max_hours=1.5, clock=lambda: 3600.0 * next(hours)) is None
    tuning.run_search(path, out, progress=False, commit=True)
    log = subprocess.run(["git", "-C", str(repo), "log", "--format=%s", "--name-only"], capture_output=True,
                         text=True, check=True).stdout
    earlier = log[log.index("search tiny: trials finished earlier (records)"):log.index("root")]
    assert "tune/trials/trial_0000/evaluations.yml" in earlier and "trial_0001" not in earlier
    assert log.index("trial 1 finished") < log.index("trials finished earlier")  # newest first


def test_a_commit_waits_for_another_gits_index_lock(tmp_path):
    """Another git holding the index lock for a moment does not fail the commit (git itself does
    not wait): the commit goes in once the lock is gone."""
    import subprocess
    import threading

    from helpers import git_repo
    from training.commits import commit_paths

    repo = git_repo(tmp_path / "repo")
    record = repo / "record.yml"
    record.write_text("a: 1\n")
    lock = repo / ".git" / "index.lock"
    lock.write_text("")
    threading.Timer(1.2, lock.unlink).start()  # the other git finishes after 1.2 s
    assert commit_paths([record], "records")
    log = subprocess.run(["git", "-C", str(repo), "log", "--format=%s"], capture_output=True, text=True, check=True)
    assert log.stdout.splitlines()[0] == "records"


def test_a_pruned_trials_commit_says_pruned(tmp_path):
    study = optuna.create_study(direction="minimize")
    trial = study.ask()
    trial.report(0.5, 10)
    study.tell(trial, state=TrialState.PRUNED)
    failed = study.ask()
    failed.set_user_attr("error", "swarm-train exit status 1")
    study.tell(failed, state=TrialState.FAIL)
    study.add_trial(optuna.trial.create_trial(params={}, distributions={}, value=0.25))
    outcomes = [tuning._trial_outcome(t) for t in study.get_trials()]
    assert outcomes == ["pruned, best score 0.5000", "failed (swarm-train exit status 1)", "score 0.2500"]


def test_the_command_that_started_a_tuned_run_resumes_it_and_a_changed_search_or_table_is_refused(finished, tmp_path):
    """``--resume`` given the starting command again (``--tuned-from`` included, as ``swarm-eval
    study run`` gives it) continues the run; another ``best.yml``, ``--tuned-from`` on an untuned
    run, and a hyperparameter file edited since the start are each refused."""
    import shutil

    _, out, best = finished
    run, table = tmp_path / "run", tmp_path / "table.yml"
    shutil.copy(Path(train.HYPERPARAMS_FILE), table)
    argv = ["--scenario", "one_node_4", "--set", "max_cycles=40", "--n-envs", "1", "--timesteps", "160", "--out",
            str(run), "--no-progress", "--no-tb", "--hp", "eval.freq_timesteps=160", "--hp", "eval.episodes=1",
            "--hyperparams", str(table), "--tuned-from", str(out)]
    assert train.main(argv) == 0
    resume = [*argv, "--resume"]
    resume[resume.index("--timesteps") + 1] = "320"
    assert train.main(resume) == 0
    assert yaml.safe_load((run / "status.yml").read_text())["timesteps"] == 320
    hp = yaml.safe_load((run / "hyperparams.yml").read_text())
    assert hp["ppo"]["learning_rate"] == best["hyperparams"]["ppo.learning_rate"]
    resume[resume.index("--timesteps") + 1] = "480"
    other = tmp_path / "other"
    shutil.copytree(out, other)
    (other / tuned.BEST_FILE).write_text((out / tuned.BEST_FILE).read_text() + "# edited\n")
    with pytest.raises(SystemExit, match="2"):
        train.main([*resume[:resume.index("--tuned-from")], "--tuned-from", str(other), "--resume"])
    table.write_text(table.read_text().replace("gamma: 0.99", "gamma: 0.9", 1))
    with pytest.raises(SystemExit, match="2"):  # the edited table: refused, naming the key
        train.main(resume)
    assert yaml.safe_load((run / "status.yml").read_text())["timesteps"] == 320  # left as it was
    untuned = tmp_path / "untuned"
    plain = [a.replace(str(run), str(untuned)) for a in argv[:argv.index("--hyperparams")]]
    assert train.main(plain) == 0
    with pytest.raises(SystemExit, match="2"):
        train.main([*plain, "--tuned-from", str(out), "--resume"])


def test_a_packaged_table_recorded_by_another_checkout_is_this_installations_file(tmp_path):
    """A resumed run whose ``args.yml`` names the packaged table of a checkout or machine that is
    gone reads this package's file of that name (``run`` then checks the values); other paths stay."""
    packaged = Path(train.HYPERPARAMS_FILE)
    gone = f"/gone/checkout/training/hyperparams/{packaged.name}"
    assert train._packaged_table(gone) == str(packaged.parent / packaged.name)
    assert train._packaged_table("/gone/checkout/mine/ppo.yml") == "/gone/checkout/mine/ppo.yml"
    assert train._packaged_table("/gone/checkout/training/hyperparams/absent.yml").startswith("/gone")
    here = tmp_path / "ppo.yml"
    here.write_text("{}")
    assert train._packaged_table(str(here)) == str(here) and train._packaged_table(None) is None


def test_the_resume_check_reads_a_key_the_tables_gained_later_as_its_old_value(tmp_path):
    """``run``'s resume check: a key of the run's hyperparams.yml that comes out otherwise (or is
    gone) is a change; a key the tables gained after the run was recorded (``physics``,
    ``sensing``: :data:`training.run_loop.HP_KEYS_ADDED_LATER`) is read as the value runs had
    then, so only another value is a change; any other new key is one."""
    from types import SimpleNamespace

    from training import run_loop

    (tmp_path / "hyperparams.yml").write_text("ppo: {learning_rate: 0.001, n_epochs: 10}\nn_copies: 4\n")
    folder = SimpleNamespace(path=tmp_path)
    same = {"ppo": {"learning_rate": 0.001, "n_epochs": 10}, "n_copies": 4}
    assert run_loop._changed_hyperparams(folder, same) == []
    assert run_loop._changed_hyperparams(folder, {**same, "sensing": "exact", "physics": "exact"}) == []
    assert run_loop._changed_hyperparams(folder, {**same, "sensing": "fast"}) == ["sensing"]
    assert run_loop._changed_hyperparams(folder, {**same, "unheard_of": 1}) == ["unheard_of"]
    assert run_loop._changed_hyperparams(folder, {**same, "env_runners": 2}) == []  # a process option's, from the command
    assert run_loop._changed_hyperparams(folder, {**same, "ppo": {"learning_rate": 0.002, "n_epochs": 10}}) == [
        "ppo.learning_rate"]
    assert run_loop._changed_hyperparams(folder, {"ppo": {"learning_rate": 0.001}, "n_copies": 4}) == ["ppo.n_epochs"]
