"""Configuration: validation with clear errors, overrides, YAML/JSON round trips, scenarios."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import swarm_env
from swarm_env import config as C
from swarm_env.formations import slot_offsets
from swarm_env.scenarios import SCENARIOS, scenario_config


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_yaml_and_json_round_trip(name):
    cfg = scenario_config(name)
    assert C.SwarmConfig.from_yaml(cfg.to_yaml()) == cfg
    assert C.SwarmConfig.from_json(cfg.to_json()) == cfg


def test_round_trip_with_obstacles_and_enums():
    cfg = scenario_config("one_node_4").with_overrides(
        activation="simultaneous",
        fusion="fixed",
        arena={"obstacles": (C.Obstacle(kind="box", center_xy_m=(0.5, 0.5), size_xy_m=(0.2, 0.4)),)},
    )
    back = C.SwarmConfig.from_yaml(cfg.to_yaml())
    assert back == cfg
    assert back.activation.activation is C.Activation.SIMULTANEOUS
    assert back.arena.obstacles[0].kind is C.ObstacleKind.BOX


def test_field_names_are_unique_across_sections():
    owners = C._field_owners()
    assert owners["noise"] == "sensors" and owners["activation"] == "activation"


def test_flat_overrides_reach_the_right_section():
    env = swarm_env.parallel_env("four_nodes_10", n_robots=50, activation="simultaneous", noise=False)
    assert len(env.possible_agents) == 50
    assert env.config.activation.activation is C.Activation.SIMULTANEOUS
    assert env.config.sensors.noise is False


def test_lists_become_the_tuples_of_tuple_fields():
    listed = C.SwarmConfig().with_overrides(
        activation_order=[0], spawn_region_m=[0.1, 0.1, 1.5, 1.5], arena={"obstacles": [{"kind": "circle"}]}
    )
    tupled = C.SwarmConfig().with_overrides(
        activation_order=(0,), spawn_region_m=(0.1, 0.1, 1.5, 1.5), arena={"obstacles": (C.Obstacle(),)}
    )
    assert listed == tupled and hash(listed) == hash(tupled)
    assert listed.activation.activation_order == (0,) and listed.arena.obstacles == (C.Obstacle(),)
    assert isinstance(listed.formation.spawn_region_m, tuple)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("max_cycles=300", ("max_cycles", 300)),
        (" noise = false", ("noise", False)),
        ("activation=simultaneous", ("activation", "simultaneous")),
        ("activation_order=[0, 2, 1, 3]", ("activation_order", [0, 2, 1, 3])),
        ("ppo.n_steps=64", ("ppo.n_steps", 64)),
        ("residual.gate_clearance_m=0.2", ("residual.gate_clearance_m", 0.2)),
        ("eval.budget_from=", ("eval.budget_from", None)),
        ("note=a=b", ("note", "a=b")),
    ],
)
def test_parse_assignment_reads_yaml_values(text, expected):
    assert C.parse_assignment(text) == expected


@pytest.mark.parametrize("text", ["max_cycles", "=3", "1a=2", "a.=1", "a..b=1", "a b=1", "-x=1"])
def test_parse_assignment_rejects_bad_keys_naming_the_form(text):
    with pytest.raises(ValueError, match=r"is not KEY=VALUE with KEY an identifier or dotted identifiers"):
        C.parse_assignment(text)


def test_parse_assignment_rejects_bad_yaml():
    with pytest.raises(ValueError, match=r"'k=\[1,': the value after '=' is not valid YAML"):
        C.parse_assignment("k=[1,")


@pytest.mark.parametrize(
    ("overrides", "fragment"),
    [
        ({"n_robots": 0}, "n_robots"),
        ({"n_robots": -3}, "n_robots"),
        ({"dt_s": 0.0}, "dt_s"),
        ({"dt_s": -0.1}, "dt_s"),
        ({"ir_dropout_prob": 1.5}, "ir_dropout_prob"),
        ({"ir_outlier_prob": -0.1}, "ir_outlier_prob"),
        ({"ir_crosstalk_per_emitter": 1.5}, "ir_crosstalk_per_emitter"),
        ({"activation": "sometimes"}, "'alternating'"),
        ({"no_such_field": 1}, "no_such_field"),
        ({"fusion_alpha": 2.0}, "fusion_alpha"),
        ({"max_cycles": 0}, "max_cycles"),
        ({"substeps": 0}, "substeps"),
        ({"n_neighbours": 0}, "n_neighbours"),
    ],
)
def test_invalid_config_raises_naming_the_field(overrides, fragment):
    with pytest.raises(ValueError, match=fragment):
        swarm_env.parallel_env("four_nodes_10", **overrides)


def test_unknown_scenario_lists_valid_names():
    with pytest.raises(ValueError, match="four_nodes_10"):
        swarm_env.parallel_env("pentagon_7")


def test_unknown_shape_name():
    with pytest.raises(ValueError, match="shape"):
        C.NodeSpec(shape="hexagon")


def test_more_robots_than_explicit_slots():
    with pytest.raises(ValueError, match="n_robots"):
        C.NodeSpec(shape="points", n_robots=3, points_m=((0, 0), (0.3, 0)))


def test_activation_order_must_cover_nodes():
    with pytest.raises(ValueError, match="activation_order"):
        swarm_env.parallel_env("four_nodes_10", activation_order=(0, 1))


def test_config_is_frozen():
    cfg = scenario_config()
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.sensors.noise = False  # type: ignore[misc]


def test_derived_values_are_properties():
    cfg = scenario_config()
    assert cfg.physics.substep_s == pytest.approx(cfg.physics.dt_s / cfg.physics.substeps)
    assert cfg.robot.radius_m == pytest.approx(0.055)


@pytest.mark.parametrize("name", sorted(SCENARIOS))
@pytest.mark.parametrize("n", [1, 3, 37, 120])
def test_scaling_gives_exactly_n_robots_inside_the_arena(name, n):
    cfg = scenario_config(name, n_robots=n)
    assert cfg.n_robots == n
    env = swarm_env.SwarmEnv(cfg)
    env.reset(seed=0)
    pos = env.positions_m
    assert np.all(pos > 0) and np.all(pos[:, 0] < cfg.arena.width_m) and np.all(pos[:, 1] < cfg.arena.height_m)
    slots = env.slots_m
    assert np.all(slots[:, 0] > 0) and np.all(slots[:, 0] < cfg.arena.width_m)


def test_presets_match_the_paper():
    assert scenario_config("one_node_4").n_nodes == 1
    four = scenario_config("four_nodes_10")
    assert (four.n_robots, four.n_nodes) == (10, 4)
    # A triangle of triangles: every slot has a neighbour exactly one spacing away.
    env = swarm_env.SwarmEnv(four)
    env.reset(seed=0)
    slots = env.slots_m
    d = np.linalg.norm(slots[:, None] - slots[None], axis=2) + np.eye(10) * 9
    assert np.allclose(d.min(axis=1), 0.30)
    assert scenario_config("square_10").n_nodes == 4
    assert scenario_config("dense_20").n_robots == 20


@pytest.mark.parametrize("shape", ["ring", "triangle", "square", "line"])
@pytest.mark.parametrize("n", [2, 3, 4, 7])
def test_slot_shapes_keep_the_spacing(shape, n):
    offsets = slot_offsets(C.NodeSpec(shape=shape, n_robots=n, spacing_m=0.3))
    consecutive = np.linalg.norm(np.diff(offsets, axis=0), axis=1)
    if shape in ("ring", "line"):
        assert np.allclose(consecutive, 0.3)
    else:
        # Spaced 0.3 m along the perimeter: straight gaps shrink only where they cut a corner.
        assert np.all(consecutive <= 0.3 + 1e-9) and np.all(consecutive >= 0.15)
    assert np.allclose(offsets.mean(axis=0), 0.0, atol=0.3)


def test_triangle_of_three_is_equilateral_with_the_spacing():
    offsets = slot_offsets(C.NodeSpec(shape="triangle", n_robots=3, spacing_m=0.3))
    d = np.linalg.norm(offsets[:, None] - offsets[None], axis=2)
    assert np.allclose(d[np.triu_indices(3, 1)], 0.3)
    assert np.allclose(offsets.mean(axis=0), 0.0, atol=1e-12)


def test_docs_config_reference_is_up_to_date():
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "docs" / "config.md"
    assert path.read_text() == C.reference_markdown(), (
        "regenerate: python -c \"from swarm_env.config import reference_markdown as r; print(r(), end='')\" > docs/config.md"
    )
