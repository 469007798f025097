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
    "ir_noise_frac": lambda c: c.sensors.ir_noise_frac,
    "beacon_rx_range_m": lambda c: c.sensors.comm_range_m if c.sensors.beacon_rx_range_m is None else c.sensors.beacon_rx_range_m,
    "active_tx_hz": lambda c: c.radio.radio_active_tx_hz,
    "inactive_tx_hz": lambda c: c.radio.radio_inactive_tx_hz,
    "battery_capacity_j": lambda c: c.energy.battery_capacity_j,
}

OVERRIDES = [
    {},
    {"diameter_m": 0.2, "mass_kg": 1.5, "max_speed_mps": 0.35},
    {"comm_range_m": 1.25, "ir_max_range_m": 0.6, "ir_min_range_m": 0.05, "battery_capacity_j": 50.0},
    {"beacon_rx_range_m": 0.0},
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


# -- sensing: radius, IR band and radio range per robot -----------------------------------------

from swarm_env import sensors  # noqa: E402
from swarm_env.config import SensorConfig  # noqa: E402
from swarm_env.robots import SensingParams  # noqa: E402

CLEAN_IR = SensorConfig(ir_noise_frac=0.0, ir_dropout_prob=0.0, ir_outlier_prob=0.0, fusion_gate_sigma=0.0,
                        ir_occlusion=False)
NO_GEOMETRY = sensors.OcclusionGeometry(np.zeros((0, 4)), np.zeros(0), np.zeros((0, 3)))


def _sense_three(robots: SensingParams | None):
    # robots 0 and 1 are 0.95 m apart, robot 2 0.5 m below robot 0; neighbours: each other two
    positions = np.array([[1.0, 1.0], [1.95, 1.0], [1.0, 0.5]])
    state = sensors.init_sensor_state(CLEAN_IR, 3, np.random.default_rng(0))
    neighbours = np.array([[1, 2], [0, 2], [0, 1]])
    return sensors.sense(
        CLEAN_IR, state, np.random.default_rng(1), positions_m=positions, headings_rad=np.zeros(3),
        beacon_m=np.tile([50.0, 50.0], (3, 1)), neighbour_idx=neighbours, occluder_idx=np.tile(np.arange(3), (3, 1)),
        robot_radius_m=None if robots is not None else 0.055, robots=robots, geometry=NO_GEOMETRY, step=0, dt_s=0.1,
    )


def test_ir_surface_gaps_use_both_robots_radii_and_the_band_is_the_receivers():
    uniform = SensingParams(np.full(3, 0.055), np.full(3, 0.1), np.full(3, 0.8), np.full(3, 2.0))
    plain, as_arrays = _sense_three(None), _sense_three(uniform)
    for name in ("nbr_ir_read", "nbr_ir_range_m", "nbr_range_m", "nbr_rssi_range_m"):
        np.testing.assert_array_equal(getattr(plain, name), getattr(as_arrays, name))  # bit for bit
    # gap 0-1 = 0.95 - 0.11 = 0.84 > 0.8: out of band both ways; 0-2 and 1-2 in band / out
    assert plain.nbr_ir_read.tolist() == [[False, True], [False, False], [True, False]]
    # robot 1 with a 0.1 m body: gap 0.95 - 0.155 = 0.795, in band for robots 0 and 1 alike
    bigger = _sense_three(uniform._replace(radius_m=np.array([0.055, 0.1, 0.055])))
    assert bigger.nbr_ir_read.tolist() == [[True, True], [True, False], [True, False]]
    assert bigger.nbr_ir_range_m[0, 0] == pytest.approx(0.95, abs=1e-12)  # gap + both radii
    # robot 0's own sensor reaching 0.9 m: it reads robot 1, robot 1 still does not read it
    longer = _sense_three(uniform._replace(ir_max_range_m=np.array([0.9, 0.8, 0.8])))
    assert longer.nbr_ir_read.tolist() == [[True, True], [False, False], [True, False]]
    # the other receivers' readings are untouched by robot 0's sensor
    np.testing.assert_array_equal(longer.nbr_ir_range_m[1:], plain.nbr_ir_range_m[1:])


def test_a_planted_radio_range_blinds_only_that_robot():
    plain, planted = _pair()
    n = plain.n_robots
    row = 4  # robot 4 of copy 0
    _plant(planted, "comm_range_m", row, 0.01)
    actions = np.random.default_rng(5).uniform(-1, 1, size=(4, 2, n, 2))
    for step_actions in actions:
        a, b = plain.step(step_actions), planted.step(step_actions)
    layout = plain.obs_layout
    rows_a, rows_b = a[0].reshape(2 * n, -1), b[0].reshape(2 * n, -1)
    assert (layout.get(rows_b[row], "beacon_valid") == 0).all()
    assert layout.get(rows_a[row], "beacon_valid").all()
    others = np.arange(2 * n) != row
    np.testing.assert_array_equal(rows_a[others], rows_b[others])  # robot 4 still sends and is sensed
    assert not (rows_a[row] == rows_b[row]).all()


@pytest.mark.parametrize(
    ("n_robots", "n_envs", "overrides"),
    [
        (None, 1, {}),  # dense occlusion test, one copy
        (None, 3, {"ir_crosstalk_per_emitter": 0.02, "radio_mac": "aloha"}),  # compact occlusion
        (60, 2, {}),  # tree proximity
        (300, 5, {}),  # sensed in blocks of copies
    ],
)
def test_equal_arrays_on_the_per_robot_paths_give_the_scalar_paths_bits(monkeypatch, n_robots, n_envs, overrides):
    # RobotParams.value hands out the arrays: every stage runs its per-robot branch
    config = swarm_env.make_config("four_nodes_10", n_robots=n_robots).with_overrides(max_cycles=20, **overrides)
    scalar = swarm_env.SwarmVectorEnv(config, n_envs=n_envs)
    scalar.reset(seed=11)
    monkeypatch.setattr(RobotParams, "value", lambda self, name: getattr(self, name))
    arrays = swarm_env.SwarmVectorEnv(config, n_envs=n_envs)
    arrays.reset(seed=11)
    rng = np.random.default_rng(2)
    for _ in range(4):
        actions = rng.uniform(-1, 1, size=(n_envs, scalar.n_robots, 2))
        a, b = scalar.step(actions), arrays.step(actions)
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[1], b[1])
    arrays.reset(copies=[0])  # a one-copy sensing call slices the arrays
    scalar.reset(copies=[0])
    np.testing.assert_array_equal(scalar.observations, arrays.observations)


@pytest.mark.parametrize("considered", [False, True])  # all links at once / only the considered ones
def test_a_robot_blocks_sight_lines_with_its_own_radius(considered):
    # robot 0 at the origin looks at robot 1 (1, 0); robot 2 sits 0.08 m off that line, the
    # other 297 robots far away.  Blocked only when robot 2 itself is wider than 0.08 m.
    n = 300
    positions = np.column_stack([np.arange(n) * 10.0, np.full(n, 5.0)])
    positions[:3] = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.08]]
    origin = positions.view(np.complex128)[:, 0]
    target = origin[[1] + [0] * (n - 1)][:, None]
    link = target - origin[:, None]
    occluders = np.tile([2, 1, 0], (n, 1))
    mask = np.zeros((n, 1), dtype=bool)
    mask[0] = True

    def blocked(radius):
        return sensors._line_of_sight_blocked(
            origin, target, link, np.abs(link) ** 2, occluders, radius, NO_GEOMETRY, positions, positions,
            considered=mask if considered else None,
        )[0, 0]

    radii = np.full(n, 0.055)
    assert not blocked(0.055) and not blocked(radii)
    wide_occluder, wide_observer = radii.copy(), radii.copy()
    wide_occluder[2], wide_observer[0] = 0.1, 0.1
    assert blocked(wide_occluder) and blocked(0.1)
    assert not blocked(wide_observer)


# -- the dynamic model's nominal model per robot -------------------------------------------------

from swarm_env.config import ControlConfig, RobotConfig  # noqa: E402
from swarm_env.lowlevel import TrackingController, draw_true_parameters  # noqa: E402
from swarm_env.robots import uniform_robot_params  # noqa: E402


@pytest.mark.parametrize("low_level", ["none", "nominal", "nominal+adaptive", "adaptive"])
def test_a_mixed_swarms_controller_gives_each_robot_its_own_robots_controller_bits(low_level):
    # robot 1 is heavier, faster and stronger: its row must be what a controller of a swarm
    # of such robots computes, the others what the default controller computes
    control = ControlConfig(low_level=low_level)
    default, other = RobotConfig(), RobotConfig(mass_kg=0.4, max_speed_mps=0.3, max_drive_force_n=3.0,
                                                max_drive_torque_nm=0.08)
    mixed = uniform_robot_params(default, 3)
    mixed = _varied(mixed, 1, {name: float(values[0]) for name, values in uniform_robot_params(other, 1).as_dict().items()})
    controllers = {
        "mixed": TrackingController(control, default, 3, 0.025, robots=mixed),
        "default": TrackingController(control, default, 3, 0.025),
        "other": TrackingController(control, other, 3, 0.025),
    }
    assert controllers["mixed"].input_max.shape == (3, 2) and controllers["default"].input_max.shape == (2,)
    rng = np.random.default_rng(4)
    for _ in range(30):
        args = [rng.uniform(-0.3, 0.3, 3), rng.uniform(-3, 3, 3), rng.uniform(-0.3, 0.3, 3), rng.uniform(-3, 3, 3)]
        out = {key: np.stack(c(*args)) for key, c in controllers.items()}
        np.testing.assert_array_equal(out["mixed"][:, [0, 2]], out["default"][:, [0, 2]])
        np.testing.assert_array_equal(out["mixed"][:, 1], out["other"][:, 1])
    assert not np.array_equal(out["default"][:, 1], out["other"][:, 1])


def test_true_parameters_are_drawn_around_each_robots_own_nominal_mass():
    robot = RobotConfig()
    params = _varied(uniform_robot_params(robot, 3), 2, {"mass_kg": 1.0, "moment_kgm2": 0.01})
    plain = draw_true_parameters(robot, 3, 0.2, np.random.default_rng(0))
    mixed = draw_true_parameters(robot, 3, 0.2, np.random.default_rng(0), robots=params)
    np.testing.assert_array_equal(mixed.mass_kg[:2], plain.mass_kg[:2])
    assert mixed.mass_kg[2] == pytest.approx(plain.mass_kg[2] / robot.mass_kg * 1.0, rel=1e-15)  # same factor
    assert mixed.moment_kgm2[2] == pytest.approx(plain.moment_kgm2[2] / robot.moment_kgm2 * 0.01, rel=1e-15)


def test_a_mixed_swarm_runs_the_same_on_the_exact_and_the_shared_physics(monkeypatch):
    # robot 3 of every copy is a different robot from construction on (world, drives, trackers)
    config = swarm_env.make_config("four_nodes_10").with_overrides(
        max_cycles=40, dynamics="dynamic", param_uncertainty=0.2, disturbance_frac=0.2, activation="simultaneous")
    base = swarm_env.robot_params(config)
    mixed = _varied(base, 3, {"radius_m": 0.08, "mass_kg": 0.5, "moment_kgm2": 0.0016, "max_speed_mps": 0.1,
                              "max_drive_force_n": 3.0})
    monkeypatch.setattr("swarm_env.vector.robot_params", lambda cfg: mixed)
    finals = {}
    for physics in ("exact", "shared"):
        venv = swarm_env.SwarmVectorEnv(config, n_envs=3, physics=physics)
        venv.reset(seed=[1, 2, 3])
        for _ in range(15):
            venv.step(np.full((3, venv.n_robots, 2), 0.8))
        assert (venv.commands.speed_mps.reshape(3, -1)[:, 3] == 0.8 * 0.1).all()
        finals[physics] = venv.positions_m.copy()
    np.testing.assert_allclose(finals["exact"], finals["shared"], atol=1e-9)
