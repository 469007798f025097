"""Crash harness: kill a command with SIGKILL at random moments, resume it, compare its outputs.

Usage::

    python tools/crash_test.py --kills 20 --seed 0 [--timesteps 2048] [--work /tmp/crash]
    python tools/crash_test.py --command eval --command mechanisms --command frontier --kills 20 --seed 0

``--command`` (repeatable; default ``train``): ``train`` (below), ``eval`` (``swarm-eval`` with
``--json``, ``--csv``, ``--plots`` and ``--gif``: two controllers, 2 episodes of ``one_node_4``),
``mechanisms`` (``swarm-eval mechanisms --cache`` on an 8-cell grid of ``one_node_4``, 1.5 s
episodes, 2 seeds; with ``--json``, ``--markdown``, ``--figures``) and ``frontier`` (``swarm-eval
frontier --cache`` on 2 settings x 3 episodes of ``one_node_4``, same outputs).  These have no
resume flag: the documented way on is to run the same command again (the same ``--cache``), and
every trial does that in its own folder (relative output paths, so the recorded command lines
match).  They are compared with the uninterrupted run's: JSON reports without ``provenance``,
``sources_changed_during_run``, ``wall_s`` and the ``*_from_cache`` counts (the code is hashed
at each start, and the time and the cache hits differ by design), markdown with those two
figures masked, everything else by bytes, the cache entries included (same names, same bytes).
After each kill a file counts as damaged when it does not parse (JSON, YAML, PNG/GIF by Pillow),
a cache entry when :func:`experiments.jobs.cache_entry_problem` finds anything wrong, and a
figure folder when it holds a partial set (neither none nor all of the reference's figures).

For ``swarm-train`` (sb3, ``one_node_4``, a tiny PPO): one uninterrupted reference run gives the
outputs and the wall time ``T``; then each trial starts the same run, kills it with SIGKILL after
``t ~ U(0, T)`` seconds (``numpy.random.Generator(PCG64(seed))``, one draw per trial), and
continues it with ``--resume`` (a run killed before it wrote its first checkpoint is refused by
``--resume`` and started again with ``--overwrite``) until it completes.  Every output is then
compared with the reference's: the model's weights and Adam state by hash (``policy.pth``,
``policy.optimizer.pth``, ``pytorch_variables.pth`` inside the zip; its ``data`` member holds
wall-clock times), the ``VecNormalize`` statistics by value (the pickle's bytes hold an RNG
object's identity), ``evaluations.yml`` without its timing fields, the other records by bytes
(``status.yml``, ``timing.yml`` and ``tb/`` are per process and skipped).  It also counts, after
each kill, the files that do not parse (YAML, zip, pickle) and the temporaries left behind, and
after the resume any temporaries still there.  Prints one table row per command (markdown).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import os
import pickle
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's experiments package (the damage checks use it), as the commands do
TINY = ["--scenario", "one_node_4", "--n-envs", "2", "--set", "max_cycles=40", "--hp", "ppo.n_steps=32",
        "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=2", "--hp", "eval.freq_timesteps=512",
        "--hp", "eval.episodes=1", "--no-progress", "--no-tb", "--checkpoint-rollouts", "1"]
SKIPPED = {"status.yml", "timing.yml", "tb", "command.txt"}
"""Per-process records: pids, resumes, wall times, the command line."""
MODEL_MEMBERS = ("policy.pth", "policy.optimizer.pth", "pytorch_variables.pth")


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


def train_command(out: Path, timesteps: int, *extra: str) -> list[str]:
    return [sys.executable, "-m", "training.train", *TINY, "--timesteps", str(timesteps), "--out", str(out), *extra]


def run(command: list[str], log: Path, cwd: Path | None = None) -> int:
    with open(log, "a") as handle:
        return subprocess.call(command, env=_env(), stdout=handle, stderr=subprocess.STDOUT, cwd=cwd)


def fingerprint(folder: Path) -> dict[str, str]:
    """What must match the reference run, file by file (see the module docstring)."""
    out = {}
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if path.is_dir() or name.split("/")[0] in SKIPPED or name.startswith("checkpoints"):
            continue
        if path.suffix == ".zip":
            with zipfile.ZipFile(path) as archive:
                digest = hashlib.sha256(b"".join(archive.read(m) for m in MODEL_MEMBERS)).hexdigest()
        elif path.name.endswith("vecnormalize.pkl"):
            with open(path, "rb") as handle:
                stats = pickle.load(handle)
            digest = hashlib.sha256(b"".join(np.asarray(a, dtype=np.float64).tobytes() for a in (
                stats.obs_rms.mean, stats.obs_rms.var, stats.obs_rms.count, stats.ret_rms.mean, stats.ret_rms.var,
                stats.ret_rms.count))).hexdigest()
        elif path.name == "evaluations.yml":
            record = yaml.safe_load(path.read_text())
            for row in record.get("evaluations") or []:
                row.pop("eval_time_s", None)
                row.pop("wall_time_s", None)
            digest = hashlib.sha256(yaml.safe_dump(record).encode()).hexdigest()
        elif path.name == "args.yml":  # the folder and the flags that name it differ by design
            record = {k: v for k, v in yaml.safe_load(path.read_text()).items() if k not in ("out", "resume", "overwrite")}
            digest = hashlib.sha256(yaml.safe_dump(record).encode()).hexdigest()
        else:
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
        out[name] = digest
    return out


def damaged_files(folder: Path) -> list[str]:
    """Files that do not parse, and temporaries (``.NAME.<random>.tmp...``) left in the folder."""
    bad = []
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if ".tmp" in path.name:
            bad.append(f"{name} (temporary)")
            continue
        if path.is_dir() or name.startswith("tb"):
            continue
        try:
            if path.suffix == ".yml":
                yaml.safe_load(path.read_text())
            elif path.suffix == ".zip":
                with zipfile.ZipFile(path) as archive:
                    if archive.testzip() is not None:
                        raise ValueError("bad member")
            elif path.suffix == ".pkl":
                with open(path, "rb") as handle:
                    pickle.load(handle)
        except Exception as exc:  # noqa: BLE001 - any failure to parse is what we count
            bad.append(f"{name} ({type(exc).__name__})")
    return bad


def kill_after(command: list[str], seconds: float, log: Path, cwd: Path | None = None) -> bool:
    """Start ``command``, SIGKILL it after ``seconds``; False if it ended by itself first."""
    with open(log, "a") as handle:
        process = subprocess.Popen(command, env=_env(), stdout=handle, stderr=subprocess.STDOUT, cwd=cwd)
    try:
        process.wait(timeout=seconds)
        return False
    except subprocess.TimeoutExpired:
        process.send_signal(signal.SIGKILL)
        process.wait()
        return True


def crash_train(kills: int, seed: int, timesteps: int, work: Path) -> dict[str, object]:
    work.mkdir(parents=True, exist_ok=True)
    reference = work / "reference"
    shutil.rmtree(reference, ignore_errors=True)
    start = time.monotonic()
    assert run(train_command(reference, timesteps), work / "reference.log") == 0, (work / "reference.log").read_text()
    wall = time.monotonic() - start
    expected = fingerprint(reference)
    rng = np.random.Generator(np.random.PCG64(seed))
    row = {"trials": kills, "kills": 0, "resumes": 0, "restarts": 0, "identical": 0, "differing": 0, "damaged after kill": 0,
           "left after resume": 0, "wall_s": round(wall, 1)}
    for trial in range(kills):
        out = work / f"trial_{trial}"
        shutil.rmtree(out, ignore_errors=True)
        log = work / f"trial_{trial}.log"
        log.unlink(missing_ok=True)
        if not kill_after(train_command(out, timesteps), float(rng.uniform(0.0, wall)), log):
            row["identical" if fingerprint(out) == expected else "differing"] += 1
            continue
        row["kills"] += 1
        damage = damaged_files(out)
        row["damaged after kill"] += sum(1 for d in damage if "(temporary)" not in d)
        code = run(train_command(out, timesteps, "--resume"), log)
        row["resumes"] += 1
        if code != 0:  # killed before its first checkpoint: --resume refuses, start again
            row["restarts"] += 1
            code = run(train_command(out, timesteps, "--overwrite"), log)
        left = damaged_files(out)
        row["left after resume"] += len(left)
        same = code == 0 and fingerprint(out) == expected
        row["identical" if same else "differing"] += 1
        if not same:
            got = fingerprint(out) if code == 0 else {}
            print(f"trial {trial}: exit {code}; differing: "
                  f"{sorted(k for k in expected if got.get(k) != expected[k])}; damage {damage}; left {left}", flush=True)
    return row


# -- swarm-eval, mechanisms, frontier: rerun the same command -----------------------------------

MECHANISMS_GRID = """\
policy: potential-field
seeds: {first: 1000, count: 2}
scenarios:
  - {scenario: one_node_4, horizon_s: 1.5}
channels:
  ideal: {radio_mac: ideal}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
inactive_modes:
  scale0.25: {inactive_mode: scale, inactive_command_scale: 0.25}
  hold: {inactive_mode: hold}
inactive_tx_duty: [1.0, 0.25]
schedules: [alternating, simultaneous]
"""
"""The tiny grid of ``tests/test_mechanisms_cli.py``: 8 cells, 16 episodes of 15 steps."""
FRONTIER_STUDY = """\
reference: potential-field
test:
  seeds: {first: 10000, count: 3}
frontier:
  scenario: one_node_4
  set: {max_cycles: 30}
  controllers: [potential-field]
  cruise_speed_mps: [0.06, 0.16]
  clearance_m: [0.12]
"""
"""The tiny study of ``tests/test_frontier.py``: 2 settings, 3 episodes each of 30 steps."""
REPORT_RUN_FIELDS = ("provenance", "sources_changed_during_run", "wall_s", "cells_from_cache", "chunks_from_cache")
"""JSON fields that describe the run, not its numbers (see the module docstring)."""
_MARKDOWN_RUN_FIGURES = re.compile(r"in \d+ s with|\(\d+ of \d+ (cells|chunks) read from the cache\)")


def rerun_command(name: str, work: Path) -> list[str]:
    """The command line of ``name`` (run inside a trial folder: its outputs are relative paths)."""
    if name == "eval":
        return [sys.executable, "-m", "experiments.evaluate", "--policy", "potential-field", "--policy", "behavior-based",
                "--scenario", "one_node_4", "--episodes", "2", "--set", "max_cycles=60", "--json", "r.json", "--csv",
                "r.csv", "--plots", "plots", "--gif", "a.gif", "--gif-stride", "4", "--no-progress"]
    reports = ["--json", "r.json", "--markdown", "r.md", "--figures", "figures", "--cache", "cache", "--no-progress"]
    if name == "mechanisms":
        grid = work / "grid.yml"
        grid.write_text(MECHANISMS_GRID)
        return [sys.executable, "-m", "experiments.evaluate", "mechanisms", "--grid", str(grid), *reports]
    if name == "frontier":
        study = work / "study.yml"
        study.write_text(FRONTIER_STUDY)
        return [sys.executable, "-m", "experiments.evaluate", "frontier", "--study", str(study), "--episodes", "3", *reports]
    raise ValueError(f"unknown command {name!r}")


def report_fingerprint(folder: Path) -> dict[str, str]:
    """What must match the uninterrupted run, file by file (see the module docstring)."""
    out = {}
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if path.is_dir() or path.suffix == ".log":
            continue
        if path.suffix == ".json" and not name.startswith("cache/"):
            record = json.loads(path.read_text())
            for field in REPORT_RUN_FIELDS:
                record.pop(field, None)
            data = json.dumps(record, sort_keys=True).encode()
        elif path.suffix == ".md":
            data = _MARKDOWN_RUN_FIGURES.sub("#", path.read_text()).encode()
        else:
            data = path.read_bytes()
        out[name] = hashlib.sha256(data).hexdigest()
    return out


def report_damage(folder: Path, figures_expected: dict[str, int]) -> list[str]:
    """Files that do not parse, cache entries not to be trusted, partial figure sets, and
    temporaries (``.NAME.<random>.tmp...``, marked ``(temporary)``) in a trial folder."""
    from PIL import Image

    from experiments.jobs import cache_entry_problem

    bad = []
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if path.is_dir() or path.suffix == ".log":
            continue
        if ".tmp" in path.name:
            bad.append(f"{name} (temporary)")
            continue
        try:
            if name.startswith("cache/"):
                problem = cache_entry_problem(path)[1]
                if problem:
                    raise ValueError(problem)
            elif path.suffix == ".json":
                json.loads(path.read_text())
            elif path.suffix in (".png", ".gif"):
                with Image.open(path) as image:
                    image.verify()
        except Exception as exc:  # noqa: BLE001 - any failure to parse is what we count
            bad.append(f"{name} ({type(exc).__name__}: {str(exc)[:60]})")
    for directory, count in figures_expected.items():
        # pathlib's glob matches dot files too: the temporaries (counted above) are not figures
        present = len([p for p in (folder / directory).glob("*.png") if not p.name.startswith(".")]) \
            if (folder / directory).is_dir() else 0
        if present not in (0, count):
            bad.append(f"{directory}/ (a partial set: {present} of {count} figures)")
    return bad


def crash_rerun(name: str, kills: int, seed: int, work: Path) -> dict[str, object]:
    """Trials of ``name`` killed at ``U(0, T)`` and run again with the same command (module docstring)."""
    work = work / name
    work.mkdir(parents=True, exist_ok=True)
    command = rerun_command(name, work)
    reference = work / "reference"
    shutil.rmtree(reference, ignore_errors=True)
    reference.mkdir()
    start = time.monotonic()
    log = reference / "run.log"
    assert run(command, log, cwd=reference) == 0, log.read_text()
    wall = time.monotonic() - start
    expected = report_fingerprint(reference)
    figures = {d: len(list((reference / d).glob("*.png"))) for d in ("plots", "figures") if (reference / d).is_dir()}
    rng = np.random.Generator(np.random.PCG64(seed))
    row = {"trials": kills, "kills": 0, "resumes": 0, "restarts": 0, "identical": 0, "differing": 0, "damaged after kill": 0,
           "left after resume": 0, "wall_s": round(wall, 1)}
    for trial in range(kills):
        out = work / f"trial_{trial}"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir()
        log = out / "run.log"
        if kill_after(command, float(rng.uniform(0.0, wall)), log, cwd=out):
            row["kills"] += 1
            damage = report_damage(out, figures)
            row["damaged after kill"] += sum(1 for d in damage if "(temporary)" not in d)
            if any("(temporary)" not in d for d in damage):
                print(f"{name} trial {trial}: damaged after the kill: {damage}", flush=True)
            code = run(command, log, cwd=out)
            row["resumes"] += 1
        else:
            code, damage = 0, []
        left = report_damage(out, figures)
        row["left after resume"] += len(left)
        same = code == 0 and report_fingerprint(out) == expected
        row["identical" if same else "differing"] += 1
        if not same or left:
            got = report_fingerprint(out) if code == 0 else {}
            print(f"{name} trial {trial}: exit {code}; differing: "
                  f"{sorted(k for k in {*expected, *got} if got.get(k) != expected.get(k))}; left {left}", flush=True)
        with open(work / "progress.jsonl", "a") as handle:  # the row so far, for a run stopped before its end
            handle.write(json.dumps({"trial": trial, **row, "trials": trial + 1}) + "\n")
    return row


ROW_LABELS = {
    "eval": "swarm-eval --json --csv --plots --gif (2 controllers x 2 episodes, one_node_4)",
    "mechanisms": "swarm-eval mechanisms --cache (8 cells x 2 seeds, one_node_4 1.5 s)",
    "frontier": "swarm-eval frontier --cache (2 settings x 3 episodes, one_node_4)",
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--command", action="append", choices=["train", *ROW_LABELS], default=None,
                        help="what to kill (repeatable; default train)")
    parser.add_argument("--kills", type=int, default=10, help="trials per command (each kills the run once, if it still runs)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill moments")
    parser.add_argument("--timesteps", type=int, default=2048, help="robot-steps of the swarm-train run")
    parser.add_argument("--work", default="/tmp/crash_test", help="scratch folder")
    args = parser.parse_args()
    rows = {}
    for name in args.command or ["train"]:
        if name == "train":
            rows[f"swarm-train sb3 one_node_4 {args.timesteps} steps"] = crash_train(args.kills, args.seed, args.timesteps,
                                                                                  Path(args.work))
        else:
            rows[ROW_LABELS[name]] = crash_rerun(name, args.kills, args.seed, Path(args.work))
        label, row = list(rows.items())[-1]
        print(f"done: {label}: {row}", flush=True)
    first = next(iter(rows.values()))
    print("| command | " + " | ".join(first) + " |")
    print("|---" * (len(first) + 1) + "|")
    for label, row in rows.items():
        print(f"| {label} | " + " | ".join(str(v) for v in row.values()) + " |")
    return 0 if all(row["differing"] == 0 and row["damaged after kill"] == 0 and row["left after resume"] == 0
                    for row in rows.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
