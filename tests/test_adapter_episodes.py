"""Episode accounting of the SB3 adapter (``training/sb3_adapter.py`` contract), in process and
with worker processes.

At an episode end every slot's ``terminal_observation`` is the observation of the step that
ended the episode (checked against the engine stepped alongside with the same seeds and
actions), the returned observation is the next episode's first, and the episode's returns,
lengths and team distance (through SB3's ``VecMonitor``, as ``swarm-train`` wraps it) restart
with each episode, matching sums kept by hand.  The behaviour-cloning returns-to-go restart at
episode ends too.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from helpers import line_config  # noqa: E402
from stable_baselines3.common.vec_env import VecMonitor  # noqa: E402

import swarm_env  # noqa: E402
from swarm_env.vector import copy_seeds  # noqa: E402
from training.sb3_adapter import SwarmVecEnv  # noqa: E402

MAX_CYCLES = 4
N_COPIES = 2


def _config(**overrides):
    return line_config(1, 3, max_cycles=MAX_CYCLES, **overrides)


def _actions(rng: np.random.Generator, rows: int) -> np.ndarray:
    return rng.uniform(-1.0, 1.0, (rows, 2)).astype(np.float32)


def _run_alongside_the_engine(workers: int, check_terminal: bool, check_returns: bool) -> int:
    """Step the adapter (in SB3's ``VecMonitor``) and the engine with the same seeds and actions
    over three episodes, checking the episode ends; returns the number of ends seen."""
    cfg = _config()
    monitor = VecMonitor(SwarmVecEnv(cfg, n_copies=N_COPIES, seed=3, workers=workers))
    engine = swarm_env.SwarmVectorEnv(cfg, n_envs=N_COPIES)
    try:
        obs = monitor.reset()
        first = engine.reset(seed=copy_seeds(3, N_COPIES))[0].astype(np.float32).reshape(obs.shape)
        assert obs.tobytes() == first.tobytes()
        positions = engine.positions_m
        returns = np.zeros(monitor.num_envs)
        travelled = np.zeros(N_COPIES)
        rng = np.random.default_rng(0)
        ends = 0
        for t in range(3 * MAX_CYCLES):
            actions = _actions(rng, monitor.num_envs)
            obs, rewards, dones, infos = monitor.step(actions)
            stepped = engine.step(actions.astype(np.float64).reshape(N_COPIES, cfg.n_robots, 2))
            last = stepped.observations.astype(np.float32).reshape(obs.shape)
            travelled += [sum(math.hypot(*d) for d in copy) for copy in engine.positions_m - positions]
            positions = engine.positions_m
            returns += rewards
            if (t + 1) % MAX_CYCLES:
                assert not dones.any() and obs.tobytes() == last.tobytes()
                assert all("episode" not in info and "terminal_observation" not in info for info in infos)
                continue
            ends += 1
            assert dones.all()
            if check_terminal:
                terminal = np.stack([info["terminal_observation"] for info in infos])
                assert terminal.tobytes() == last.tobytes(), t  # the ending step's, not the one before
            if check_returns:
                for slot, info in enumerate(infos):
                    assert info["episode"]["l"] == MAX_CYCLES
                    assert info["episode"]["r"] == pytest.approx(returns[slot], rel=1e-5, abs=1e-5), (t, slot)
                teams = [info["team"] for info in infos if "team" in info]
                assert [team["length"] for team in teams] == [MAX_CYCLES] * N_COPIES
                np.testing.assert_allclose([team["distance_travelled_m"] for team in teams], travelled, rtol=1e-9)
            returns[:] = 0.0
            travelled[:] = 0.0
            first = engine.reset(copies=list(range(N_COPIES)))[0].astype(np.float32).reshape(obs.shape)
            assert obs.tobytes() == first.tobytes()  # the returned observation is the next episode's first
            positions = engine.positions_m
        return ends
    finally:
        monitor.close()


def test_terminal_observation_is_the_observation_of_the_step_that_ended_the_episode():
    assert _run_alongside_the_engine(0, check_terminal=True, check_returns=False) == 3


def test_returns_lengths_and_team_metrics_restart_with_each_episode():
    assert _run_alongside_the_engine(0, check_terminal=False, check_returns=True) == 3


def test_a_worker_process_gives_the_same_terminal_observations_returns_and_lengths():
    assert _run_alongside_the_engine(1, check_terminal=True, check_returns=True) == 3


def test_behaviour_cloning_returns_to_go_restart_at_episode_ends():
    from stable_baselines3 import PPO

    from training import hyperparameters
    from training import warm_start as warm

    cfg = _config()
    hp = hyperparameters.load_hyperparams(hyperparameters.HYPERPARAMS_FILE, "one_node_4",
                                          [("bc.episodes_per_copy", 3), ("ppo.gamma", 0.5)])
    venv = SwarmVecEnv(cfg, n_copies=N_COPIES)
    model = PPO("MlpPolicy", venv, seed=0, n_steps=16, batch_size=32, device="cpu")
    info = warm.behaviour_clone(model, None, [cfg], N_COPIES, "potential-field", 0, hp, seed=7)
    # the same expert episodes (seed + 1), discounted to the end of their own episode only
    expert = SwarmVecEnv(cfg, n_copies=N_COPIES, seed=8, reference="potential-field")
    expert.reset()
    rewards = np.array([expert.expert_step()[1] for _ in range(3 * MAX_CYCLES)]).reshape(3, MAX_CYCLES, -1)
    to_go = [sum(0.5**j * episode[t + j] for j in range(MAX_CYCLES - t)) for episode in rewards for t in range(MAX_CYCLES)]
    assert info["samples"] == 3 * MAX_CYCLES * venv.num_envs
    assert info["expert_mean_return"] == pytest.approx(float(np.mean(to_go)), rel=1e-6)
