"""Crash consistency: a ``swarm-train`` killed with SIGKILL resumes from its last periodic
checkpoint, and what a kill leaves behind (temporaries, a half-recorded checkpoint) is never
trusted or left over."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from training import run_folder  # noqa: E402
from training.run_folder import RunFolder, RunFolderError  # noqa: E402

BIN = Path(sys.executable).parent
ROOT = Path(__file__).resolve().parents[1]
TINY = ["--scenario", "one_node_4", "--n-envs", "2", "--set", "max_cycles=40", "--hp", "ppo.n_steps=32",
        "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=1", "--hp", "eval.freq_timesteps=100000",
        "--hp", "eval.episodes=1", "--no-progress", "--no-tb"]


def _train_process(out: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    with open(out.parent / f"{out.name}.log", "a") as log:  # files, not pipes: a killed child leaves none open
        return subprocess.Popen([sys.executable, "-m", "training.train", *TINY, "--out", str(out), *extra],
                                env=env, stdout=log, stderr=subprocess.STDOUT)


def _wait_for(predicate, process: subprocess.Popen, timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not predicate():
        assert process.poll() is None, "the run ended early"
        assert time.monotonic() < deadline, "timed out waiting for the run"
        time.sleep(0.05)


def test_a_sigkilled_run_resumes_from_its_last_periodic_checkpoint(tmp_path):
    out = tmp_path / "run"
    process = _train_process(out, "--timesteps", "200000", "--checkpoint-rollouts", "1")

    def second_checkpoint() -> bool:  # the one at the start, then one after the first rollout
        try:
            checkpoint = yaml.safe_load((out / "status.yml").read_text()).get("checkpoint") or {}
        except (OSError, yaml.YAMLError):
            return False
        return checkpoint.get("timesteps", 0) > 0

    _wait_for(second_checkpoint, process)
    process.send_signal(signal.SIGKILL)
    process.wait()
    status = yaml.safe_load((out / "status.yml").read_text())
    assert status["state"] == "training" and status["timesteps"] == status["checkpoint"]["timesteps"] > 0
    # a temporary a kill could leave mid-write: removed on resume, and --overwrite counts it as the run's
    (out / ".model.zip.abc123.tmp.zip").write_bytes(b"half")
    folder = RunFolder(out, resume=True)
    assert folder.resume_from == out / status["checkpoint"]["path"]
    assert folder.removed_temporaries == [".model.zip.abc123.tmp.zip"]
    reached = status["timesteps"]
    resumed = _train_process(out, "--resume", "--timesteps", str(reached + 128))
    assert resumed.wait(timeout=240) == 0, (tmp_path / "run.log").read_text()
    final = yaml.safe_load((out / "status.yml").read_text())
    assert final["state"] == "complete" and final["timesteps"] >= reached + 128 and "checkpoint" not in final
    assert [r["at_timesteps"] for r in final["resumes"]] == [reached]
    assert not (out / run_folder.PERIODIC_DIR).exists()  # the final model.zip replaced the checkpoints
    assert not [p.name for p in out.iterdir() if ".tmp" in p.name]


def test_resume_refuses_a_live_run_and_a_checkpoint_that_does_not_match(tmp_path):
    out = tmp_path / "run"
    process = _train_process(out, "--timesteps", "200000")
    _wait_for(lambda: (out / run_folder.PERIODIC_DIR).is_dir() and any((out / run_folder.PERIODIC_DIR).iterdir())
              and "checkpoint" in (yaml.safe_load((out / "status.yml").read_text()) or {}), process)
    try:
        with pytest.raises(RunFolderError, match="still training"):
            RunFolder(out, resume=True)
    finally:
        process.send_signal(signal.SIGKILL)
        process.wait()
    status = yaml.safe_load((out / "status.yml").read_text())
    model = out / status["checkpoint"]["path"] / "model.zip"
    model.write_bytes(model.read_bytes()[:100])  # truncated after the run recorded it
    with pytest.raises(RunFolderError, match="differs from what the run recorded"):
        RunFolder(out, resume=True)


def test_a_new_run_refuses_a_folder_with_foreign_dotfiles_but_not_run_temporaries(tmp_path):
    assert run_folder.is_run_temporary(".model.zip.x1y2.tmp.zip")
    assert run_folder.is_run_temporary(".000000000512.k3.tmp") is False  # only inside checkpoints/
    assert not run_folder.is_run_temporary(".bashrc") and not run_folder.is_run_temporary(".notes.tmp")
    out = tmp_path / "run"
    out.mkdir()
    (out / "status.yml").write_text("state: training\n")
    (out / ".status.yml.q.tmp.yml").write_text("half")
    RunFolder(out, overwrite=True)
    assert sorted(p.name for p in out.iterdir()) == ["status.yml"]


def test_overwrite_refuses_a_run_whose_process_is_alive_and_takes_one_whose_process_died(tmp_path):
    import socket

    out = tmp_path / "run"
    out.mkdir()
    alive = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        (out / "status.yml").write_text(yaml.safe_dump({"state": "training", "pid": alive.pid,
                                                        "host": socket.gethostname()}))
        with pytest.raises(RunFolderError, match=f"still training \\(process {alive.pid}"):
            RunFolder(out, overwrite=True)
        assert (out / "status.yml").exists()  # refused before anything was removed
    finally:
        alive.kill()
        alive.wait()
    RunFolder(out, overwrite=True)  # the process is gone: the folder is the run's to replace
    assert yaml.safe_load((out / "status.yml").read_text())["pid"] == os.getpid()


def _weights(folder: Path) -> bytes:
    import zipfile

    with zipfile.ZipFile(folder / "model.zip") as archive:
        return archive.read("policy.pth") + archive.read("policy.optimizer.pth")


def test_a_killed_and_resumed_run_ends_with_the_uninterrupted_runs_weights_bit_for_bit(tmp_path):
    from training import train as train_cli

    steps = ["--timesteps", "1024", "--checkpoint-rollouts", "1", "--hp", "eval.freq_timesteps=256"]
    killed = tmp_path / "killed"
    process = _train_process(killed, *steps)

    def past_first_rollouts() -> bool:
        try:
            return (yaml.safe_load((killed / "status.yml").read_text()).get("checkpoint") or {}).get("timesteps", 0) >= 256
        except (OSError, yaml.YAMLError, AttributeError):
            return False

    _wait_for(past_first_rollouts, process)
    process.send_signal(signal.SIGKILL)
    process.wait()
    assert process.returncode == -signal.SIGKILL
    at = yaml.safe_load((killed / "status.yml").read_text())["timesteps"]
    assert _train_process(killed, *steps, "--resume").wait(timeout=240) == 0, (tmp_path / "killed.log").read_text()
    whole = tmp_path / "whole"
    train_cli.main([*TINY, *steps, "--out", str(whole)])
    status = yaml.safe_load((killed / "status.yml").read_text())
    assert status["resumes"][0]["exact"] and status["resumes"][0]["at_timesteps"] == at < 1024
    assert _weights(killed) == _weights(whole)
    assert (killed / "evaluations.yml").read_bytes() == (whole / "evaluations.yml").read_bytes()


@pytest.fixture
def small_tmpfs(tmp_path):
    """A 64 KiB tmpfs (root only: as root, chmod does not stop writes), unmounted after the test."""
    mount = tmp_path / "small"
    mount.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)],
                                           capture_output=True).returncode != 0:
        pytest.skip("cannot mount a small tmpfs here (needs root and mount permission)")
    try:
        yield mount
    finally:
        subprocess.run(["umount", str(mount)], check=False)


def _temporaries(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if ".tmp" in p.name)


def test_a_full_disk_stops_swarm_train_with_one_line_and_no_half_written_files(small_tmpfs, capsys):
    from training import train as train_cli

    out = small_tmpfs / "run"
    with pytest.raises(SystemExit) as info:  # the first checkpoint (model + env state) does not fit in 64 KiB
        train_cli.main([*TINY, "--timesteps", "256", "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert info.value.code == 2 and len(err) == 1 and "no space left on the device" in err[0], err
    assert yaml.safe_load((out / "status.yml").read_text())["state"] == "training"  # parses: written whole
    assert _temporaries(small_tmpfs) == []


def test_a_full_or_read_only_disk_stops_swarm_eval_with_one_line_and_keeps_earlier_outputs(small_tmpfs, capsys):
    from experiments import evaluate

    earlier = small_tmpfs / "earlier.csv"
    earlier.write_text("kept\n")
    (small_tmpfs / "filler").write_bytes(b"\0" * (60 * 1024))  # leaves less than a JSON report's size
    command = ["--policy", "potential-field", "--scenario", "one_node_4", "--episodes", "1", "--set", "max_cycles=5",
               "--no-progress", "--json", str(small_tmpfs / "report.json")]
    assert evaluate.main(command) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no space left on the device" in err[0], err
    assert earlier.read_text() == "kept\n" and not (small_tmpfs / "report.json").exists()
    assert _temporaries(small_tmpfs) == []
    (small_tmpfs / "filler").unlink()
    subprocess.run(["mount", "-o", "remount,ro", str(small_tmpfs)], check=True)
    with pytest.raises(SystemExit) as info:  # refused before any episode runs
        evaluate.main(command)
    assert info.value.code == 2 and "read-only file system" in capsys.readouterr().err.lower()
    assert earlier.read_text() == "kept\n"


def test_swarm_eval_removes_what_a_sigkilled_earlier_run_left_mid_write(tmp_path):
    from experiments import evaluate

    report = tmp_path / "report.json"
    stale = [tmp_path / ".report.json.k9x.tmp.json", tmp_path / "figs" / ".deviation.png.a1.tmp.png"]
    stale[1].parent.mkdir()
    for path in stale:
        path.write_text("half")
    foreign = tmp_path / ".notes.tmp.json"
    foreign.write_text("mine")
    assert evaluate.main(["--policy", "potential-field", "--scenario", "one_node_4", "--episodes", "1", "--set",
                          "max_cycles=5", "--no-progress", "--json", str(report), "--plots", str(tmp_path / "figs")]) == 0
    assert not any(path.exists() for path in stale) and foreign.read_text() == "mine"
    assert "policies" in __import__("json").loads(report.read_text())
