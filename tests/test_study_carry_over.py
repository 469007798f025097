"""``swarm-eval study run --carry-over``: a run longer than a session is interrupted when the
hours are up, its checkpoint carried over (committed) and resumed by the next invocation on any
machine (experiments/study/runner.py's module docstring).

The training process is a stand-in for ``swarm-train`` (a script that writes a run folder with a
checkpoint the way :class:`training.run_folder.RunFolder` does, then waits for Ctrl-C), so the
runner's part is pinned without training: the signal reaching the process group, what the
carried copy holds, that ``swarm-train --resume``'s own check accepts it on another host, and
the records of the finished run."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from experiments import study as study_mod
from helpers import git_repo
from experiments.study import DEFAULT_STUDY_V2, RUN_RECORD, load_study, run_folder
from experiments.study.runner import CARRY_RECORD, UNFINISHED, carry_run, restore_run, run_study
# A stand-in for ``python -m training.train ARGS``: with --resume it checks the folder as
# swarm-train does (RunFolder(resume=True)) and completes the run; else it starts one with a
# checkpoint at 64 robot-steps, writes ``started`` beside it and waits for SIGINT (then state
# ``interrupted``, exit 130, as swarm-train's Ctrl-C).
FAKE_TRAIN = r'''
import os, signal, socket, sys, time
from pathlib import Path
import yaml
from training.run_folder import RunFolder, sha256_of

args = sys.argv[1:]
out = Path(args[args.index("--out") + 1])
log = Path(os.environ["FAKE_LOG"])
with open(log, "a") as handle:
    handle.write(" ".join(args) + "\n")
if "--resume" in args:
    folder = RunFolder(out, resume=True)          # refuses a folder swarm-train could not resume
    status = folder.status
    status.update(state="complete", timesteps=512)
    status.pop("checkpoint", None)
    (out / "evaluations.yml").write_text("evaluations: []\n")
    (out / "status.yml").write_text(yaml.safe_dump(status))
    sys.exit(0)
out.mkdir(parents=True, exist_ok=True)
checkpoint = out / "checkpoints" / "000000000064"
checkpoint.mkdir(parents=True)
(checkpoint / "experiment.pt").write_bytes(b"weights")
(out / "tb").mkdir()
(out / "tb" / "events").write_text("log")
(out / ".status.yml.abc.tmp").write_text("half")  # what a kill during an atomic write leaves
status = {"state": "training", "run_id": "r", "timesteps": 64, "files": {}, "resumes": [],
          "pid": os.getpid(), "host": socket.gethostname(),
          "checkpoint": {"path": "checkpoints/000000000064", "timesteps": 64, "sha256": sha256_of(checkpoint)}}
(out / "status.yml").write_text(yaml.safe_dump(status))

def interrupted(signum, frame):
    status["state"] = "interrupted"
    (out / "status.yml").write_text(yaml.safe_dump(status))
    sys.exit(130)

signal.signal(signal.SIGINT, interrupted)
(out.parent / "started").write_text(str(os.getpid()))
while True:
    time.sleep(0.05)
'''


def _git(repo: Path, *args: str) -> str:
    return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True, text=True).stdout


def _fake_python(tmp_path: Path) -> Path:
    script = tmp_path / "fake_train.py"
    script.write_text(FAKE_TRAIN)
    python = tmp_path / "python"
    repo_root = Path(__file__).resolve().parents[1]
    # the runner calls PYTHON -m training.train ARGS: drop "-m training.train", run the stand-in
    python.write_text(f"#!/bin/sh\nshift 2\nPYTHONPATH={repo_root} exec {sys.executable} {script} \"$@\"\n")
    python.chmod(0o755)
    return python


def _tiny_study(tmp_path: Path) -> Path:
    data = yaml.safe_load(DEFAULT_STUDY_V2.read_text())
    data["methods"] = {"mappo": {"backend": "benchmarl", "algo": "mappo"}}
    data["training"].update(robot_steps=512, seeds=[0], eval_every_robot_steps=256)
    data["training"]["stop_rule"]["min_timesteps"] = {"from_scratch": 256, "warm_start": 128}
    del data["ablation"]
    data["selection"]["seeds"] = {"first": 2000, "count": 1}
    data["tracks"] = {"only": {"train": {"scenario": "one_node_4", "set": {"max_cycles": 40}}, "test": ["dense_20"]}}
    path = tmp_path / "study_tiny.yml"
    path.write_text(yaml.safe_dump(data))
    return path


def _setting(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, object, Path, Path, Path]:
    """A git repository, the tiny study, its study folder in the repository, the stand-in's
    interpreter and the log of its calls."""
    repo = git_repo(tmp_path / "repo")
    log = tmp_path / "calls.log"
    monkeypatch.setenv("FAKE_LOG", str(log))
    return repo, load_study(_tiny_study(tmp_path)), repo / "runs" / "tiny", _fake_python(tmp_path), log


def test_a_run_cut_by_the_hours_is_carried_over_committed_and_resumed_on_another_machine(tmp_path, capsys,
                                                                                       monkeypatch):
    repo, study, runs, python, log = _setting(tmp_path, monkeypatch)
    carried, target = (run_folder(root, study.track("only"), study.method("mappo"), 0) for root in (runs / UNFINISHED, runs))

    # the session has 8 s (the stand-in is up in about 1): the run is still training then, so it is
    # interrupted and carried over
    began = time.monotonic()
    assert run_study(study, runs, commit=True, max_hours=8.0 / 3600, carry_over=True, python=str(python),
                     progress=False) == 0
    assert time.monotonic() - began < 60  # SIGINT stopped it: no wait for the SIGKILL grace
    out = capsys.readouterr().out
    assert "the time is up; only/mappo/seed_0 interrupted at 64 robot-steps" in out
    assert "carried over and committed" in out
    assert not (target / RUN_RECORD).exists()
    status = yaml.safe_load((carried / "status.yml").read_text())
    assert status["state"] == "interrupted" and "pid" not in status and "host" not in status
    assert status["checkpoint"]["timesteps"] == 64
    assert (carried / "checkpoints" / "000000000064" / "experiment.pt").read_bytes() == b"weights"
    assert not (carried / "tb").exists() and not (carried / ".status.yml.abc.tmp").exists()
    parts = yaml.safe_load((carried / CARRY_RECORD).read_text())["parts"]
    assert len(parts) == 1 and 7.0 <= parts[0]["wall_s"] < 60
    assert _git(repo, "log", "-1", "--format=%s").startswith(
        "study study_tiny run only/mappo/seed_0: carried over to the next session (at 64 robot-steps)")
    committed = set(_git(repo, "ls-tree", "-r", "--name-only", "HEAD").splitlines())
    rel = f"runs/tiny/{UNFINISHED}/only/mappo/seed_0"
    assert {f"{rel}/status.yml", f"{rel}/{CARRY_RECORD}", f"{rel}/checkpoints/000000000064/experiment.pt"} <= committed
    assert not any(".work" in name for name in committed)

    # a new machine: only what is committed survives (no work folder); a record of a process on
    # another host would count as alive, which is why the carried copy names none
    import shutil

    shutil.rmtree(runs / ".work")
    assert study_mod.main(["run", "--spec", str(study.path), "--runs", str(runs), "--commit", "--max-hours", "1",
                           "--carry-over", "--python", str(python), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "carried over from an earlier session" in out
    calls = log.read_text().splitlines()
    assert len(calls) == 2 and "--resume" not in calls[0] and "--resume" in calls[1]
    record = yaml.safe_load((target / RUN_RECORD).read_text())
    assert record["parts"] == 2 and record["carried_wall_s"] == parts[0]["wall_s"]
    assert record["wall_s"] >= record["carried_wall_s"] and record["timesteps"] == 512
    assert not (runs / UNFINISHED).exists()  # the carried copy and the folders it was in
    committed = set(_git(repo, "ls-tree", "-r", "--name-only", "HEAD").splitlines())
    assert f"runs/tiny/only/mappo/seed_0/{RUN_RECORD}" in committed
    assert not any(UNFINISHED in name for name in committed)  # the carried copy left git with its run
    assert _git(repo, "log", "-1", "--format=%s").startswith("study study_tiny run only/mappo/seed_0: finished")


def test_without_carry_over_max_hours_still_lets_the_run_finish(tmp_path, capsys, monkeypatch):
    """The old rule: --max-hours alone never interrupts a run it started."""
    study = load_study(_tiny_study(tmp_path))
    runs = tmp_path / "runs"
    fast = tmp_path / "python"
    fast.write_text("#!/bin/sh\nexit 7\n")  # ends at once; its exit status comes back
    fast.chmod(0o755)
    assert run_study(study, runs, max_hours=1.0, python=str(fast), progress=False) == 7
    assert not (runs / UNFINISHED).exists()


def test_carry_over_needs_max_hours(tmp_path, capsys):
    spec = _tiny_study(tmp_path)
    with pytest.raises(SystemExit):
        study_mod.main(["run", "--spec", str(spec), "--runs", str(tmp_path / "runs"), "--carry-over"])
    assert "--carry-over needs --max-hours" in capsys.readouterr().err
    with pytest.raises(ValueError, match="--carry-over needs --max-hours"):
        run_study(load_study(spec), tmp_path / "runs", carry_over=True)


def test_a_run_without_a_checkpoint_is_not_carried(tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    (work / "status.yml").write_text(yaml.safe_dump({"state": "training", "timesteps": 0}))
    with pytest.raises(ValueError, match="no checkpoint to resume from"):
        carry_run(work, tmp_path / "carried", 1.0)
    assert not (tmp_path / "carried").exists()


def test_restore_keeps_a_work_folder_that_holds_a_run(tmp_path):
    carried, work = tmp_path / "carried", tmp_path / "work"
    for folder, timesteps in ((carried, 64), (work, 128)):
        folder.mkdir()
        (folder / "status.yml").write_text(yaml.safe_dump({"state": "interrupted", "timesteps": timesteps}))
    assert not restore_run(carried, work)
    assert yaml.safe_load((work / "status.yml").read_text())["timesteps"] == 128
    (work / "status.yml").unlink()
    assert restore_run(carried, work)
    assert yaml.safe_load((work / "status.yml").read_text())["timesteps"] == 64


def test_commit_refuses_a_study_folder_git_ignores(tmp_path):
    repo = git_repo(tmp_path / "repo")
    (repo / ".gitignore").write_text("/runs/*\n")
    study = load_study(_tiny_study(tmp_path))
    with pytest.raises(ValueError, match=r"git ignores .*runs/tiny.*'!/runs/tiny/'"):
        run_study(study, repo / "runs" / "tiny", commit=True, python="/nonexistent", progress=False)
    assert not (repo / "runs" / "tiny" / ".work").exists()


def test_the_declared_study_folders_are_committable():
    """The folders the declared studies and searches name for their runs are not git-ignored
    (their --commit would fail at the first finished run)."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        pytest.skip("not a git checkout")
    folders = ["runs/study_v2", "runs/study_v2_ablation", "runs/hetero_v1", "runs/communication",
               "runs/tune_mappo", "runs/tune_ppo", "runs/tune_ippo"]
    for folder in folders:
        probe = subprocess.run(["git", "-C", str(root), "check-ignore", "-q", "--", f"{folder}/run.yml"])
        assert probe.returncode == 1, f"{folder} is git-ignored"


def test_a_training_run_is_snapshotted_and_committed_while_it_trains_and_a_lost_machine_resumes_from_it(
        tmp_path, capsys, monkeypatch):
    """--carry-over with --snapshot-every: the carried copy is taken (and committed) while the run
    trains, before the hours are up; a machine lost right after it (no carry at the end) costs
    nothing committed, and the next invocation resumes from the snapshot."""
    repo, study, runs, python, log = _setting(tmp_path, monkeypatch)
    carried, target = (run_folder(root, study.track("only"), study.method("mappo"), 0) for root in (runs / UNFINISHED, runs))

    assert run_study(study, runs, commit=True, max_hours=8.0 / 3600, carry_over=True, snapshot_every_s=3.0,
                     python=str(python), progress=False) == 0
    out = capsys.readouterr().out
    assert "snapshot of the training run (checkpoint at 64 robot-steps), committed" in out
    subjects = _git(repo, "log", "--format=%s").splitlines()
    snapshots = [s for s in subjects if s == "study study_tiny run only/mappo/seed_0: snapshot while training "
                                             "(checkpoint at 64 robot-steps)"]
    assert 1 <= len(snapshots) <= 2  # at 3 s and 6 s of an 8 s session
    assert subjects[0].startswith("study study_tiny run only/mappo/seed_0: carried over")  # the carry comes last
    # the first snapshot's commit holds a copy the next machine can resume: interrupted, no process named
    first = _git(repo, "log", "--format=%H", "--grep", "snapshot while training").split()[-1]
    rel = f"runs/tiny/{UNFINISHED}/only/mappo/seed_0"
    status = yaml.safe_load(_git(repo, "show", f"{first}:{rel}/status.yml"))
    assert status["state"] == "interrupted" and "pid" not in status and status["checkpoint"]["timesteps"] == 64
    parts = yaml.safe_load(_git(repo, "show", f"{first}:{rel}/{CARRY_RECORD}"))["parts"]
    assert len(parts) == 1 and 2.5 <= parts[0]["wall_s"] < 8.0  # the part so far, not the session's
    assert _git(repo, "show", f"{first}:{rel}/checkpoints/000000000064/experiment.pt") == "weights"

    # the machine is lost after that snapshot: the repository is rolled back to it, the work folder gone
    _git(repo, "reset", "--hard", first)
    import shutil

    shutil.rmtree(runs / ".work")
    assert run_study(study, runs, commit=True, max_hours=1.0, carry_over=True, python=str(python), progress=False) == 0
    assert "carried over from an earlier session" in capsys.readouterr().out
    assert "--resume" in log.read_text().splitlines()[-1]
    record = yaml.safe_load((target / RUN_RECORD).read_text())
    assert record["parts"] == 2 and record["carried_wall_s"] == parts[0]["wall_s"] and not carried.exists()


def test_a_snapshot_keeps_the_last_good_copy_when_the_folder_keeps_changing(tmp_path, monkeypatch):
    from experiments.study import runner

    work, target = tmp_path / "work", tmp_path / "carried"
    (work / "checkpoints" / "000000000064").mkdir(parents=True)
    (work / "checkpoints" / "000000000064" / "experiment.pt").write_bytes(b"weights")
    (work / "status.yml").write_text(yaml.safe_dump({"state": "training", "timesteps": 64, "pid": 1,
                                                     "checkpoint": {"path": "checkpoints/000000000064"}}))
    snapshot = runner.snapshot_run(work, target, 5.0)
    assert snapshot == target and yaml.safe_load((target / "status.yml").read_text())["state"] == "interrupted"
    assert yaml.safe_load((target / CARRY_RECORD).read_text())["parts"][0]["wall_s"] == 5.0
    # the trainer writes during every copy: no snapshot, the earlier one stays as it was
    copy_files = runner._copy_for_carrying

    def busy(work_, destination, wall_s):
        copy_files(work_, destination, wall_s)
        (work / "evaluations.yml").write_text(f"evaluations: [{destination.name}]\n")  # a new file, each copy

    monkeypatch.setattr(runner, "_copy_for_carrying", busy)
    with pytest.raises(ValueError, match=r"changed during each of 3 copies; no snapshot taken"):
        runner.snapshot_run(work, target, 9.0)
    assert yaml.safe_load((target / CARRY_RECORD).read_text())["parts"][0]["wall_s"] == 5.0
    assert not (target / "evaluations.yml").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary folder left


def test_snapshot_every_must_be_a_finite_number_of_seconds(tmp_path, capsys):
    spec = _tiny_study(tmp_path)
    with pytest.raises(SystemExit):
        study_mod.main(["run", "--spec", str(spec), "--runs", str(tmp_path / "runs"), "--max-hours", "1",
                        "--carry-over", "--snapshot-every", "-5"])
    assert "--snapshot-every -5.0: must be a finite number of seconds >= 0" in capsys.readouterr().err
    assert not (tmp_path / "runs").exists()


def test_a_snapshot_that_fails_is_skipped_and_said_never_raised(tmp_path, monkeypatch, capsys):
    """A snapshot is a safety copy: a file-system error while taking it must not stop the run."""
    from experiments.study import runner

    def failing(work, target, wall_s):
        raise FileNotFoundError(2, "No such file or directory", str(target))

    monkeypatch.setattr(runner, "snapshot_run", failing)
    take = runner._snapshots(tmp_path / "work", tmp_path / "carried", "only/mappo/seed_0", "study tiny", None)
    take(60.0)  # no exception
    assert "No such file or directory" in capsys.readouterr().out
