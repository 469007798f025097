"""Command-to-motion latency in closed form (issue 16, part 6; docs/lowlevel.md).

pymunk's ``Space.step`` moves every body with the velocity it had *before* the step and solves
the new velocities afterwards, so the raw pymunk state lags the command by one substep.  The
world reports the state after the position update that ends the substep (``World.read_state``),
so from rest a constant command moves a robot ``v n h`` in n substeps, not ``v (n - 1) h``.
"""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.config import ArenaConfig, PhysicsConfig, RobotConfig
from swarm_env.world import World

ROBOT, ARENA, PHYSICS = RobotConfig(), ArenaConfig(), PhysicsConfig()
H = PHYSICS.substep_s


def _one_robot(dynamics: str = "kinematic", **physics) -> World:
    return World(ROBOT, ARENA, PhysicsConfig(**physics), dynamics, np.array([[1.0, 1.0]]), np.array([0.0]))


@pytest.mark.parametrize("n", [1, 2, 3, 8])
def test_a_straight_command_moves_v_n_h_in_n_substeps(n):
    # 0.2 m/s is reached within one substep: m v / h = 2 N, the drive's force limit.
    v = ROBOT.max_speed_mps
    world = _one_robot()
    for _ in range(n):
        world.substep_kinematic(np.array([v]), np.array([0.0]))
    x = world.read_state().positions_m[0, 0] - 1.0
    assert x == pytest.approx(v * n * H, rel=1e-9, abs=1e-12), f"{x / (v * H):.3f} substeps of motion in {n}"


@pytest.mark.parametrize("n", [1, 2, 5])
def test_a_turn_command_turns_omega_n_h_in_n_substeps(n):
    omega = 1.0  # I omega / h = 0.015 N m, within the drive's 0.05 N m
    world = _one_robot()
    for _ in range(n):
        world.substep_kinematic(np.array([0.0]), np.array([omega]))
    turned = world.read_state().headings_rad[0]
    assert turned == pytest.approx(omega * n * H, rel=1e-9), f"{turned / (omega * H):.3f} substeps of turn in {n}"


def test_the_direction_of_motion_is_the_heading_at_the_start_of_the_substep():
    # Driving a circle at constant (v, omega), the velocity written at a substep points along
    # the heading the body has while that velocity moves it: the chord of each substep lags
    # the heading at its end by omega h (half a substep behind the midpoint heading; the raw
    # pymunk order gave 2 omega h, 1.5 substeps behind the midpoint).
    v, omega = 0.1, 1.0
    world = _one_robot()
    for _ in range(10):
        world.substep_kinematic(np.array([v]), np.array([omega]))
    before = world.read_state()
    world.substep_kinematic(np.array([v]), np.array([omega]))
    after = world.read_state()
    chord = after.positions_m[0] - before.positions_m[0]
    lag = after.headings_rad[0] - np.arctan2(chord[1], chord[0])
    assert lag == pytest.approx(omega * H, rel=1e-6)  # the chord follows the heading at the substep's start


def test_the_env_moves_a_full_period_in_the_first_step_from_rest():
    env = swarm_env.parallel_env("one_node_4", noise=False, activation="simultaneous")
    env.reset(seed=2)
    before = env.positions_m
    env.step({a: np.array([1.0, 0.0], np.float32) for a in env.agents})
    travelled = np.linalg.norm(env.positions_m - before, axis=1)
    assert np.allclose(travelled, ROBOT.max_speed_mps * PHYSICS.dt_s, rtol=1e-9)


def test_dynamic_model_a_constant_force_from_rest_moves_semi_implicit_euler():
    # Force F from rest, no drag: v_k = k a h, x_n = sum_k v_k h = a h^2 n (n + 1) / 2
    # (pymunk's raw order gives n (n - 1) / 2).
    world = _one_robot("dynamic")
    force, n = 0.1, 6
    a = force / ROBOT.mass_kg
    for _ in range(n):
        world.substep_dynamic(np.array([force]), np.array([0.0]), world.read_state())
    x = world.read_state().positions_m[0, 0] - 1.0
    assert x == pytest.approx(a * H**2 * n * (n + 1) / 2, rel=1e-9)


def test_substep_lag_reports_the_raw_pymunk_state_one_substep_behind():
    v, omega, n = ROBOT.max_speed_mps, 1.0, 3
    world = _one_robot(substep_lag=True)
    for _ in range(n):
        world.substep_kinematic(np.array([v]), np.array([omega]))
    state = world.read_state()
    assert state.headings_rad[0] == pytest.approx(omega * (n - 1) * H, rel=1e-9)
    assert np.hypot(*(state.positions_m[0] - 1.0)) == pytest.approx(v * (n - 1) * H, rel=1e-3)
