"""Per-robot parameter arrays (``swarm_env/robots.py``): what :func:`swarm_env.robot_params`
returns without building an env, and that the engine reads them per robot: a different value
planted in one robot's row changes that robot (where it is observable) and leaves every other
robot's numbers bit for bit as they were.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import line_config

import swarm_env
from swarm_env import world as world_module
from swarm_env.robots import RobotParams

# field -> where its one value lives in the config
SCALARS = {
    "radius_m": lambda c: c.robot.diameter_m / 2.0,
    "mass_kg": lambda c: c.robot.mass_kg,
    "moment_kgm2": lambda c: 0.5 * c.robot.mass_kg * (c.robot.diameter_m / 2.0) ** 2,
    "max_speed_mps": lambda c: c.robot.max_speed_mps,
    "max_turn_rate_radps": lambda c: c.robot.max_turn_rate_radps,
    "max_drive_force_n": lambda c: c.robot.max_drive_force_n,
    "max_drive_torque_nm": lambda c: c.robot.max_drive_torque_nm,
    "ir_min_range_m": lambda c: c.sensors.ir_min_range_m,
    "ir_max_range_m": lambda c: c.sensors.ir_max_range_m,
    "comm_range_m": lambda c: c.sensors.comm_range_m,
    "active_tx_hz": lambda c: c.radio.radio_active_tx_hz,
    "inactive_tx_hz": lambda c: c.radio.radio_inactive_tx_hz,
    "battery_capacity_j": lambda c: c.energy.battery_capacity_j,
}

OVERRIDES = [
    {},
    {"diameter_m": 0.2, "mass_kg": 1.5, "max_speed_mps": 0.35},
    {"comm_range_m": 1.25, "ir_max_range_m": 0.6, "ir_min_range_m": 0.05, "battery_capacity_j": 50.0},
    {"radio_active_tx_hz": 3.0, "radio_inactive_tx_hz": 0.0, "max_drive_torque_nm": 0.2},
]


@pytest.mark.parametrize("scenario", ["one_node_4", "four_nodes_10"])
@pytest.mark.parametrize("overrides", OVERRIDES)
def test_robot_params_are_the_config_scalars_for_every_robot_without_building_an_env(monkeypatch, scenario, overrides):
    def forbidden(*args, **kwargs):
        raise AssertionError("robot_params built an env")

    for target in (world_module.World, world_module.SharedWorld, swarm_env.SwarmVectorEnv, swarm_env.SwarmEnv):
        monkeypatch.setattr(target, "__init__", forbidden)
    config = swarm_env.make_config(scenario).with_overrides(**overrides)
    params = swarm_env.robot_params(config)
    assert isinstance(params, RobotParams)
    assert set(params.as_dict()) == set(SCALARS)
    for name, scalar in SCALARS.items():
        values = getattr(params, name)
        assert values.shape == (config.n_robots,) and values.dtype == np.float64, name
        assert (values == scalar(config)).all(), name  # exactly the scalar
        assert not values.flags.writeable, name


def test_tile_repeats_the_robots_copy_by_copy_and_value_collapses_only_equal_arrays():
    params = swarm_env.robot_params(line_config(1, 3))
    varied = params.replace(max_speed_mps=np.array([0.1, 0.2, 0.3]))
    tiled = varied.tile(2)
    assert tiled.max_speed_mps.tolist() == [0.1, 0.2, 0.3, 0.1, 0.2, 0.3]  # row m N + i
    assert tiled.rows(slice(3, 6)).max_speed_mps.tolist() == [0.1, 0.2, 0.3]
    assert params.value("max_speed_mps") == 0.2 and isinstance(params.value("max_speed_mps"), float)
    assert varied.value("max_speed_mps") is varied.max_speed_mps


@pytest.mark.parametrize(
    ("field", "values", "message"),
    [
        ("radius_m", [0.05, 0.0, 0.05], "radius_m must be >= 1e-09"),
        ("mass_kg", [1.0, np.nan, 1.0], "mass_kg must hold finite numbers"),
        ("active_tx_hz", [1.0, -1.0, 1.0], "active_tx_hz must be >= 0"),
        ("comm_range_m", [[2.0, 2.0, 2.0]], "comm_range_m must be a 1-D array"),
        ("max_speed_mps", [0.2, 0.2], "one entry per robot"),
    ],
)
def test_bad_parameter_arrays_are_refused_naming_the_field(field, values, message):
    params = swarm_env.robot_params(line_config(1, 3))
    with pytest.raises(ValueError, match=message):
        params.replace(**{field: np.array(values)})
    params.replace(inactive_tx_hz=np.zeros(3))  # a silent robot is allowed


def _plant(venv: swarm_env.SwarmVectorEnv, field: str, row: int, value: float) -> None:
    """Give robot row ``row`` (copy by copy) its own ``field`` (a private override)."""
    values = getattr(venv._row_params, field).copy()
    values[row] = value
    venv._row_params = venv._row_params.replace(**{field: values})


def _pair(n_envs: int = 2, **overrides) -> tuple[swarm_env.SwarmVectorEnv, swarm_env.SwarmVectorEnv]:
    config = swarm_env.make_config("four_nodes_10").with_overrides(max_cycles=40, **overrides)
    pair = swarm_env.SwarmVectorEnv(config, n_envs=n_envs), swarm_env.SwarmVectorEnv(config, n_envs=n_envs)
    for venv in pair:
        venv.reset(seed=7)
    return pair


def test_a_planted_max_speed_scales_only_that_robots_commanded_speed():
    plain, planted = _pair(activation="simultaneous")
    n = plain.n_robots
    row = n + 3  # robot 3 of copy 1
    _plant(planted, "max_speed_mps", row, 0.05)
    _plant(planted, "max_turn_rate_radps", row, 1.0)
    actions = np.full((2, n, 2), 0.5)
    plain.step(actions)
    planted.step(actions)
    speed, turn = planted.commands.speed_mps, planted.commands.turn_rate_radps
    assert speed[row] == 0.5 * 0.05 and turn[row] == 0.5 * 1.0
    others = np.arange(2 * n) != row
    np.testing.assert_array_equal(speed[others], plain.commands.speed_mps[others])
    np.testing.assert_array_equal(turn[others], plain.commands.turn_rate_radps[others])
    assert (plain.commands.speed_mps == 0.5 * 0.2).all()  # the default: the config's limit


def test_unplanted_params_leave_the_engine_bit_identical_to_a_fresh_env():
    # replacing the arrays by equal ones changes nothing at all
    plain, replaced = _pair()
    for field in SCALARS:
        _plant(replaced, field, 0, float(getattr(replaced._row_params, field)[0]))
    rng = np.random.default_rng(3)
    for _ in range(8):
        actions = rng.uniform(-1.0, 1.0, size=(2, plain.n_robots, 2))
        a, b = plain.step(actions), replaced.step(actions)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])


# -- physics: shapes, bodies and drive joints per robot -----------------------------------------

PLANTED_BODY = {"radius_m": 0.12, "mass_kg": 0.8, "moment_kgm2": 0.004, "max_drive_force_n": 5.0,
                "max_drive_torque_nm": 0.3}


def _varied(params: RobotParams, row: int, planted: dict[str, float]) -> RobotParams:
    arrays = {}
    for name, value in planted.items():
        values = getattr(params, name).copy()
        values[row] = value
        arrays[name] = values
    return params.replace(**arrays)


def _bodies_and_joints(space, bodies):
    """Per body (in the given order): (mass, moment, shape radius, pivot max force, gear max force)."""
    shape_of = {shape.body: shape for shape in space.shapes if hasattr(shape, "robot_index")}
    joints = {}
    for constraint in space.constraints:
        joints.setdefault(constraint.b, {})[type(constraint).__name__] = constraint.max_force
    return [(b.mass, b.moment, shape_of[b].radius, joints[b]["PivotJoint"], joints[b]["GearJoint"]) for b in bodies]


def _expected(params: RobotParams) -> list[tuple[float, ...]]:
    return list(zip(params.mass_kg.tolist(), params.moment_kgm2.tolist(), params.radius_m.tolist(),
                    params.max_drive_force_n.tolist(), params.max_drive_torque_nm.tolist()))


def test_a_world_builds_each_robot_from_its_own_parameters():
    config = line_config(1, 3)
    params = _varied(swarm_env.robot_params(config), 1, PLANTED_BODY)
    positions, headings = np.array([[0.5, 0.5], [1.0, 0.5], [1.5, 0.5]]), np.zeros(3)
    world = world_module.World(config.robot, config.arena, config.physics, config.control.dynamics,
                               positions, headings, params=params)
    assert _bodies_and_joints(world.space, world._robot_bodies) == _expected(params)
    world.reset(positions, headings)  # the next episode keeps them
    assert _bodies_and_joints(world.space, world._robot_bodies) == _expected(params)
    default = world_module.World(config.robot, config.arena, config.physics, config.control.dynamics,
                                 positions, headings)
    assert _bodies_and_joints(default.space, default._robot_bodies) == _expected(swarm_env.robot_params(config))


def test_a_shared_world_builds_each_row_from_its_own_parameters_across_spaces():
    config = line_config(1, 3)
    params = _varied(swarm_env.robot_params(config).tile(3), 7, PLANTED_BODY)  # robot 1 of copy 2
    world = world_module.SharedWorld(config.robot, config.arena, config.physics, config.control.dynamics, 3, 3,
                                     copies_per_space=2, params=params)
    positions = np.tile([[0.5, 0.5], [1.0, 0.5], [1.5, 0.5]], (3, 1, 1))
    world.reset_copies([0, 1, 2], positions, np.zeros((3, 3)))
    found = []
    for block in world._blocks:
        for bodies in block.copy_bodies:
            found += _bodies_and_joints(block.space, bodies)
    assert found == _expected(params)


def test_a_planted_radius_makes_contact_only_where_that_robot_reaches():
    # centres 0.2 m apart: two default bodies (0.055 m) are clear; with robot 1 at 0.16 m the
    # pair 0-1 overlaps, robot 2 (far away) stays clear
    config = line_config(1, 3)
    positions, headings = np.array([[1.0, 1.0], [1.2, 1.0], [2.5, 1.0]]), np.zeros(3)
    counts = {}
    for radius in (None, 0.16):
        params = swarm_env.robot_params(config)
        if radius is not None:
            params = _varied(params, 1, {"radius_m": radius})
        world = world_module.World(config.robot, config.arena, config.physics, config.control.dynamics,
                                   positions, headings, params=params)
        world.substep_kinematic(np.zeros(3), np.zeros(3))
        counts[radius] = world.pop_contacts()[0].tolist()
    assert counts == {None: [0, 0, 0], 0.16: [1, 1, 0]}


def test_a_planted_battery_capacity_empties_and_stops_only_that_robot():
    # idle draw alone is 0.2 W x 0.1 s = 0.02 J per step: a 0.05 J battery is flat after 3 steps
    plain, planted = _pair(activation="simultaneous", battery_depletion=True)
    n = plain.n_robots
    _plant(planted, "battery_capacity_j", 2, 0.05)  # robot 2 of copy 0
    actions = np.full((2, n, 2), 0.5)
    for _ in range(5):
        a, b = plain.step(actions), planted.step(actions)
    frac = b.info["battery_frac"]
    assert frac[0, 2] == 0.0 and (np.delete(frac[0], 2) > 0.99).all()
    assert (planted.commands.normalised[2] == 0.0).all()  # stopped
    assert (np.delete(planted.commands.normalised[:n], 2, axis=0) != 0.0).all()
    assert b.info["packets_sent"][0, 2] == 0 and (np.delete(b.info["packets_sent"][0], 2) == 1).all()
    np.testing.assert_array_equal(a[0][1], b[0][1])  # the other copy: bit for bit
    np.testing.assert_array_equal(a.info["battery_frac"][1], frac[1])
