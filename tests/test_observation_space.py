"""Observations stay inside the observation space for randomised configs and actions."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import swarm_env
from swarm_env.observation import ObsLayout


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    scenario=st.sampled_from(sorted(swarm_env.SCENARIOS)),
    n_robots=st.one_of(st.none(), st.integers(1, 30)),
    noise=st.booleans(),
    fusion=st.sampled_from(["inverse_variance", "fixed"]),
    activation=st.sampled_from(["alternating", "simultaneous"]),
    heading_bias=st.sampled_from([0.0, 0.26]),
    n_neighbours=st.integers(1, 8),
    comm_range=st.floats(0.3, 4.0),
    seed=st.integers(0, 2**31 - 1),
)
def test_observations_inside_the_space(scenario, n_robots, noise, fusion, activation, heading_bias, n_neighbours, comm_range, seed):
    env = swarm_env.parallel_env(
        scenario,
        n_robots=n_robots,
        noise=noise,
        fusion=fusion,
        activation=activation,
        heading_bias_rms_rad=heading_bias,
        n_neighbours=n_neighbours,
        comm_range_m=comm_range,
        max_cycles=40,
    )
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    space = env.observation_space(env.possible_agents[0])
    while True:
        for agent, value in obs.items():
            assert value.dtype == np.float32 and space.contains(value), (agent, value)
        if not env.agents:
            break
        # Extreme actions too: out-of-box values must be clipped, not break the bounds.
        actions = {a: (rng.uniform(-3, 3, 2)).astype(np.float32) for a in env.agents}
        obs, *_ = env.step(actions)
    assert env.state_space.contains(env.state())


def test_layout_names_cover_the_vector_exactly():
    layout = ObsLayout(n_neighbours=4, range_bound_m=4.0, vector_bound_m=5.0)
    covered = np.zeros(layout.size, dtype=int)
    for name in layout.names:
        covered[layout.slices[name]] += 1
    assert np.all(covered == 1)
    assert layout.get(np.zeros((3, layout.size)), "nbr_range_m").shape == (3, 4)
    assert layout.get(np.zeros((3, layout.size)), "beacon_range_m").shape == (3,)


def test_layout_reads_what_the_sensors_measured():
    env = swarm_env.parallel_env("four_nodes_10", noise=False)
    obs, _ = env.reset(seed=3)
    batch = np.stack([obs[a] for a in env.possible_agents])
    layout = env.obs_layout
    # Ideal sensors: ranges are the true centre distances to the listed neighbours.
    pos = env.positions_m
    nbr = env.sensed_neighbours
    true = np.linalg.norm(pos[:, None, :] - pos[np.maximum(nbr, 0)], axis=2)
    valid = layout.get(batch, "nbr_valid") > 0.5
    assert np.allclose(layout.get(batch, "nbr_range_m")[valid], true[valid], atol=1e-5)
    # The slot vector, rotated back to the arena frame, points at the true slot.
    heading = env.headings_rad
    body = np.stack([layout.get(batch, "slot_body_x_m"), layout.get(batch, "slot_body_y_m")], axis=1)
    c, s = np.cos(heading), np.sin(heading)
    world = np.stack([c * body[:, 0] - s * body[:, 1], s * body[:, 0] + c * body[:, 1]], axis=1)
    assert np.allclose(pos + world, env.slots_m, atol=1e-5)


def test_unknown_field_lists_the_fields():
    layout = ObsLayout(n_neighbours=2, range_bound_m=4.0, vector_bound_m=5.0)
    try:
        layout.get(np.zeros(layout.size), "speed")
    except KeyError as error:
        assert "beacon_range_m" in str(error)
    else:  # pragma: no cover
        raise AssertionError("no error")


@pytest.mark.parametrize("overrides", [{}, {"radio_mac": "aloha"}, {"n_neighbours": 3}, {"comm_range_m": 0.8}])
@pytest.mark.parametrize("scenario", ["four_nodes_10", "dense_20", "moving_four_nodes_10"])
def test_obs_layout_of_a_config_is_the_envs_without_building_one(monkeypatch, scenario, overrides):
    config = swarm_env.make_config(scenario, **overrides)
    expected = swarm_env.SwarmEnv(config).obs_layout

    def no_world(*args, **kwargs):
        raise AssertionError("obs_layout(config) built a world")

    monkeypatch.setattr("swarm_env.world.World.__init__", no_world)
    layout = swarm_env.obs_layout(config)
    assert layout == expected
    assert layout.names == expected.names and layout.size == expected.size
    assert (layout.age_bound_s is None) == ("radio_mac" not in overrides)
