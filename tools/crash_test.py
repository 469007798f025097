"""Crash harness: kill a command with SIGKILL at random moments, resume it, compare its outputs.

Usage::

    python tools/crash_test.py --kills 20 --seed 0 [--timesteps 2048] [--work /tmp/crash]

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


def run(command: list[str], log: Path) -> int:
    with open(log, "a") as handle:
        return subprocess.call(command, env=_env(), stdout=handle, stderr=subprocess.STDOUT)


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


def kill_after(command: list[str], seconds: float, log: Path) -> bool:
    """Start ``command``, SIGKILL it after ``seconds``; False if it ended by itself first."""
    with open(log, "a") as handle:
        process = subprocess.Popen(command, env=_env(), stdout=handle, stderr=subprocess.STDOUT)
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kills", type=int, default=10, help="trials (each kills the run once, if it still runs)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill moments")
    parser.add_argument("--timesteps", type=int, default=2048, help="robot-steps of the swarm-train run")
    parser.add_argument("--work", default="/tmp/crash_test", help="scratch folder")
    args = parser.parse_args()
    row = crash_train(args.kills, args.seed, args.timesteps, Path(args.work))
    print("| command | " + " | ".join(row) + " |")
    print("|---" * (len(row) + 1) + "|")
    print(f"| swarm-train sb3 one_node_4 {args.timesteps} steps | " + " | ".join(str(v) for v in row.values()) + " |")
    return 0 if row["differing"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
