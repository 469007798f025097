"""Crash harness: kill a command with SIGKILL at random moments, resume it, compare its outputs.

Usage::

    python tools/crash_test.py --kills 20 --seed 0 [--timesteps 2048] [--work /tmp/crash]
    python tools/crash_test.py --command eval --command mechanisms --command frontier --kills 20 --seed 0
    python tools/crash_test.py --command benchmarl --command rllib --command study --kills 10 --seed 0

``--command`` (repeatable; default ``train``): ``train`` (below), ``benchmarl`` and ``rllib``
(``swarm-train`` on those backends, resumed from their last periodic checkpoint, not bit for bit:
below), ``study`` (``swarm-eval study train`` on a tiny study: one SB3 method, two seeds; run
again after the kill, it resumes each SB3 run from its checkpoint, bit for bit, and starts a run
without one again; its run folders are compared as ``train``'s), ``eval`` (``swarm-eval`` with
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

For ``benchmarl`` and ``rllib`` (tiny runs: :data:`BACKEND_TINY`), whose resume is documented as
not bit for bit, each trial's process group is killed at ``t ~ U(0, T)`` and the run continued
with ``--resume`` when its ``status.yml`` names a checkpoint, else started again with
``--overwrite``.  Its final policy then plays :data:`FINAL_EVAL_SEEDS` (20 episodes on the
selection range) and its mean end deviation is compared with the reference run's 95 %
Student-t interval (:func:`experiments.stats.mean_ci95`): ``identical`` (every episode's
deviation equal to the reference's, bit for bit), ``within interval`` or ``outside interval``.
After each kill it counts files that do not parse (YAML, JSON, torch, pickle) and a checkpoint
that ``status.yml`` names but whose folder does not hash to its record; after the resume,
anything of these left, temporaries included.  In these and ``study`` the kill moment is
``u W`` with ``u ~ U(0, 1)`` (seeded) and ``W`` the wall time of the latest run that was not
killed (the reference's at first): on a machine whose load changes, ``W`` follows the runs' own
length (a reference run under a load spike once put 14 of 15 moments after their runs' end).
``study`` and these kill the command's whole
process group (the command in a session of its own), as a preempted job or a dead machine loses
every process; ``train`` and the ``swarm-eval`` commands kill the command's own process.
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
BACKEND_TINY = {
    "benchmarl": ["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--n-envs", "4", "--set",
                  "max_cycles=20", "--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp",
                  "experiment.on_policy_minibatch_size=40", "--hp", "experiment.on_policy_n_minibatch_iters=1", "--hp",
                  "experiment.evaluation=false", "--hp", "eval.freq_timesteps=960", "--hp", "eval.episodes=1",
                  "--no-progress", "--no-tb", "--checkpoint-every", "0", "--checkpoint-rollouts", "1"],
    "rllib": ["--backend", "rllib", "--scenario", "one_node_4", "--n-envs", "2", "--set", "max_cycles=20", "--hp",
              "ppo.train_batch_size_per_learner=160", "--hp", "ppo.minibatch_size=80", "--hp", "ppo.num_epochs=1", "--hp",
              "eval.episodes=1", "--env-runners", "0", "--no-progress", "--no-tb", "--checkpoint-every", "0",
              "--checkpoint-rollouts", "1"],
}
"""The tiny runs of the backends that resume, but not bit for bit (module docstring): BenchMARL
MAPPO in batches of 80 frames x 4 robots = 320 robot-steps, an evaluation every 960; RLlib PPO in
iterations of 160 robot-steps sampled by the driver (no env-runner actors); a checkpoint after
every batch or iteration."""
DEFAULT_TIMESTEPS = {"sb3": 2048, "benchmarl": 3200, "rllib": 1600}
"""Robot-steps of each backend's run when ``--timesteps`` is not given (10 batches / iterations
for benchmarl and rllib)."""
FINAL_EVAL_SEEDS = range(2000, 2020)
"""Episodes on which the final policies of benchmarl and rllib runs are compared (model
selection range): 20 seeds, one end deviation each."""
LOADER_PREFIX = {"sb3": "ppo", "benchmarl": "benchmarl", "rllib": "rllib"}
SKIPPED = {"status.yml", "timing.yml", "tb", "command.txt"}
"""Per-process records: pids, resumes, wall times, the command line."""
MODEL_MEMBERS = ("policy.pth", "policy.optimizer.pth", "pytorch_variables.pth")


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


def train_command(out: Path, timesteps: int, *extra: str, backend: str = "sb3") -> list[str]:
    tiny = TINY if backend == "sb3" else BACKEND_TINY[backend]
    return [sys.executable, "-m", "training.train", *tiny, "--timesteps", str(timesteps), "--out", str(out), *extra]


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


def _read_yaml(path: Path) -> None:
    yaml.safe_load(path.read_text())


def _read_zip(path: Path) -> None:
    with zipfile.ZipFile(path) as archive:
        if archive.testzip() is not None:
            raise ValueError("bad member")


def _read_pickle(path: Path) -> None:
    with open(path, "rb") as handle:
        pickle.load(handle)


def _read_torch(path: Path) -> None:
    import torch

    torch.load(path, map_location="cpu", weights_only=False)


READERS = {".yml": _read_yaml, ".zip": _read_zip, ".pkl": _read_pickle, ".json": lambda path: json.loads(path.read_text()),
           ".pt": _read_torch}
"""How each kind of output file is parsed to tell whether a kill left it damaged."""


def damaged_files(folder: Path, suffixes: tuple[str, ...] = (".yml", ".zip", ".pkl")) -> list[str]:
    """Files with one of ``suffixes`` that do not parse (:data:`READERS`), and temporaries
    (``.NAME.<random>.tmp...``) left in the folder."""
    bad = []
    for path in sorted(folder.rglob("*")):
        name = path.relative_to(folder).as_posix()
        if ".tmp" in path.name:
            bad.append(f"{name} (temporary)")
            continue
        if path.is_dir() or name.startswith("tb") or path.suffix not in suffixes:
            continue
        try:
            READERS[path.suffix](path)
        except Exception as exc:  # noqa: BLE001 - any failure to parse is what we count
            bad.append(f"{name} ({type(exc).__name__})")
    return bad


def kill_after(command: list[str], seconds: float, log: Path, cwd: Path | None = None, group: bool = False) -> bool:
    """Start ``command``, SIGKILL it after ``seconds``; False if it ended by itself first.  With
    ``group``, the command runs in a session of its own and the kill goes to every process in it
    (its ``swarm-train`` children, Ray's local processes), as when a job is preempted or its
    machine dies; otherwise to the command's process alone."""
    with open(log, "a") as handle:
        process = subprocess.Popen(command, env=_env(), stdout=handle, stderr=subprocess.STDOUT, cwd=cwd,
                                   start_new_session=group)
    try:
        process.wait(timeout=seconds)
        return False
    except subprocess.TimeoutExpired:
        if group:
            os.killpg(process.pid, signal.SIGKILL)
        else:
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


# -- benchmarl and rllib: resumed, not bit for bit -----------------------------------------------

def final_deviations(out: Path, backend: str) -> list[float]:
    """The end deviation (m) of the run's final policy on each of :data:`FINAL_EVAL_SEEDS`, on the
    run's own config (deterministic actions)."""
    from experiments.policies import run_episodes
    from swarm_env.metrics import EPISODE_METRICS
    from training.run_folder import RunFolder

    results = run_episodes(RunFolder.read(out).config(), f"{LOADER_PREFIX[backend]}:{out}", list(FINAL_EVAL_SEEDS))
    return [float(EPISODE_METRICS["deviation_m"].value(r.summary)) for r in results]


def backend_damage(folder: Path) -> list[str]:
    """Files of a benchmarl or rllib run folder that do not parse (YAML, JSON, torch, pickle), a
    checkpoint that ``status.yml`` names whose folder does not hash to its record (the one thing
    ``--resume`` trusts), and temporaries (``(temporary)``)."""
    from training.run_folder import sha256_of

    bad = damaged_files(folder, (".yml", ".json", ".pt", ".pkl"))
    try:
        checkpoint = (yaml.safe_load((folder / "status.yml").read_text()) or {}).get("checkpoint")
    except (OSError, yaml.YAMLError):
        checkpoint = None  # a status.yml that does not parse is counted above
    if checkpoint and sha256_of(folder / checkpoint["path"]) != checkpoint["sha256"]:
        bad.append(f"{checkpoint['path']} (differs from the sha256 status.yml records)")
    return bad


RAY_START_TIMEOUT = "The current node timed out during startup"
"""Ray's error when its local node does not start within its fixed 30 s (a loaded machine)."""


def run_starting_ray(command: list[str], log: Path, row: dict[str, object]) -> int:
    """:func:`run`, run again (up to 3 times, counted in ``row["ray start retries"]``) when it
    failed because Ray's local node did not start in time: nothing was trained then."""
    for _ in range(3):
        before = log.stat().st_size if log.exists() else 0
        code = run(command, log)
        with open(log, "rb") as handle:
            handle.seek(before)
            if code == 0 or RAY_START_TIMEOUT.encode() not in handle.read():
                return code
        row["ray start retries"] = int(row.get("ray start retries", 0)) + 1
    return code


def recorded_checkpoint(folder: Path) -> bool:
    """Whether the run folder's ``status.yml`` names a periodic checkpoint (what ``--resume`` needs)."""
    try:
        return bool((yaml.safe_load((folder / "status.yml").read_text()) or {}).get("checkpoint"))
    except (OSError, yaml.YAMLError, AttributeError):
        return False


def crash_backend(backend: str, kills: int, seed: int, timesteps: int, work: Path) -> dict[str, object]:
    """Trials of a benchmarl or rllib run killed at ``U(0, T)`` (its process group) and resumed;
    their final policies compared with the reference's on :data:`FINAL_EVAL_SEEDS`."""
    from experiments.stats import mean_ci95

    work = work / backend
    work.mkdir(parents=True, exist_ok=True)
    reference = work / "reference"
    shutil.rmtree(reference, ignore_errors=True)
    start = time.monotonic()
    log = work / "reference.log"
    log.unlink(missing_ok=True)
    assert run_starting_ray(train_command(reference, timesteps, backend=backend), log, {}) == 0, log.read_text()
    wall = time.monotonic() - start
    expected = final_deviations(reference, backend)
    mean, low, high = mean_ci95(expected)
    print(f"{backend} reference: {wall:.1f} s; final deviation {mean:.4f} m, 95 % interval [{low:.4f}, {high:.4f}] "
          f"over seeds {FINAL_EVAL_SEEDS.start}-{FINAL_EVAL_SEEDS.stop - 1}", flush=True)
    rng = np.random.Generator(np.random.PCG64(seed))
    window = wall  # the latest uninterrupted run's wall time (module docstring)
    row = {"trials": kills, "kills": 0, "resumes": 0, "restarts": 0, "identical": 0, "within interval": 0,
           "outside interval": 0, "damaged after kill": 0, "left after resume": 0, "wall_s": round(wall, 1),
           "ray start retries": 0, "reference deviation_m": f"{mean:.4f} [{low:.4f}, {high:.4f}]", "trial means": []}
    for trial in range(kills):
        out = work / f"trial_{trial}"
        shutil.rmtree(out, ignore_errors=True)
        log = work / f"trial_{trial}.log"
        log.unlink(missing_ok=True)
        code = 0
        started = time.monotonic()
        killed = kill_after(train_command(out, timesteps, backend=backend), float(rng.uniform(0.0, 1.0)) * window, log,
                            group=True)
        if not killed:
            window = time.monotonic() - started
        else:
            row["kills"] += 1
            damage = backend_damage(out) if out.is_dir() else []
            row["damaged after kill"] += sum(1 for d in damage if "(temporary)" not in d)
            if any("(temporary)" not in d for d in damage):
                print(f"{backend} trial {trial}: damaged after the kill: {damage}", flush=True)
            # killed before its first checkpoint, --resume would refuse (and cost a Ray or torch start to say
            # so): started again with --overwrite, as swarm-eval study train decides (continue_flag)
            if recorded_checkpoint(out):
                code = run_starting_ray(train_command(out, timesteps, "--resume", backend=backend), log, row)
                row["resumes"] += 1
            else:
                row["restarts"] += 1
                code = run_starting_ray(train_command(out, timesteps, "--overwrite", backend=backend), log, row)
        left = backend_damage(out)
        row["left after resume"] += len(left)
        if code != 0:
            row["outside interval"] += 1
            print(f"{backend} trial {trial}: exit {code}; left {left}", flush=True)
            continue
        got = final_deviations(out, backend)
        trial_mean = float(np.mean(got))
        row["trial means"].append(round(trial_mean, 4))
        if got == expected:
            row["identical"] += 1
        elif low <= trial_mean <= high:
            row["within interval"] += 1
        else:
            row["outside interval"] += 1
            print(f"{backend} trial {trial}: final deviation {trial_mean:.4f} m outside [{low:.4f}, {high:.4f}]", flush=True)
        if left:
            print(f"{backend} trial {trial}: left after the resume: {left}", flush=True)
        with open(work / "progress.jsonl", "a") as handle:  # the row so far, for a run stopped before its end
            handle.write(json.dumps({"trial": trial, **row, "trials": trial + 1}) + "\n")
    return row


# -- swarm-eval study train: rerun the same command ----------------------------------------------

def tiny_study(work: Path) -> Path:
    """The declared study cut down to one track (``one_node_4``, 40-step episodes), one method
    (SB3 PPO), two training seeds, 4,096 robot-steps each (two rollouts of 4 copies x 128 steps x
    4 robots), an evaluation every 2,048 on one selection seed."""
    from experiments.frontier import DEFAULT_STUDY

    data = yaml.safe_load(DEFAULT_STUDY.read_text())
    data["methods"] = {"ppo": {"backend": "sb3", "algo": "ppo"}}
    data["training"].update(seeds=[0, 1], robot_steps=4096, eval_every_robot_steps=2048)
    data["selection"]["seeds"] = {"first": 2000, "count": 1}
    data["test"]["scenarios"] = {"short": {"scenario": "one_node_4", "set": {"max_cycles": 40}}}
    data["tracks"] = {"only": {"train": {"scenario": "one_node_4", "set": {"max_cycles": 40}}, "test": ["short"]}}
    path = work / "study.yml"
    path.write_text(yaml.safe_dump(data))
    return path


def study_fingerprint(runs: Path) -> dict[str, str]:
    """:func:`fingerprint` of every run folder under ``runs`` (``TRACK/METHOD/seed_S``), keyed by its path."""
    return {f"{folder.relative_to(runs).as_posix()}/{name}": digest
            for folder in sorted(runs.glob("*/*/seed_*")) if folder.is_dir()
            for name, digest in fingerprint(folder).items()}


def study_damage(runs: Path) -> list[str]:
    """:func:`damaged_files` of every run folder under ``runs``, keyed by its path."""
    return [f"{folder.relative_to(runs).as_posix()}/{d}" for folder in sorted(runs.glob("*/*/seed_*")) if folder.is_dir()
            for d in damaged_files(folder)]


def crash_study(kills: int, seed: int, work: Path) -> dict[str, object]:
    """Trials of ``swarm-eval study train`` killed at ``U(0, T)`` (its process group: the study
    and the ``swarm-train`` it runs) and run again with the same command; every run folder
    compared with the uninterrupted study's as :func:`crash_train` compares one."""
    work = work / "study"
    work.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "experiments.evaluate", "study", "--study", str(tiny_study(work)), "train",
               "--runs", "runs"]
    reference = work / "reference"
    shutil.rmtree(reference, ignore_errors=True)
    reference.mkdir()
    start = time.monotonic()
    log = reference / "run.log"
    assert run(command, log, cwd=reference) == 0, log.read_text()
    wall = time.monotonic() - start
    expected = study_fingerprint(reference / "runs")
    rng = np.random.Generator(np.random.PCG64(seed))
    window = wall  # the latest uninterrupted run's wall time (module docstring)
    row = {"trials": kills, "kills": 0, "reruns": 0, "runs resumed": 0, "runs restarted": 0, "identical": 0, "differing": 0,
           "damaged after kill": 0, "left after rerun": 0, "wall_s": round(wall, 1)}
    for trial in range(kills):
        out = work / f"trial_{trial}"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir()
        log = out / "run.log"
        code = 0
        started = time.monotonic()
        killed = kill_after(command, float(rng.uniform(0.0, 1.0)) * window, log, cwd=out, group=True)
        if not killed:
            window = time.monotonic() - started
        else:
            row["kills"] += 1
            damage = study_damage(out / "runs")
            row["damaged after kill"] += sum(1 for d in damage if "(temporary)" not in d)
            if any("(temporary)" not in d for d in damage):
                print(f"study trial {trial}: damaged after the kill: {damage}", flush=True)
            code = run(command, log, cwd=out)
            row["reruns"] += 1
        # the rerun's "running: ..." lines (the killed run's found empty folders, so named no flag)
        lines = [line for line in log.read_text().splitlines() if line.startswith("running: ")]
        row["runs resumed"] += sum(1 for line in lines if line.endswith(" --resume"))
        row["runs restarted"] += sum(1 for line in lines if line.endswith(" --overwrite"))
        left = study_damage(out / "runs")
        row["left after rerun"] += len(left)
        same = code == 0 and study_fingerprint(out / "runs") == expected
        row["identical" if same else "differing"] += 1
        if not same or left:
            got = study_fingerprint(out / "runs") if code == 0 else {}
            print(f"study trial {trial}: exit {code}; differing: "
                  f"{sorted(k for k in {*expected, *got} if got.get(k) != expected.get(k))}; left {left}", flush=True)
        with open(work / "progress.jsonl", "a") as handle:
            handle.write(json.dumps({"trial": trial, **row, "trials": trial + 1}) + "\n")
    return row


# -- swarm-eval, mechanisms, frontier: rerun the same command -----------------------------------

MECHANISMS_GRID = (ROOT / "tests" / "data" / "tiny_mechanisms.yml").read_text()
"""The tiny grid of ``tests/test_mechanisms_cli.py``: 8 cells, 16 episodes of 15 steps."""
FRONTIER_STUDY = (ROOT / "tests" / "data" / "tiny_frontier.yml").read_text()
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


BACKEND_LABELS = {
    "benchmarl": "swarm-train benchmarl mappo one_node_4 (batches of 320 robot-steps)",
    "rllib": "swarm-train rllib ppo one_node_4 (iterations of 160 robot-steps)",
}
ROW_LABELS = {
    "study": "swarm-eval study train (1 method x 2 seeds x 4096 robot-steps, one_node_4)",
    "eval": "swarm-eval --json --csv --plots --gif (2 controllers x 2 episodes, one_node_4)",
    "mechanisms": "swarm-eval mechanisms --cache (8 cells x 2 seeds, one_node_4 1.5 s)",
    "frontier": "swarm-eval frontier --cache (2 settings x 3 episodes, one_node_4)",
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--command", action="append", choices=["train", *BACKEND_LABELS, *ROW_LABELS], default=None,
                        help="what to kill (repeatable; default train)")
    parser.add_argument("--kills", type=int, default=10, help="trials per command (each kills the run once, if it still runs)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill moments")
    parser.add_argument("--timesteps", type=int, default=None,
                        help="robot-steps of the swarm-train run (default: 2048 sb3, 3200 benchmarl, 1600 rllib)")
    parser.add_argument("--work", default="/tmp/crash_test", help="scratch folder")
    args = parser.parse_args()
    rows = {}
    for name in args.command or ["train"]:
        if name == "train":
            timesteps = args.timesteps or DEFAULT_TIMESTEPS["sb3"]
            rows[f"swarm-train sb3 one_node_4 {timesteps} steps"] = crash_train(args.kills, args.seed, timesteps,
                                                                             Path(args.work))
        elif name in BACKEND_LABELS:
            timesteps = args.timesteps or DEFAULT_TIMESTEPS[name]
            rows[f"{BACKEND_LABELS[name]}, {timesteps} steps"] = crash_backend(name, args.kills, args.seed, timesteps,
                                                                             Path(args.work))
        elif name == "study":
            rows[ROW_LABELS[name]] = crash_study(args.kills, args.seed, Path(args.work))
        else:
            rows[ROW_LABELS[name]] = crash_rerun(name, args.kills, args.seed, Path(args.work))
        label, row = list(rows.items())[-1]
        print(f"done: {label}: {row}", flush=True)
    for label, row in rows.items():  # one table per row shape (the backends not bit for bit have interval columns)
        print("| command | " + " | ".join(row) + " |")
        print("|---" * (len(row) + 1) + "|")
        print(f"| {label} | " + " | ".join(str(v) for v in row.values()) + " |")
    return 0 if all(row.get("differing", 0) == 0 and row.get("outside interval", 0) == 0 and row["damaged after kill"] == 0
                    and row.get("left after resume", 0) == 0 and row.get("left after rerun", 0) == 0
                    for row in rows.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
