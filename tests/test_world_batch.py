"""swarm_env.world.WorldBatch: the exact path's worlds driven and read in one stacked array give
each world's own numbers bit for bit, across resets (new row layouts) and pickling."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from swarm_env.config import Dynamics, SwarmConfig
from swarm_env.world import World, WorldBatch

N = 6


def _worlds(count: int, seed: int) -> list[World]:
    cfg = SwarmConfig()
    rng = np.random.default_rng(seed)
    worlds = []
    for _ in range(count):
        positions = np.stack([rng.uniform(0.4, 2.8, N), rng.uniform(0.4, 1.6, N)], axis=1)
        positions[:, 0] += np.arange(N) * 1e-3  # distinct robots
        worlds.append(World(cfg.robot, cfg.arena, cfg.physics, Dynamics.KINEMATIC, positions, rng.uniform(-3, 3, N)))
    return worlds


def _states(worlds: list[World]) -> np.ndarray:
    return np.concatenate([w._read_all().copy() for w in worlds])


def test_batched_substeps_and_reads_equal_each_worlds_own_bit_for_bit():
    alone, batched = _worlds(4, 1), _worlds(4, 1)
    batch, reads = WorldBatch(), WorldBatch(drives=False)
    rng = np.random.default_rng(2)
    for substep in range(40):
        speed, turn = rng.uniform(-0.3, 0.3, 4 * N), rng.uniform(-2, 2, 4 * N)
        if substep == 15:  # a reset of one world: a new row layout that the batch must pick up
            start = np.stack([np.linspace(0.5, 2.5, N), np.full(N, 1.0)], axis=1)
            alone[2].reset(start, np.zeros(N))
            batched[2].reset(start, np.zeros(N))
        for k, world in enumerate(alone):
            world.substep_kinematic(speed[k * N:(k + 1) * N], turn[k * N:(k + 1) * N])
        batch.substep_kinematic(batched, speed, turn)
        assert np.array_equal(_states(alone), _states(batched)), substep
    positions, headings = reads.read_pose(batched)
    own = [w.read_pose() for w in alone]
    assert np.array_equal(positions, np.concatenate([p for p, _ in own]))
    assert np.array_equal(headings, np.concatenate([h for _, h in own]))
    moved = np.abs(_states(batched)[:, 1:3] - _states(_worlds(4, 1))[:, 1:3]).max()
    assert moved > 0.05  # the commands did move the robots


def test_a_pickled_batch_rebinds_its_worlds_and_continues_the_same():
    worlds, batch = _worlds(3, 4), WorldBatch()
    speed, turn = np.full(3 * N, 0.2), np.full(3 * N, 0.5)
    batch.substep_kinematic(worlds, speed, turn)
    clone_worlds, clone_batch = pickle.loads(pickle.dumps((worlds, batch)))
    for _ in range(5):
        batch.substep_kinematic(worlds, speed, turn)
        clone_batch.substep_kinematic(clone_worlds, speed, turn)
    assert np.array_equal(_states(worlds), _states(clone_worlds))


def test_a_reading_batch_refuses_to_drive():
    with pytest.raises(RuntimeError, match="only reads"):
        WorldBatch(drives=False).substep_kinematic(_worlds(1, 0), np.zeros(N), np.zeros(N))


def test_direct_batch_calls_give_the_public_pymunk_batch_numbers(monkeypatch):
    from swarm_env import world as world_module

    assert world_module._DIRECT_BATCH  # this pymunk supports them (else the public calls run)
    direct, public = _worlds(2, 9), _worlds(2, 9)
    speed, turn = np.linspace(-0.3, 0.3, N), np.linspace(-2, 2, N)
    for _ in range(12):
        for world in direct:
            world.substep_kinematic(speed, turn)
        with monkeypatch.context() as patch:
            patch.setattr(world_module, "_DIRECT_BATCH", False)
            for world in public:
                world.substep_kinematic(speed, turn)
            public_state = _states(public)
        assert np.array_equal(_states(direct), public_state)
    assert np.array_equal(direct[0].read_state().positions_m, public[0].read_state().positions_m)
