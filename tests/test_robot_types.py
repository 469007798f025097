"""Robot types (``RobotConfig.types``, ``NodeSpec.robot_types``): declared in Python and YAML,
validated per type, and turned into per-robot arrays by :func:`swarm_env.robot_params`.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import swarm_env
from swarm_env.config import DEFAULT_ROBOT_TYPE, NodeSpec, RobotConfig, RobotType, SwarmConfig, robot_type_names
from swarm_env.robots import robot_type_of

BIG = {"name": "big", "diameter_m": 0.2, "mass_kg": 0.8, "max_speed_mps": 0.1, "max_turn_rate_radps": 1.5,
       "max_drive_force_n": 3.0, "max_drive_torque_nm": 0.1, "ir_min_range_m": 0.15, "ir_max_range_m": 1.5,
       "ir_noise_frac": 0.01, "comm_range_m": 3.0, "radio_active_tx_hz": 5.0, "radio_inactive_tx_hz": 1.0,
       "battery_capacity_j": 40000.0}
SMALL = {"name": "small", "diameter_m": 0.08, "max_speed_mps": 0.3}


def two_type_config(**overrides) -> SwarmConfig:
    """Two nodes: node 0 holds 2 big and 1 base robot, node 1 holds 3 small ones."""
    nodes = [
        {"beacon_xy_m": [0.9, 1.0], "n_robots": 3, "robot_types": [["big", 2], ["default", 1]], "spacing_m": 0.4},
        {"beacon_xy_m": [2.3, 1.0], "n_robots": 3, "robot_types": [["small", 3]]},
    ]
    return swarm_env.make_config("one_node_4").with_overrides(
        types=[BIG, SMALL], formation={"nodes": nodes}, **overrides
    )


def test_default_config_dict_is_unchanged_by_the_type_fields():
    # configs at their defaults keep the dicts (and so the cache keys) written before types existed
    data = swarm_env.make_config("four_nodes_10").to_dict()
    assert "types" not in data["robot"]
    assert all("robot_types" not in node for node in data["formation"]["nodes"])
    assert SwarmConfig.from_dict(data) == swarm_env.make_config("four_nodes_10")
    assert robot_type_names(SwarmConfig()) == (DEFAULT_ROBOT_TYPE,)


def test_type_fields_left_unset_are_left_out_of_the_dict():
    data = two_type_config().to_dict()
    assert data["robot"]["types"][1] == SMALL  # only the changed parameters
    assert data["formation"]["nodes"][1]["robot_types"] == [["small", 3]]


def test_two_types_round_trip_through_yaml_json_and_flat_overrides():
    config = two_type_config()
    assert SwarmConfig.from_yaml(config.to_yaml()) == config
    assert SwarmConfig.from_json(config.to_json()) == config
    assert SwarmConfig.from_dict(json.loads(json.dumps(config.to_dict()))) == config
    assert config.robot.types == (RobotType(**BIG), RobotType(**SMALL))
    assert config.formation.nodes[0].robot_types == (("big", 2), ("default", 1))


def test_yaml_text_declares_types():
    text = """
robot:
  types:
  - {name: big, diameter_m: 0.2, mass_kg: 0.8}
formation:
  nodes:
  - {beacon_xy_m: [1.6, 1.0], n_robots: 4, robot_types: [[big, 1], [default, 3]]}
"""
    config = SwarmConfig.from_yaml(text)
    params = swarm_env.robot_params(config)
    np.testing.assert_array_equal(params.radius_m, [0.1, 0.055, 0.055, 0.055])
    np.testing.assert_array_equal(params.mass_kg, [0.8, 0.25, 0.25, 0.25])


def test_robot_params_follow_each_robots_type_in_slot_order():
    config = two_type_config()
    np.testing.assert_array_equal(robot_type_of(config), [1, 1, 0, 2, 2, 2])
    params = swarm_env.robot_params(config)
    base = config.robot
    expected = {
        "radius_m": [0.1, 0.1, base.radius_m, 0.04, 0.04, 0.04],
        "mass_kg": [0.8, 0.8, base.mass_kg, base.mass_kg, base.mass_kg, base.mass_kg],
        "moment_kgm2": [0.5 * 0.8 * 0.1**2] * 2 + [base.moment_kgm2] + [0.5 * base.mass_kg * 0.04**2] * 3,
        "max_speed_mps": [0.1, 0.1, base.max_speed_mps, 0.3, 0.3, 0.3],
        "max_turn_rate_radps": [1.5, 1.5] + [base.max_turn_rate_radps] * 4,
        "max_drive_force_n": [3.0, 3.0] + [base.max_drive_force_n] * 4,
        "max_drive_torque_nm": [0.1, 0.1] + [base.max_drive_torque_nm] * 4,
        "ir_min_range_m": [0.15, 0.15] + [config.sensors.ir_min_range_m] * 4,
        "ir_max_range_m": [1.5, 1.5] + [config.sensors.ir_max_range_m] * 4,
        "comm_range_m": [3.0, 3.0] + [config.sensors.comm_range_m] * 4,
        "active_tx_hz": [5.0, 5.0] + [config.radio.radio_active_tx_hz] * 4,
        "inactive_tx_hz": [1.0, 1.0] + [config.radio.radio_inactive_tx_hz] * 4,
        "battery_capacity_j": [40000.0, 40000.0] + [config.energy.battery_capacity_j] * 4,
    }
    for name, values in expected.items():
        np.testing.assert_allclose(getattr(params, name), values, rtol=0, atol=1e-15, err_msg=name)


def test_the_base_robot_type_follows_the_base_sections():
    # a type changes only what it names: the rest follows later changes of the base sections
    config = two_type_config(max_speed_mps=0.15, comm_range_m=1.5)
    params = swarm_env.robot_params(config)
    np.testing.assert_array_equal(params.max_speed_mps, [0.1, 0.1, 0.15, 0.3, 0.3, 0.3])
    np.testing.assert_array_equal(params.comm_range_m, [3.0, 3.0, 1.5, 1.5, 1.5, 1.5])


def test_an_unknown_type_name_names_it_and_the_known_types():
    config = two_type_config()
    nodes = [dict(n) for n in config.to_dict()["formation"]["nodes"]]
    nodes[1]["robot_types"] = [["smal", 3]]
    with pytest.raises(ValueError, match=r"nodes\[1\].*unknown robot type 'smal' \(did you mean 'small'\?\); "
                                         r"known types: default, big, small"):
        config.with_overrides(formation={"nodes": nodes})


@pytest.mark.parametrize(
    ("robot_type", "message"),
    [
        ({"name": "fast", "max_speed_mps": 40.0}, r"robot type 'fast'.*could pass through"),  # tunnels
        ({"name": "tiny", "diameter_m": 0.005}, r"robot type 'tiny'.*robot radius"),  # thinner than a substep's move
        ({"name": "blind", "ir_min_range_m": 1.0}, r"robot type 'blind'.*ir_max_range_m.*must exceed ir_min_range_m"),
        ({"name": "heavy", "mass_kg": -1.0}, r"robot type 'heavy'.*RobotConfig.mass_kg"),
        ({"name": "odd", "max_speed_mps": "quick"}, r"RobotType 'odd'.max_speed_mps"),
        ({"name": "default"}, r"RobotType.name = 'default'"),
        ({"name": ""}, r"RobotType.name"),
        ({"name": "x", "radius_m": 0.1}, r"unknown field.*radius_m"),
    ],
)
def test_each_type_is_validated_like_the_base_robot(robot_type, message):
    with pytest.raises(ValueError, match=message):
        swarm_env.make_config("one_node_4").with_overrides(types=[robot_type])


def test_unused_types_are_validated_too():
    base = swarm_env.make_config("one_node_4")
    with pytest.raises(ValueError, match="robot type 'fast'"):
        base.with_overrides(types=[{"name": "fast", "max_speed_mps": 40.0}])
    with pytest.raises(ValueError, match=r"repeated: \['a'\]"):
        RobotConfig(types=({"name": "a"}, {"name": "a"}))


@pytest.mark.parametrize(
    ("robot_types", "message"),
    [
        ([["default", 3]], r"counts sum to 3; they must sum to n_robots = 4"),
        ([["default", 0], ["default", 4]], r"count of 'default' must be an integer >= 1"),
        ([["default"]], r"\(type name, count\) pairs"),
        ([[3, 4]], r"3 is not a type name"),
        ("default", r"NodeSpec.robot_types"),
    ],
)
def test_node_type_counts_are_checked(robot_types, message):
    with pytest.raises(ValueError, match=message):
        NodeSpec(n_robots=4, robot_types=robot_types)
