"""``swarm-eval study run``: a study's runs one by one, across sessions (issue 33, "The study spans
sessions").

A session lasts at most a few hours and the next may start on a new machine with only what is
committed, so the runner keeps two folders:

- the **study folder** ``RUNS/TRACK/METHOD/seed_S``: one folder per *finished* run, written
  atomically (:func:`swarm_env.files.atomic_directory`) after the run finished: its records
  (``args.yml``, ``config.yml``, ``hyperparams.yml``, ``policy.yml``, ``evaluations.yml``,
  ``timing.yml``, ``status.yml``, ``bc.yml``...), its models (the kept ``best_*`` and the final
  one) and :data:`RUN_RECORD` (the command, the study file's sha256, the wall time, the host and
  the sha256 of every file copied).  Left out: TensorBoard logs, periodic checkpoints and
  BenchMARL's experiment folder (:data:`LEFT_OUT`).  With ``--commit`` the runner ``git add``s
  and ``git commit``s that one folder, with a message naming the run, as soon as it is written;
- the **work folder** ``RUNS/.work/...`` (ignored by git: :data:`GITIGNORE`): the run while it
  trains, with its crash-safe checkpoints; a run interrupted on this machine continues from
  them (``swarm-train --resume``: bit for bit on SB3, not on BenchMARL or RLlib, whose resumed
  runs end within their evaluation's interval, docs/robustness.md; a run of hours is not started
  again for that), one lost with its machine starts again.

A run is finished when its study folder holds :data:`RUN_RECORD`; the runner skips those and
starts (or resumes) the others in the study's order (:func:`planned_runs`: seed by seed, every
method at each seed).  ``--max-hours H`` stops between runs: before a run it stops when ``H``
hours have passed since it started, or when the longest finished run of the same method (its
:data:`RUN_RECORD` wall time; with none yet, the longest of the study) would not fit in what is
left, so a session's end does not cut a run.
"""

from __future__ import annotations

import hashlib
import os
import platform
import shlex
import shutil
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import yaml

from swarm_env.files import atomic_directory, atomic_write_text

from .spec import Method, Study, Track
from .train import PROG, claimed, run_folder, run_state, train_command

__all__ = ["GITIGNORE", "LEFT_OUT", "RUN_RECORD", "PlannedRun", "commit_run", "planned_runs", "publish_run",
           "run_study", "waiting_on"]

RUN_RECORD = "run.yml"
"""The runner's record in a finished run's study folder; its presence marks the run finished."""
LEFT_OUT = ("tb", "checkpoints", "checkpoint", "benchmarl")
"""What the study folder leaves out of a run folder: logs, periodic checkpoints, BenchMARL's own folder."""
WORK = ".work"
"""The study folder's subfolder where runs train (not committed)."""
GITIGNORE = f"/{WORK}/\n.*.lock\n"
"""The study folder's ``.gitignore``: the work folder and the run locks stay out of git."""


@dataclass(frozen=True)
class PlannedRun:
    """One declared run of a study."""

    track: Track
    method: Method
    seed: int

    @property
    def name(self) -> str:
        """``TRACK/METHOD/seed_S``: the run's folder below the study folder and its name in commits."""
        return f"{self.track.name}/{self.method.name}/seed_{self.seed}"


def planned_runs(study: Study, only: Sequence[str] = (), tracks: Sequence[str] = ()) -> list[PlannedRun]:
    """The study's runs in the order they train: track by track, seed by seed, every method at
    each seed (an interrupted study has its methods equally far along)."""
    methods = [study.method(name) for name in only] if only else list(study.methods)
    chosen = [study.track(name) for name in tracks] if tracks else list(study.tracks)
    return [PlannedRun(t, m, s) for t in chosen for s in study.train_seeds for m in methods]


def waiting_on(method: Method) -> str | None:
    """Why ``method``'s runs cannot start yet (its ``tuned_from`` search has no ``best.yml``), or None."""
    from training.tuned import BEST_FILE

    if method.tuned_from is None or (Path(method.tuned_from) / BEST_FILE).is_file():
        return None
    return (f"waits on its hyperparameter search: {Path(method.tuned_from) / BEST_FILE} is missing "
            f"(run swarm-tune on the search whose --out is {method.tuned_from}, and commit its folder)")


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _file_hashes(folder: Path) -> dict[str, str]:
    """``relative path -> sha256`` of every file below ``folder``, in path order."""
    return {str(p.relative_to(folder)): _sha256(p) for p in sorted(folder.rglob("*")) if p.is_file()}


def publish_run(work: Path, target: Path, record: dict[str, Any]) -> Path:
    """Copy the finished run in ``work`` to ``target`` atomically (without :data:`LEFT_OUT`), with
    :data:`RUN_RECORD` = ``record`` plus the sha256 of every file copied; ValueError unless the
    run in ``work`` is complete."""
    if run_state(work) != "complete":
        raise ValueError(f"{work}: the run is not complete (status.yml state {run_state(work)!r}); nothing published")
    with atomic_directory(target) as temporary:
        shutil.copytree(work, temporary, ignore=shutil.ignore_patterns(*LEFT_OUT), dirs_exist_ok=True)
        full = {**record, "files": _file_hashes(temporary)}
        atomic_write_text(temporary / RUN_RECORD, yaml.safe_dump(full, sort_keys=False))
    return target


def _git(repo: Path, *args: str) -> str:
    done = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"git {' '.join(args)} in {repo} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stdout


def commit_run(paths: Sequence[Path], message: str) -> bool:
    """``git add`` and ``git commit`` exactly ``paths`` (nothing else staged goes in) in the
    repository holding them; False when they hold nothing new to commit."""
    first = Path(paths[0]).resolve()
    repo = Path(_git(first if first.is_dir() else first.parent, "rev-parse", "--show-toplevel").strip())
    names = [os.path.relpath(Path(p).resolve(), repo) for p in paths]
    _git(repo, "add", "--", *names)
    if not _git(repo, "status", "--porcelain", "--", *names).strip():
        return False
    _git(repo, "commit", "-q", "-m", message, "--", *names)
    return True


def _recorded_wall_s(target: Path) -> float | None:
    record = target / RUN_RECORD
    if not record.is_file():
        return None
    return (yaml.safe_load(record.read_text()) or {}).get("wall_s")


def _longest_wall_s(study_folder: Path, run: PlannedRun, runs: Sequence[PlannedRun]) -> float | None:
    """The longest recorded wall time of a finished run of ``run``'s method; with none finished
    yet, of any finished run of the study (None: nothing finished)."""
    def longest(chosen: Sequence[PlannedRun]) -> float | None:
        times = [t for r in chosen if (t := _recorded_wall_s(run_folder(study_folder, r.track, r.method, r.seed))) is not None]
        return max(times) if times else None

    same = longest([r for r in runs if r.method == run.method and r.track == run.track])
    return same if same is not None else longest(runs)


def _command_for(study: Study, run: PlannedRun, work_root: Path, python: str, progress: bool) -> list[str]:
    """The ``swarm-train`` process of ``run`` in the work folder: resumed from its checkpoint when
    an earlier session left one, else started (over whatever an unfinished start left)."""
    args = train_command(study, run.track, run.method, run.seed, work_root)
    if progress:
        args = [a for a in args if a != "--no-progress"]
    folder = run_folder(work_root, run.track, run.method, run.seed)
    command = [python, "-m", "training.train", *args]
    if run_state(folder) in ("training", "interrupted") and _has_checkpoint(folder):
        command.append("--resume")
    elif folder.exists() and any(folder.iterdir()):
        command.append("--overwrite")
    return command


def _has_checkpoint(folder: Path) -> bool:
    status = yaml.safe_load((folder / "status.yml").read_text()) or {}
    return bool(status.get("checkpoint")) or (folder / "model.zip").is_file()


def run_study(study: Study, study_folder: Path, *, only: Sequence[str] = (), tracks: Sequence[str] = (),
              python: str = sys.executable, commit: bool = False, max_hours: float | None = None,
              dry_run: bool = False, progress: bool = True, clock: Callable[[], float] = time.monotonic) -> int:
    """Train the study's unfinished runs one by one into ``study_folder`` (module docstring);
    returns the exit status (0 also when ``max_hours`` stopped it between runs)."""
    from tqdm import tqdm

    start = clock()
    runs = planned_runs(study, only, tracks)
    study_folder.mkdir(parents=True, exist_ok=True)
    if commit and not dry_run:
        try:
            _git(study_folder, "rev-parse", "--show-toplevel")
        except RuntimeError as exc:
            raise ValueError(f"--commit: {study_folder} is not inside a git repository ({exc})") from None
    work_root = study_folder / WORK
    ignore = study_folder / ".gitignore"
    if not ignore.is_file():
        atomic_write_text(ignore, GITIGNORE)
    study_sha = _sha256(Path(study.path)) if study.path else None
    label = f"study {Path(study.path).stem}" if study.path else "study"
    finished = [r for r in runs if (run_folder(study_folder, r.track, r.method, r.seed) / RUN_RECORD).is_file()]
    bar = tqdm(total=len(runs), initial=len(finished), desc="study runs", unit="run", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    try:
        for run in runs:
            target = run_folder(study_folder, run.track, run.method, run.seed)
            if (target / RUN_RECORD).is_file():
                if commit and not dry_run and commit_run([target, ignore], f"{label} run {run.name}: finished (records)"):
                    print(f"{target}: finished in an earlier session, committed now", flush=True)
                else:
                    print(f"{target}: finished, skipped", flush=True)
                continue
            reason = waiting_on(run.method)
            if reason is not None:
                print(f"{target}: {reason}; skipped", flush=True)
                continue
            if max_hours is not None:
                left_s = max_hours * 3600.0 - (clock() - start)
                longest = _longest_wall_s(study_folder, run, runs)
                if left_s <= 0 or (longest is not None and longest > left_s):
                    why = "the time is up" if left_s <= 0 else (f"the longest finished run of its method (else of the "
                                                               f"study) took {longest / 3600:.2f} h, "
                                                               f"{left_s / 3600:.2f} h are left")
                    print(f"{PROG} run: --max-hours {max_hours:g}: stopping before {run.name} ({why})", flush=True)
                    return 0
            work = run_folder(work_root, run.track, run.method, run.seed)
            with claimed(work) if not dry_run else _held() as mine:
                if not mine:
                    print(f"{work}: in progress in another process, skipped", flush=True)
                    continue
                if run_state(work) != "complete":
                    command = _command_for(study, run, work_root, python, progress)
                    print(("would run: " if dry_run else "running: ") + shlex.join(command), flush=True)
                    if dry_run:
                        continue
                    began = time.time()
                    status = subprocess.call(command)
                    wall_s = time.time() - began
                    if status != 0 or run_state(work) != "complete":
                        print(f"{PROG} run: {run.name} ended with exit status {status} (state {run_state(work)!r}); "
                              "stopping", file=sys.stderr, flush=True)
                        return status or 1
                else:  # finished in an earlier session that stopped before publishing it
                    saved = work / "command.txt"
                    command, wall_s = (saved.read_text().strip() if saved.is_file() else None), None
                if dry_run:
                    continue
                record = {
                    "run": run.name, "study": study.path, "study_sha256": study_sha,
                    "command": shlex.join(command) if isinstance(command, list) else command,
                    "wall_s": round(wall_s, 1) if wall_s is not None else _timing_wall_s(work),
                    "host": platform.node(), "finished_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                    "timesteps": int((yaml.safe_load((work / "status.yml").read_text()) or {}).get("timesteps", 0)),
                }
                publish_run(work, target, record)
                shutil.rmtree(work, ignore_errors=True)  # published: the checkpoints are not needed any more
            if commit:
                commit_run([target, ignore], f"{label} run {run.name}: finished ({record['timesteps']} robot-steps, "
                           f"{record['wall_s']} s)")
            print(f"{target}: finished and {'committed' if commit else 'written'}", flush=True)
            bar.update(1)
    finally:
        bar.close()
    return 0


def _timing_wall_s(work: Path) -> float | None:
    timing = work / "timing.yml"
    return (yaml.safe_load(timing.read_text()) or {}).get("wall_time_s") if timing.is_file() else None


class _held:
    """A stand-in for :func:`.train.claimed` in a dry run: holds nothing, claims the run."""

    def __enter__(self) -> bool:
        return True

    def __exit__(self, *exc: object) -> None:
        return None
