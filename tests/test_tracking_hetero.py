"""baselines/tracking.py reads each robot's own limits and radius (swarm_env.robot_params)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from baselines.tracking import SlotPursuit, normalised_actions
from swarm_env import robot_params
from swarm_env.scenarios import scenario_config

HETERO = scenario_config("hetero_10")
PARAMS = robot_params(HETERO)
LARGE = int(np.flatnonzero(PARAMS.max_speed_mps == 0.12)[0])
SMALL = int(np.flatnonzero(PARAMS.max_speed_mps == 0.26)[0])


def _frozen_env(positions_m: np.ndarray, slots_m: np.ndarray, headings_rad: np.ndarray) -> SimpleNamespace:
    """The three true-state fields SlotPursuit reads, held fixed."""
    return SimpleNamespace(positions_m=positions_m, slots_m=slots_m, headings_rad=headings_rad)


def test_actions_are_normalised_by_each_robots_own_limits():
    v = np.full(HETERO.n_robots, 0.06)
    omega = np.full(HETERO.n_robots, 1.0)
    actions = normalised_actions(v, omega, PARAMS)
    assert actions[LARGE, 0] == np.float32(0.06 / 0.12) and actions[SMALL, 0] == np.float32(0.06 / 0.26)
    assert actions[LARGE, 1] == np.float32(1.0 / 2.0) and actions[SMALL, 1] == np.float32(1.0 / 5.0)


def test_a_far_slow_robot_drives_at_its_own_top_speed():
    # Every robot 1 m behind its slot, facing it: |u| is capped, at the robot's own speed limit
    # where that is below u_max (0.12 < 0.15 m/s: a full command, not 0.15 / 0.2 of the base's).
    n = HETERO.n_robots
    positions = np.stack([np.arange(n) * 1.0, np.zeros(n)], axis=1)
    slots = positions + np.array([0.0, 1.0])
    pursuit = SlotPursuit(HETERO)
    pursuit.act(_frozen_env(positions, slots, np.full(n, np.pi / 2)))  # first call: slot velocity 0
    actions = pursuit.act(_frozen_env(positions, slots, np.full(n, np.pi / 2)))
    assert actions[LARGE, 0] == np.float32(1.0)
    assert actions[SMALL, 0] == np.float32(0.15 / 0.26)


def test_the_pair_clearance_grows_with_the_bodies():
    # Two robots 0.22 m apart: beyond the base pair's clear_m (0.2 m), inside two large robots'
    # (0.2 + 0.08 + 0.08 - 0.11 = 0.25 m): only the large pair pushes, k_r (1 - 0.22 / 0.25).
    n = HETERO.n_robots
    far = np.stack([np.arange(n) * 10.0, np.zeros(n)], axis=1)
    pursuit = SlotPursuit(HETERO)
    large = np.flatnonzero(PARAMS.max_speed_mps == 0.12)[:2]
    base = np.flatnonzero(PARAMS.max_speed_mps == 0.2)
    positions = far.copy()
    positions[large[1]] = positions[large[0]] + [0.22, 0.0]
    push = np.hypot(*pursuit._repulsion(positions)[large[0]])
    assert np.isclose(push, 0.15 * (1.0 - 0.22 / 0.25))
    homogeneous = SlotPursuit(scenario_config("moving_four_nodes_10"))
    positions = far.copy()
    positions[1] = positions[0] + [0.22, 0.0]
    assert np.all(homogeneous._repulsion(positions) == 0.0)
    assert base.size == 1  # the leader: the one base-sized robot of hetero_10


def test_homogeneous_swarm_gets_the_base_robots_actions_exactly():
    config = scenario_config("moving_four_nodes_10")
    rng = np.random.default_rng(0)
    positions = rng.uniform(0.5, 2.5, size=(config.n_robots, 2))
    slots = positions + rng.normal(0.0, 0.3, size=positions.shape)
    headings = rng.uniform(-np.pi, np.pi, size=config.n_robots)
    pursuit = SlotPursuit(config)
    pursuit.act(_frozen_env(positions, slots, headings))
    actions = pursuit.act(_frozen_env(positions, slots + 0.003, headings))
    # The same law written with the base robot's scalars (the code before robot_params).
    velocity = np.full_like(slots, 0.003 / config.physics.dt_s)
    away = positions[:, None, :] - positions[None, :, :]
    distance = np.linalg.norm(away, axis=2)
    np.fill_diagonal(distance, np.inf)
    weight = 0.15 * np.clip(1.0 - distance / 0.2, 0.0, None) / np.maximum(distance, 1e-9)
    push = (weight[:, :, None] * away).sum(axis=1)
    c = s = np.sqrt(0.5)
    push = np.stack([c * push[:, 0] + s * push[:, 1], -s * push[:, 0] + c * push[:, 1]], axis=1)
    u = velocity + 0.5 * (slots + 0.003 - positions) + push
    u = u * np.minimum(1.0, 0.15 / np.maximum(np.linalg.norm(u, axis=1), 1e-12))[:, None]
    alpha = np.angle(np.exp(1j * (np.arctan2(u[:, 1], u[:, 0]) - headings)))
    expected = normalised_actions(np.linalg.norm(u, axis=1) * np.cos(alpha), 2.0 * alpha, config.robot)
    np.testing.assert_array_equal(actions, expected)
