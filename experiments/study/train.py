"""``swarm-eval study train``: every run of the study, one ``swarm-train`` process each, into
``RUNS/TRACK/METHOD/seed_S``; resumable, and shareable between processes (:func:`claimed`)."""

from __future__ import annotations

import contextlib
import fcntl
import shlex
import subprocess
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path

import yaml

from .spec import Method, Study, Track

__all__ = ["PROG", "claimed", "continue_flag", "run_folder", "run_state", "train_command", "train_runs"]

PROG = "swarm-eval study"


def run_folder(runs: str | Path, track: Track, method: Method, seed: int) -> Path:
    """The run folder of ``method`` in ``track`` with training seed ``seed``."""
    return Path(runs) / track.name / method.name / f"seed_{seed}"


def train_command(study: Study, track: Track, method: Method, seed: int, runs: str | Path) -> list[str]:
    """The ``swarm-train`` arguments of one run (without the program): the study's budget, the
    track's config and the seed, and the selection seeds as the evaluation hyperparameters; then
    the method's own switches (residual; study v2: the method's ``--set``, behaviour cloning,
    memory, tuned values, ``--hp`` and the study's stop rule)."""
    args = [
        "--backend", method.backend, "--algo", method.algo, "--scenario", track.train.scenario,
        *[part for field, value in track.train.overrides for part in ("--set", f"{field}={value}")],
        "--timesteps", str(study.budget(method)), "--seed", str(seed),
        "--out", str(run_folder(runs, track, method, seed)),
        "--hp", f"eval.freq_timesteps={study.eval_every_robot_steps}",
        "--hp", f"eval.episodes={len(study.selection_seeds)}",
        "--hp", f"eval.seed={study.selection_seeds.start}",
        "--no-progress",
    ]
    if method.residual:
        args.append("--residual")
    if method.group_by != "all":
        args += ["--group-by", method.group_by]
    if study.hyperparams is not None:
        args += ["--hyperparams", str(study.hyperparams)]
    args += [part for field, value in method.overrides for part in ("--set", f"{field}={value}")]
    if method.bc_steps:
        args += ["--bc-steps", str(method.bc_steps)]
    if method.policy_memory != "none":
        args += ["--policy-memory", method.policy_memory]
    if method.tuned_from is not None:
        args += ["--tuned-from", method.tuned_from]
    args += [part for key, value in method.hp for part in ("--hp", f"{key}={_yaml_value(value)}")]
    rule = study.method_stop_rule(method)
    if rule is not None:
        args += ["--hp", f"eval.stop_rule={_yaml_value(rule)}"]
    return args


def _yaml_value(value: object) -> str:
    """``value`` as the one-line YAML that ``--hp KEY=VALUE`` reads back (:func:`swarm_env.config.parse_assignment`)."""
    return yaml.safe_dump(value, default_flow_style=True, width=10_000).strip().removesuffix("...").strip()


def _status(folder: Path) -> dict:
    status = folder / "status.yml"
    return (yaml.safe_load(status.read_text()) or {}) if status.is_file() else {}


def run_state(folder: Path) -> str | None:
    """The state in a run folder's ``status.yml`` (``complete``, ``training``, ...), None if absent."""
    return _status(folder).get("state")


def continue_flag(folder: Path, method: Method) -> str:
    """How an unfinished run in ``folder`` goes on: ``--resume`` from the periodic checkpoint its
    ``status.yml`` names when the backend resumes bit for bit (SB3: the run ends as an
    uninterrupted one would), else ``--overwrite`` (started again: BenchMARL's and RLlib's resumes
    are not bit for bit, and the study's numbers must not depend on where a run was stopped)."""
    try:
        checkpoint = _status(folder).get("checkpoint")
    except (yaml.YAMLError, AttributeError, UnicodeDecodeError):
        checkpoint = None  # swarm-train --resume would refuse it: start again
    return "--resume" if method.backend == "sb3" and checkpoint else "--overwrite"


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


def train_runs(study: Study, runs: Path, only: Sequence[str], tracks: Sequence[str], python: str, dry_run: bool) -> int:
    """Run every missing or unfinished run of the study, one after the other, skipping those
    another ``train`` process holds (:func:`claimed`); returns the exit status."""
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
                command.append(continue_flag(folder, method))
            print(("would run: " if dry_run else "running: ") + shlex.join(command), flush=True)
            if dry_run:
                continue
            status = subprocess.call(command)
        if status != 0:
            print(f"{PROG} train: {folder} ended with exit status {status}; stopping", file=sys.stderr)
            return status
    return 0
