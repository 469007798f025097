"""``swarm-tune``: a declared hyperparameter search (Optuna, as rl-zoo3 does) on the tuning seeds.

Usage::

    swarm-tune training/searches/ppo.yml --out runs/tune_ppo [--max-hours H] [--commit] [--no-progress]

The search file (YAML, committed before its results; :func:`load_search`) declares the method
(``backend``, ``algo``, ``scenario``), the search space per hyperparameter (dotted ``--hp`` keys:
``float`` with ``log``, ``int``, ``categorical``), the trial budget ``n_trials``, the sampler's
seed, the pruner (``median``, ``successive_halving``, ``threshold`` or ``none``) and its
settings, the robot-steps per trial and the evaluation: ``episodes`` from ``seed``, all inside
the tuning range 1000-1999 (:data:`TUNING_SEEDS`; the selection and test ranges are refused).

Each trial is one ``swarm-train`` run (the shared run loop) in ``OUT/trials/trial_NNNN``, with the
trial's values as ``--hp`` overrides and the evaluation on the tuning seeds; every evaluation row
of its checkpoint selection is reported to the pruner (:data:`training.selection.EVALUATION_OBSERVERS`)
as the best :func:`training.selection.selection_score` so far, so tuning optimises what the
selection scores.  The trial's value is its best checkpoint's score.  The study lives in
``OUT/study.db`` (Optuna's RDB storage, SQLite): a killed or interrupted ``swarm-tune`` given the
same ``--out`` marks the unfinished trial and runs the remaining ones, never repeating a finished
one.  The sampler is ``TPESampler(seed=sampler.seed + k)`` for the trial after ``k`` finished ones,
so a resumed search samples what the uninterrupted one would have.  At the end ``OUT/best.yml``
(:func:`best_record`) holds the chosen values, the trial, its score, the search file's sha256 and
the trial counts; ``swarm-train --tuned-from OUT`` trains with them and records where they came from.
``--max-hours H`` stops between trials (exit status 0, resumable as above): before a trial, when
``H`` hours have passed or the longest trial so far (its ``wall_s``, else its ``timing.yml``)
would not fit in what is left, so a session's end does not cut a trial and throw its hours away.
``--commit`` commits, as each trial finishes, ``study.db`` and that trial's records (its folder
less what ``OUT/.gitignore`` leaves out: the models and BenchMARL's folders), at the end
``best.yml``, and at the start whatever an earlier session finished but did not commit, so a
search spans sessions and machines (:mod:`training.commits`; ``OUT`` must not be git-ignored).
Exit status: 0 done (or stopped by ``--max-hours``), 2 a refused search file or folder, 130 Ctrl-C
(resumable).
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn

import yaml

from swarm_env.files import atomic_write_text

from .commits import CommitError, check_committable, commit_paths
from .extras import MissingExtraError, require_extra
from .run_folder import read_yaml, write_yaml
from .tuned import BEST_FILE, sha256_file

__all__ = ["PROG", "PRUNERS", "SearchFileError", "TUNING_SEEDS", "best_record", "check_evaluation", "hp_argument",
           "load_search", "main", "run_search"]

PROG = "swarm-tune"

TUNING_SEEDS = range(1000, 2000)
"""The tuning range (issue 33; ``experiments/seeds.py`` lists every reserved range, which
``training`` may not import): a search evaluates its trials on these seeds only."""

STUDY_FILE = "study.db"
TRIALS_DIR = "trials"
GITIGNORE = """# written by swarm-tune: a search's result is study.db and best.yml, and each finished trial's
# records (evaluations, args, timing); not the trials' models nor BenchMARL's experiment folders
trials/*/benchmarl/
trials/*/checkpoints/
trials/*/*.zip
trials/*/*.pt
trials/*/*.pkl
"""
"""``OUT/.gitignore`` (written when missing): what ``--commit`` leaves out of a trial's folder."""

PRUNERS = {
    "none": {},
    "median": {"n_startup_trials": int, "n_warmup_steps": int, "interval_steps": int, "n_min_trials": int},
    "successive_halving": {"min_resource": int, "reduction_factor": int, "min_early_stopping_rate": int},
    "threshold": {"lower": float, "upper": float, "n_warmup_steps": int},
}
"""Pruner names and the settings each takes (Optuna's arguments; steps count robot-steps)."""

_TOP_KEYS = {"method", "backend", "algo", "scenario", "hyperparams", "train_args", "fixed", "trial_timesteps",
             "train_seed", "n_trials", "sampler", "pruner", "evaluation", "space"}
_REQUIRED = ("method", "backend", "scenario", "trial_timesteps", "n_trials", "sampler", "pruner", "evaluation", "space")
_PARAM_KEYS = {"float": {"type", "low", "high", "log"}, "int": {"type", "low", "high", "log", "step"},
               "categorical": {"type", "choices"}}


class SearchFileError(ValueError):
    """A search file that is not allowed; the message names the file and the field."""


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_number(value: Any) -> bool:
    return (_is_int(value) or isinstance(value, float)) and math.isfinite(value)


def _check_param(where: str, spec: Any) -> None:
    """ValueError unless ``spec`` is one parameter of the search space."""
    if not isinstance(spec, dict) or spec.get("type") not in _PARAM_KEYS:
        raise SearchFileError(f"{where}: must be a mapping with type: float, int or categorical, got {spec!r}")
    kind = spec["type"]
    unknown = set(spec) - _PARAM_KEYS[kind]
    if unknown:
        raise SearchFileError(f"{where}: unknown keys {sorted(unknown)}; a {kind} takes {sorted(_PARAM_KEYS[kind])}")
    if kind == "categorical":
        choices = spec.get("choices")
        if isinstance(choices, dict):  # named choices: the names are sampled, the values trained
            ok = bool(choices) and all(isinstance(name, str) for name in choices)
        else:
            ok = isinstance(choices, list) and bool(choices) and all(
                value is None or isinstance(value, (bool, int, float, str)) for value in choices)
        if not ok:
            raise SearchFileError(f"{where}.choices: must be a non-empty list of numbers, strings, booleans or "
                                  f"nulls, or a mapping of names to values (lists, mappings), got {choices!r}")
        return
    check = _is_int if kind == "int" else _is_number
    for bound in ("low", "high"):
        if not check(spec.get(bound)):
            raise SearchFileError(f"{where}.{bound}: must be {'an integer' if kind == 'int' else 'a number'}, "
                                  f"got {spec.get(bound)!r}")
    if not spec["low"] < spec["high"]:
        raise SearchFileError(f"{where}: low ({spec['low']!r}) must be below high ({spec['high']!r})")
    if not isinstance(spec.get("log", False), bool):
        raise SearchFileError(f"{where}.log: must be true or false, got {spec['log']!r}")
    if spec.get("log") and spec["low"] <= 0:
        raise SearchFileError(f"{where}.low: a log scale needs low > 0, got {spec['low']!r}")
    if "step" in spec and not (_is_int(spec["step"]) and spec["step"] >= 1):
        raise SearchFileError(f"{where}.step: must be an integer >= 1, got {spec['step']!r}")


def check_evaluation(where: str, evaluation: Any) -> range:
    """The seeds of a search's ``evaluation`` (``{seed: INT, episodes: INT}``), which must lie in
    :data:`TUNING_SEEDS`; SearchFileError naming the field otherwise."""
    if not isinstance(evaluation, dict) or set(evaluation) - {"seed", "episodes"}:
        raise SearchFileError(f"{where}: must be a mapping {{seed: INT, episodes: INT}}, got {evaluation!r}")
    seed, episodes = evaluation.get("seed"), evaluation.get("episodes")
    if not _is_int(episodes) or episodes < 1:
        raise SearchFileError(f"{where}.episodes: must be an integer >= 1, got {episodes!r}")
    if not _is_int(seed):
        raise SearchFileError(f"{where}.seed: must be an integer, got {seed!r}")
    seeds = range(seed, seed + episodes)
    if seeds[0] < TUNING_SEEDS[0] or seeds[-1] > TUNING_SEEDS[-1]:
        raise SearchFileError(
            f"{where}: seeds {seeds[0]}-{seeds[-1]} leave the tuning range {TUNING_SEEDS[0]}-{TUNING_SEEDS[-1]}; a search "
            "evaluates on the tuning seeds only (2000-2999 select checkpoints, 10000 and up are the reported test set)")
    return seeds


def load_search(path: str | Path) -> dict[str, Any]:
    """The search file at ``path``, checked and completed with its defaults; SearchFileError
    (a ValueError) naming the file and the field that is not allowed."""
    path = Path(path)
    try:
        search = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise SearchFileError(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(search, dict):
        raise SearchFileError(f"{path}: a search file is a mapping of {sorted(_TOP_KEYS)}")
    unknown = set(search) - _TOP_KEYS
    if unknown:
        raise SearchFileError(f"{path}: unknown fields {sorted(unknown)}; allowed: {sorted(_TOP_KEYS)}")
    for key in _REQUIRED:
        if key not in search:
            raise SearchFileError(f"{path}: {key}: missing (required: {', '.join(_REQUIRED)})")
    from .backends import BACKENDS

    if search["backend"] not in BACKENDS:
        raise SearchFileError(f"{path}: backend: {search['backend']!r} is not one of {', '.join(BACKENDS)}")
    search.setdefault("algo", "ppo")
    search.setdefault("hyperparams", None)
    search.setdefault("train_args", [])
    search.setdefault("fixed", {})
    search.setdefault("train_seed", 0)
    for key in ("trial_timesteps", "n_trials"):
        if not (_is_int(search[key]) and search[key] >= 1):
            raise SearchFileError(f"{path}: {key}: must be an integer >= 1, got {search[key]!r}")
    if not _is_int(search["train_seed"]) or search["train_seed"] < 0:
        raise SearchFileError(f"{path}: train_seed: must be an integer >= 0, got {search['train_seed']!r}")
    if not (isinstance(search["train_args"], list) and all(isinstance(a, str) for a in search["train_args"])):
        raise SearchFileError(f"{path}: train_args: must be a list of swarm-train arguments (strings)")
    if not isinstance(search["fixed"], dict):
        raise SearchFileError(f"{path}: fixed: must be a mapping of dotted hyperparameters to values")
    sampler = search["sampler"]
    if not (isinstance(sampler, dict) and set(sampler) <= {"seed", "n_startup_trials"} and _is_int(sampler.get("seed"))
            and _is_int(sampler.get("n_startup_trials", 1)) and sampler.get("n_startup_trials", 1) >= 0):
        raise SearchFileError(f"{path}: sampler: must be {{seed: INT, n_startup_trials: INT >= 0}} (TPE), got {sampler!r}")
    pruner = search["pruner"]
    if not (isinstance(pruner, dict) and pruner.get("name") in PRUNERS):
        raise SearchFileError(f"{path}: pruner.name: must be one of {', '.join(PRUNERS)}, got {pruner!r}")
    settings = PRUNERS[pruner["name"]]
    for key, value in pruner.items():
        if key == "name":
            continue
        if key not in settings:
            raise SearchFileError(f"{path}: pruner.{key}: the {pruner['name']} pruner takes {sorted(settings) or 'no settings'}")
        if not (_is_int(value) if settings[key] is int else _is_number(value)):
            raise SearchFileError(f"{path}: pruner.{key}: must be {'an integer' if settings[key] is int else 'a number'}, "
                                  f"got {value!r}")
    check_evaluation(f"{path}: evaluation", search["evaluation"])
    space = search["space"]
    if not (isinstance(space, dict) and space):
        raise SearchFileError(f"{path}: space: must be a non-empty mapping of dotted hyperparameters to their ranges")
    for key, spec in space.items():
        _check_param(f"{path}: space.{key}", spec)
    for key in (*space, *search["fixed"]):
        if str(key).startswith("eval.") and key != "eval.freq_timesteps":
            raise SearchFileError(f"{path}: {key}: the evaluation seeds and episodes are the search's evaluation "
                                  "field (budget_from may stay the hyperparameter file's)")
    both = set(space) & set(search["fixed"])
    if both:
        raise SearchFileError(f"{path}: fixed: {sorted(both)} are also in space")
    return search


def hp_argument(key: str, value: Any) -> str:
    """``KEY=VALUE`` as ``swarm-train --hp`` reads it back (the value in YAML flow style)."""
    text = yaml.safe_dump(value, default_flow_style=True, width=math.inf).splitlines()[0]
    return f"{key}={text}"


def _pruner(settings: dict[str, Any]) -> Any:
    import optuna

    name, kwargs = settings["name"], {k: v for k, v in settings.items() if k != "name"}
    if name == "median":
        return optuna.pruners.MedianPruner(**kwargs)
    if name == "successive_halving":
        return optuna.pruners.SuccessiveHalvingPruner(**kwargs)
    if name == "threshold":
        return optuna.pruners.ThresholdPruner(**kwargs)
    return optuna.pruners.NopPruner()


def _suggest(trial: Any, space: dict[str, Any]) -> dict[str, Any]:
    """The trial's hyperparameter values (named categorical choices mapped to their values)."""
    values = {}
    for key, spec in space.items():
        if spec["type"] == "float":
            values[key] = trial.suggest_float(key, spec["low"], spec["high"], log=spec.get("log", False))
        elif spec["type"] == "int":
            values[key] = trial.suggest_int(key, spec["low"], spec["high"], step=spec.get("step", 1),
                                            log=spec.get("log", False))
        else:
            choices = spec["choices"]
            picked = trial.suggest_categorical(key, list(choices))
            values[key] = choices[picked] if isinstance(choices, dict) else picked
    return values


def trial_argv(search: dict[str, Any], values: dict[str, Any], folder: Path, progress: bool) -> list[str]:
    """The ``swarm-train`` arguments of one trial."""
    argv = ["--backend", search["backend"], "--algo", search["algo"], "--scenario", search["scenario"],
            "--timesteps", str(search["trial_timesteps"]), "--seed", str(search["train_seed"]), "--out", str(folder),
            "--no-tb", *search["train_args"]]
    if search["hyperparams"]:
        argv += ["--hyperparams", str(search["hyperparams"])]
    if not progress:
        argv.append("--no-progress")
    evaluation = search["evaluation"]
    overrides = {**search["fixed"], **values, "eval.seed": evaluation["seed"], "eval.episodes": evaluation["episodes"]}
    for key, value in overrides.items():
        argv += ["--hp", hp_argument(key, value)]
    return argv


class _Interrupted(Exception):
    pass


def _run_trial(study: Any, search: dict[str, Any], out: Path, progress: bool) -> None:
    """Ask for one trial, train it with ``swarm-train`` and tell the study how it ended."""
    import optuna
    from optuna.trial import TrialState

    from . import selection, train

    trial = study.ask()
    values = _suggest(trial, search["space"])
    folder = out / TRIALS_DIR / f"trial_{trial.number:04d}"
    trial.set_user_attr("run_folder", str(folder.relative_to(out)))
    best = [math.inf]

    def report(row: dict[str, Any]) -> None:
        best[0] = min(best[0], selection.selection_score(row))
        trial.report(best[0], int(row["timesteps"]))
        if trial.should_prune():
            raise optuna.TrialPruned(f"pruned at {row['timesteps']} robot-steps, best score {best[0]:.4f}")

    print(f"{PROG}: trial {trial.number}: " + " ".join(hp_argument(k, v) for k, v in values.items()), flush=True)
    selection.EVALUATION_OBSERVERS.append(report)
    began, pruned = time.monotonic(), None
    try:
        status = train.main(trial_argv(search, values, folder, progress))
    except optuna.TrialPruned as exc:
        status, pruned = None, exc
    except SystemExit as exc:
        status = exc.code
    except KeyboardInterrupt:
        status = 130
    finally:
        selection.EVALUATION_OBSERVERS.remove(report)
    trial.set_user_attr("wall_s", round(time.monotonic() - began, 1))  # what --max-hours plans with
    if pruned is not None:
        study.tell(trial, state=TrialState.PRUNED)
        print(f"{PROG}: trial {trial.number}: {pruned}", flush=True)
        return
    if status == 130:
        trial.set_user_attr("interrupted", True)
        study.tell(trial, state=TrialState.FAIL)
        raise _Interrupted
    if status not in (0, None):
        trial.set_user_attr("error", f"swarm-train exit status {status}")
        study.tell(trial, state=TrialState.FAIL)
        print(f"{PROG}: trial {trial.number}: swarm-train failed (exit status {status}); counted as failed", flush=True)
        return
    rows = (read_yaml(folder / selection.EVALUATIONS_FILE).get("evaluations") or [])
    best_rows = [row for row in rows if row.get("best")]
    if not best_rows:
        trial.set_user_attr("error", "no evaluation")
        study.tell(trial, state=TrialState.FAIL)
        return
    score = selection.selection_score(best_rows[-1])
    trial.set_user_attr("best_timesteps", int(best_rows[-1]["timesteps"]))
    study.tell(trial, score)
    print(f"{PROG}: trial {trial.number}: score {score:.4f} (best checkpoint at {best_rows[-1]['timesteps']} robot-steps)",
          flush=True)


def _counts(study: Any) -> dict[str, int]:
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False)
    interrupted = sum(t.state == TrialState.FAIL and t.user_attrs.get("interrupted", False) for t in trials)
    return {"complete": sum(t.state == TrialState.COMPLETE for t in trials),
            "pruned": sum(t.state == TrialState.PRUNED for t in trials),
            "failed": sum(t.state == TrialState.FAIL for t in trials) - interrupted,
            "interrupted": interrupted}


def best_record(study: Any, search: dict[str, Any], search_path: Path, out: Path) -> dict[str, Any]:
    """``best.yml``: the chosen values (the best complete trial's), where they came from and the
    trial counts."""
    best = study.best_trial
    values = _suggest(best, search["space"])  # a FrozenTrial answers with its own params
    fixed = {k: v for k, v in search["fixed"].items() if not str(k).startswith("eval.")}
    hyperparams = {**fixed, **{k: v for k, v in values.items() if not k.startswith("eval.")}}
    hp_line = shlex.join([arg for key, value in hyperparams.items() for arg in ("--hp", hp_argument(key, value))])
    counts = _counts(study)
    return {
        "search": str(search_path), "search_sha256": sha256_file(search_path), "method": search["method"],
        "backend": search["backend"], "algo": search["algo"], "scenario": search["scenario"],
        "evaluation": dict(search["evaluation"]), "trial_timesteps": search["trial_timesteps"],
        "n_trials": search["n_trials"], "trials": counts, "n_pruned": counts["pruned"],
        "best_trial": best.number, "score": float(best.value), "objective": "training.selection.selection_score of the "
        "trial's best checkpoint on the evaluation seeds (smaller is better)",
        "run_folder": best.user_attrs.get("run_folder"), "params": dict(best.params), "hyperparams": hyperparams,
        "hp_args": hp_line,
        "train_args": list(search["train_args"]),
        "command": shlex.join(["swarm-train", "--backend", search["backend"], "--algo", search["algo"], "--scenario",
                               search["scenario"], *search["train_args"],
                               *(["--hyperparams", str(search["hyperparams"])] if search["hyperparams"] else []),
                               "--tuned-from", str(out.resolve())]),
    }


def _longest_trial_s(study: Any, out: Path) -> float | None:
    """The longest wall time of a finished (complete or pruned) trial: its ``wall_s``, else its
    ``timing.yml`` (a trial of a search started before ``wall_s`` was recorded); None if none."""
    from optuna.trial import TrialState

    times = []
    for trial in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.PRUNED)):
        wall_s = trial.user_attrs.get("wall_s")
        timing = out / str(trial.user_attrs.get("run_folder", "")) / "timing.yml"
        if wall_s is None and trial.user_attrs.get("run_folder") and timing.is_file():
            wall_s = read_yaml(timing).get("wall_time_s")
        if isinstance(wall_s, (int, float)):
            times.append(float(wall_s))
    return max(times) if times else None


def search_progress(search_path: str | Path, out: str | Path) -> dict[str, Any]:
    """Where the search of ``search_path`` in the folder ``out`` stands, read from its own records
    (``OUT/study.db``, ``OUT/best.yml``): its trial budget, the finished trials by state (the
    interrupted ones apart: they do not count), whether a trial is running, the best complete
    trial and the wall time of the finished trials.  A search not started yet has no trials."""
    import optuna
    from optuna.trial import TrialState

    search = load_search(search_path)
    out = Path(out)
    progress: dict[str, Any] = {"search": str(search_path), "out": str(out), "n_trials": search["n_trials"],
                                "complete": 0, "pruned": 0, "failed": 0, "interrupted": 0, "running": 0,
                                "best_trial": None, "best_score": None, "wall_h": 0.0, "done": (out / BEST_FILE).is_file()}
    if not (out / STUDY_FILE).is_file():
        return progress
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.load_study(study_name=search["method"], storage=f"sqlite:///{(out / STUDY_FILE).resolve()}")
    trials = study.get_trials(deepcopy=False)
    progress.update(_counts(study), running=sum(t.state == TrialState.RUNNING for t in trials))
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    if complete:
        best = min(complete, key=lambda t: t.value)
        progress.update(best_trial=best.number, best_score=round(float(best.value), 4))
    finished = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
    wall_s = sum(float(t.user_attrs.get("wall_s") or 0.0) for t in trials
                 if t.state in finished and not t.user_attrs.get("interrupted", False))
    progress["wall_h"] = round(wall_s / 3600.0, 2)
    return progress


def _finished_folders(study: Any, out: Path) -> list[Path]:
    """The folders of the trials that finished (complete, pruned or failed; not interrupted)."""
    from optuna.trial import TrialState

    states = (TrialState.COMPLETE, TrialState.PRUNED, TrialState.FAIL)
    return [out / str(t.user_attrs["run_folder"]) for t in study.get_trials(deepcopy=False, states=states)
            if t.user_attrs.get("run_folder") and not t.user_attrs.get("interrupted", False)
            and (out / str(t.user_attrs["run_folder"])).is_dir()]


def _interrupted_folders(study: Any, out: Path) -> list[Path]:
    """The folders of the trials a killed or stopped ``swarm-tune`` left interrupted, where this
    machine still has them: their records up to the interruption (so that the folders the study
    names are in git, and a checkout's ``git status`` shows none of them as stray files)."""
    from optuna.trial import TrialState

    return [out / str(t.user_attrs["run_folder"]) for t in study.get_trials(deepcopy=False, states=(TrialState.FAIL,))
            if t.user_attrs.get("run_folder") and t.user_attrs.get("interrupted", False)
            and (out / str(t.user_attrs["run_folder"])).is_dir()]


def _trial_outcome(trial: Any) -> str:
    """How a finished trial ended, for its commit message (a pruned trial's value is Optuna's
    last reported one: its best score when it was pruned)."""
    from optuna.trial import TrialState

    if trial.state == TrialState.COMPLETE:
        return f"score {trial.value:.4f}"
    if trial.state == TrialState.PRUNED:
        return "pruned" + (f", best score {trial.value:.4f}" if trial.value is not None else "")
    return "failed" + (f" ({trial.user_attrs['error']})" if trial.user_attrs.get("error") else "")


def run_search(search_path: str | Path, out: str | Path, progress: bool = True, max_hours: float | None = None,
               commit: bool = False, clock: Callable[[], float] = time.monotonic) -> dict[str, Any] | None:
    """Run (or resume) the search declared in ``search_path`` in the folder ``out``; returns
    ``best.yml``, or None when ``max_hours`` stopped it between trials (module docstring).
    With ``commit`` each finished trial's records are committed as it finishes.
    Raises :class:`SearchFileError` for a bad file, a folder of another search or (``commit``)
    one outside a repository or ignored by it, :class:`training.commits.CommitError` when a
    commit fails, KeyboardInterrupt when a trial was interrupted (the study resumes from ``out``)."""
    import optuna
    from optuna.trial import TrialState

    start = clock()
    if max_hours is not None and not max_hours > 0:
        raise SearchFileError(f"--max-hours {max_hours:g}: must be > 0 (hours)")
    search_path, out = Path(search_path), Path(out)
    search = load_search(search_path)
    digest = sha256_file(search_path)
    out.mkdir(parents=True, exist_ok=True)
    if commit:
        try:
            check_committable(out, STUDY_FILE, "--out")
        except ValueError as exc:
            raise SearchFileError(str(exc)) from None
    ignore = out / ".gitignore"
    if not ignore.is_file():
        atomic_write_text(ignore, GITIGNORE)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = f"sqlite:///{(out / STUDY_FILE).resolve()}"
    study = optuna.create_study(study_name=search["method"], storage=storage, direction="minimize",
                                pruner=_pruner(search["pruner"]), load_if_exists=True)
    recorded = study.user_attrs.get("search_sha256")
    if recorded is None:
        study.set_user_attr("search_sha256", digest)
        study.set_user_attr("search", str(search_path))
    elif recorded != digest:
        raise SearchFileError(f"--out {out}: its study is of a search file with sha256 {recorded[:12]}..., not "
                              f"{search_path} ({digest[:12]}...): a declared search is not changed once it ran")
    for trial in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):  # a killed swarm-tune's
        optuna.trial.Trial(study, trial._trial_id).set_user_attr("interrupted", True)
        study.tell(trial.number, state=TrialState.FAIL)
    label = f"search {search['method']}"
    records = [out / STUDY_FILE, ignore]
    earlier = _finished_folders(study, out) if commit else []
    if earlier and commit_paths([*records, *earlier], f"{label}: trials finished earlier (records)"):
        print(f"{PROG}: committed the trials an earlier session finished", flush=True)
    left = _interrupted_folders(study, out) if commit else []
    if left and commit_paths([*records, *left], f"{label}: the records of trials an earlier session left interrupted "
                                                 "(not counted; their values are tried again)"):
        print(f"{PROG}: committed the records of the trials an earlier session left interrupted", flush=True)
    sampler = search["sampler"]
    while True:
        counts = _counts(study)
        finished = counts["complete"] + counts["pruned"] + counts["failed"]
        if finished >= search["n_trials"]:
            break
        if max_hours is not None:
            left_s = max_hours * 3600.0 - (clock() - start)
            longest = _longest_trial_s(study, out)
            if left_s <= 0 or (longest is not None and longest > left_s):
                why = "the time is up" if left_s <= 0 else (f"the longest trial so far took {longest / 3600:.2f} h, "
                                                           f"{left_s / 3600:.2f} h are left")
                print(f"{PROG}: --max-hours {max_hours:g}: stopping before trial {len(study.trials)} ({why}); "
                      f"{finished} of {search['n_trials']} trials finished; the same --out resumes", flush=True)
                return None
        # reseeded per finished count: a resumed search samples what the uninterrupted one would
        study.sampler = optuna.samplers.TPESampler(seed=sampler["seed"] + finished,
                                                   n_startup_trials=sampler.get("n_startup_trials", 10))
        try:
            _run_trial(study, search, out, progress)
        except _Interrupted:
            raise KeyboardInterrupt from None
        if commit:
            trial = study.get_trials(deepcopy=False)[-1]
            commit_paths([*records, out / str(trial.user_attrs["run_folder"])],
                         f"{label}: trial {trial.number} finished, {_trial_outcome(trial)} (records)")
    if not study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)):
        raise SearchFileError(f"{search_path}: none of its {search['n_trials']} trials completed (all pruned or failed)")
    record = best_record(study, search, search_path, out)
    write_yaml(out / BEST_FILE, record)
    if commit:
        commit_paths([*records, out / BEST_FILE], f"{label}: finished, best trial {record['best_trial']} "
                     f"(score {record['score']:.4f}): {BEST_FILE}")
    return record


def stop(message: str, status: int = 2) -> NoReturn:
    print(f"{PROG}: {message}", file=sys.stderr, flush=True)
    raise SystemExit(status)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("search", help="the declared search file (YAML, e.g. training/searches/ppo.yml)")
    parser.add_argument("--out", required=True, help="search folder: study.db, trials/, best.yml; the same --out resumes")
    parser.add_argument("--max-hours", type=float, default=None, metavar="H", help="stop between trials once H hours "
                        "have passed, or when the next trial would not fit in what is left (the longest trial so far)")
    parser.add_argument("--commit", action="store_true", help="git-commit study.db and each finished trial's "
                        "records as it finishes, and best.yml at the end (--out must not be git-ignored)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars in the trials")
    args = parser.parse_args(argv)
    try:
        require_extra("swarm-tune", "tune", "optuna")
    except MissingExtraError as exc:
        stop(str(exc))
    try:
        record = run_search(args.search, args.out, progress=not args.no_progress, max_hours=args.max_hours,
                            commit=args.commit)
    except (SearchFileError, OSError, CommitError) as exc:
        stop(str(exc))
    except KeyboardInterrupt:
        stop(f"interrupted; continue with: {PROG} {shlex.quote(args.search)} --out {shlex.quote(args.out)}", status=130)
    if record is None:
        return 0
    print(f"{PROG}: best trial {record['best_trial']} (score {record['score']:.4f}) of {record['n_trials']} "
          f"({record['n_pruned']} pruned); {Path(args.out) / BEST_FILE}", flush=True)
    print(f"{PROG}: {record['hp_args']}", flush=True)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
