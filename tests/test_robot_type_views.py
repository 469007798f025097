"""Robot types in the views that are not the engine's: the RLlib env's rows (one shared policy,
the type in each row), the episode record and its matplotlib snapshot (bodies to scale, a
legend naming the types only with several)."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env.episodes import record_episode

BIG = {"name": "big", "diameter_m": 0.15, "max_speed_mps": 0.15}
SMALL = {"name": "small", "diameter_m": 0.08}


def typed_config(**overrides) -> swarm_env.SwarmConfig:
    """One node of 4 robots of 3 types (slots: big, default, default, small)."""
    nodes = [{"beacon_xy_m": [1.6, 1.0], "n_robots": 4, "robot_types": [["big", 1], ["default", 2], ["small", 1]]}]
    return swarm_env.make_config("one_node_4").with_overrides(types=[BIG, SMALL], formation={"nodes": nodes}, **overrides)


def test_the_rllib_rows_carry_each_robots_type_for_one_shared_policy():
    pytest.importorskip("ray.rllib")
    import training.ray_cluster  # noqa: F401 - before ray
    from training.rllib_env import SwarmRobotsVectorEnv

    config = typed_config(max_cycles=5)
    env = SwarmRobotsVectorEnv(config, n_copies=2)
    layout = env.obs_layout
    assert env.single_observation_space.shape == (layout.size,) and layout.robot_types == ("default", "big", "small")
    obs, _ = env.reset(seed=2)
    own = np.stack([layout.get(obs, f"type_{name}") for name in layout.robot_types], axis=-1)
    np.testing.assert_array_equal(own, np.tile(np.eye(3)[[1, 0, 0, 2]], (2, 1)))  # rows copy by copy, slot order
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    np.testing.assert_array_equal(obs, venv.reset(seed=2)[0].reshape(8, -1))


def test_the_episode_record_holds_radii_and_types_only_with_several_types():
    from baselines import make_controller

    plain = swarm_env.make_config("one_node_4", max_cycles=3)
    result = record_episode(plain, make_controller("potential-field", swarm_env.obs_layout(plain), plain), 0, label="pf")
    assert result.robot_radius_m is None and result.type_names == () and result.robot_type is None
    typed = typed_config(max_cycles=3)
    result = record_episode(typed, make_controller("potential-field", swarm_env.obs_layout(typed), typed), 0, label="pf")
    np.testing.assert_array_equal(result.robot_radius_m, [0.075, 0.055, 0.055, 0.04])
    assert result.type_names == ("default", "big", "small")
    np.testing.assert_array_equal(result.robot_type, [1, 0, 0, 2])


def test_the_positions_plot_draws_bodies_to_scale_with_a_legend_of_the_types(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from baselines import make_controller
    from experiments import plots

    drawn = []
    original = plots._snapshot

    def spy(ax, r, k, links, title):
        original(ax, r, k, links, title)
        drawn.append(ax)

    monkeypatch.setattr(plots, "_snapshot", spy)
    for config in (swarm_env.make_config("one_node_4", max_cycles=3), typed_config(max_cycles=3)):
        result = record_episode(config, make_controller("potential-field", swarm_env.obs_layout(config), config), 0, label="pf")
        plots.positions_plot(result, tmp_path / f"{len(result.type_names)}.png")
    plain, typed = drawn[0], drawn[2]
    assert plain.get_legend() is None
    labels = [text.get_text() for text in typed.get_legend().get_texts()]
    assert labels == ["default (d = 11 cm)", "big (d = 15 cm)", "small (d = 8 cm)"]
    bodies = [p for p in typed.patches if p.get_zorder() == 3]
    assert [b.get_radius() for b in bodies] == [0.075, 0.055, 0.055, 0.04]
    assert [b.get_hatch() for b in bodies] == ["....", "", "", "////"]  # the first type plain
    assert {p.get_radius() for p in plain.patches if p.get_zorder() == 3} == {0.055}


def test_the_docs_page_examples_are_what_the_code_does():
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "robot_types.md").read_text()
    block = re.search(r"```yaml\n(.*?)```", text, re.S).group(1)
    config = swarm_env.SwarmConfig.from_yaml(block)
    assert config.robot.types == typed_config().robot.types
    assert config.formation.nodes == typed_config().formation.nodes
    np.testing.assert_array_equal(swarm_env.robot_params(config).radius_m, [0.075, 0.055, 0.055, 0.04])
    assert "params.radius_m                           # [0.075, 0.055, 0.055, 0.04]" in text
    pytest.importorskip("torchrl")
    from swarm_env.torchrl import agent_groups

    groups = {k: [f"robot_{i}" for i in v.tolist()] for k, v in agent_groups(config, "type").items()}
    assert f"env.group_map   # {groups}" in text


def test_a_robot_that_sends_no_packets_is_never_listed_so_no_type_is_guessed():
    # the small type never transmits (ALOHA, 0 Hz): its robots are in IR range of the others but never
    # heard, so no robot lists them, and the listed neighbours' type flags are each one known type
    small = dict(SMALL, radio_active_tx_hz=0.0, radio_inactive_tx_hz=0.0)
    config = typed_config(activation="simultaneous", radio_mac="aloha").with_overrides(types=[BIG, small])
    venv = swarm_env.SwarmVectorEnv(config, n_envs=1)
    venv.reset(seed=6)
    layout = venv.obs_layout
    silent = 3  # the small robot's slot
    heard_small = np.zeros(4, bool)
    for _ in range(40):
        obs = venv.step(np.zeros((1, 4, 2)))[0][0]
        listed = layout.get(obs, "nbr_valid") > 0
        flags = np.stack([layout.get(obs, f"nbr_type_{name}") for name in layout.robot_types], axis=-1)
        assert (flags.sum(axis=-1) == listed).all()
        assert not (venv.sensed_neighbours[0] == silent)[listed].any()
        heard_small |= (layout.get(obs, "nbr_type_small") > 0).any(axis=1)
    assert not heard_small.any()
    positions = venv.positions_m[0]
    gaps = np.linalg.norm(positions - positions[silent], axis=1)[:silent]
    assert (gaps < config.sensors.ir_max_range_m).any()  # within IR range of someone all along
