"""The one run loop of every backend (training/run_loop.py) and RunFolder.read, on a made-up
backend: what the loop writes and in which order, and what it does on Ctrl-C."""

from __future__ import annotations

import argparse

import pytest
import yaml

from training import run_folder
from training.run_folder import PolicyLayoutError, RunFolder, RunFolderError
from training.run_loop import PATH_ARGS, RunSpec, resolved_args, run
from training.train import build_parser


class FakeLearner:
    """Counts steps in batches of 7 robot-steps; its model is a text file."""

    def __init__(self, folder: RunFolder, saves_on_interrupt: bool, interrupt_at: int | None) -> None:
        self.folder = folder
        self.saves_on_interrupt = saves_on_interrupt
        self.interrupt_at = interrupt_at
        self.steps = 0
        self.calls: list[str] = []
        self.records_at_learn: list[str] = []

    @property
    def timesteps(self) -> int:
        return self.steps

    def learn(self, timesteps: int) -> None:
        self.calls.append("learn")
        self.records_at_learn = sorted(p.name for p in self.folder.path.iterdir())
        while self.steps < timesteps:
            if self.interrupt_at is not None and self.steps >= self.interrupt_at:
                raise KeyboardInterrupt
            self.steps += 7

    def save(self, folder: RunFolder) -> None:
        self.calls.append("save")
        folder.write_text("model.txt", f"{self.steps}\n")
        folder.record_saved("model.txt")

    def timing(self, learn_wall_s: float, wall_s: float) -> dict:
        self.calls.append("timing")
        return {"agent_steps": self.steps, "learn_wall_s": learn_wall_s}

    def summary(self, timing: dict, folder: RunFolder) -> list[str]:
        return [f"fake: {timing['agent_steps']} steps"]

    def close(self) -> None:
        self.calls.append("close")


class FakeBackend:
    name = "fake"

    def __init__(self, saves_on_interrupt: bool = False, interrupt_at: int | None = None) -> None:
        self.options = (saves_on_interrupt, interrupt_at)
        self.learner: FakeLearner | None = None

    def require(self) -> None:
        pass

    def configure(self, args: argparse.Namespace) -> RunSpec:
        import swarm_env

        config = swarm_env.make_config("one_node_4")
        return RunSpec(args=args, configs=[config], hp={"lr": 0.5}, resolved_args=resolved_args(args, n_envs=3),
                       algo="fakeppo", policy_extra={"share": True})

    def prepare(self, spec: RunSpec, folder: RunFolder) -> FakeLearner:
        self.learner = FakeLearner(folder, *self.options)
        return self.learner


def _args(tmp_path, *extra: str) -> tuple[argparse.Namespace, list[str]]:
    argv = ["--timesteps", "30", "--out", str(tmp_path / "run"), *extra]
    return build_parser().parse_args(argv), argv


def test_the_loop_writes_the_start_records_before_learning_then_model_timing_and_state(tmp_path, capsys):
    backend = FakeBackend()
    args, argv = _args(tmp_path)
    timing = run(backend, backend.configure(args), argv)
    out = tmp_path / "run"
    learner = backend.learner
    assert learner.records_at_learn == ["args.yml", "command.txt", "config.yml", "hyperparams.yml", "policy.yml",
                                        "status.yml"]
    assert learner.calls == ["learn", "save", "timing", "close"]
    assert timing == {"agent_steps": 35, "learn_wall_s": timing["learn_wall_s"]}  # 5 batches of 7 >= 30
    policy = yaml.safe_load((out / "policy.yml").read_text())
    assert policy["algo"] == "fakeppo" and list(policy)[-2:] == ["backend", "share"] and policy["backend"] == "fake"
    records = RunFolder.read(out)
    assert records.status["state"] == "complete" and records.status["timesteps"] == 35
    assert records.args["n_envs"] == 3 and records.args["out"] == str(out.resolve())
    assert records.backend == "fake" and records.evaluations is None
    records.check_model(out / "model.txt")  # saved by this run, hash recorded
    assert yaml.safe_load((out / "timing.yml").read_text())["agent_steps"] == 35
    assert (out / "command.txt").read_text().startswith("swarm-train --timesteps 30 --out ")
    assert capsys.readouterr().out.strip().splitlines() == ["fake: 35 steps"]


@pytest.mark.parametrize("saves", [False, True])
def test_ctrl_c_while_learning_ends_with_130_and_the_state_interrupted(tmp_path, capsys, saves):
    backend = FakeBackend(saves_on_interrupt=saves, interrupt_at=14)
    args, argv = _args(tmp_path)
    with pytest.raises(SystemExit) as stop:
        run(backend, backend.configure(args), argv)
    assert stop.value.code == 130
    out = tmp_path / "run"
    status = RunFolder.read(out).status
    assert status["state"] == "interrupted" and status["timesteps"] == 14
    # a backend that resumes saves its model as the checkpoint; the others save nothing
    assert (out / "model.txt").is_file() == saves == (out / "timing.yml").is_file()
    assert backend.learner.calls[-1] == "close"
    err = capsys.readouterr().err
    assert ("continue with: swarm-train --resume" in err) == saves
    assert ("saves no checkpoint" in err) != saves


def test_a_non_empty_run_folder_is_refused_with_one_line_before_the_backend_builds_anything(tmp_path, capsys):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "notes.txt").write_text("mine")
    backend = FakeBackend()
    args, argv = _args(tmp_path)
    with pytest.raises(SystemExit) as stop:
        run(backend, backend.configure(args), argv)
    assert stop.value.code == 2 and backend.learner is None
    assert "is not empty" in capsys.readouterr().err
    assert [p.name for p in (tmp_path / "run").iterdir()] == ["notes.txt"]


def test_resolved_args_records_every_path_absolute(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args, _ = _args(tmp_path)
    args.out, args.init_from, args.hyperparams = "runs/a", "runs/b/model.zip", "hp.yml"
    record = resolved_args(args, n_envs=2)
    for key in PATH_ARGS:
        assert record[key].startswith(str(tmp_path.resolve()) + "/")
    assert record["out"] == str(tmp_path.resolve() / "runs" / "a") and record["n_envs"] == 2
    assert list(record)[: len(vars(args))] == list(vars(args))  # the arguments' order, then what was resolved


def test_run_folder_read_gives_none_for_absent_records_and_checks_backend_and_hashes(tmp_path):
    records = RunFolder.read(tmp_path)
    assert (records.status, records.args, records.policy, records.evaluations, records.backend) == (None,) * 5
    records.require_backend("sb3", default="sb3")  # a folder of an earlier release counts as the default's
    with pytest.raises(PolicyLayoutError, match="holds a 'sb3' run, not a 'rllib' one"):
        records.require_backend("rllib", default="sb3")
    with pytest.raises(FileNotFoundError, match="neither policy.yml nor config.yml"):
        records.expected_layout()
    records.check_model(tmp_path / "anything.zip")  # no status.yml: accepted as it is

    folder = RunFolder(tmp_path / "run")
    folder.write_text("model.txt", "weights\n")
    folder.record_saved("model.txt")
    run_folder.write_yaml(folder.path / "policy.yml", {"backend": "rllib", "observation": {"obs_size": 3}})
    records = RunFolder.read(folder.path)
    assert records.backend == "rllib" and records.expected_layout() == {"obs_size": 3}
    records.check_model(folder.path / "model.txt")
    (folder.path / "model.txt").write_text("changed\n")
    with pytest.raises(RunFolderError, match="contents differ"):
        RunFolder.read(folder.path).check_model(folder.path / "model.txt")
    with pytest.raises(RunFolderError, match="did not save this file"):
        records.check_model(folder.path / "other.txt")
