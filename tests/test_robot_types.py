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


# -- the engine builds and drives each robot as its type ----------------------------------------


def _bodies(space, bodies):
    """(mass, moment, shape radius) of each body, in the given order (read back from pymunk)."""
    shape_of = {shape.body: shape for shape in space.shapes if hasattr(shape, "robot_index")}
    return [(b.mass, b.moment, shape_of[b].radius) for b in bodies]


def _expected_bodies(config: SwarmConfig, n_copies: int) -> list[tuple[float, float, float]]:
    params = swarm_env.robot_params(config)
    return list(zip(params.mass_kg.tolist(), params.moment_kgm2.tolist(), params.radius_m.tolist())) * n_copies


@pytest.mark.parametrize("physics", ["exact", "shared"])
def test_two_type_bodies_have_their_types_radii_and_masses(physics):
    config = two_type_config()
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2, physics=physics)
    venv.reset(seed=3)
    if physics == "exact":
        found = [row for world in venv._worlds for row in _bodies(world.space, world._robot_bodies)]
    else:
        found = [row for block in venv._shared_world._blocks for bodies in block.copy_bodies
                 for row in _bodies(block.space, bodies)]
    assert found == _expected_bodies(config, 2)
    assert [r for _, _, r in found[:6]] == [0.1, 0.1, 0.055, 0.04, 0.04, 0.04]
    assert [m for m, _, _ in found[:6]] == [0.8, 0.8, 0.25, 0.25, 0.25, 0.25]
    # start positions leave room for the largest body
    positions = venv.positions_m.reshape(-1, 6, 2)
    radii = swarm_env.robot_params(config).radius_m
    for copy in positions:
        gap = np.linalg.norm(copy[:, None] - copy[None], axis=2) - (radii[:, None] + radii[None])
        assert gap[~np.eye(6, dtype=bool)].min() > 0.0


def test_speed_limits_per_type_are_honoured():
    config = two_type_config(activation="simultaneous", spawn_clearance_m=0.3)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=1)
    venv.reset(seed=4)
    limits = np.array([0.1, 0.1, 0.2, 0.3, 0.3, 0.3])
    turn_limits = np.array([1.5, 1.5, 3.6, 3.6, 3.6, 3.6])
    actions = np.tile([[0.5, -0.25]], (1, 6, 1))
    for _ in range(3):
        venv.step(actions)
    np.testing.assert_array_equal(venv.commands.speed_mps, 0.5 * limits)  # closed form: action x own limit
    np.testing.assert_array_equal(venv.commands.turn_rate_radps, -0.25 * turn_limits)
    full = np.tile([[1.0, 0.0]], (1, 6, 1))
    for _ in range(3):
        venv.step(full)
    speed = venv._worlds[0].read_state().forward_speed_mps
    assert (np.abs(speed) <= limits * (1 + 1e-6)).all()
    np.testing.assert_allclose(speed, limits, rtol=0.02)  # each reaches its own limit, no more


def test_sensing_ranges_per_type():
    # the small type hears nothing beyond 0.3 m, the big type senses out to 3 m; IR noise off
    # for the big type only: its IR ranges are the true centre distances
    config = two_type_config(activation="simultaneous", ir_outlier_prob=0.0, ir_dropout_prob=0.0, ir_foldback=False,
                             ir_occlusion=False)
    short = [dict(t) for t in config.to_dict()["robot"]["types"]]
    short[1]["comm_range_m"] = 0.3
    short[0]["ir_noise_frac"] = 0.0
    config = config.with_overrides(types=short)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=1)
    venv.reset(seed=5)
    venv.step(np.zeros((1, 6, 2)))
    readings, neighbours, positions = venv.readings, venv.sensed_neighbours[0], venv.positions_m[0]
    dist = np.linalg.norm(positions[neighbours] - positions[:, None], axis=2)
    small, big = slice(3, 6), slice(0, 2)
    assert (dist[small][readings.nbr_valid[small]] <= 0.3).all()
    assert readings.nbr_valid[big].any() and (dist[big][readings.nbr_valid[big]] > 0.3).any()
    read = readings.nbr_ir_read[big]
    assert read.any()
    np.testing.assert_allclose(readings.nbr_ir_range_m[big][read], dist[big][read], rtol=0, atol=1e-12)
    read_base = readings.nbr_ir_read[2]
    assert read_base.any() and not np.allclose(readings.nbr_ir_range_m[2][read_base], dist[2][read_base], atol=1e-6)
    # the IR band is the receiver's: the big type reads out to 1.5 m surface to surface
    gaps = dist - (swarm_env.robot_params(config).radius_m[:, None] + swarm_env.robot_params(config).radius_m[neighbours])
    assert (gaps[big][read] <= 1.5).all() and (gaps[2][read_base] <= config.sensors.ir_max_range_m).all()


def test_packet_rates_per_type():
    # ALOHA: the big type sends at 5 Hz when active (p = 0.5 per step), the small type never
    rates = [dict(BIG), dict(SMALL, radio_active_tx_hz=0.0, radio_inactive_tx_hz=0.0)]
    config = two_type_config(activation="simultaneous", radio_mac="aloha").with_overrides(types=rates)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=1)
    venv.reset(seed=6)
    sent = np.zeros(6)
    for _ in range(200):
        sent += venv.step(np.zeros((1, 6, 2))).info["packets_sent"][0]
    assert sent[2] == 200  # the base robot: 10 Hz x 0.1 s = every step
    assert (sent[3:] == 0).all()
    assert (np.abs(sent[:2] - 100) < 4 * np.sqrt(200 * 0.25)).all()  # binomial(200, 0.5), 4 sigma


# -- what robots observe of types ------------------------------------------------------------


def test_one_type_leaves_the_layout_as_it_is():
    base = swarm_env.make_config("four_nodes_10")
    declared_unused = base.with_overrides(types=[BIG])
    assert swarm_env.obs_layout(declared_unused) == swarm_env.obs_layout(base)
    assert not any("type" in name for name in swarm_env.obs_layout(base).names)


@pytest.mark.parametrize("mac", ["ideal", "aloha"])
def test_each_robot_observes_its_own_type_and_its_neighbours_types(mac):
    config = two_type_config(radio_mac=mac)
    layout = swarm_env.obs_layout(config)
    assert layout.robot_types == ("default", "big", "small")
    names = ["type_default", "type_big", "type_small"]
    assert layout.scalar_names[-3:] == tuple(names)
    assert layout.neighbour_names[-3:] == tuple(f"nbr_{name}" for name in names)
    low, high = layout.bounds
    assert all((low[layout.slices[f]] == 0).all() and (high[layout.slices[f]] == 1).all() for f in layout.names if "type_" in f)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=8)
    true_type = np.array([1, 1, 0, 2, 2, 2])  # index into layout.robot_types
    rng = np.random.default_rng(0)
    for _ in range(5):
        obs = venv.step(rng.uniform(-1, 1, size=(2, 6, 2)))[0]
        own = np.stack([layout.get(obs, name) for name in names], axis=-1)  # (M, N, types)
        np.testing.assert_array_equal(own, np.broadcast_to(np.eye(3)[true_type], own.shape))
        nbr = np.stack([layout.get(obs, f"nbr_{name}") for name in names], axis=-1)  # (M, N, K, types)
        listed = layout.get(obs, "nbr_valid") > 0
        expected = np.where(listed[..., None], np.eye(3)[true_type[venv.sensed_neighbours]], 0.0)
        np.testing.assert_array_equal(nbr, expected)
        assert listed.any() and (nbr.sum(axis=-1) == listed).all()  # one type per listed neighbour, none in empty slots


def test_type_names_must_be_identifiers():
    with pytest.raises(ValueError, match="RobotType.name = 'big one' is invalid: must be an identifier"):
        RobotType(name="big one")


def test_the_render_draws_each_body_to_scale():
    from swarm_env.config import ArenaConfig, RenderConfig
    from swarm_env.render import Frame, Renderer

    renderer = Renderer(RenderConfig(), ArenaConfig(), "rgb_array")

    def draw(positions, radii):
        frame = Frame(positions_m=positions, headings_rad=np.zeros(2), robot_radius_m=radii,
                      node_of_robot=np.zeros(2, int), active_nodes=np.zeros(1, bool), ghost_m=np.full((1, 2), -100.0),
                      slots_m=positions.copy(), links=np.zeros((0, 2), int), trails_m=np.zeros((0, 2, 2)),
                      time_s=0.0, step=0, title="")  # slot under the robot: no slot line
        return renderer.draw(frame).astype(int)

    empty = draw(np.full((2, 2), -100.0), 0.055)

    def drawn_pixels(radii):
        changed = (draw(np.array([[0.8, 1.0], [2.4, 1.0]]), radii) != empty).any(axis=2)
        half = changed.shape[1] // 2
        return changed[:, :half].sum(), changed[:, half:].sum()

    same = drawn_pixels(0.055)
    assert drawn_pixels(np.array([0.055, 0.055])) == same  # an array of equal radii draws the same
    left, right = drawn_pixels(np.array([0.055, 0.11]))
    assert left == same[0] and 3.0 < right / left < 5.0  # twice the radius: about four times the area
    renderer.close()
    with pytest.raises(ValueError, match=r"robot_radius_m must be a number or \(2,\)"):
        Frame(positions_m=np.zeros((2, 2)), headings_rad=np.zeros(2), robot_radius_m=np.array([0.05, -1.0]),
              node_of_robot=np.zeros(2, int), active_nodes=np.zeros(1, bool), ghost_m=np.zeros((1, 2)),
              slots_m=np.zeros((2, 2)), links=np.zeros((0, 2), int), trails_m=np.zeros((0, 2, 2)), time_s=0.0, step=0)


def test_an_explicit_action_table_must_fit_every_type():
    base = swarm_env.make_config("one_node_4").with_overrides(action_type="discrete", action_table=[[0.15, 0.0], [0.0, 1.0]])
    with pytest.raises(ValueError, match=r"robot type 'slow'.*row 0 = \(0.15 m/s"):
        base.with_overrides(types=[{"name": "slow", "max_speed_mps": 0.1}])
    assert base.with_overrides(types=[{"name": "fast", "max_speed_mps": 0.15}]).robot.types[0].name == "fast"
