"""The RLlib backend's periodic checkpoints and ``--resume`` (the run folder's rules, as SB3's): a
run stopped after a checkpoint resumes from it and finishes."""

from __future__ import annotations

import os

import pytest
import yaml

pytest.importorskip("ray.rllib")

from training import train as train_cli  # noqa: E402
from training.rllib_backend import CHECKPOINT_DIR, RLlibLearner  # noqa: E402
from training.run_folder import RunFolder  # noqa: E402

TINY = ["--hp", "ppo.train_batch_size_per_learner=160", "--hp", "ppo.minibatch_size=80", "--hp", "ppo.num_epochs=1",
        "--hp", "eval.episodes=1", "--set", "max_cycles=20", "--env-runners", "0", "--n-envs", "2", "--no-progress",
        "--no-tb"]
"""Training iterations of 160 robot-steps, sampled by the driver's own env runner (no Ray actors)."""


def test_a_run_stopped_after_a_checkpoint_resumes_from_it_and_finishes(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(os.environ, "RAY_USAGE_STATS_ENABLED", "0")
    out = tmp_path / "run"
    args = ["--backend", "rllib", "--scenario", "one_node_4", "--timesteps", "640", "--seed", "0", "--out", str(out),
            "--checkpoint-every", "0", "--checkpoint-rollouts", "2", *TINY]
    save = RLlibLearner.save_checkpoint
    saved_at: list[int] = []

    def save_then_stop(self):  # a checkpoint at the start, after iteration 2; Ctrl-C after the one of iteration 2
        save(self)
        saved_at.append(self.timesteps)
        if len(saved_at) == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(RLlibLearner, "save_checkpoint", save_then_stop)
    with pytest.raises(SystemExit) as stop:
        train_cli.main(args)
    assert stop.value.code == 130 and saved_at == [0, 320]
    assert "continue from its last periodic one, at 320 robot-steps" in capsys.readouterr().err
    status = RunFolder.read(out).status
    assert status["state"] == "interrupted" and status["checkpoint"]["timesteps"] == 320
    assert (out / status["checkpoint"]["path"] / CHECKPOINT_DIR).is_dir()
    assert len(list((out / "checkpoints").iterdir())) == 1  # the older one removed once the newer is recorded

    monkeypatch.setattr(RLlibLearner, "save_checkpoint", save)
    assert train_cli.main(["--resume", "--out", str(out), "--no-progress"]) == 0  # arguments from args.yml
    status = RunFolder.read(out).status
    assert status["state"] == "complete" and status["timesteps"] == 640 and "checkpoint" not in status
    (resume,) = status["resumes"]
    assert resume["at_timesteps"] == 320 and resume["exact"] is False
    assert not (out / "checkpoints").exists() and list(status["files"]) == ["checkpoint"]
    timing = yaml.safe_load((out / "timing.yml").read_text())
    assert timing["agent_steps"] == 640 and timing["env_steps"] == (640 - 320) // 4  # this part's env-steps
    (row,) = yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"]
    assert row["timesteps"] == 640 and row["best"] is True
