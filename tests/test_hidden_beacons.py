"""A robot's beacon receiver (``beacon_rx_range_m``, per robot type) and the scenario built on
it, ``hidden_beacons_10``, in which most robots never hear their beacon and must learn where
their slots are from their neighbours."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env import obs_layout
from swarm_env.config import RobotType, SensorConfig, SwarmConfig
from swarm_env.scenarios import UNAWARE_TYPE


def _beacon_valid(env, obs) -> np.ndarray:
    layout = obs_layout(env.config)
    return np.array([float(layout.get(obs[agent], "beacon_valid")) for agent in env.agents])


def test_the_default_receiver_is_the_radio_range_and_leaves_the_config_dict_unchanged():
    config = swarm_env.make_config("four_nodes_10")
    assert config.sensors.beacon_rx_range_m is None
    assert "beacon_rx_range_m" not in config.to_dict()["sensors"]
    params = swarm_env.robot_params(config)
    np.testing.assert_array_equal(params.beacon_rx_range_m, params.comm_range_m)
    assert SwarmConfig.from_dict(config.to_dict()) == config


def test_a_robot_hears_its_beacon_exactly_within_its_receiver_range():
    # ideal sensing: beacon_valid is the closed-form test |p - b| <= range, robot by robot
    for range_m in (0.0, 0.5, 1.0):
        env = swarm_env.parallel_env("four_nodes_10", noise=False, beacon_rx_range_m=range_m)
        obs, _ = env.reset(seed=1003)
        distance = np.linalg.norm(env.positions_m - env.ghost_m[env.node_of_robot], axis=1)
        valid = _beacon_valid(env, obs)
        assert 0 < (distance <= 1.0).sum() < env.num_agents_total  # the seed puts robots on both sides
        np.testing.assert_array_equal(valid, (distance <= range_m).astype(float))
        layout = obs_layout(env.config)
        ranges = np.array([float(layout.get(obs[a], "beacon_range_m")) for a in env.agents])
        assert (ranges[valid == 0] == 0).all()
        if range_m == 0.0:
            assert not valid.any()
            slots = np.array([[float(layout.get(obs[a], f)) for f in ("slot_body_x_m", "slot_body_y_m")] for a in env.agents])
            assert not slots.any()
        else:
            assert (ranges[valid == 1] <= range_m * 1.000001).all()


def test_hidden_beacons_10_hides_the_beacon_from_the_unaware_type_only():
    env = swarm_env.parallel_env("hidden_beacons_10")
    config = env.config
    params = swarm_env.robot_params(config)
    unaware = params.beacon_rx_range_m == 0
    assert unaware.sum() == 6 and (params.beacon_rx_range_m[~unaware] == config.sensors.comm_range_m).all()
    # the first robot of each node hears (slot order), and the centre node's one robot
    first = np.cumsum([0] + [node.n_robots for node in config.formation.nodes])[:-1]
    assert (~unaware[first]).all()
    obs, _ = env.reset(seed=1001)
    layout = obs_layout(config)
    assert f"type_{UNAWARE_TYPE}" in layout.names
    for _ in range(5):
        assert not _beacon_valid(env, obs)[unaware].any()
        flags = np.array([float(layout.get(obs[a], f"type_{UNAWARE_TYPE}")) for a in env.agents])
        np.testing.assert_array_equal(flags, unaware.astype(float))
        obs, *_ = env.step({agent: env.action_space(agent).sample() * 0 for agent in env.agents})


def test_bad_receiver_ranges_are_refused_naming_the_field():
    with pytest.raises(ValueError, match="beacon_rx_range_m"):
        SensorConfig(beacon_rx_range_m=-0.1)
    with pytest.raises(ValueError, match="beacon_rx_range_m"):
        RobotType(name="deaf", beacon_rx_range_m=float("nan"))
    with pytest.raises(ValueError, match="beacon_rx_range_m"):
        swarm_env.parallel_env("four_nodes_10", beacon_rx_range_m="far")
