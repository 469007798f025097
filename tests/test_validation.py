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
