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

A run longer than a session would then never start, or one cut by the session's end would be
lost with its machine.  ``--carry-over`` (with ``--max-hours``) carries runs across sessions
instead: a run starts whenever time is left, and when the hours are up the runner interrupts it
(SIGINT to its process group, as Ctrl-C: SB3 saves a checkpoint, BenchMARL and RLlib keep their
last periodic one; SIGKILL after :data:`GRACE_S`) and copies its resumable state, the work
folder without its logs, to ``RUNS/_unfinished/TRACK/METHOD/seed_S`` (:data:`UNFINISHED`; with
``--commit`` committed at once, so it survives the machine).  The next invocation, on any
machine, puts it back in the work folder when the work folder has none and resumes it
(``swarm-train --resume``, bit for bit on SB3); the run's finished record then names its parts
(``parts``, ``carried_wall_s``) and its commit removes the carried copy.

A machine can also go away in the middle of a session, before the hours are up.  So with
``--carry-over`` the runner also *snapshots* the run while it trains, every ``--snapshot-every``
seconds (:data:`SNAPSHOT_EVERY_S` by default): the same carried copy, taken without stopping the
process (:func:`snapshot_run`), and committed with ``--commit``.  A lost machine then costs at most
that long of a run, plus the time back to its last periodic checkpoint; the next invocation
resumes from the snapshot as from any carried copy.
"""

from __future__ import annotations

import hashlib
import math
import os
import platform
import shlex
import shutil
import signal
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
from training.commits import check_committable, commit_paths

from .spec import Method, Study, Track
from .train import PROG, claimed, run_folder, run_state, train_command

__all__ = ["CARRY_RECORD", "GITIGNORE", "LEFT_OUT", "RUN_RECORD", "SNAPSHOT_EVERY_S", "UNFINISHED", "PlannedRun",
           "carry_run", "planned_runs", "publish_run", "restore_run", "run_study", "snapshot_run", "study_progress",
           "waiting_on"]

RUN_RECORD = "run.yml"
"""The runner's record in a finished run's study folder; its presence marks the run finished."""
LEFT_OUT = ("tb", "checkpoints", "checkpoint", "benchmarl")
"""What the study folder leaves out of a run folder: logs, periodic checkpoints, BenchMARL's own folder."""
WORK = ".work"
"""The study folder's subfolder where runs train (not committed)."""
GITIGNORE = f"/{WORK}/\n.*.lock\n"
"""The study folder's ``.gitignore``: the work folder and the run locks stay out of git."""
UNFINISHED = "_unfinished"
"""The study folder's subfolder of runs carried over to the next session (``--carry-over``; committed)."""
CARRY_RECORD = "carry.yml"
"""The runner's record in a carried run: the wall time and host of each part so far."""
CARRY_LEFT_OUT = ("tb",)
"""What a carried run leaves out of its work folder: the logs (the checkpoints are what it carries)."""
GRACE_S = 120.0
"""Seconds an interrupted run gets to save its checkpoint and stop before the runner kills it."""
SNAPSHOT_EVERY_S = 3600.0
"""Default seconds between snapshots of a training run under ``--carry-over``: at most a third of
a 3-hour session lost with a machine, for about 1.6 MB committed per snapshot (a BenchMARL run)."""
SNAPSHOT_TRIES = 3
"""Copies :func:`snapshot_run` makes before it gives up on a run folder that keeps changing."""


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


def carry_run(work: Path, target: Path, wall_s: float) -> Path:
    """Copy the interrupted run in ``work`` to ``target`` atomically, for the next session (module
    docstring): without :data:`CARRY_LEFT_OUT` and the temporaries a kill left, its ``status.yml``
    marked ``interrupted`` without the stopped process (a machine that reads it cannot tell that
    the process is gone), and :data:`CARRY_RECORD` with this part's ``wall_s`` added to the
    earlier parts'.  ValueError (nothing written) when ``work`` holds no checkpoint to resume from."""
    with atomic_directory(target) as temporary:
        _copy_for_carrying(work, temporary, wall_s)
    return target


class _Changed(Exception):
    """The run folder changed while :func:`snapshot_run` copied it."""


def snapshot_run(work: Path, target: Path, wall_s: float) -> Path:
    """:func:`carry_run` of a run that is still training (``wall_s``: this part's time so far):
    the copy replaces ``target`` only when no file it copies changed while it was made (names,
    sizes and modification times listed before and after), so it is the folder as a kill at one
    instant would leave it, which ``swarm-train --resume`` accepts; tried :data:`SNAPSHOT_TRIES`
    times.  ValueError, ``target`` left as it was, when the run has no checkpoint yet or its folder
    changed during every copy."""
    for _ in range(SNAPSHOT_TRIES):
        try:
            with atomic_directory(target) as temporary:
                before = _listing(work)
                _copy_for_carrying(work, temporary, wall_s)
                if _listing(work) != before:
                    raise _Changed
            return target
        except _Changed:
            continue
    raise ValueError(f"{work}: the run folder changed during each of {SNAPSHOT_TRIES} copies; no snapshot taken")


def _carried(work: Path, directory: str, names: list[str]) -> set[str]:
    """``shutil.copytree``'s ignore rule of a carried copy: the logs and the temporaries a kill left."""
    from training.run_folder import is_run_temporary

    top = Path(directory) == work
    return {n for n in names if (top and n in CARRY_LEFT_OUT) or is_run_temporary(n) or (n.startswith(".") and ".tmp" in n)}


def _listing(work: Path) -> list[tuple[str, int, int]]:
    """Path, size and modification time (ns) of every file a carried copy of ``work`` holds."""
    found = []
    for directory, folders, files in os.walk(work):
        skipped = _carried(work, directory, [*folders, *files])
        folders[:] = sorted(f for f in folders if f not in skipped)
        for name in sorted(f for f in files if f not in skipped):
            path = Path(directory, name)
            try:
                info = path.stat()
            except FileNotFoundError:  # removed since the walk listed it (an older checkpoint)
                continue
            found.append((str(path.relative_to(work)), info.st_size, info.st_mtime_ns))
    return found


def _copy_for_carrying(work: Path, destination: Path, wall_s: float) -> None:
    """Fill ``destination`` with the carried copy of ``work`` (:func:`carry_run`)."""
    if run_state(work) not in ("training", "interrupted") or not _has_checkpoint(work):
        raise ValueError(f"{work}: the run has no checkpoint to resume from (state {run_state(work)!r}); "
                         "nothing to carry over, the next session starts it again")
    earlier = yaml.safe_load((work / CARRY_RECORD).read_text()) if (work / CARRY_RECORD).is_file() else None
    parts = list((earlier or {}).get("parts", []))
    parts.append({"wall_s": round(wall_s, 1), "host": platform.node(),
                  "stopped_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")})
    try:
        shutil.copytree(work, destination, ignore=lambda d, names: _carried(work, d, names), dirs_exist_ok=True)
    except shutil.Error as exc:  # a file removed while copying (an older checkpoint): the folder changed
        raise _Changed from exc
    status = yaml.safe_load((destination / "status.yml").read_text()) or {}
    status["state"] = "interrupted"
    status.pop("pid", None)
    status.pop("host", None)
    atomic_write_text(destination / "status.yml", yaml.safe_dump(status, sort_keys=False))
    atomic_write_text(destination / CARRY_RECORD, yaml.safe_dump({"parts": parts}, sort_keys=False))


def restore_run(carried: Path, work: Path) -> bool:
    """Put the carried run ``carried`` back as the work folder ``work`` when ``work`` holds no run
    (a new machine, or a cleaned work folder); True when it did.  A work folder that holds a run
    is newer than or equal to the carried copy taken from it, so it is kept."""
    if not (carried / "status.yml").is_file() or (work / "status.yml").is_file():
        return False
    with atomic_directory(work) as temporary:
        shutil.copytree(carried, temporary, dirs_exist_ok=True)
    return True


def _carried_parts(work: Path) -> list[dict[str, Any]]:
    record = work / CARRY_RECORD
    return list((yaml.safe_load(record.read_text()) or {}).get("parts", [])) if record.is_file() else []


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


def _train(command: list[str], deadline_s: float | None, snapshot_every_s: float | None = None,
           snapshot: Callable[[float], None] | None = None) -> tuple[int, bool]:
    """Run the ``swarm-train`` ``command`` in a process group of its own; with ``deadline_s``,
    interrupt it then (SIGINT to the group, SIGKILL after :data:`GRACE_S`); with ``snapshot``,
    call it every ``snapshot_every_s`` seconds while the process runs, with the seconds so far.
    Returns its exit status and whether the deadline interrupted it."""
    child = subprocess.Popen(command, start_new_session=True)
    began = time.monotonic()
    try:
        while True:
            left_s = None if deadline_s is None else deadline_s - (time.monotonic() - began)
            wait_s = left_s
            if snapshot is not None and snapshot_every_s:
                wait_s = snapshot_every_s if left_s is None else min(left_s, snapshot_every_s)
            try:
                return child.wait(timeout=None if wait_s is None else max(wait_s, 0.0)), False
            except subprocess.TimeoutExpired:
                if left_s is not None and time.monotonic() - began >= deadline_s:
                    break
                snapshot(time.monotonic() - began)
    except BaseException:  # Ctrl-C of the runner: the run stops with it (its group does not see the terminal's)
        _stop_group(child)
        raise
    _stop_group(child)
    return child.returncode, True


def _stop_group(child: subprocess.Popen) -> None:
    for sig, wait_s in ((signal.SIGINT, GRACE_S), (signal.SIGKILL, None)):
        try:
            os.killpg(child.pid, sig)
        except ProcessLookupError:
            pass
        try:
            child.wait(timeout=wait_s)
            return
        except subprocess.TimeoutExpired:
            continue


def run_study(study: Study, study_folder: Path, *, only: Sequence[str] = (), tracks: Sequence[str] = (),
              python: str = sys.executable, commit: bool = False, max_hours: float | None = None,
              carry_over: bool = False, snapshot_every_s: float = SNAPSHOT_EVERY_S, dry_run: bool = False,
              progress: bool = True, clock: Callable[[], float] = time.monotonic) -> int:
    """Train the study's unfinished runs one by one into ``study_folder`` (module docstring);
    returns the exit status (0 also when ``max_hours`` stopped it between runs, or stopped and
    carried a run over with ``carry_over``).  With ``carry_over``, a training run is snapshotted
    every ``snapshot_every_s`` seconds (0: never)."""
    from tqdm import tqdm

    if carry_over and max_hours is None:
        raise ValueError("--carry-over needs --max-hours (the time after which a run is carried over)")
    if not (snapshot_every_s >= 0 and math.isfinite(snapshot_every_s)):
        raise ValueError(f"--snapshot-every {snapshot_every_s!r}: must be a finite number of seconds >= 0 (0: no snapshots)")
    start = clock()
    runs = planned_runs(study, only, tracks)
    study_folder.mkdir(parents=True, exist_ok=True)
    if commit and not dry_run:
        check_committable(study_folder, RUN_RECORD, "--runs")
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
                if commit and not dry_run and commit_paths([target, ignore], f"{label} run {run.name}: finished (records)"):
                    print(f"{target}: finished in an earlier session, committed now", flush=True)
                else:
                    print(f"{target}: finished, skipped", flush=True)
                continue
            reason = waiting_on(run.method)
            if reason is not None:
                print(f"{target}: {reason}; skipped", flush=True)
                continue
            left_s = None
            if max_hours is not None:
                left_s = max_hours * 3600.0 - (clock() - start)
                longest = _longest_wall_s(study_folder, run, runs)
                if left_s <= 0 or (not carry_over and longest is not None and longest > left_s):
                    why = "the time is up" if left_s <= 0 else (f"the longest finished run of its method (else of the "
                                                               f"study) took {longest / 3600:.2f} h, "
                                                               f"{left_s / 3600:.2f} h are left")
                    print(f"{PROG} run: --max-hours {max_hours:g}: stopping before {run.name} ({why})", flush=True)
                    return 0
            work = run_folder(work_root, run.track, run.method, run.seed)
            carried = run_folder(study_folder / UNFINISHED, run.track, run.method, run.seed)
            with claimed(work) if not dry_run else _held() as mine:
                if not mine:
                    print(f"{work}: in progress in another process, skipped", flush=True)
                    continue
                if not dry_run and restore_run(carried, work):
                    print(f"{work}: carried over from an earlier session ({carried}), resumed", flush=True)
                if run_state(work) != "complete":
                    command = _command_for(study, run, work_root, python, progress)
                    print(("would run: " if dry_run else "running: ") + shlex.join(command), flush=True)
                    if dry_run:
                        continue
                    began = time.time()
                    take = _snapshots(work, carried, run.name, label, [carried, ignore] if commit else None)
                    status, cut = _train(command, left_s if carry_over else None,
                                         snapshot_every_s if carry_over else None, take if carry_over else None)
                    wall_s = time.time() - began
                    if cut:
                        print(f"{PROG} run: --max-hours {max_hours:g}: the time is up; {run.name} interrupted at "
                              f"{(yaml.safe_load((work / 'status.yml').read_text()) or {}).get('timesteps', 0)} "
                              "robot-steps", flush=True)
                        try:
                            carry_run(work, carried, wall_s)
                        except ValueError as exc:
                            print(f"{PROG} run: {exc}", flush=True)
                            return 0
                        if commit:
                            commit_paths([carried, ignore], f"{label} run {run.name}: carried over to the next session "
                                       f"(at {(yaml.safe_load((carried / 'status.yml').read_text()) or {}).get('timesteps', 0)}"
                                       " robot-steps)")
                        print(f"{carried}: carried over and {'committed' if commit else 'written'}; the next "
                              f"invocation resumes it", flush=True)
                        return 0
                    if status != 0 or run_state(work) != "complete":
                        print(f"{PROG} run: {run.name} ended with exit status {status} (state {run_state(work)!r}); "
                              "stopping", file=sys.stderr, flush=True)
                        return status or 1
                else:  # finished in an earlier session that stopped before publishing it
                    saved = work / "command.txt"
                    command, wall_s = (saved.read_text().strip() if saved.is_file() else None), None
                if dry_run:
                    continue
                last_wall_s = round(wall_s, 1) if wall_s is not None else _timing_wall_s(work)
                parts = _carried_parts(work)
                carried_s = round(sum(p["wall_s"] for p in parts), 1)
                record = {
                    "run": run.name, "study": study.path, "study_sha256": study_sha,
                    "command": shlex.join(command) if isinstance(command, list) else command,
                    "wall_s": (round(last_wall_s + carried_s, 1) if last_wall_s is not None else None),
                    "host": platform.node(), "finished_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
                    "timesteps": int((yaml.safe_load((work / "status.yml").read_text()) or {}).get("timesteps", 0)),
                }
                if parts:  # carried over from earlier sessions: wall_s adds up every part
                    record.update(parts=len(parts) + 1, carried_wall_s=carried_s)
                publish_run(work, target, record)
                shutil.rmtree(work, ignore_errors=True)  # published: the checkpoints are not needed any more
            was_carried = carried.exists()
            if was_carried:
                shutil.rmtree(carried)  # finished: the carried copy goes (and, with --commit, from git too)
                _remove_empty_parents(carried, study_folder / UNFINISHED)
            if commit:
                commit_paths([target, ignore, *([carried] if was_carried else [])],
                           f"{label} run {run.name}: finished ({record['timesteps']} robot-steps, {record['wall_s']} s)")
            print(f"{target}: finished and {'committed' if commit else 'written'}", flush=True)
            bar.update(1)
    finally:
        bar.close()
    return 0


def study_progress(study: Study, study_folder: Path) -> list[dict[str, Any]]:
    """Where each declared run of ``study`` in ``study_folder`` stands, in the order they train,
    read from the folder alone: ``finished`` (its :data:`RUN_RECORD`: robot-steps, wall time),
    ``carried`` (its copy in :data:`UNFINISHED`: the robot-steps of its checkpoint, the wall time
    of its parts), ``waiting`` (on its hyperparameter search, with the reason) or ``not started``;
    and, beside, ``here``: the robot-steps of an unfinished run's work folder on this machine (it
    trains, or it was stopped here), which is not committed and goes with the machine."""
    rows = []
    for run in planned_runs(study):
        target = run_folder(study_folder, run.track, run.method, run.seed)
        carried = run_folder(study_folder / UNFINISHED, run.track, run.method, run.seed)
        work = run_folder(study_folder / WORK, run.track, run.method, run.seed)
        row: dict[str, Any] = {"run": run.name, "state": "not started", "timesteps": None, "wall_h": None, "why": None,
                               "here": None}
        if run_state(work) in ("training", "interrupted"):
            row["here"] = (yaml.safe_load((work / "status.yml").read_text()) or {}).get("timesteps")
        if (target / RUN_RECORD).is_file():
            record = yaml.safe_load((target / RUN_RECORD).read_text()) or {}
            row.update(state="finished", timesteps=record.get("timesteps"),
                       wall_h=round(float(record["wall_s"]) / 3600.0, 2) if record.get("wall_s") is not None else None)
        elif (carried / "status.yml").is_file():
            status = yaml.safe_load((carried / "status.yml").read_text()) or {}
            row.update(state="carried", timesteps=(status.get("checkpoint") or {}).get("timesteps", status.get("timesteps")),
                       wall_h=round(sum(p["wall_s"] for p in _carried_parts(carried)) / 3600.0, 2))
        elif (reason := waiting_on(run.method)) is not None:
            row.update(state="waiting", why=reason)
        rows.append(row)
    return rows


def _snapshots(work: Path, carried: Path, name: str, label: str,
               commit: list[Path] | None) -> Callable[[float], None]:
    """The snapshot of run ``name`` that :func:`_train` takes while it trains: :func:`snapshot_run`
    into ``carried``, then (``commit``: the paths to commit) its commit."""
    def take(wall_s: float) -> None:
        try:
            snapshot_run(work, carried, wall_s)
        except (ValueError, OSError) as exc:  # no snapshot this time; the run goes on either way
            print(f"{PROG} run: {exc}", flush=True)
            return
        steps = ((yaml.safe_load((carried / "status.yml").read_text()) or {}).get("checkpoint") or {}).get("timesteps", 0)
        if commit is not None:
            commit_paths(commit, f"{label} run {name}: snapshot while training (checkpoint at {steps} robot-steps)")
        print(f"{carried}: snapshot of the training run (checkpoint at {steps} robot-steps), "
              f"{'committed' if commit is not None else 'written'}", flush=True)

    return take


def _remove_empty_parents(folder: Path, top: Path) -> None:
    """Remove the folders above ``folder`` up to ``top`` (included) that are left empty."""
    for parent in folder.parents:
        if top not in (parent, *parent.parents):
            return
        try:
            parent.rmdir()
        except OSError:  # not empty
            return


def _timing_wall_s(work: Path) -> float | None:
    timing = work / "timing.yml"
    return (yaml.safe_load(timing.read_text()) or {}).get("wall_time_s") if timing.is_file() else None


class _held:
    """A stand-in for :func:`.train.claimed` in a dry run: holds nothing, claims the run."""

    def __enter__(self) -> bool:
        return True

    def __exit__(self, *exc: object) -> None:
        return None
