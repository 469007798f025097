"""``physics="shared"``: M copies in one pymunk space.  Deterministic bit for bit (also across
processes), each copy isolated in its own region and reported in its own frame, contacts counted
per copy, partial resets, both motion models, and statistically the same episodes as the exact
path (one space per copy) under the paper's controller."""

from __future__ import annotations

import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from helpers import line_config, pursuit_actions
from scipy import stats

import swarm_env
from baselines import make_controller
from swarm_env.vector import PHYSICS_PATHS, SwarmVectorEnv
from swarm_env import world as world_module
from swarm_env.world import region_origins

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(params=["one space", "spaces of 2 copies"])
def space_size(request, monkeypatch):
    """Run with every copy in one space, and split into spaces of two copies (as larger batches
    are split by ``COPIES_PER_SPACE``): the split must not change what a copy sees."""
    if request.param == "spaces of 2 copies":
        monkeypatch.setattr(world_module, "COPIES_PER_SPACE", 2)
    return request.param


def _stream_digest(physics: str, n_envs: int, seed: int, steps: int, **overrides) -> str:
    """sha256 of the observations, rewards and infos of a random-action run (actions from ``seed``)."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=n_envs, physics=physics, **overrides)
    obs, _ = venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    digest = hashlib.sha256(obs.tobytes())
    for _ in range(steps):
        obs, rewards, _, _, info = venv.step(rng.uniform(-1, 1, (n_envs, venv.n_robots, 2)))
        digest.update(obs.tobytes())
        digest.update(rewards.tobytes())
        for key in sorted(info):
            digest.update(np.ascontiguousarray(info[key]).tobytes())
    return digest.hexdigest()


def _positions_after(physics: str, config, seeds, actions) -> np.ndarray:
    venv = SwarmVectorEnv(config, len(seeds), physics=physics)
    venv.reset(seed=list(seeds))
    for step_actions in actions:
        venv.step(step_actions)
    return venv.positions_m


# -- bad input -------------------------------------------------------------------------------


@pytest.mark.parametrize("physics", ["fast", "", "Shared", None, 1])
def test_unknown_physics_is_refused_naming_the_field_and_the_values(physics):
    with pytest.raises(ValueError, match=r"physics = .* allowed: 'exact', 'shared'"):
        SwarmVectorEnv(swarm_env.make_config(), 2, physics=physics)
    with pytest.raises(ValueError, match="physics"):
        swarm_env.vector_env(n_envs=2, physics=physics)


def test_the_paths_are_named_and_exact_is_the_default():
    assert PHYSICS_PATHS == ("exact", "shared")
    assert swarm_env.vector_env(n_envs=2).physics == "exact"
    assert _stream_digest("exact", 3, 5, 8) == _stream_digest("exact", 3, 5, 8)


# -- determinism ----------------------------------------------------------------------------


@pytest.mark.usefixtures("space_size")
def test_shared_physics_is_bitwise_deterministic_within_a_process():
    assert _stream_digest("shared", 5, 11, 30) == _stream_digest("shared", 5, 11, 30)


def test_shared_physics_is_bitwise_deterministic_across_processes():
    code = (
        "import sys; sys.path.insert(0, 'tests'); "
        "from test_shared_physics import _stream_digest; "
        "print(_stream_digest('shared', 5, 11, 30))"
    )
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert result.stdout.strip() == _stream_digest("shared", 5, 11, 30)


@pytest.mark.usefixtures("space_size")
def test_shared_physics_tracks_the_exact_path_to_rounding_over_a_short_run():
    # Only the region offsets and the solver's order differ: over a few steps the two paths agree
    # to far below a micrometre (a wrong frame or a missed command would be off by metres or mm).
    config = swarm_env.make_config("four_nodes_10", noise=False)
    actions = np.random.default_rng(3).uniform(-1, 1, (5, 4, config.n_robots, 2))
    exact = _positions_after("exact", config, [21, 22, 23, 24], actions)
    shared = _positions_after("shared", config, [21, 22, 23, 24], actions)
    np.testing.assert_allclose(shared, exact, rtol=0, atol=1e-9)


# -- regions, frames and contacts ---------------------------------------------------------------


def test_regions_leave_a_gap_between_the_outer_faces_of_neighbouring_walls():
    arena = swarm_env.make_config("four_nodes_10").arena
    origins = region_origins(arena, 10)  # a 4 x 3 grid, the last row partly filled
    t = arena.wall_thickness_m
    low, high = origins - 2 * t, origins + np.array([arena.width_m, arena.height_m]) + 2 * t  # wall outer faces
    for a in range(10):
        for b in range(a + 1, 10):
            apart_x = max(low[a, 0], low[b, 0]) - min(high[a, 0], high[b, 0])
            apart_y = max(low[a, 1], low[b, 1]) - min(high[a, 1], high[b, 1])
            assert max(apart_x, apart_y) >= 1.0 - 1e-12, (a, b)
    assert len({tuple(o) for o in origins.tolist()}) == 10


def test_robots_at_full_speed_stay_in_their_own_arena_reported_in_its_frame():
    config = swarm_env.make_config("four_nodes_10", noise=False, activation="simultaneous", max_cycles=400)
    venv = SwarmVectorEnv(config, 4, physics="shared")
    venv.reset(seed=7)
    radius, width, height = config.robot.radius_m, config.arena.width_m, config.arena.height_m
    rng = np.random.default_rng(0)
    worst_wall = 0.0
    for step in range(150):
        if step % 25 == 0:  # full speed, rare turns: robots ram the walls
            turn = rng.uniform(-1, 1, (4, config.n_robots))
        venv.step(np.stack([np.ones_like(turn), turn], axis=-1))
        pos = venv.positions_m
        worst_wall = max(worst_wall, float(np.max(radius - pos[..., 0])), float(np.max(radius - pos[..., 1])),
                         float(np.max(pos[..., 0] + radius - width)), float(np.max(pos[..., 1] + radius - height)))
    assert worst_wall < 0.2 * radius, worst_wall  # as the exact path's wall test


@pytest.mark.usefixtures("space_size")
def test_head_on_contacts_are_counted_per_copy_and_per_robot():
    # Three copies of the exact path's head-on test, one space: each copy's two robots meet once.
    config = line_config(activation="simultaneous", max_cycles=80)
    venv = SwarmVectorEnv(config, 3, physics="shared")
    venv.reset(seed=[1, 2, 3])
    contacts = np.zeros((3, 2), dtype=np.int64)
    team = np.zeros(3, dtype=np.int64)
    for _ in range(60):
        _, _, _, _, info = venv.step(pursuit_actions(venv.positions_m, venv.headings_rad))
        contacts += info["contacts"]
        team += info["team_collisions"]
    np.testing.assert_array_equal(contacts, np.ones((3, 2)))
    np.testing.assert_array_equal(team, [1, 1, 1])


# -- partial resets ---------------------------------------------------------------------------


@pytest.mark.usefixtures("space_size")
def test_a_partial_reset_starts_that_copy_as_a_fresh_env_and_leaves_the_others():
    config = swarm_env.make_config("four_nodes_10", noise=False)
    rng = np.random.default_rng(4)
    actions = rng.uniform(-1, 1, (16, 3, config.n_robots, 2))
    venv = SwarmVectorEnv(config, 3, physics="shared")
    venv.reset(seed=[30, 31, 32])
    for t in range(6):
        venv.step(actions[t])
    venv.reset(seed=[40], copies=[1])
    for t in range(6, 16):
        venv.step(actions[t])
    # copy 1 from seed 40 (10 steps) and copies 0, 2 uninterrupted (16 steps), each alone, exact
    fresh = _positions_after("exact", config, [40], actions[6:, 1:2])
    np.testing.assert_allclose(venv.positions_m[1], fresh[0], rtol=0, atol=1e-9)
    for copy, seed in ((0, 30), (2, 32)):
        alone = _positions_after("exact", config, [seed], actions[:, copy : copy + 1])
        np.testing.assert_allclose(venv.positions_m[copy], alone[0], rtol=0, atol=1e-9)


@pytest.mark.usefixtures("space_size")
def test_repeated_partial_resets_keep_the_body_count_and_contacts_clean():
    config = line_config(activation="simultaneous", max_cycles=200)
    venv = SwarmVectorEnv(config, 3, physics="shared")
    venv.reset(seed=[1, 2, 3])
    world = venv._shared_world
    bodies = sum(len(space.bodies) for space in world.spaces)
    for round_ in range(4):
        for _ in range(30):  # long enough for the pursuit to end in contact
            venv.step(pursuit_actions(venv.positions_m, venv.headings_rad))
        venv.reset(seed=[10 + round_], copies=[round_ % 3])
        assert sum(len(space.bodies) for space in world.spaces) == bodies
        assert sum(len(space.constraints) for space in world.spaces) == 2 * 3 * 2
        assert world.robot_contacts[2 * (round_ % 3) : 2 * (round_ % 3) + 2].sum() == 0


# -- the dynamic model ------------------------------------------------------------------------


@pytest.mark.usefixtures("space_size")
def test_dynamic_model_gives_each_robot_its_true_mass_and_tracks_the_exact_path():
    config = swarm_env.make_config("four_nodes_10", noise=False, dynamics="dynamic", param_uncertainty=0.2,
                                    disturbance_frac=0.3)
    venv = SwarmVectorEnv(config, 3, physics="shared")
    venv.reset(seed=[5, 6, 7])
    world = venv._shared_world
    true_masses = np.concatenate([drive.plant.mass_kg for drive in venv.drives])
    assert np.ptp(true_masses) > 0  # drawn per robot
    np.testing.assert_array_equal(world.body_masses_kg(), true_masses)
    actions = np.random.default_rng(8).uniform(-1, 1, (5, 3, config.n_robots, 2))
    for step_actions in actions:
        venv.step(step_actions)
    exact = _positions_after("exact", config, [5, 6, 7], actions)
    np.testing.assert_allclose(venv.positions_m, exact, rtol=0, atol=1e-9)


# -- statistics of whole episodes -------------------------------------------------------------


def _controller_episodes(physics: str, seeds: range, max_cycles: int) -> list:
    venv = swarm_env.vector_env("four_nodes_10", n_envs=len(seeds), physics=physics, max_cycles=max_cycles)
    controller = make_controller("potential-field", venv.obs_layout, venv.config)
    obs, _ = venv.reset(seed=list(seeds))
    controller.reset(venv.n_envs * venv.n_robots)
    while True:
        actions = controller.act(obs.reshape(-1, obs.shape[-1])).reshape(venv.n_envs, venv.n_robots, 2)
        obs, _, terminated, truncated, _ = venv.step(actions)
        if (terminated | truncated).all():
            return venv.episode_summaries()


def test_the_paper_controller_has_the_same_episode_statistics_on_both_paths():
    # Copies in one space differ from the exact path in the last bits, which contacts and the
    # controller's switching amplify over an episode: per episode the numbers may move, but over
    # many seeds (tuning seeds 1000-1999) their distributions must agree.
    seeds = range(1000, 1032)
    exact = _controller_episodes("exact", seeds, 400)
    shared = _controller_episodes("shared", seeds, 400)

    def column(summaries, name):
        return np.array([getattr(s, name) for s in summaries], dtype=float)

    for name in ("deviation_m", "collisions"):
        a, b = column(exact, name), column(shared, name)
        diff = b - a
        if np.any(diff != 0):  # paired t-test of the per-seed differences
            assert stats.ttest_rel(a, b).pvalue > 0.01, (name, a.mean(), b.mean())
        # and the shared path's mean inside the exact path's 99 % confidence interval
        half = stats.t.ppf(0.995, len(a) - 1) * a.std(ddof=1) / np.sqrt(len(a))
        assert abs(b.mean() - a.mean()) <= half, (name, a.mean(), b.mean(), half)
    settled_exact, settled_shared = column(exact, "converged"), column(shared, "converged")
    table = [[settled_exact.sum(), len(seeds) - settled_exact.sum()],
             [settled_shared.sum(), len(seeds) - settled_shared.sum()]]
    assert stats.fisher_exact(table).pvalue > 0.01, table
    assert 0.0 < settled_exact.mean()  # the controller settles some episodes: the comparison means something
