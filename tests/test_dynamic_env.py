"""The dynamic motion model (wheel forces, true parameters, disturbances) in the full env."""

from __future__ import annotations

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, seed_test
from pettingzoo.utils.conversions import parallel_to_aec

import swarm_env

DYNAMIC = {"dynamics": "dynamic", "param_uncertainty": 0.2, "disturbance_frac": 0.3, "max_cycles": 100}


def test_parallel_and_aec_api():
    parallel_api_test(swarm_env.parallel_env("four_nodes_10", **DYNAMIC), num_cycles=150)
    api_test(parallel_to_aec(swarm_env.parallel_env("four_nodes_10", **DYNAMIC)), num_cycles=150)


def test_seed_test():
    seed_test(lambda: swarm_env.env("one_node_4", **DYNAMIC), num_cycles=100)


def _trace(seed):
    env = swarm_env.parallel_env("four_nodes_10", **DYNAMIC)
    rng = np.random.default_rng(0)
    env.reset(seed=seed)
    out = []
    while env.agents:
        obs, rew, *_ = env.step({a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents})
        out.append(np.stack([obs[a] for a in env.possible_agents]).tobytes())
        out.append(np.array([rew[a] for a in env.possible_agents]).tobytes())
    return b"".join(out)


def test_strict_determinism():
    assert _trace(4) == _trace(4)
    assert _trace(4) != _trace(5)


@pytest.mark.parametrize("low_level", ["nominal", "nominal+adaptive", "adaptive"])
def test_commands_are_tracked_under_uncertainty(low_level):
    env = swarm_env.parallel_env("one_node_4", noise=False, activation="simultaneous", low_level=low_level, **DYNAMIC)
    env.reset(seed=1)
    for _ in range(20):
        env.step({a: np.array([0.5, 0.0], np.float32) for a in env.agents})
    before = env.positions_m
    for _ in range(10):
        env.step({a: np.array([0.5, 0.0], np.float32) for a in env.agents})
    speed = np.linalg.norm(env.positions_m - before, axis=1) / 1.0
    assert np.allclose(speed, 0.1, rtol=0.1)


def test_uncertainty_draws_per_robot_masses():
    env = swarm_env.parallel_env("four_nodes_10", **DYNAMIC)
    env.reset(seed=0)
    masses = np.array([b.mass for b in env._engine._worlds[0]._robot_bodies])
    assert masses.std() > 0 and np.all(np.abs(masses / 0.25 - 1) <= 0.2 + 1e-12)


def test_substep_too_long_for_the_low_level_fails_at_construction():
    with pytest.raises(ValueError, match="substep"):
        swarm_env.parallel_env("one_node_4", dynamics="dynamic", substeps=1)


@pytest.mark.parametrize(("rls_rate", "substeps", "decimation"), [("control", 4, 4), ("control", 5, 5), ("substep", 4, 1)])
def test_rls_rate_sets_the_estimation_window(rls_rate, substeps, decimation):
    env = swarm_env.parallel_env("one_node_4", rls_rate=rls_rate, substeps=substeps, **DYNAMIC)
    assert env.drive.tracker.rls_decimation == decimation
    env.reset(seed=0)
    for _ in range(10):
        env.step({a: np.array([0.8, 0.5], np.float32) for a in env.agents})
    # 10 steps = 10 x substeps calls: one update per full window after the first call
    assert env.drive.tracker.rls.n_updates.max() == (10 * substeps - 1) // decimation


def test_unknown_rls_rate_is_rejected_naming_the_field():
    with pytest.raises(ValueError, match="rls_rate"):
        swarm_env.parallel_env("one_node_4", rls_rate="sometimes")
