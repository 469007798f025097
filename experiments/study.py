"""``swarm-eval study``: learned control against the paper's controller, as a declared study.

    swarm-eval study train  [--study experiments/grids/study.yml] --runs DIR [--only METHOD]
                            [--track TRACK] [--python PYTHON] [--dry-run]
    swarm-eval study report [--study ...] --runs DIR --cache DIR [--frontier FRONTIER.json] \\
                            --json study.json --markdown study.md --figures DIR [--workers 2]
    swarm-eval study ship   --report study.json --to runs/shipped [--overwrite]

The study (methods, training seeds, budget, tracks, selection and test seeds, test scenarios,
goals, how the best method is chosen) lives in a YAML file committed before any of its results
(:data:`DEFAULT_STUDY`).

A study has *tracks*: a training config and the test scenarios its models play (the ideal
channel, with zero-shot scenarios; a radio-constrained channel, whose observation adds packet
ages, so its models are trained on it).  ``train`` runs ``swarm-train`` once per track, method
and training seed (track by track, seed by seed, every method at each), into
``RUNS/TRACK/METHOD/seed_S``, each in a process of its own (``--python`` picks the interpreter;
the BenchMARL methods need the ``benchmarl`` extra).  Every run has the same budget of
robot-steps and keeps the checkpoint that ``swarm-train``'s rule picks on the selection seeds
(``eval.*`` hyperparameters set from the study).  A run whose ``status.yml`` says ``complete``
is skipped, so ``train`` resumes a study after an interruption; a run in any other state is
started again (``--overwrite``).  Each run is claimed with an exclusive lock on
``RUNS/TRACK/METHOD/.seed_S.lock`` (``flock``, released by the operating system when the process
ends, however it ends), so several ``train`` processes can share a study, on one machine or on
several with a shared filesystem that supports ``flock``: a run another process holds is
skipped, not started twice.

``report`` refuses to run before every declared run is complete, then works in two steps, per
track:

1. **Choice, on the selection seeds only.** Each run's kept checkpoint has its evaluation row in
   ``evaluations.yml`` (the selection seeds).  The reference runs on the same seeds; per run and
   metric the ratio (run mean / reference mean) is taken; per method the interquartile mean of
   the ratios over training seeds (:func:`experiments.stats.iqm_ci95`).  Among the methods whose
   deviation ratio is at most ``choice.eligible_deviation_ratio``, the best meets the most goals
   there (ties: the lower deviation ratio); the shipped run is the first track's best method's
   run with the smallest checkpoint key (:func:`training.selection.row_key` of its kept row).
2. **Test, once.** Every run's kept model and the reference play the test seeds of every test
   scenario (paired: the same seeds).  Per run: the means, the ratio of means and the paired
   difference (run - reference) with its 95 % interval.  Per method: the IQM over training
   seeds of the ratio, with a 95 % bootstrap interval over runs (rliable's method), against the
   goals; and, with ``--frontier`` (the JSON of ``swarm-eval frontier``) on the frontier's own
   scenario and seeds, whether the method's IQM point lies beyond the controller's frontier in
   the deviation-distance and near-miss-distance planes.

``ship`` copies the report's shipped run folder (``shipped_run``) to ``--to``, atomically,
without BenchMARL's own experiment folder (``benchmarl/``: its checkpoint, not needed to load the
policy) and only if the run's model files still have the hashes the report was made with.

Episodes are cached under ``--cache`` (keyed by config, policy, the model's hashes from
``status.yml`` and seeds), so a report resumes and a retrained run never reads a stale file.
Output: JSON, markdown (per track: the choice, the test tables per scenario with the seed
ranges named, the training cost) and figures (per track the learning curves from
``evaluations.yml`` with a band across training seeds; with ``--frontier``, the methods' IQM
points on the controller's frontier).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import fcntl
import json
import math
import shlex
import subprocess
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env.config import SwarmConfig
from swarm_env.files import AtomicGroup
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import SCORED_METRICS
from training.selection import row_key

from .configs import build_config
from .frontier import DEFAULT_STUDY, PLANES, FrontierStudy, beyond_frontier, frontier_figures, frontier_points
from .frontier import load_study as load_frontier_study
from .jobs import EPISODE_METRICS, CachedJob, Job, cache_name, cached_numbers, run_jobs
from .outputs import (
    add_report_arguments,
    check_report_arguments,
    clear_outputs,
    interruptible,
    publish,
    with_provenance,
)
from .seeds import seed_range_use, seeds_block
from .stats import iqm_ci95, mean_ci95_band, paired_difference, stat

__all__ = [
    "DEFAULT_STUDY",
    "METRICS",
    "Method",
    "Study",
    "NamedConfig",
    "Track",
    "choose",
    "kept_row",
    "load_study",
    "main",
    "policy_spec",
    "ratio",
    "run_folder",
    "ship",
    "train_command",
]

PROG = "swarm-eval study"
METRICS = tuple(EPISODE_METRICS)
"""Per-episode figures of the study (:data:`experiments.jobs.EPISODE_METRICS`): final deviation
(m), near-miss events, collisions, team distance travelled (m); smaller is better for each."""

EVAL_ROW_NAMES = {REGISTRY[name].key: name for name in SCORED_METRICS}
"""Study metric -> its name in ``evaluations.yml`` rows (the registry's two names of each metric,
:data:`swarm_env.metrics.EPISODE_METRICS`: ``key`` -> ``name``)."""

SB3_MODEL = "best_model.zip"


@dataclass(frozen=True)
class Method:
    """One learning method: the ``swarm-train`` backend, algorithm and residual switch."""

    name: str
    backend: str
    algo: str
    residual: bool = False


@dataclass(frozen=True)
class NamedConfig:
    """A named env config: a scenario with config overrides (a test scenario, a track's training config)."""

    name: str
    scenario: str
    overrides: tuple[tuple[str, Any], ...] = ()

    def config(self) -> SwarmConfig:
        return build_config(self.scenario, self.overrides)


@dataclass(frozen=True)
class Track:
    """A training config and the names of the test scenarios its models play."""

    name: str
    train: NamedConfig
    test: tuple[str, ...]


@dataclass(frozen=True)
class Study:
    """The study as declared in its YAML file (see the file for each field's meaning)."""

    reference: str
    tracks: tuple[Track, ...]
    robot_steps: int
    train_seeds: tuple[int, ...]
    eval_every_robot_steps: int
    methods: tuple[Method, ...]
    selection_seeds: range
    test_scenarios: dict[str, NamedConfig]
    goal: dict[str, float]
    eligible_deviation_ratio: float
    bootstrap_reps: int
    frontier: FrontierStudy
    """The ``frontier`` section (:func:`experiments.frontier.load_study`: the same file, its checks)."""

    @property
    def test_seeds(self) -> range:
        """The test seeds (``test.seeds``, read with the frontier section)."""
        return self.frontier.seeds

    def method(self, name: str) -> Method:
        for method in self.methods:
            if method.name == name:
                return method
        raise ValueError(f"unknown method {name!r}; the study has {', '.join(m.name for m in self.methods)}")

    def track(self, name: str) -> Track:
        for track in self.tracks:
            if track.name == name:
                return track
        raise ValueError(f"unknown track {name!r}; the study has {', '.join(t.name for t in self.tracks)}")


def load_study(path: str | Path = DEFAULT_STUDY) -> Study:
    """Read and check a study file; a ValueError names the field that is wrong.  The ``frontier``
    section and ``test.seeds`` are read by :func:`experiments.frontier.load_study`."""
    frontier = load_frontier_study(path)
    data = yaml.safe_load(Path(path).read_text())
    try:
        training, selection, test = data["training"], data["selection"], data["test"]
        methods = tuple(
            Method(name, str(m["backend"]), str(m["algo"]), bool(m.get("residual", False)))
            for name, m in data["methods"].items()
        )
        def named(name: str, block: dict[str, Any]) -> NamedConfig:  # {scenario: NAME, set: {FIELD: VALUE}}
            return NamedConfig(name, str(block["scenario"]), tuple((block.get("set") or {}).items()))

        scenarios = {name: named(name, block) for name, block in test["scenarios"].items()}
        tracks = tuple(Track(name, named(name, t["train"]), tuple(str(x) for x in t["test"]))
                       for name, t in data["tracks"].items())
        study = Study(
            reference=str(data["reference"]),
            tracks=tracks,
            robot_steps=int(training["robot_steps"]),
            train_seeds=tuple(int(s) for s in training["seeds"]),
            eval_every_robot_steps=int(training["eval_every_robot_steps"]),
            methods=methods,
            selection_seeds=seeds_block(selection["seeds"], f"{path}: selection.seeds"),
            test_scenarios=scenarios,
            goal={str(k): float(v) for k, v in test["goal"].items()},
            eligible_deviation_ratio=float(data["choice"]["eligible_deviation_ratio"]),
            bootstrap_reps=int(test["bootstrap_reps"]),
            frontier=frontier,
        )
    except (KeyError, TypeError, AttributeError) as exc:
        raise ValueError(f"{path}: missing or malformed field {exc}") from None
    for method in study.methods:
        if method.backend not in ("sb3", "benchmarl", "rllib"):
            raise ValueError(f"{path}: methods.{method.name}.backend {method.backend!r}; allowed: sb3, benchmarl, rllib")
        if method.residual and method.backend != "sb3":
            raise ValueError(f"{path}: methods.{method.name}.residual is only supported by the sb3 backend")
    declared = {  # switches the file states and this module implements: a file may not claim another
        "test.metrics": (test.get("metrics"), list(METRICS)),
        "test.aggregate": (test.get("aggregate"), "iqm"),
        "choice.best_method": (data["choice"].get("best_method"), "most_goals_on_selection"),
        "choice.shipped": (data["choice"].get("shipped"), "smallest_checkpoint_key"),
    }
    for field, (value, implemented) in declared.items():
        if value != implemented:
            raise ValueError(f"{path}: {field} = {value!r}; this version implements {implemented!r} only")
    unknown = sorted(set(study.goal) - set(METRICS))
    if unknown:
        raise ValueError(f"{path}: test.goal has unknown metrics {unknown}; allowed: {', '.join(METRICS)}")
    if len(set(study.train_seeds)) != len(study.train_seeds) or not study.train_seeds:
        raise ValueError(f"{path}: training.seeds must be distinct and not empty, got {list(study.train_seeds)}")
    if not study.tracks:
        raise ValueError(f"{path}: tracks must name at least one track")
    for track in study.tracks:
        unknown = [name for name in track.test if name not in study.test_scenarios]
        if unknown or not track.test:
            raise ValueError(f"{path}: tracks.{track.name}.test names {unknown or 'nothing'}; test.scenarios has "
                             f"{', '.join(study.test_scenarios)}")
        track.train.config()  # raises ValueError naming a bad override
    for scenario in study.test_scenarios.values():
        scenario.config()
    return study


# -- training ------------------------------------------------------------------------------------


def run_folder(runs: str | Path, track: Track, method: Method, seed: int) -> Path:
    """The run folder of ``method`` in ``track`` with training seed ``seed``."""
    return Path(runs) / track.name / method.name / f"seed_{seed}"


def train_command(study: Study, track: Track, method: Method, seed: int, runs: str | Path) -> list[str]:
    """The ``swarm-train`` arguments of one run (without the program): the study's budget, the
    track's config and the seed, and the selection seeds as the evaluation hyperparameters."""
    args = [
        "--backend", method.backend, "--algo", method.algo, "--scenario", track.train.scenario,
        *[part for field, value in track.train.overrides for part in ("--set", f"{field}={value}")],
        "--timesteps", str(study.robot_steps), "--seed", str(seed),
        "--out", str(run_folder(runs, track, method, seed)),
        "--hp", f"eval.freq_timesteps={study.eval_every_robot_steps}",
        "--hp", f"eval.episodes={len(study.selection_seeds)}",
        "--hp", f"eval.seed={study.selection_seeds.start}",
        "--no-progress",
    ]
    if method.residual:
        args.append("--residual")
    return args


def run_state(folder: Path) -> str | None:
    """The state in a run folder's ``status.yml`` (``complete``, ``training``, ...), None if absent."""
    status = folder / "status.yml"
    if not status.is_file():
        return None
    return (yaml.safe_load(status.read_text()) or {}).get("state")


@contextlib.contextmanager
def claimed(folder: Path) -> Iterator[bool]:
    """Hold the run in ``folder`` for this process while the block runs: yields False (and holds
    nothing) when another process holds it.  The lock is ``flock`` on a file beside the folder,
    so it ends with its process and never goes stale."""
    folder.parent.mkdir(parents=True, exist_ok=True)
    with open(folder.parent / f".{folder.name}.lock", "a") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            yield False
            return
        try:
            yield True
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def train(study: Study, runs: Path, only: Sequence[str], tracks: Sequence[str], python: str, dry_run: bool) -> int:
    """Run every missing or unfinished run of the study, one after the other, skipping those
    another ``train`` process holds (:func:`claimed`)."""
    methods = [study.method(name) for name in only] if only else list(study.methods)
    chosen = [study.track(name) for name in tracks] if tracks else list(study.tracks)
    # seed by seed, every method at each: an interrupted study has the methods equally far along
    for track, seed, method in ((t, s, m) for t in chosen for s in study.train_seeds for m in methods):
        folder = run_folder(runs, track, method, seed)
        with claimed(folder) if not dry_run else contextlib.nullcontext(True) as mine:
            if not mine:
                print(f"{folder}: in progress in another process, skipped", flush=True)
                continue
            if run_state(folder) == "complete":  # read under the lock: another process may just have finished it
                print(f"{folder}: complete, skipped")
                continue
            command = [python, "-m", "training.train", *train_command(study, track, method, seed, runs)]
            if folder.exists() and any(folder.iterdir()):
                command.append("--overwrite")  # an unfinished run starts again
            print(("would run: " if dry_run else "running: ") + shlex.join(command), flush=True)
            if dry_run:
                continue
            status = subprocess.call(command)
        if status != 0:
            print(f"{PROG} train: {folder} ended with exit status {status}; stopping", file=sys.stderr)
            return status
    return 0


# -- choice on the selection seeds ---------------------------------------------------------------


def read_evaluations(folder: Path) -> dict[str, Any]:
    path = folder / "evaluations.yml"
    if not path.is_file():
        raise ValueError(f"{folder}: no evaluations.yml (the run has not evaluated a checkpoint)")
    return yaml.safe_load(path.read_text())


def kept_row(evaluations: dict[str, Any]) -> dict[str, Any]:
    """The evaluation row of the checkpoint a run kept: the last row marked ``best``."""
    rows = [row for row in evaluations["evaluations"] if row.get("best")]
    if not rows:
        raise ValueError("evaluations.yml has no row marked best")
    return rows[-1]


def ratio(mine: float, reference: float) -> float | None:
    """``mine / reference``; None when the reference is 0 (a ratio to nothing is undefined)."""
    return None if reference == 0 else mine / reference


def _iqm_block(values: Sequence[float | None], reps: int) -> dict[str, Any] | None:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    if len(finite) != len(values) or not finite:
        return None
    return iqm_ci95(finite, reps=reps)


def goals_met(iqm: dict[str, dict[str, Any] | None], goal: dict[str, float]) -> list[str]:
    """The metrics whose IQM ratio is within its goal."""
    return [m for m, limit in goal.items() if iqm.get(m) is not None and iqm[m]["mean"] <= limit]


def worse(iqm: dict[str, dict[str, Any] | None]) -> list[str]:
    """The metrics on which a method is worse than the reference beyond doubt: the 95 % interval
    of its IQM ratio lies above 1 ("no worse on dense_20" means this list is empty)."""
    return [m for m, block in iqm.items() if block is not None and block["ci95"][0] > 1]


def choose(per_method: dict[str, dict[str, Any]], goal: dict[str, float], eligible_deviation_ratio: float) -> str:
    """The best method: among those whose IQM deviation ratio is at most
    ``eligible_deviation_ratio`` (a policy that barely moves meets the safety and distance goals
    without doing the task), the most goals met at the IQM ratio, ties broken by the lower
    deviation ratio; with none eligible, the lowest deviation ratio.  A method without a deviation
    ratio is never eligible and loses ties."""
    def deviation(name: str) -> float:
        block = per_method[name]["iqm_ratio"].get("deviation_m")
        return block["mean"] if block else math.inf

    eligible = [name for name in per_method if deviation(name) <= eligible_deviation_ratio]
    if not eligible:
        return min(per_method, key=deviation)
    return min(eligible, key=lambda name: (-len(goals_met(per_method[name]["iqm_ratio"], goal)), deviation(name)))


# -- episodes ------------------------------------------------------------------------------------


def policy_spec(method: Method, folder: Path) -> str:
    """The ``swarm-eval --policy`` spec of a run's kept model."""
    if method.backend == "sb3":
        return f"ppo:{folder / SB3_MODEL}"
    return f"{method.backend}:{folder}"


def run_hashes(folder: Path) -> Any:
    """The ``files`` hashes of a run folder's ``status.yml`` (None without one): what identifies its models."""
    status = folder / "status.yml"
    return (yaml.safe_load(status.read_text()) or {}).get("files") if status.is_file() else None


def _model_hashes(spec: str) -> Any:
    """What identifies the model behind a ``PREFIX:PATH`` spec (None for a scripted controller)."""
    if ":" not in spec:
        return None
    path = Path(spec.partition(":")[2])
    return run_hashes(path if path.is_dir() else path.parent)


def episodes_job(config: SwarmConfig, spec: str, seeds: range, cache_dir: Path | None) -> CachedJob:
    """All of ``seeds`` for one policy in one job, cached by config, policy, seeds and the model's
    file hashes (a retrained run never reads a stale file)."""
    job = Job(config, spec, seeds.start, None, len(seeds))
    cache = None if cache_dir is None else str(cache_dir / cache_name(job, extra=_model_hashes(spec)))
    return CachedJob(job, cache)


# -- the report ----------------------------------------------------------------------------------


def complete_runs(study: Study, runs: Path) -> dict[str, dict[str, dict[int, Path]]]:
    """The finished run folders, by track, method and seed; a ValueError lists those that are not."""
    missing, folders = [], {}
    for track in study.tracks:
        folders[track.name] = {}
        for method in study.methods:
            folders[track.name][method.name] = {}
            for seed in study.train_seeds:
                folder = run_folder(runs, track, method, seed)
                if run_state(folder) != "complete":
                    missing.append(str(folder))
                folders[track.name][method.name][seed] = folder
    if missing:
        raise ValueError(f"runs not complete (run `{PROG} train` first): {', '.join(missing)}")
    return folders


def _selection_block(study: Study, folders: dict[str, dict[int, Path]], reference: dict[str, list[float]]) -> dict[str, Any]:
    ref_means = {m: float(np.mean(reference[m])) for m in METRICS}
    per_method = {}
    for name, by_seed in folders.items():
        runs = {}
        for seed, folder in by_seed.items():
            evaluations = read_evaluations(folder)
            row = kept_row(evaluations)
            runs[seed] = {
                "timesteps": int(row["timesteps"]),
                "means": {m: float(row[EVAL_ROW_NAMES[m]]) for m in METRICS},
                "ratio": {m: ratio(float(row[EVAL_ROW_NAMES[m]]), ref_means[m]) for m in METRICS},
                "checkpoint_key": list(row_key(row)),
            }
        iqm = {m: _iqm_block([r["ratio"][m] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        per_method[name] = {"runs": runs, "iqm_ratio": iqm, "goals_met": goals_met(iqm, study.goal)}
    best = choose(per_method, study.goal, study.eligible_deviation_ratio)
    shipped_seed = min(per_method[best]["runs"], key=lambda s: tuple(per_method[best]["runs"][s]["checkpoint_key"]))
    return {"reference_means": ref_means, "methods": per_method, "best_method": best, "shipped_seed": shipped_seed}


def _scenario_block(study: Study, numbers: dict[str, dict[int, dict[str, list[float]]]],
                    reference: dict[str, list[float]], frontier: dict[str, Any] | None) -> dict[str, Any]:
    block: dict[str, Any] = {"reference": {m: stat(reference[m]) for m in METRICS}, "methods": {}}
    ref_means = {m: float(np.mean(reference[m])) for m in METRICS}
    for name, by_seed in numbers.items():
        runs = {
            seed: {
                "means": {m: stat(values[m]) for m in METRICS},
                "ratio": {m: ratio(float(np.mean(values[m])), ref_means[m]) for m in METRICS},
                "difference": {m: paired_difference(values[m], reference[m]) for m in METRICS},
            }
            for seed, values in by_seed.items()
        }
        iqm = {m: _iqm_block([r["ratio"][m] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        iqm_means = {m: _iqm_block([r["means"][m]["mean"] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        method_block = {"runs": runs, "iqm_ratio": iqm, "iqm_means": iqm_means, "goals_met": goals_met(iqm, study.goal),
                        "worse": worse(iqm)}
        if frontier is not None:
            method_block["beyond_frontier"] = _beyond(frontier, iqm_means)
        block["methods"][name] = method_block
    return block


def _beyond(frontier: dict[str, Any], iqm_means: dict[str, Any]) -> dict[str, bool]:
    """For each plane of the frontier report, whether the method's IQM point (of the runs' test
    means) lies beyond the controller's front (:func:`experiments.frontier.beyond_frontier`)."""
    out = {}
    for plane, (x_name, y_name) in PLANES.items():
        if iqm_means.get(x_name) is None or iqm_means.get(y_name) is None:
            continue
        point = (iqm_means[x_name]["mean"], iqm_means[y_name]["mean"])
        out[plane] = bool(beyond_frontier(point, frontier_points(frontier, plane)))
    return out


def _frontier_matches(frontier: dict[str, Any] | None, scenario: NamedConfig, study: Study) -> bool:
    """Whether a frontier report was run on this test scenario (same scenario, no overrides) and on
    all of the study's test seeds, so its points are comparable with the runs' means."""
    if frontier is None:
        return False
    return (frontier["scenario"] == scenario.scenario and not scenario.overrides and not frontier["study"]["set"]
            and frontier["complete"] and frontier["seeds"] == [study.test_seeds.start, study.test_seeds.stop - 1])


def report(study: Study, runs: Path, cache_dir: Path | None, workers: int, progress: bool,
           frontier: dict[str, Any] | None) -> dict[str, Any]:
    """Per track: the choice on the selection seeds, then every run and the reference on the
    track's test scenarios."""
    folders = complete_runs(study, runs)
    jobs, keys = [], []
    for track in study.tracks:
        jobs.append(episodes_job(track.train.config(), study.reference, study.selection_seeds, cache_dir))
        keys.append((track.name, "selection", "reference", None))
        for name in track.test:
            config = study.test_scenarios[name].config()
            jobs.append(episodes_job(config, study.reference, study.test_seeds, cache_dir))
            keys.append((track.name, name, "reference", None))
            for method in study.methods:
                for seed, folder in folders[track.name][method.name].items():
                    jobs.append(episodes_job(config, policy_spec(method, folder), study.test_seeds, cache_dir))
                    keys.append((track.name, name, method.name, seed))
    results = run_jobs(jobs, workers, progress=progress, desc="study episodes", worker=cached_numbers)
    by_key = dict(zip(keys, results))
    tracks = {}
    for track in study.tracks:
        track_folders = folders[track.name]
        selection = _selection_block(study, track_folders, by_key[(track.name, "selection", "reference", None)])
        test = {}
        for name in track.test:
            numbers = {m.name: {seed: by_key[(track.name, name, m.name, seed)] for seed in study.train_seeds}
                       for m in study.methods}
            matches = _frontier_matches(frontier, study.test_scenarios[name], study)
            test[name] = _scenario_block(study, numbers, by_key[(track.name, name, "reference", None)],
                                         frontier if matches else None)
        best = selection["best_method"]
        tracks[track.name] = {
            "train": {"scenario": track.train.scenario, "set": dict(track.train.overrides)},
            "selection": selection,
            "test": test,
            "best_method": best,
            "best_method_goals_met_on_test": test[track.test[0]]["methods"][best]["goals_met"],
            "best_run": str(run_folder(runs, track, study.method(best), selection["shipped_seed"])),
            "curves": learning_curves(track_folders),
            "timing": timing(track_folders),
        }
    return {
        "study": {
            "reference": study.reference,
            "training": {"robot_steps": study.robot_steps, "seeds": list(study.train_seeds)},
            "methods": {m.name: dataclasses.asdict(m) for m in study.methods},
            "selection_seeds": [study.selection_seeds.start, study.selection_seeds.stop - 1],
            "test_seeds": [study.test_seeds.start, study.test_seeds.stop - 1],
            "test_scenarios": {s.name: {"scenario": s.scenario, "set": dict(s.overrides)}
                               for s in study.test_scenarios.values()},
            "goal": study.goal,
        },
        "seed_range": {
            "selection": seed_range_use(study.selection_seeds.start, study.selection_seeds.stop - 1),
            "test": seed_range_use(study.test_seeds.start, study.test_seeds.stop - 1),
        },
        "tracks": tracks,
        "shipped_run": tracks[study.tracks[0].name]["best_run"],
        "shipped_model_files": run_hashes(Path(tracks[study.tracks[0].name]["best_run"])),
    }


def learning_curves(folders: dict[str, dict[int, Path]]) -> dict[str, Any]:
    """Per method: the selection-seed evaluation rows of its runs against robot-steps, as the mean
    and 95 % band across training seeds at the robot-step counts every run evaluated."""
    curves = {}
    for name, by_seed in folders.items():
        rows = [read_evaluations(folder)["evaluations"] for folder in by_seed.values()]
        steps = sorted(set.intersection(*[{int(r["timesteps"]) for r in rs} for rs in rows]))
        curve: dict[str, Any] = {"robot_steps": steps}
        for m in METRICS:
            table = np.array([[next(float(r[EVAL_ROW_NAMES[m]]) for r in rs if int(r["timesteps"]) == t) for t in steps] for rs in rows])
            mean, low, high = mean_ci95_band(table) if steps else (np.array([]),) * 3
            curve[m] = {"mean": mean.tolist(), "low": low.tolist(), "high": high.tolist()}
        curves[name] = curve
    return curves


def timing(folders: dict[str, dict[int, Path]]) -> dict[str, Any]:
    """Per method: the mean over its runs of the wall time and the whole-loop env-steps/s, from the
    ``timing.yml`` every backend writes (``training.run_folder.timing_record``)."""
    out = {}
    for name, by_seed in folders.items():
        records = [yaml.safe_load((f / "timing.yml").read_text()) or {} for f in by_seed.values() if (f / "timing.yml").is_file()]
        out[name] = {"runs": len(records)}
        for key, label in (("wall_time_s", "wall_s"), ("env_steps_per_s", "env_steps_per_s")):
            values = [float(r[key]) for r in records if r.get(key) is not None]
            out[name][label] = float(np.mean(values)) if values else None
    return out


# -- shipping ------------------------------------------------------------------------------------

SHIP_LEFT_OUT = ("benchmarl",)
"""What ``ship`` leaves out of a run folder: BenchMARL's experiment folder (its own checkpoint;
the policy loads from ``best_policy.pt``/``policy.pt``)."""


def ship(rep: dict[str, Any], to: Path, overwrite: bool) -> Path:
    """Copy the report's shipped run to ``to`` (see the module docstring); a ValueError says why not."""
    import shutil

    from swarm_env.files import atomic_directory

    source = Path(rep["shipped_run"])
    hashes = rep.get("shipped_model_files")
    if run_state(source) != "complete":
        raise ValueError(f"{source}: not a complete run folder")
    if hashes is not None and run_hashes(source) != hashes:
        raise ValueError(f"{source}: its model files changed since the report (status.yml hashes differ)")
    if to.exists() and any(to.iterdir()) and not overwrite:
        raise ValueError(f"{to} is not empty; give --overwrite to replace it")
    with atomic_directory(to) as temporary:
        shutil.copytree(source, temporary, ignore=shutil.ignore_patterns(*SHIP_LEFT_OUT), dirs_exist_ok=True)
    return to


# -- text and figures ----------------------------------------------------------------------------


def _ratio_text(block: dict[str, Any] | None) -> str:
    if block is None:
        return "n/a"
    low, high = block["ci95"]
    return f"{block['mean']:.2f} [{low:.2f}, {high:.2f}]"


def format_markdown(rep: dict[str, Any]) -> str:
    """Tables of the report, per track: the choice on the selection seeds, the test set per
    scenario, the training cost."""
    study, goal = rep["study"], rep["study"]["goal"]
    lines = [
        f"# Study: learned policies against `{study['reference']}`",
        "",
        f"{study['training']['robot_steps']:,} robot-steps per run, training seeds {study['training']['seeds']}. "
        f"Selection seeds {study['selection_seeds'][0]}-{study['selection_seeds'][1]} ({rep['seed_range']['selection']}); "
        f"test seeds {study['test_seeds'][0]}-{study['test_seeds'][1]} ({rep['seed_range']['test']}).",
        "Ratios are run mean / reference mean on the same seeds; per method the IQM over training seeds with its "
        "bootstrap 95 % interval over runs (rliable's method). Goals (at most): "
        + ", ".join(f"{m} {v:g}x" for m, v in goal.items()) + ".",
        "",
    ]
    for track_name, track in rep["tracks"].items():
        overrides = ", ".join(f"{k}={v}" for k, v in track["train"]["set"].items())
        lines += [f"## Track `{track_name}`: trained on {track['train']['scenario']}" + (f" ({overrides})" if overrides else ""),
                  "", "### Choice, on the selection seeds", "",
                  "| method | " + " | ".join(METRICS) + " | goals met |", "|---|" + "---|" * (len(METRICS) + 1)]
        for name, block in track["selection"]["methods"].items():
            lines.append(f"| {name} | " + " | ".join(_ratio_text(block["iqm_ratio"][m]) for m in METRICS)
                         + f" | {len(block['goals_met'])} of {len(goal)} |")
        lines += ["", f"Best method: **{track['best_method']}**; its best run: `{track['best_run']}`.", ""]
        for scenario, block in track["test"].items():
            lines += [f"### Test: {scenario}", "",
                      "| method | " + " | ".join(METRICS) + " | goals met | worse than the reference | beyond frontier |",
                      "|---|" + "---|" * (len(METRICS) + 3)]
            for name, mb in block["methods"].items():
                beyond = ", ".join(f"{k}: {'yes' if v else 'no'}" for k, v in mb.get("beyond_frontier", {}).items()) or "n/a"
                lines.append(f"| {name} | " + " | ".join(_ratio_text(mb["iqm_ratio"][m]) for m in METRICS)
                             + f" | {len(mb['goals_met'])} of {len(goal)} | {', '.join(mb['worse']) or 'none'} | {beyond} |")
            lines += ["", "Per run, paired difference (run - reference) with its 95 % interval (* excludes 0):", "",
                      "| method | seed | " + " | ".join(METRICS) + " |", "|---|---|" + "---|" * len(METRICS)]
            for name, mb in block["methods"].items():
                for seed, run in mb["runs"].items():
                    cells = []
                    for m in METRICS:
                        d = run["difference"][m]
                        low, high = d["ci95"]
                        cells.append(f"{d['mean']:+.3g} [{low:+.3g}, {high:+.3g}]" + ("*" if d.get("significant") else ""))
                    lines.append(f"| {name} | {seed} | " + " | ".join(cells) + " |")
            lines.append("")
        lines += ["### Training cost", "", "| method | runs | wall time per run (s) | env-steps/s |", "|---|---|---|---|"]
        for name, t in track["timing"].items():
            wall = "n/a" if t["wall_s"] is None else f"{t['wall_s']:.0f}"
            rate = "n/a" if t["env_steps_per_s"] is None else f"{t['env_steps_per_s']:.0f}"
            lines.append(f"| {name} | {t['runs']} | {wall} | {rate} |")
        lines.append("")
    lines.append(f"Shipped run (the first track's best): `{rep['shipped_run']}`.")
    return "\n".join(lines) + "\n"


def figures(rep: dict[str, Any], directory: str | Path, frontier: dict[str, Any] | None = None) -> list[Path]:
    """Learning curves per track: one panel per metric, per method the mean and 95 % band across
    training seeds of the selection-seed evaluations, the reference's mean on the same seeds dashed;
    with a frontier report, every test scenario placed against it gets the frontier's planes with
    each method's IQM point (``frontier_TRACK_SCENARIO_PLANE.png``)."""
    from matplotlib.figure import Figure

    written = []
    with AtomicGroup() as group:
        for track_name, track in rep["tracks"].items():
            fig = Figure(figsize=(3.6 * len(METRICS), 3.2), layout="constrained")
            axes = fig.subplots(1, len(METRICS))
            for name, curve in track["curves"].items():
                steps = np.asarray(curve["robot_steps"], dtype=float)
                for ax, m in zip(axes, METRICS):
                    line = ax.plot(steps, curve[m]["mean"], label=name)[0]
                    ax.fill_between(steps, curve[m]["low"], curve[m]["high"], color=line.get_color(), alpha=0.2)
            reference = track["selection"]["reference_means"]
            for ax, m in zip(axes, METRICS):
                ax.axhline(reference[m], color="k", linestyle="--", linewidth=1, label=rep["study"]["reference"])
                ax.set_xlabel("robot-steps")
                ax.set_title(m, fontsize=9)
            axes[0].legend(fontsize=7)
            fig.suptitle(f"track {track_name}, selection seeds: mean and 95 % band across training seeds", fontsize=10)
            path = Path(directory) / f"learning_curves_{track_name}.png"
            fig.savefig(group.stage(path), format="png", dpi=100)
            written.append(path)
    for track_name, track in rep["tracks"].items():
        for scenario, block in track["test"].items():
            placed = {name: mb["iqm_means"] for name, mb in block["methods"].items() if "beyond_frontier" in mb}
            if frontier is not None and placed:
                written += frontier_figures(frontier, directory, {f"{n} (IQM)": m for n, m in placed.items()},
                                            prefix=f"frontier_{track_name}_{scenario}_")
    return written


# -- command line --------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description="Learned control against the paper's controller, as a "
                                     "declared study (experiments/grids/study.yml): train its runs, report once on the "
                                     "test seeds, ship the chosen run.")
    parser.add_argument("--study", type=Path, default=DEFAULT_STUDY, help="the study YAML (default: the declared one)")
    sub = parser.add_subparsers(dest="command", required=True)
    tr = sub.add_parser("train", help="train every missing run of the study")
    tr.add_argument("--runs", type=Path, required=True, help="folder of the run folders (TRACK/METHOD/seed_S)")
    tr.add_argument("--only", action="append", default=[], metavar="METHOD", help="only this method (repeatable)")
    tr.add_argument("--track", action="append", default=[], metavar="TRACK", help="only this track (repeatable)")
    tr.add_argument("--python", default=sys.executable, help="interpreter that runs swarm-train (default: this one)")
    tr.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    rp = sub.add_parser("report", help="choose on the selection seeds, then test every run once")
    rp.add_argument("--runs", type=Path, required=True, help="folder of the run folders (TRACK/METHOD/seed_S)")
    rp.add_argument("--frontier", type=Path, help="the JSON of swarm-eval frontier (places the methods against it)")
    add_report_arguments(rp, figures="the learning curves and frontier figures", cache="each job's episode numbers")
    sh = sub.add_parser("ship", help="copy the report's shipped run folder (without BenchMARL's checkpoint folder)")
    sh.add_argument("--report", type=Path, required=True, help="the JSON of swarm-eval study report")
    sh.add_argument("--to", type=Path, required=True, help="where the run folder goes (e.g. runs/shipped)")
    sh.add_argument("--overwrite", action="store_true", help="replace a non-empty --to")
    return parser


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval study``; returns the exit status."""
    argv = list(sys.argv[2:] if argv is None else argv)
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "ship":
            rep = json.loads(args.report.read_text())
            print(f"{PROG}: shipped {rep['shipped_run']} to {ship(rep, args.to, args.overwrite)}")
            return 0
        study = load_study(args.study)
        if args.command == "train":
            for name in args.only:
                study.method(name)
            for name in args.track:
                study.track(name)
            return train(study, args.runs, args.only, args.track, args.python, args.dry_run)
        check_report_arguments(args)
        frontier = json.loads(args.frontier.read_text()) if args.frontier is not None else None
        complete_runs(study, args.runs)
    except (ValueError, OSError) as exc:
        parser.error(str(exc))
    clear_outputs(args.json, args.markdown)
    rep = with_provenance(lambda: report(study, args.runs, args.cache, args.workers, not args.no_progress, frontier))
    rep["command"] = shlex.join(["swarm-eval", "study", *argv])
    publish(format_markdown(rep), rep, args.json, args.markdown,
            (lambda: figures(rep, args.figures, frontier)) if args.figures else None)
    return 0
