"""Physics sanity: walls hold, robots do not tunnel or overlap, contacts are counted and stop robots."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import line_config, pursuit_actions

import swarm_env


def test_no_robot_leaves_the_arena_at_full_speed_over_10k_steps():
    env = swarm_env.parallel_env("dense_20", max_cycles=10_000, noise=False)
    env.reset(seed=0)
    cfg = env.config
    rng = np.random.default_rng(0)
    radius = cfg.robot.radius_m
    worst_wall = 0.0
    worst_overlap = 0.0
    steps = 0
    while env.agents:
        # Full speed ahead, with turns that change rarely so robots ram walls and each other.
        if steps % 50 == 0:
            turn = rng.choice([-1.0, 0.0, 1.0], size=len(env.agents)) * rng.uniform(0, 1, len(env.agents))
        env.step({a: np.array([1.0, t], np.float32) for a, t in zip(env.agents, turn)})
        pos = env.positions_m
        worst_wall = max(worst_wall, float(np.max(radius - pos[:, 0])), float(np.max(radius - pos[:, 1])),
                         float(np.max(pos[:, 0] + radius - cfg.arena.width_m)),
                         float(np.max(pos[:, 1] + radius - cfg.arena.height_m)))
        d = np.linalg.norm(pos[:, None] - pos[None], axis=2) + np.eye(len(pos))
        worst_overlap = max(worst_overlap, float(cfg.robot.diameter_m - d.min()))
        steps += 1
    assert steps == 10_000
    # pymunk finds a contact only after the substep that made it: 0.4 m/s closing speed x 25 ms.
    assert worst_wall < 0.2 * radius, worst_wall
    assert worst_overlap < 0.2 * radius, worst_overlap


def test_robots_driving_through_a_crowd_register_contacts():
    env = swarm_env.parallel_env("dense_20", noise=False, activation="simultaneous")
    env.reset(seed=0)
    total = 0
    for _ in range(100):
        _, _, _, _, infos = env.step({a: np.array([1.0, 0.0], np.float32) for a in env.agents})
        total += infos["robot_0"]["team_collisions"]
    assert total > 0


@pytest.mark.parametrize("dynamics", ["kinematic", "dynamic"])
def test_head_on_robots_register_a_contact_and_stop(dynamics):
    # Two robots steer at each other at full speed (a pursuit law) and keep pushing after they meet.
    env = swarm_env.SwarmEnv(line_config(activation="simultaneous", max_cycles=80, dynamics=dynamics))
    env.reset(seed=1)
    diameter = env.config.robot.diameter_m
    contacts, gaps, moves = [], [], []
    while env.agents:
        before = env.positions_m
        _, _, _, _, infos = env.step(dict(zip(env.agents, pursuit_actions(before, env.headings_rad))))
        contacts.append(infos["robot_0"]["team_collisions"])
        gaps.append(float(np.linalg.norm(env.positions_m[0] - env.positions_m[1])))
        moves.append(float(np.linalg.norm(env.positions_m - before, axis=1).max()))
    hit = contacts.index(1)
    assert 5 < hit < 60 and sum(contacts) == 1  # one contact begun: they stay in touch afterwards
    assert min(gaps) > 0.9 * diameter  # they do not pass through each other
    # and stop: from a few steps after the contact neither moves more than 1 mm per step, while
    # full speed would be 20 mm per step
    assert max(moves[hit + 3 :]) < 1e-3, max(moves[hit + 3 :])
    assert max(gaps[hit + 3 :]) < diameter + 2e-3


def test_commanded_speed_is_tracked_in_the_open():
    env = swarm_env.parallel_env("one_node_4", noise=False, activation="simultaneous")
    env.reset(seed=2)
    env.step({a: np.array([0.5, 0.0], np.float32) for a in env.agents})  # spin-up
    before = env.positions_m
    env.step({a: np.array([0.5, 0.0], np.float32) for a in env.agents})
    env.step({a: np.array([0.5, 0.0], np.float32) for a in env.agents})
    travelled = np.linalg.norm(env.positions_m - before, axis=1)
    expected = 0.5 * env.config.robot.max_speed_mps * 2 * env.config.physics.dt_s
    assert np.allclose(travelled, expected, rtol=0.1)


def test_turn_rate_is_tracked():
    env = swarm_env.parallel_env("one_node_4", noise=False, activation="simultaneous")
    env.reset(seed=2)
    env.step({a: np.array([0.0, 0.5], np.float32) for a in env.agents})  # spin-up
    before = env.headings_rad
    env.step({a: np.array([0.0, 0.5], np.float32) for a in env.agents})
    turned = np.angle(np.exp(1j * (env.headings_rad - before)))
    assert np.allclose(turned, 0.5 * 3.6 * 0.1, rtol=0.15)


def test_obstacles_block_robots():
    obstacle = swarm_env.config.Obstacle(kind="circle", center_xy_m=(1.6, 1.0), radius_m=0.3)
    env = swarm_env.parallel_env("one_node_4", noise=False, activation="simultaneous",
                                 arena={"obstacles": (obstacle,)})
    env.reset(seed=0)
    for _ in range(300):
        # drive towards the obstacle's centre with a simple pursuit law
        pos, heading = env.positions_m, env.headings_rad
        bearing = np.arctan2(1.0 - pos[:, 1], 1.6 - pos[:, 0]) - heading
        turn = np.clip(2 * np.angle(np.exp(1j * bearing)), -1, 1)
        env.step({a: np.array([1.0, t], np.float32) for a, t in zip(env.agents, turn)})
        gap = np.linalg.norm(env.positions_m - [1.6, 1.0], axis=1)
        assert np.all(gap > 0.3 + 0.055 * 0.8)
