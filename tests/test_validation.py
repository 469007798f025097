"""Every input validated: config fields, physics validity, robot counts, YAML shapes, hyperparameters.

A bad value raises ``ValueError`` naming the field and what is allowed; a valid one runs validly
(robots never leave the arena, observations and ``state()`` stay in their spaces).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import swarm_env
from swarm_env import SwarmConfig
from swarm_env.config import MAX_MAGNITUDE, MAX_ROBOTS, SUBSTEP_TRAVEL_FRACTION, substep_travel_m


@pytest.mark.parametrize(
    ("overrides", "field"),
    [
        ({"dt_s": 1e300}, "PhysicsConfig.dt_s"),
        ({"mass_kg": math.inf}, "RobotConfig.mass_kg"),
        ({"comm_range_m": 2 * MAX_MAGNITUDE}, "SensorConfig.comm_range_m"),
        ({"ir_foldback": "no"}, "SensorConfig.ir_foldback"),
        ({"noise": 1}, "SensorConfig.noise"),
        ({"terminate_on_success": "yes"}, "EpisodeConfig.terminate_on_success"),
        ({"max_cycles": 2.5}, "EpisodeConfig.max_cycles"),
        ({"substeps": True}, "PhysicsConfig.substeps"),
        ({"n_neighbours": 500}, "SensorConfig.n_neighbours"),
        ({"spawn_region_m": (0.0, 0.0, 4.0, 1.0)}, "FormationConfig.spawn_region_m"),
        ({"activation_order": 3}, "ActivationConfig.activation_order"),
        ({"obstacles": 5}, "ArenaConfig.obstacles"),
        ({"nodes": ({"n_robots": 2, "colour": "red"},)}, "FormationConfig.nodes[0]"),
        ({"nodes": ({"beacon_xy_m": (5.0, 1.0)},)}, "beacon_xy_m"),
        ({"nodes": ({"beacon_xy_m": (1.0, 1.0), "waypoints_m": ((1.0, 9.0),), "beacon_speed_mps": 0.1},)}, "waypoints_m"),
        ({"dt_s": 2.0}, "PhysicsConfig.substeps"),
        ({"max_speed_mps": 5.0}, "PhysicsConfig.substeps"),
        ({"max_drive_force_n": 100.0}, "PhysicsConfig.substeps"),
    ],
)
def test_bad_config_values_name_the_field(overrides, field):
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
        swarm_env.make_config(**overrides)


@pytest.mark.parametrize("text", ["nodes: 4", "obstacles: 5", "activation_order: 3", "spawn_region_m: 5"])
def test_yaml_shape_mistakes_name_the_field(text):
    key, value = text.split(": ")
    section = {"nodes": "formation", "obstacles": "arena", "activation_order": "activation", "spawn_region_m": "formation"}[key]
    with pytest.raises(ValueError, match=f"{section}.{key} = {value} is invalid: expected a list"):
        SwarmConfig.from_yaml(f"{section}:\n  {text}\n")


def test_numpy_scalars_are_accepted_and_stored_as_python_numbers():
    config = swarm_env.make_config(n_robots=np.int64(6), substeps=np.int32(5), mass_kg=np.float64(0.3), noise=np.bool_(False))
    assert config.n_robots == 6 and type(config.physics.substeps) is int and config.physics.substeps == 5
    assert type(config.robot.mass_kg) is float and config.sensors.noise is False
    assert config == SwarmConfig.from_yaml(config.to_yaml())  # still round-trips


@pytest.mark.parametrize("count", [MAX_ROBOTS + 1, 10**6, 0, 2.5, True, "10"])
def test_robot_counts_are_checked_before_anything_is_built(count):
    with pytest.raises(ValueError, match=rf"n_robots = .* must be an integer in 1\.\.{MAX_ROBOTS:,}"):
        swarm_env.make_config(n_robots=count)


def test_the_substep_limit_names_the_substeps_that_would_work():
    with pytest.raises(ValueError, match="use substeps >= (\\d+)") as info:
        swarm_env.make_config(dt_s=0.5)
    needed = int(info.value.args[0].split("use substeps >= ")[1].split(",")[0])
    config = swarm_env.make_config(dt_s=0.5, substeps=needed)  # exactly enough
    limit = SUBSTEP_TRAVEL_FRACTION * min(config.robot.radius_m, config.arena.wall_thickness_m)
    assert substep_travel_m(config.robot, config.physics) <= limit
    with pytest.raises(ValueError):
        swarm_env.make_config(dt_s=0.5, substeps=needed - 1)


def _min_substeps(dt_s: float, speed: float, force: float) -> int:
    for substeps in range(1, 1001):
        try:
            swarm_env.make_config(dt_s=dt_s, max_speed_mps=speed, max_drive_force_n=force, substeps=substeps)
            return substeps
        except ValueError:
            continue
    raise AssertionError("no valid substeps")


@pytest.mark.parametrize("dynamics", ["kinematic", "dynamic"])
@pytest.mark.parametrize(("dt_s", "speed", "force"), [(0.05, 0.2, 2.0), (0.2, 0.5, 2.0), (0.5, 1.0, 5.0), (0.1, 2.0, 20.0)])
def test_valid_physics_keeps_every_robot_inside_the_arena(dt_s, speed, force, dynamics):
    """Robots driven full speed into the walls and each other never leave the arena."""
    substeps = _min_substeps(dt_s, speed, force)
    extra = {"low_level": "none"} if dynamics == "dynamic" else {}
    env = swarm_env.parallel_env("dense_20", dt_s=dt_s, max_speed_mps=speed, max_drive_force_n=force,
                                 substeps=substeps, dynamics=dynamics, max_cycles=120, **extra)
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(0)
    radius, width, height = env.config.robot.radius_m, env.config.arena.width_m, env.config.arena.height_m
    # Contacts are soft: robots pressed into a wall by the others sink in by up to ~7 mm at
    # these speeds and forces (0 at the defaults); passing through (the dt_s = 2 s failure this
    # guards against ended 5 m outside) would move a centre past the wall.
    slack = 0.5 * radius
    while env.agents:
        # mostly full speed ahead, turning rarely: robots pile into the walls and each other
        actions = np.column_stack([np.ones(20), rng.choice([0.0, 0.0, 0.0, 1.0, -1.0], 20)])
        obs, *_ = env.step(dict(zip(env.agents, actions)))
        p = env.positions_m
        assert np.all(p >= radius - slack) and np.all(p[:, 0] <= width - radius + slack), env.time_s
        assert np.all(p[:, 1] <= height - radius + slack), env.time_s
        assert env.state_space.contains(env.state())
        space = env.observation_space(env.possible_agents[0])
        assert all(space.contains(o) for o in obs.values())


@pytest.mark.parametrize(
    ("override", "message"),
    [
        (("ppo.gamma", 2), "ppo.gamma = 2 is invalid: must be a discount in (0, 1]"),
        (("ppo.n_steps", 0), "ppo.n_steps = 0 is invalid"),
        (("ppo.batch_size", 64.5), "ppo.batch_size = 64.5 is invalid"),
        (("ppo.learning_rate", "3e-4"), "write it with a decimal point"),
        (("policy.net_arch", "big"), "policy.net_arch = 'big' is invalid"),
        (("policy.activation_fn", "gelu"), "policy.activation_fn = 'gelu' is invalid"),
        (("normalize.clip_obs", -1), "normalize.clip_obs = -1 is invalid"),
        (("residual.scale", 0), "residual.scale = 0 is invalid"),
        (("eval.episodes", 0), "eval.episodes = 0 is invalid"),
        (("n_copies", True), "n_copies = True is invalid"),
    ],
)
def test_bad_hyperparameters_name_the_key(override, message):
    from training.hyperparameters import HYPERPARAMS_FILE, load_hyperparams

    with pytest.raises(ValueError, match=re.escape(message)):
        load_hyperparams(HYPERPARAMS_FILE, "four_nodes_10", [override])


def test_the_packaged_hyperparameters_pass_their_own_checks():
    from swarm_env import SCENARIOS
    from training.hyperparameters import HYPERPARAMS_FILE, load_hyperparams

    for scenario in SCENARIOS:
        load_hyperparams(HYPERPARAMS_FILE, scenario)


# None is the dead agents' action: a live agent may not give it either
@pytest.mark.parametrize("bad", [np.array([np.nan, 0.0]), np.array([0.0, np.inf]), np.zeros(3), "fast", None])
def test_the_aec_form_refuses_a_bad_action_when_given_and_stays_usable(bad):
    env = swarm_env.env(max_cycles=3)
    env.reset(seed=0)
    env.step(np.zeros(2))  # robot_0 acts; robot_1 is next
    with pytest.raises(ValueError, match="the action of robot_1"):
        env.step(bad)
    assert env.agent_selection == "robot_1"  # nothing stored, nobody skipped
    steps = 0
    for agent in env.agent_iter():
        _, _, terminated, truncated, _ = env.last()
        env.step(None if terminated or truncated else np.zeros(2))
        steps += 1
    assert steps == 3 * 10 - 1 + 10  # the rest of the 3 cycles, then each agent's final step


# ------------------------------------------------------------------------------------------------
# Geometry that cannot be: obstacles outside the arena, slots outside the arena
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "obstacle",
    [
        {"kind": "circle", "center_xy_m": (5.0, 1.0), "radius_m": 0.3},
        {"kind": "circle", "center_xy_m": (-0.2, -0.2), "radius_m": 0.28},  # corner gap 0.283 m > radius
        {"kind": "box", "center_xy_m": (1.6, -0.5), "size_xy_m": (0.4, 0.4)},
        {"kind": "box", "center_xy_m": (3.2 + 0.15 * math.sqrt(2) + 0.05, 1.0), "size_xy_m": (0.3, 0.3),
         "angle_rad": math.pi / 4},  # a diamond whose corner stops 5 cm short of the right wall
        {"kind": "box", "center_xy_m": (3.2 + 0.16, 2.0 + 0.16), "size_xy_m": (0.3, 0.3), "angle_rad": math.pi / 4},
        # ^ past the top-right corner: its bounding box overlaps the arena, its edge x + y = 5.3 misses (5.2, corner)
    ],
)
def test_an_obstacle_entirely_outside_the_arena_is_refused_by_its_index(obstacle):
    inside = {"kind": "circle", "center_xy_m": (0.5, 0.5), "radius_m": 0.1}
    with pytest.raises(ValueError, match=rf"ArenaConfig\.obstacles\[1\]\.center_xy_m .* entirely outside the arena"):
        swarm_env.make_config("one_node_4", obstacles=(inside, obstacle))


@pytest.mark.parametrize(
    "obstacle",
    [
        {"kind": "circle", "center_xy_m": (-0.2, 1.0), "radius_m": 0.21},  # 1 cm inside the left wall
        {"kind": "circle", "center_xy_m": (-0.2, -0.2), "radius_m": 0.29},  # reaches past the corner
        {"kind": "box", "center_xy_m": (3.2 + 0.15 * math.sqrt(2) - 0.05, 1.0), "size_xy_m": (0.3, 0.3),
         "angle_rad": math.pi / 4},  # the diamond's corner 5 cm inside
        {"kind": "box", "center_xy_m": (3.2 + 0.08, 2.0 + 0.08), "size_xy_m": (0.3, 0.3), "angle_rad": math.pi / 4},
        {"kind": "box", "center_xy_m": (1.6, 1.0), "size_xy_m": (10.0, 10.0)},  # covers the arena
    ],
)
def test_an_obstacle_overlapping_the_arena_is_accepted(obstacle):
    config = swarm_env.make_config("one_node_4", obstacles=(obstacle,))
    assert config.arena.obstacles[0].center_xy_m == obstacle["center_xy_m"]


def test_a_slot_outside_the_arena_is_refused_naming_the_node_and_the_slot():
    nodes = ({"beacon_xy_m": (1.6, 1.0), "n_robots": 4},
             {"beacon_xy_m": (1.6, 1.0), "n_robots": 2, "shape": "line", "spacing_m": 50.0})
    # a line of 2 at 50 m: slot 0 at x = 1.6 - 25 m
    with pytest.raises(ValueError, match=r"FormationConfig\.nodes\[1\]\.spacing_m = 50\.0 is invalid: slot 0 of node 1 "
                                         r"lies at \(-23\.4, 1\) m with the beacon at the start \(1\.6, 1\), outside the arena"):
        swarm_env.make_config("one_node_4", nodes=nodes)
    # a ring of 4 at 1.5 m has radius 1.06 m: fits across the 2 m height only if centred
    swarm_env.make_config("one_node_4", nodes=({"beacon_xy_m": (1.6, 1.0), "n_robots": 4, "spacing_m": 1.4},))
    with pytest.raises(ValueError, match=r"nodes\[0\]\.points_m .* slot 1 of node 0 lies at \(1\.6, 2\.1\) m"):
        swarm_env.make_config("one_node_4", nodes=({"beacon_xy_m": (1.6, 1.0), "n_robots": 2, "shape": "points",
                                                    "points_m": ((0.0, 0.0), (0.0, 1.1))},))


def test_slots_are_checked_at_every_waypoint_of_a_moving_beacon():
    node = {"beacon_xy_m": (1.6, 1.0), "n_robots": 4, "beacon_speed_mps": 0.1, "waypoints_m": ((2.0, 1.0), (3.1, 1.0))}
    with pytest.raises(ValueError, match=r"slot \d of node 0 lies at .* with the beacon at waypoint 1 \(3\.1, 1\), outside"):
        swarm_env.make_config("one_node_4", nodes=(node,))
    swarm_env.make_config("one_node_4", nodes=({**node, "waypoints_m": ((2.0, 1.0), (2.9, 1.0))},))


def test_every_scenario_preset_and_its_scaled_forms_validate():
    from swarm_env.scenarios import SCENARIOS, scenario_config

    for name in SCENARIOS:
        for n_robots in (None, 1, 7, 60):
            assert scenario_config(name, n_robots).n_robots == (n_robots or scenario_config(name).n_robots)


def test_rssi_reference_of_0_dbm_is_a_valid_strong_transmitter():
    assert swarm_env.make_config(rssi_ref_dbm=0.0).sensors.rssi_ref_dbm == 0.0
    with pytest.raises(ValueError, match="rssi_ref_dbm"):
        swarm_env.make_config(rssi_ref_dbm=math.nan)


# ------------------------------------------------------------------------------------------------
# Names: each allowed name once, and a "did you mean"
# ------------------------------------------------------------------------------------------------


def test_an_unknown_field_lists_each_allowed_name_once_and_suggests_the_close_one():
    with pytest.raises(ValueError, match="unknown config field 'nosie' \\(did you mean 'noise'") as info:
        swarm_env.make_config(nosie=False)
    allowed = info.value.args[0].split("allowed fields: ")[1].split(", ")
    assert len(allowed) == len(set(allowed)) and allowed.count("activation") == 1 and allowed == sorted(allowed)
    assert "did you mean" not in str(pytest.raises(ValueError, swarm_env.make_config, qqqqqq=1).value)


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: SwarmConfig.from_yaml("sensors:\n  nosie: false\n"), r"'nosie': did you mean 'noise'"),
        (lambda: swarm_env.make_config(sensors={"comm_rnage_m": 1.0}), r"'comm_rnage_m': did you mean 'comm_range_m'"),
        (lambda: swarm_env.make_config(nodes=({"n_robot": 2},)), r"'n_robot': did you mean 'n_robots'"),
        (lambda: swarm_env.make_config("four_node_10"), r"unknown scenario 'four_node_10' \(did you mean 'four_nodes_10'"),
    ],
)
def test_unknown_names_get_a_did_you_mean(build, message):
    with pytest.raises(ValueError, match=message):
        build()


# ------------------------------------------------------------------------------------------------
# Malformed YAML
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line"),
    [("sensors:\n  noise: false\n  comm_range_m: [1.0\n", 4), ("arena:\n  width_m: 3.0\n height_m: 2.0\n", 3),
     ("sensors: {noise: false\n", 2), ("\t- x\n", 1)],
)
def test_malformed_yaml_names_the_file_and_the_line(text, line):
    with pytest.raises(ValueError, match=rf"^runs/x/config\.yml: line {line}, column \d+: not valid YAML: "):
        SwarmConfig.from_yaml(text, source="runs/x/config.yml")
    with pytest.raises(ValueError, match=rf"^YAML text: line {line}, "):
        SwarmConfig.from_yaml(text)
