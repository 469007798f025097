"""The potential-field controller's slot-velocity feed-forward (baselines/potential_field.py).

(a) the beacon-velocity estimator converges to a known constant velocity on hand-written
observation rows, with the robot static and with it moving (its own velocity must be added
back from odometry); (b) in a short noise-free env run behind a beacon moving at constant
velocity the feed-forward keeps the steady-state lag below a bound that the controller without
it (``feedforward_gain=0``) exceeds; (c) with static beacons and noise off the feed-forward term
is exactly 0 and the raw estimate tiny.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import swarm_env
from baselines.potential_field import PotentialFieldController, PotentialFieldGains
from swarm_env.config import FormationConfig, NodeSpec, Shape, SwarmConfig

from helpers import line_config, observation_rows

CONFIG = line_config(1, 2)
LAYOUT = swarm_env.SwarmEnv(CONFIG).obs_layout
DT_S = CONFIG.physics.dt_s
MAX_SPEED_MPS = CONFIG.robot.max_speed_mps


def _stream(beacon_velocity_mps, robot_speed_frac: float, heading_rad: float, steps: int):
    """Observation rows of one robot at a constant heading and applied speed command (fraction
    of the limit) and a beacon moving at a constant world velocity; yields (N=1) rows."""
    beacon = np.array([0.5, -0.3])  # beacon minus robot, world frame, at step 0, m
    robot_velocity = robot_speed_frac * MAX_SPEED_MPS * np.array([math.cos(heading_rad), math.sin(heading_rad)])
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    for k in range(steps):
        rel = beacon + k * DT_S * (np.asarray(beacon_velocity_mps) - robot_velocity)
        body = (c * rel[0] + s * rel[1], -s * rel[0] + c * rel[1])  # world -> body: rotate by -heading
        rows = observation_rows(LAYOUT, [body], headings_rad=[heading_rad])
        # the command applied during the step before this observation (none before the first)
        rows[0, LAYOUT.slices["command_speed"]] = robot_speed_frac if k > 0 else 0.0
        rows[0, LAYOUT.slices["node_active"]] = 1.0
        yield rows


@pytest.mark.parametrize(
    "robot_speed_frac, heading_rad",
    [(0.0, 0.0), (0.0, 2.3), (0.5, 0.7), (0.3, -2.0)],
    ids=["static-east", "static-turned", "moving", "moving-backwards-heading"],
)
def test_estimator_converges_to_a_constant_beacon_velocity(robot_speed_frac, heading_rad):
    velocity = np.array([0.03, -0.012])  # world frame, m/s
    controller = PotentialFieldController(LAYOUT, CONFIG)
    controller.reset(1)
    history = []
    for rows in _stream(velocity, robot_speed_frac, heading_rad, steps=400):
        controller.act(rows)
        history.append(controller.beacon_velocity.velocity_world_mps[0].copy())
    # The alpha-beta filter tracks a constant velocity with zero steady-state error (closed form:
    # the estimate is the beacon's world velocity, independent of the robot's own motion).
    np.testing.assert_allclose(history[-1], velocity, atol=2e-4)
    # and it got there as a filter, not by luck at the last step: settled well before
    np.testing.assert_allclose(history[250], velocity, atol=1e-3)
    # The feed-forward is that velocity times the gain (above the dead band).
    np.testing.assert_allclose(controller.feedforward_world_mps[0], velocity, atol=2e-4)


def test_estimator_without_the_robots_own_velocity_would_be_wrong():
    """The moving case pins the odometry term: the relative vector alone changes at
    ``v_beacon - v_robot``, which differs from the truth by the robot's velocity."""
    velocity = np.array([0.03, 0.0])
    controller = PotentialFieldController(LAYOUT, CONFIG)
    controller.reset(1)
    for rows in _stream(velocity, 0.5, 0.0, steps=400):
        controller.act(rows)
    relative_rate = velocity - 0.5 * MAX_SPEED_MPS * np.array([1.0, 0.0])
    estimate = controller.beacon_velocity.velocity_world_mps[0]
    assert np.linalg.norm(estimate - velocity) < 2e-4
    assert np.linalg.norm(estimate - relative_rate) > 0.09


def _moving_beacon_config(**overrides) -> SwarmConfig:
    """Two robots on a line across the path of their node's beacon (slots 0.15 m left and right
    of it), which drives east at 0.03 m/s along y = 1 m; spawned near the slots; ideal sensors,
    the kinematic model, always active."""
    node = NodeSpec(
        beacon_xy_m=(0.6, 1.0), n_robots=2, shape=Shape.LINE, rotation_rad=math.pi / 2,
        waypoints_m=((2.8, 1.0),), beacon_speed_mps=0.03, loop_waypoints=False,
    )
    formation = FormationConfig(nodes=(node,), spawn_region_m=(0.4, 0.7, 0.8, 1.3))
    base = swarm_env.make_config("one_node_4")
    config = SwarmConfig(scenario="moving_beacon_test", arena=base.arena, formation=formation)
    return config.with_overrides(**{"noise": False, "activation": "simultaneous", "max_cycles": 400, **overrides})


def _steady_lag_m(gain: float) -> tuple[float, float]:
    """(mean, max) over the last 20 s of a 40 s run of the robots' mean distance to their slots, m."""
    config = _moving_beacon_config()
    env = swarm_env.SwarmEnv(config)
    obs, _ = env.reset(seed=1000)
    controller = PotentialFieldController(env.obs_layout, config, PotentialFieldGains(feedforward_gain=gain))
    controller.reset(config.n_robots, 1000)
    agents = env.possible_agents
    lag = []
    while env.agents:
        actions = controller.act(np.stack([obs[a] for a in agents]))
        obs, *_ = env.step(dict(zip(agents, actions)))
        lag.append(float(np.mean(np.linalg.norm(env.positions_m - env.slots_m, axis=1))))
    env.close()
    tail = np.asarray(lag[200:])
    return float(tail.mean()), float(tail.max())


def test_feedforward_keeps_a_robot_on_a_slot_moving_at_constant_velocity():
    with_ff = _steady_lag_m(1.0)
    without = _steady_lag_m(0.0)
    # Without feed-forward the robot parks, the slot leaves the parking band, the robot catches
    # up, parks again: it trails by ~ the band (2-4 cm).  With it, it moves with the slot, and
    # the parked robot's small pull (feedforward_park_gain_per_s) removes what lag it parked with.
    assert with_ff[0] < 0.005, with_ff
    assert with_ff[1] < 0.01, with_ff
    assert without[0] > 0.015, without
    assert with_ff[0] < 0.6 * without[0], (with_ff, without)


def test_static_beacons_give_no_feedforward():
    config = swarm_env.make_config("four_nodes_10").with_overrides(noise=False, max_cycles=300)
    env = swarm_env.SwarmEnv(config)
    obs, _ = env.reset(seed=1000)
    controller = PotentialFieldController(env.obs_layout, config)
    controller.reset(config.n_robots, 1000)
    agents = env.possible_agents
    feedforward, estimate = [], []
    while env.agents:
        actions = controller.act(np.stack([obs[a] for a in agents]))
        obs, *_ = env.step(dict(zip(agents, actions)))
        feedforward.append(np.abs(controller.feedforward_world_mps).max())
        estimate.append(np.linalg.norm(controller.beacon_velocity.velocity_world_mps, axis=1))
    env.close()
    assert max(feedforward) == 0.0
    speeds = np.asarray(estimate)
    assert np.median(speeds) < 1e-3, np.median(speeds)
    assert speeds.max() < PotentialFieldGains().feedforward_deadband_mps


def test_gain_zero_is_the_controller_without_feedforward():
    """``feedforward_gain=0`` disables both uses of the estimate: same actions as a gain below
    the dead band would give on a moving beacon only if the estimate is unused."""
    velocity = np.array([0.03, 0.0])
    off = PotentialFieldController(LAYOUT, CONFIG, PotentialFieldGains(feedforward_gain=0.0))
    on = PotentialFieldController(LAYOUT, CONFIG)
    off.reset(1)
    on.reset(1)
    differ = False
    for rows in _stream(velocity, 0.0, 0.0, steps=200):
        a_off, a_on = off.act(rows), on.act(rows)
        assert np.all(off.feedforward_world_mps == 0.0)
        differ |= not np.array_equal(a_off, a_on)
    assert differ


def test_gains_validate():
    with pytest.raises(ValueError):
        PotentialFieldGains(feedforward_gain=-1.0)
    with pytest.raises(ValueError):
        PotentialFieldGains(feedforward_alpha=0.0)
