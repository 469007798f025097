"""Recurrent BenchMARL policies (``--policy-memory gru|lstm``, issue 33 item 2): a few training
steps, the loaded policy's state reset at each episode start and carried across steps, a batch
of episodes equal to the episodes alone, and the options the backend refuses."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import swarm_env

pytest.importorskip("benchmarl")

from training import train as train_cli  # noqa: E402

TINY = ["--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "640", "--seed", "0",
        "--hp", "experiment.on_policy_collected_frames_per_batch=80", "--hp", "experiment.on_policy_minibatch_size=40",
        "--hp", "experiment.on_policy_n_minibatch_iters=2", "--hp", "experiment.evaluation_episodes=2",
        "--hp", "experiment.evaluation_interval=80", "--n-envs", "4", "--set", "max_cycles=20", "--no-progress",
        "--no-tb", "--hp", "eval.freq_timesteps=320", "--hp", "eval.episodes=2"]


@pytest.fixture(scope="module", params=["gru", "lstm"])
def recurrent_run(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(request.param) / "run"
    assert train_cli.main([*TINY, "--out", str(out), "--policy-memory", request.param]) == 0
    return request.param, out


def test_the_run_records_its_memory_and_the_loader_finds_the_states(recurrent_run):
    from training.benchmarl_policy import load_policy

    memory, out = recurrent_run
    assert yaml.safe_load((out / "policy.yml").read_text())["policy_memory"] == memory
    assert yaml.safe_load((out / "args.yml").read_text())["policy_memory"] == memory
    controller = load_policy(out, swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20)))
    names = [key[-1] for key, _ in controller.recurrent]
    assert names == (["_hidden_gru_0"] if memory == "gru" else ["_hidden_lstm_h_0", "_hidden_lstm_c_0"])
    assert all(shape == (1, 128) for _, shape in controller.recurrent)  # BenchMARL's packaged 128 units, 1 layer
    assert controller.state_width == 128 * len(names)


def test_the_state_resets_at_reset_and_changes_across_steps(recurrent_run):
    from training.benchmarl_policy import load_policy

    _, out = recurrent_run
    env = swarm_env.SwarmEnv(swarm_env.make_config("one_node_4", max_cycles=20))
    controller = load_policy(out, env)
    obs = np.random.default_rng(0).normal(size=(4, env.obs_layout.size)).astype(np.float32)
    controller.reset(4)
    assert controller.hidden.shape == (4, controller.state_width) and not controller.hidden.any()
    first = controller.act(obs)
    states = [controller.hidden.copy()]
    later = [controller.act(obs) for _ in range(3)]
    states.append(controller.hidden.copy())
    assert np.abs(states[0]).max() > 0 and np.abs(states[1] - states[0]).max() > 1e-5
    assert max(np.abs(action - first).max() for action in later) > 0  # the memory changes the action
    controller.reset(4)
    assert not controller.hidden.any()
    np.testing.assert_array_equal(controller.act(obs), first)  # after reset: as at the first step


def test_a_batch_of_episodes_gives_each_episode_as_alone(recurrent_run):
    from swarm_env.episodes import record_episodes
    from training.benchmarl_policy import load_policy

    _, out = recurrent_run
    config = swarm_env.make_config("one_node_4", max_cycles=20)
    env = swarm_env.SwarmEnv(config)
    controller = load_policy(out, env)
    assert controller.rows_independent
    seeds = [2000, 2001, 2002]
    batched = record_episodes(config, controller, seeds, label="gru")
    alone = [record_episodes(config, load_policy(out, env), [seed], label="gru")[0] for seed in seeds]
    for one, other in zip(batched, alone):
        np.testing.assert_array_equal(one.commands, other.commands)
        assert one.summary == other.summary


def test_recurrent_benchmarl_policies_need_mappo_or_ippo(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        train_cli.main([*TINY, "--out", str(tmp_path / "a"), "--policy-memory", "framestack:2"])
    assert stop.value.code == 2 and "the benchmarl backend has no such policy" in capsys.readouterr().err
    args = [a if a != "mappo" else "masac" for a in TINY]
    with pytest.raises(SystemExit) as stop:
        train_cli.main([*args, "--out", str(tmp_path / "b"), "--policy-memory", "gru"])
    assert stop.value.code == 2 and "recurrent policies with mappo and ippo (not masac)" in capsys.readouterr().err
