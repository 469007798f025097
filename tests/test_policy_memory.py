"""Policies with memory on the SB3 path (training/memory.py, issue 33 item 2): the option and its
errors, a few training steps of ``--policy-memory lstm`` and ``framestack:K``, and the loaded
policy: its state reset at each episode start and carried across steps, the LSTM's actions those
of ``model.predict``, the frame stack SB3's ``VecFrameStack``, and a batch of episodes equal to
the episodes alone."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import swarm_env
from training import train as train_cli
from training.memory import PolicyMemory, check_memory_backend, parse_policy_memory

pytest.importorskip("stable_baselines3")

TRAIN = ["--scenario", "one_node_4", "--timesteps", "256", "--n-envs", "2", "--seed", "0", "--set", "max_cycles=20",
         "--hp", "ppo.n_steps=32", "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=1", "--hp", "eval.episodes=2",
         "--hp", "eval.freq_timesteps=128", "--no-progress", "--no-tb"]


def _config():
    return swarm_env.make_config("one_node_4", max_cycles=20)


@pytest.mark.parametrize(("text", "memory"), [("none", PolicyMemory("none")), (None, PolicyMemory("none")),
                                              ("lstm", PolicyMemory("lstm")), ("gru", PolicyMemory("gru")),
                                              ("framestack:4", PolicyMemory("framestack", 4))])
def test_the_option_parses(text, memory):
    assert parse_policy_memory(text) == memory
    assert str(memory) == (text or "none")


@pytest.mark.parametrize("text", ["rnn", "framestack", "framestack:1", "framestack:x", "framestack:65", "lstm:2", ""])
def test_a_bad_option_names_the_allowed_values_and_backends(text):
    with pytest.raises(ValueError, match=r"must be one of none, lstm, gru, framestack:K .*sb3: none, lstm, framestack:K; "
                                         r"benchmarl: none, gru, lstm; rllib: none"):
        parse_policy_memory(text)


def test_each_backend_refuses_the_memories_it_lacks():
    check_memory_backend(PolicyMemory("lstm"), "sb3")
    check_memory_backend(PolicyMemory("gru"), "benchmarl")
    for memory, backend in ((PolicyMemory("gru"), "sb3"), (PolicyMemory("framestack", 2), "benchmarl"),
                            (PolicyMemory("lstm"), "rllib")):
        with pytest.raises(ValueError, match=f"the {backend} backend has no such policy"):
            check_memory_backend(memory, backend)


def test_the_cli_refuses_gru_on_sb3_and_memory_with_residual(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        train_cli.main([*TRAIN, "--out", str(tmp_path / "a"), "--policy-memory", "gru"])
    assert stop.value.code == 2 and "the sb3 backend has no such policy" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        train_cli.main([*TRAIN, "--out", str(tmp_path / "b"), "--policy-memory", "lstm", "--residual"])
    assert stop.value.code == 2 and "--policy-memory lstm with --residual" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        train_cli.main([*TRAIN, "--out", str(tmp_path / "c"), "--policy-memory", "bogus"])
    assert stop.value.code == 2 and "--policy-memory 'bogus' is invalid" in capsys.readouterr().err


@pytest.fixture(scope="module")
def lstm_run(tmp_path_factory):
    pytest.importorskip("sb3_contrib")
    from training.hyperparameters import HYPERPARAMS_FILE

    folder = tmp_path_factory.mktemp("lstm")
    table = yaml.safe_load(HYPERPARAMS_FILE.read_text())
    table["default"]["policy"]["lstm_hidden_size"] = 16  # not in the packaged table: --hp cannot add it
    (folder / "hp.yml").write_text(yaml.safe_dump(table))
    out = folder / "run"
    train_cli.main([*TRAIN, "--out", str(out), "--policy-memory", "lstm", "--hyperparams", str(folder / "hp.yml")])
    return out


@pytest.fixture(scope="module")
def framestack_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("stack") / "run"
    train_cli.main([*TRAIN, "--out", str(out), "--policy-memory", "framestack:3"])
    return out


def test_an_lstm_run_records_its_memory_and_loads_as_a_recurrent_controller(lstm_run):
    from sb3_contrib import RecurrentPPO

    from training.policies import RecurrentPPOController, load_policy

    assert yaml.safe_load((lstm_run / "args.yml").read_text())["policy_memory"] == "lstm"
    assert yaml.safe_load((lstm_run / "policy.yml").read_text())["policy_memory"] == "lstm"
    assert len(yaml.safe_load((lstm_run / "evaluations.yml").read_text())["evaluations"]) == 2
    assert RecurrentPPO.load(lstm_run / "model.zip", device="cpu").policy.lstm_actor.hidden_size == 16
    env = swarm_env.SwarmEnv(_config())
    controller = load_policy(lstm_run, env)
    assert isinstance(controller, RecurrentPPOController) and controller.state_size == 16


def test_the_lstm_state_resets_at_reset_changes_across_steps_and_acts_as_model_predict(lstm_run):
    from training.policies import load_policy

    env = swarm_env.SwarmEnv(_config())
    controller = load_policy(lstm_run, env)
    model = controller.model
    rng = np.random.default_rng(3)
    observations = rng.normal(size=(5, 4, env.obs_layout.size)).astype(np.float32)
    controller.reset(4)
    assert controller.hidden.shape == (4, 32) and not controller.hidden.any()
    state, start, hiddens = None, np.ones(4, dtype=bool), []
    for obs in observations:
        action = controller.act(obs)
        expected, state = model.predict(controller.normalise(obs), state=state, episode_start=start, deterministic=True)
        start = np.zeros(4, dtype=bool)
        np.testing.assert_allclose(action, np.clip(expected, -1, 1), atol=1e-6)
        np.testing.assert_allclose(controller.hidden[:, :16], state[0][0], atol=1e-6)  # hidden, then cell
        np.testing.assert_allclose(controller.hidden[:, 16:], state[1][0], atol=1e-6)
        hiddens.append(controller.hidden.copy())
    assert all(np.abs(a - b).max() > 1e-4 for a, b in zip(hiddens, hiddens[1:]))
    # the same observation acts differently with a different memory, and as at the start after reset
    first = controller.act(observations[0])
    controller.reset(4)
    assert not controller.hidden.any()
    fresh = controller.act(observations[0])
    np.testing.assert_array_equal(fresh, load_policy(lstm_run, env).act(observations[0]))
    assert np.abs(first - fresh).max() > 1e-6  # the memory changes the action on the same observation


def _episodes_alone_and_batched(run, seeds):
    from swarm_env.episodes import record_episodes
    from training.policies import load_policy

    config = _config()
    env = swarm_env.SwarmEnv(config)
    controller = load_policy(run, env)
    assert controller.rows_independent
    batched = record_episodes(config, controller, seeds, label="memory")
    alone = [record_episodes(config, load_policy(run, env), [seed], label="memory")[0] for seed in seeds]
    return batched, alone


@pytest.mark.parametrize("fixture", ["lstm_run", "framestack_run"])
def test_a_batch_of_episodes_gives_each_episode_as_alone(fixture, request):
    batched, alone = _episodes_alone_and_batched(request.getfixturevalue(fixture), [2000, 2001, 2002])
    for one, other in zip(batched, alone):
        np.testing.assert_array_equal(one.commands, other.commands)
        assert one.summary == other.summary


def test_the_frame_stack_is_vecframestacks_and_resets(framestack_run):
    from stable_baselines3.common.vec_env import VecFrameStack

    from training.policies import FrameStackController, load_policy
    from training.sb3_adapter import SwarmVecEnv

    config = _config()
    env = swarm_env.SwarmEnv(config)
    controller = load_policy(framestack_run, env)
    assert isinstance(controller, FrameStackController) and controller.frames == 3
    size = env.obs_layout.size
    stacked = VecFrameStack(SwarmVecEnv([config], 1, seed=5), 3)
    obs = stacked.reset()
    controller.reset(4)
    assert not controller.stack.any()
    for step in range(6):
        controller.act(obs[:, -size:])
        np.testing.assert_array_equal(controller.stack, obs)  # oldest first, zeros before the first observation
        if step == 0:
            assert not obs[:, :2 * size].any()
        obs, *_ = stacked.step(np.zeros((4, 2), dtype=np.float32))
    stacked.close()
    controller.reset(4)
    assert not controller.stack.any()


def test_the_loader_refuses_a_frame_stack_of_another_width(framestack_run, tmp_path):
    from training.policies import load_policy
    from training.run_folder import PolicyLayoutError

    env = swarm_env.SwarmEnv(_config())
    args = yaml.safe_load((framestack_run / "args.yml").read_text())
    assert args["policy_memory"] == "framestack:3"
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(framestack_run, copy)
    args["policy_memory"] = "framestack:2"
    (copy / "args.yml").write_text(yaml.safe_dump(args))
    # a consistent folder of another width: status.yml records the edited file's hash
    from training.run_folder import sha256_of

    status = yaml.safe_load((copy / "status.yml").read_text())
    status["records"]["args.yml"] = sha256_of(copy / "args.yml")
    (copy / "status.yml").write_text(yaml.safe_dump(status))
    with pytest.raises(PolicyLayoutError, match=r"x 2 frames"):
        load_policy(copy, env)



def test_a_memory_run_resumes(tmp_path):
    from training.run_folder import RunFolder

    out = tmp_path / "run"
    train_cli.main([*TRAIN, "--out", str(out), "--policy-memory", "framestack:2"])
    train_cli.main(["--resume", "--out", str(out), "--timesteps", "512", "--no-progress", "--no-tb"])
    records = RunFolder.read(out)
    assert records.status["state"] == "complete" and records.status["timesteps"] == 512
    assert records.args["policy_memory"] == "framestack:2"  # --resume kept the run's memory
    assert records.status["resumes"][-1]["exact"] is False
