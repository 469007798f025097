"""The episode recorder (``swarm_env.episodes``): duck-typed controller objects in, arrays out."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.episodes import record_episode, record_episodes, rows_independent


class Straight:
    """Drives every robot straight at half speed: no baselines import, just the two methods."""

    rows_independent = True

    def __init__(self) -> None:
        self.resets: list[tuple[int, int | None]] = []

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.resets.append((n_robots, seed))

    def act(self, obs: np.ndarray) -> np.ndarray:
        return np.tile(np.array([0.5, 0.0], dtype=np.float32), (obs.shape[0], 1))


def test_record_episode_takes_any_controller_object():
    config = swarm_env.make_config("one_node_4", max_cycles=12)
    controller = Straight()
    result = record_episode(config, controller, 3, label="straight")
    assert controller.resets == [(4, 3)]
    assert (result.policy, result.seed, result.n_steps) == ("straight", 3, 12)
    assert result.summary.distance_travelled_m > 0
    assert np.all(result.commands[:, :, 1] == 0.0)


def test_batched_recording_equals_one_by_one():
    config = swarm_env.make_config("one_node_4", max_cycles=15)
    controller = Straight()
    assert rows_independent(controller) and not rows_independent(object())
    batched = record_episodes(config, controller, [0, 4], label="straight")
    for seed, result in zip([0, 4], batched):
        assert result.equals(record_episode(config, controller, seed, label="straight"))


def test_recorder_checks_its_arguments():
    config = swarm_env.make_config("one_node_4", max_cycles=5)
    with pytest.raises(ValueError, match="max_steps = 0"):
        record_episode(config, Straight(), 0, label="x", max_steps=0)
    env = swarm_env.SwarmEnv(config)
    try:
        with pytest.raises(ValueError, match="render_mode='rgb_array'"):
            record_episode(config, Straight(), 0, label="x", record_frames=True, env=env)
    finally:
        env.close()
