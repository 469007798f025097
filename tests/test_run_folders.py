"""Nothing lost, nothing silent: run folders, resume, Ctrl-C, and the CLIs' checks of model files.

``swarm-train`` refuses a non-empty ``--out`` unless told to resume or overwrite, writes every
record atomically and hashes every model into ``status.yml``; Ctrl-C saves a checkpoint and exits
130 with one line; ``--resume`` continues it.  ``swarm-eval`` checks every model file, statistics
pickle and run folder before any episode runs, and refuses a folder whose files disagree.
"""

from __future__ import annotations

import os
import pickle
import shutil
import signal
import subprocess
import sys
import threading
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from training import run_folder  # noqa: E402
from training import train as train_cli  # noqa: E402
from training.run_folder import RunFolder, RunFolderError, check_model_belongs  # noqa: E402

BIN = Path(sys.executable).parent
TINY = ["--scenario", "one_node_4", "--n-envs", "2", "--set", "max_cycles=40", "--hp", "ppo.n_steps=32",
        "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=1", "--hp", "eval.freq_timesteps=256",
        "--hp", "eval.episodes=1", "--no-progress", "--no-tb"]


def _train(out: Path, *extra: str, timesteps: int = 512) -> None:
    train_cli.main([*TINY, "--timesteps", str(timesteps), "--out", str(out), *extra])


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("folders") / "done"
    _train(out)
    return out


def test_a_finished_run_hashes_every_model_it_saved(finished):
    status = yaml.safe_load((finished / "status.yml").read_text())
    assert status["state"] == "complete" and status["timesteps"] == 512
    assert set(status["files"]) == {"model.zip", "vecnormalize.pkl", "best_model.zip", "best_vecnormalize.pkl"}
    for name, digest in status["files"].items():
        assert run_folder.sha256_of(finished / name) == digest
        check_model_belongs(finished / name)
    assert not [p for p in finished.iterdir() if p.name.startswith(".")]  # no temporary left behind


def test_a_second_run_into_a_full_folder_is_refused_and_changes_nothing(finished, capsys):
    before = {p.name: p.stat().st_mtime_ns for p in finished.iterdir()}
    with pytest.raises(SystemExit) as info:
        _train(finished)
    assert info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "is not empty" in err and "--resume" in err and "--overwrite" in err
    assert {p.name: p.stat().st_mtime_ns for p in finished.iterdir()} == before


def test_overwrite_replaces_a_run_but_never_foreign_files(tmp_path):
    out = tmp_path / "run"
    _train(out, timesteps=256)
    old_id = yaml.safe_load((out / "status.yml").read_text())["run_id"]
    _train(out, "--overwrite", timesteps=256)
    assert yaml.safe_load((out / "status.yml").read_text())["run_id"] != old_id
    (out / "notes.txt").write_text("mine")
    with pytest.raises(RunFolderError, match="notes.txt"):
        RunFolder(out, overwrite=True)
    assert (out / "notes.txt").read_text() == "mine" and (out / "model.zip").exists()


def test_resume_continues_the_step_count_the_optimizer_and_the_statistics(tmp_path):
    from stable_baselines3 import PPO

    out = tmp_path / "run"
    _train(out, timesteps=256)
    saved = PPO.load(out / "model.zip", device="cpu")
    with open(out / "vecnormalize.pkl", "rb") as handle:
        stats = pickle.load(handle)
    adam_steps = {k: v["step"] for k, v in saved.policy.optimizer.state_dict()["state"].items()}
    train_cli.main(["--resume", "--out", str(out), "--timesteps", "512", "--no-progress", "--no-tb"])
    resumed = PPO.load(out / "model.zip", device="cpu")
    status = yaml.safe_load((out / "status.yml").read_text())
    assert saved.num_timesteps == 256 and resumed.num_timesteps == status["timesteps"] == 512
    assert [r["at_timesteps"] for r in status["resumes"]] == [256] and status["state"] == "complete"
    # Adam's step counters went on from the checkpoint's, not from zero
    after = resumed.policy.optimizer.state_dict()["state"]
    assert all(after[k]["step"] > v for k, v in adam_steps.items())
    with open(out / "vecnormalize.pkl", "rb") as handle:
        resumed_stats = pickle.load(handle)
    assert resumed_stats.obs_rms.count > stats.obs_rms.count  # the statistics went on too
    history = yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"]
    assert [row["timesteps"] for row in history][:1] == [256] and history[-1]["timesteps"] == 512


def test_resume_works_from_another_working_directory_for_new_and_old_records(tmp_path, monkeypatch):
    from training.hyperparameters import HYPERPARAMS_FILE

    monkeypatch.chdir(tmp_path)
    _train(Path("run"), timesteps=256)  # --out relative to the directory of the first run
    out = tmp_path / "run"
    args = yaml.safe_load((out / "args.yml").read_text())
    assert args["out"] == str(out.resolve()) and args["hyperparams"] == str(HYPERPARAMS_FILE.resolve())
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    train_cli.main(["--resume", "--out", str(out), "--timesteps", "512", "--no-progress", "--no-tb"])
    # a run folder written before paths were recorded absolute: the packaged table relative to the
    # repository root, which is not the working directory here
    (out / "args.yml").write_text(yaml.safe_dump({**args, "hyperparams": "training/hyperparams/ppo.yml"}))
    with pytest.raises(SystemExit):  # an args.yml edited after the run wrote it is refused ...
        train_cli.main(["--resume", "--out", str(out), "--timesteps", "768", "--no-progress", "--no-tb"])
    status = yaml.safe_load((out / "status.yml").read_text())
    del status["records"]  # ... unless the folder predates the records' hashes, as an old one does
    (out / "status.yml").write_text(yaml.safe_dump(status))
    train_cli.main(["--resume", "--out", str(out), "--timesteps", "768", "--no-progress", "--no-tb"])
    status = yaml.safe_load((out / "status.yml").read_text())
    assert status["timesteps"] == 768 and [r["at_timesteps"] for r in status["resumes"]] == [256, 512]


def test_recorded_paths_are_absolute_and_old_relative_ones_resolve_as_before(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.yml").write_text("default: {}\n")
    assert run_folder.recorded_path("mine.yml") == str(tmp_path.resolve() / "mine.yml")
    assert run_folder.recorded_path(None) is None
    package = tmp_path / "package"
    (package / "sub").mkdir(parents=True)
    (package / "sub" / "mine.yml").write_text("")
    (package / "sub" / "other.yml").write_text("")
    # relative: the current directory first (as records were always read), then the fallbacks
    assert run_folder.stored_path("mine.yml", package / "sub") == "mine.yml"
    assert run_folder.stored_path("sub/other.yml", tmp_path / "nowhere", package) == str(package / "sub" / "other.yml")
    assert run_folder.stored_path("missing.yml", package) == "missing.yml"  # the error will name it as recorded
    assert run_folder.stored_path("/abs/missing.yml", package) == "/abs/missing.yml"


def test_resume_refuses_other_arguments_and_runs_that_left_no_checkpoint(tmp_path, capsys):
    out = tmp_path / "run"
    _train(out, timesteps=256)
    with pytest.raises(SystemExit) as info:
        train_cli.main(["--resume", "--out", str(out), "--seed", "7", "--timesteps", "512"])
    assert info.value.code == 2 and "--seed 7 differs from the run's 0" in capsys.readouterr().err
    status = yaml.safe_load((out / "status.yml").read_text())
    status["state"] = "training"  # as a run killed before it could save leaves it
    (out / "status.yml").write_text(yaml.safe_dump(status))
    with pytest.raises(RunFolderError, match="nothing to resume from"):
        RunFolder(out, resume=True)


def _eval(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(BIN / "swarm-eval"), *args], capture_output=True, text=True, timeout=240)


@pytest.mark.parametrize("damage", ["truncated", "empty", "stats", "left-over"])
def test_swarm_eval_checks_model_files_before_any_episode(finished, tmp_path, damage):
    folder = tmp_path / "damaged"
    shutil.copytree(finished, folder)
    model = folder / "model.zip"
    if damage == "truncated":
        model.write_bytes(model.read_bytes()[:2000])
    elif damage == "empty":
        model.write_bytes(b"")
    elif damage == "stats":
        (folder / "vecnormalize.pkl").write_bytes(b"\x80\x04broken")
    else:  # a second run rewrote the records: the old model.zip is not the recorded run's
        status = yaml.safe_load((folder / "status.yml").read_text())
        status["files"].pop("model.zip")
        (folder / "status.yml").write_text(yaml.safe_dump(status))
    out = tmp_path / "eval.json"
    out.write_text("{}")  # an older result
    result = _eval("--policy", "zero", "--policy", f"ppo:{model}", "--scenario", "one_node_4", "--episodes", "1",
                   "--set", "max_cycles=20", "--json", str(out), "--no-progress")
    assert result.returncode == 2
    last = result.stderr.strip().splitlines()[-1]
    assert str(folder) in last and "Traceback" not in result.stderr
    assert out.read_text() == "{}"  # checked before anything ran or was cleared
    if damage == "stats":
        assert "vecnormalize.pkl" in last
    if damage == "left-over":
        assert "earlier run" in last


def _interrupt_after(command: list[str], ready: callable, timeout_s: float = 120.0) -> subprocess.CompletedProcess:
    """Run ``command`` in its own process group; once ``ready()`` holds, send Ctrl-C to the group.

    The command gets Ctrl-C's default action even where this suite runs with SIGINT ignored (a
    background job of a non-interactive shell inherits it ignored, and Python keeps it so): there
    the commands would otherwise run to the end and exit with 0."""
    # PYTHONFAULTHANDLER: a command that does not exit is killed with SIGABRT, on which every
    # Python process of its group prints each thread's stack (so a hang names where it waits, and
    # leaves no process behind to fail a later test).
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True, env={**os.environ, "PYTHONFAULTHANDLER": "1"},
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    started = time.time()
    while not ready() and time.time() < started + timeout_s and process.poll() is None:
        time.sleep(0.2)
    became_ready_s = time.time() - started if ready() else None
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGINT)
    try:
        out, err = process.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGABRT)
        out, err = process.communicate()
        pytest.fail(f"{Path(command[0]).name} still ran {timeout_s:.0f} s after Ctrl-C (ready after "
                    f"{became_ready_s} s); the stacks of its processes:\n{err[-12000:]}")
    return subprocess.CompletedProcess(command, process.returncode, out, err)


def test_ctrl_c_during_training_saves_a_checkpoint_and_exits_130(tmp_path):
    out = tmp_path / "run"
    command = [str(BIN / "swarm-train"), *TINY, "--timesteps", "100000", "--out", str(out), "--workers", "1"]
    result = _interrupt_after(command, lambda: (out / "best_model.zip").exists())
    assert result.returncode == 130, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "interrupted at" in lines[0] and "--resume" in lines[0]
    status = yaml.safe_load((out / "status.yml").read_text())
    assert status["state"] == "interrupted" and 0 < status["timesteps"] < 100000
    check_model_belongs(out / "model.zip")
    check_model_belongs(out / "vecnormalize.pkl")
    with zipfile.ZipFile(out / "model.zip") as archive:
        assert "policy.pth" in archive.namelist()


def test_ctrl_c_during_evaluation_exits_130_without_stale_outputs(tmp_path):
    out = tmp_path / "eval.json"
    out.write_text('{"old": true}')
    command = [str(BIN / "swarm-eval"), "--policy", "potential-field", "--scenario", "dense_20", "--episodes", "40",
               "--workers", "2", "--json", str(out)]
    result = _interrupt_after(command, lambda: not out.exists(), timeout_s=60)  # cleared: the run has started
    assert result.returncode == 130
    assert result.stderr.strip().splitlines()[-1] == "swarm-eval: interrupted; outputs not written"
    assert "Traceback" not in result.stderr
    assert not out.exists()  # the older result is gone, and no partial one was written
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_a_ctrl_c_while_workers_start_is_raised_once_they_have_started():
    # The kernel may hand a process's SIGINT to any thread that does not block it; Python then
    # raises KeyboardInterrupt in the main thread even though the main thread blocks SIGINT.
    # Inside the block that starts the workers it must be held back (raised mid-spawn, it left a
    # child on an empty pipe), and raised when the block ends.
    from swarm_env.files import interrupts_deferred

    sent, handled = threading.Event(), threading.Event()

    def other_thread():  # started before the block, so SIGINT is not blocked in it
        sent.wait(10)
        signal.raise_signal(signal.SIGINT)  # delivered to this thread
        handled.set()

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)  # also where the suite ignores it
    try:
        thread = threading.Thread(target=other_thread)
        thread.start()
        finished_block = False
        with pytest.raises(KeyboardInterrupt):
            with interrupts_deferred():
                sent.set()
                assert handled.wait(10)
                sum(range(100_000))  # bytecode boundaries, where a pending interrupt is raised
                finished_block = True
        thread.join()
        assert finished_block
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, previous)


def _children(pid: int) -> list[int]:
    """The child processes of ``pid`` (from /proc)."""
    children = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text().split()
        children += [int(c) for c in text]
    return children


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    status = Path(f"/proc/{pid}/status")
    return status.exists() and "zombie" not in status.read_text()


def test_sigterm_stops_the_workers_and_exits_143(tmp_path):
    # SIGTERM to the parent alone (kill, a batch scheduler): its worker processes used to be
    # left running, orphaned, until their jobs ended
    out = tmp_path / "eval.json"
    out.write_text('{"old": true}')
    command = [str(BIN / "swarm-eval"), "--policy", "potential-field", "--scenario", "dense_20", "--episodes", "40",
               "--workers", "2", "--json", str(out)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    deadline = time.time() + 60
    workers: list[int] = []
    while time.time() < deadline and process.poll() is None and len(workers) < 2:
        time.sleep(0.2)
        workers = [pid for pid in _children(process.pid)
                   if "spawn_main" in Path(f"/proc/{pid}/cmdline").read_text(errors="replace")]
    assert len(workers) == 2, "the workers did not start"
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 143
    assert err.strip().splitlines()[-1] == "swarm-eval: terminated; outputs not written"
    assert "Traceback" not in err and not out.exists()
    time.sleep(0.5)
    assert not [pid for pid in workers if _alive(pid)]


def test_a_failing_figure_leaves_no_partial_set(tmp_path, monkeypatch):
    import swarm_env
    from experiments import plots
    from experiments.policies import run_episodes

    results = {"zero": run_episodes(swarm_env.make_config("one_node_4", max_cycles=10), "zero", [0])}
    monkeypatch.setattr(plots, "commands_plot", lambda *a: (_ for _ in ()).throw(RuntimeError("drawing failed")))
    with pytest.raises(RuntimeError, match="drawing failed"):
        plots.make_all(results, tmp_path / "figures")
    assert list((tmp_path / "figures").iterdir()) == []


def test_a_failing_animation_leaves_no_file(tmp_path, monkeypatch):
    import imageio.v3 as iio

    from swarm_env.render import save_animation

    frames = [np.zeros((16, 16, 3), np.uint8)] * 3

    def broken(path, *args, **kwargs):
        Path(path).write_bytes(b"GIF8")  # half a file, then the writer fails
        raise KeyboardInterrupt

    monkeypatch.setattr(iio, "imwrite", broken)
    with pytest.raises(KeyboardInterrupt):
        save_animation(frames, tmp_path / "episode.gif", fps=10)
    assert list(tmp_path.iterdir()) == []
