"""The BenchMARL backend's periodic checkpoints and ``--resume`` (the run folder's rules, as SB3's):
a run stopped after a checkpoint resumes from it and finishes."""

from __future__ import annotations

import pytest
import yaml

pytest.importorskip("benchmarl")

from training import train as train_cli  # noqa: E402
from training.benchmarl_backend import CHECKPOINT_FILE, BenchmarlLearner  # noqa: E402
from training.run_folder import RunFolder  # noqa: E402

TINY = ["--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
        "--hp", "experiment.on_policy_n_minibatch_iters=1", "--hp", "experiment.evaluation=false",
        "--n-envs", "4", "--set", "max_cycles=20", "--no-progress", "--no-tb",
        "--hp", "eval.freq_timesteps=500", "--hp", "eval.episodes=1"]
"""Batches of 80 frames x 4 robots = 320 robot-steps."""


def test_a_run_stopped_after_a_checkpoint_resumes_from_it_and_finishes(tmp_path, monkeypatch, capsys):
    out = tmp_path / "run"
    args = ["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "1600", "--seed", "0",
            "--out", str(out), "--checkpoint-every", "0", "--checkpoint-rollouts", "2", *TINY]
    save = BenchmarlLearner.save_checkpoint
    saved_at: list[int] = []

    def save_then_stop(self):  # a checkpoint at the start, after batch 2; Ctrl-C after the one of batch 2
        save(self)
        saved_at.append(self.timesteps)
        if len(saved_at) == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(BenchmarlLearner, "save_checkpoint", save_then_stop)
    with pytest.raises(SystemExit) as stop:
        train_cli.main(args)
    assert stop.value.code == 130 and saved_at == [0, 640]
    assert "continue from its last periodic one, at 640 robot-steps" in capsys.readouterr().err
    status = RunFolder.read(out).status
    assert status["state"] == "interrupted" and status["checkpoint"]["timesteps"] == 640
    checkpoint = out / status["checkpoint"]["path"]
    assert sorted(p.name for p in checkpoint.iterdir()) == ["evaluations.yml", CHECKPOINT_FILE]
    assert len(list((out / "checkpoints").iterdir())) == 1  # the older one removed once the newer is recorded
    rows_then = [row["timesteps"] for row in yaml.safe_load((checkpoint / "evaluations.yml").read_text())["evaluations"]]
    assert rows_then == [640]

    monkeypatch.setattr(BenchmarlLearner, "save_checkpoint", save)
    resumed = ["--resume", "--out", str(out), "--no-progress"]
    assert train_cli.main(resumed) == 0  # the run's arguments from args.yml: backend, algo, hyperparameters
    status = RunFolder.read(out).status
    assert status["state"] == "complete" and status["timesteps"] == 1600 and "checkpoint" not in status
    (resume,) = status["resumes"]
    assert resume["at_timesteps"] == 640 and resume["exact"] is False and resume["seed"] != 0
    assert not (out / "checkpoints").exists()
    rows = yaml.safe_load((out / "evaluations.yml").read_text())["evaluations"]
    assert [row["timesteps"] for row in rows] == [640, 1280, 1600]  # on from the checkpoint's: past 500, 1000, the end
    timing = yaml.safe_load((out / "timing.yml").read_text())
    assert timing["agent_steps"] == 1600 and timing["env_steps"] == (1600 - 640) // 4  # this part's env-steps

    import swarm_env
    from training.benchmarl_policy import load_policy

    env = swarm_env.parallel_env("one_node_4", max_cycles=20)
    load_policy(out, env)  # the hashes in status.yml match the files
    capsys.readouterr()
    with pytest.raises(SystemExit) as again:  # complete, no checkpoint left: nothing to resume
        train_cli.main(resumed)
    assert again.value.code == 2 and "names no checkpoint to resume from" in capsys.readouterr().err


def test_the_tensorboard_folder_moves_only_after_its_writers_are_closed(tmp_path):
    """BenchMARL's ``Logger.finish`` leaves TensorBoard's writers open; their thread flushing into
    the folder after it moved to ``tb/benchmarl`` failed there (a race seen under load).  The move
    closes them first, so every event is in the moved folder."""
    from types import SimpleNamespace

    from torchrl.record.loggers.tensorboard import TensorboardLogger

    from training.benchmarl_backend import _move_tensorboard

    folder = tmp_path / "benchmarl" / "exp"
    logger = TensorboardLogger(exp_name="exp", log_dir=str(folder))
    logger.log_scalar("counters_total_frames", 80.0, step=1)
    experiment = SimpleNamespace(folder_name=str(folder.parent), name="exp", logger=SimpleNamespace(loggers=[logger]))
    _move_tensorboard(experiment, tmp_path / "run")
    assert logger.experiment.all_writers is None  # closed: no thread left writing
    (events,) = (tmp_path / "run" / "tb" / "benchmarl").rglob("events.out.tfevents.*")
    assert b"counters_total_frames" in events.read_bytes()
    assert not folder.parent.joinpath("exp").exists()
