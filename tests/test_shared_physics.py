"""``physics="shared"``: M copies in one pymunk space.  Deterministic bit for bit (also across
processes), each copy isolated in its own region and reported in its own frame, contacts counted
per copy, partial resets, both motion models, and statistically the same episodes as the exact
path (one space per copy) under the paper's controller."""

from __future__ import annotations

import functools
import hashlib
import pickle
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
from swarm_env.config import Obstacle
from swarm_env.world import region_origins

ROOT = Path(__file__).resolve().parents[1]
SHARED_PATHS = ("shared", "shared_force")
"""The paths with copies in shared spaces: the exact path's joints, and the force drive."""
JOINT_PATHS = ("exact", "shared")
"""The paths whose robots are driven by control bodies and joints: equal to rounding in contact too."""


@pytest.fixture(params=["one space", "spaces of 2 copies"])
def space_size(request, monkeypatch):
    """Run with every copy in one space, and split into spaces of two copies (as larger batches
    are split by ``COPIES_PER_SPACE``): the split must not change what a copy sees."""
    if request.param == "spaces of 2 copies":
        monkeypatch.setattr(world_module, "COPIES_PER_SPACE", 2)
    return request.param


def _stream_digest(physics: str, n_envs: int, seed: int, steps: int, **overrides) -> str:
    """sha256 of the observations, rewards and infos of a random-action run (actions from ``seed``),
    copies 1 and M - 1 reset halfway."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=n_envs, physics=physics, **overrides)
    obs, _ = venv.reset(seed=seed)
    rng = np.random.default_rng(seed)
    digest = hashlib.sha256(obs.tobytes())
    for step in range(steps):
        if step == steps // 2:  # a partial reset mid-run: its removals reorder pymunk's bodies
            obs, _ = venv.reset(seed=[seed + 1, seed + 2], copies=[1, n_envs - 1])
            digest.update(obs.tobytes())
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
    with pytest.raises(ValueError, match=r"physics = .* allowed: 'exact', 'shared', 'shared_force'"):
        SwarmVectorEnv(swarm_env.make_config(), 2, physics=physics)
    with pytest.raises(ValueError, match="physics"):
        swarm_env.vector_env(n_envs=2, physics=physics)


def test_the_paths_are_named_and_exact_is_the_default():
    assert PHYSICS_PATHS == ("exact", "shared", "shared_force")
    assert swarm_env.vector_env(n_envs=2).physics == "exact"
    assert _stream_digest("exact", 3, 5, 8) == _stream_digest("exact", 3, 5, 8)


# -- determinism ----------------------------------------------------------------------------


@pytest.mark.usefixtures("space_size")
@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_shared_physics_is_bitwise_deterministic_within_a_process(physics):
    assert _stream_digest(physics, 5, 11, 30) == _stream_digest(physics, 5, 11, 30)


@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_shared_physics_is_bitwise_deterministic_across_processes(physics):
    code = (
        "import sys; sys.path.insert(0, 'tests'); "
        "from test_shared_physics import _stream_digest; "
        f"print(_stream_digest({physics!r}, 5, 11, 30))"
    )
    result = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert result.stdout.strip() == _stream_digest(physics, 5, 11, 30)


@pytest.mark.usefixtures("space_size")
@pytest.mark.parametrize("physics, dynamics", [("shared", "kinematic"), ("shared", "dynamic"),
                                               ("shared_force", "kinematic")])
def test_pickle_round_trip_of_shared_physics_continues_identically(physics, dynamics):
    venv = swarm_env.vector_env(n_envs=3, max_cycles=40, physics=physics, dynamics=dynamics, disturbance_frac=0.3)
    venv.reset(seed=4)
    actions = np.random.default_rng(0).uniform(-1, 1, (10, 3, 10, 2))
    for t in range(5):
        venv.step(actions[t])
    clone = pickle.loads(pickle.dumps(venv))
    for t in range(5, 10):
        a, b = venv.step(actions[t]), clone.step(actions[t])
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
        assert np.array_equal(a[4]["contacts"], b[4]["contacts"])


@pytest.mark.usefixtures("space_size")
@pytest.mark.parametrize("physics, dynamics", [("shared", "kinematic"), ("shared", "dynamic"),
                                               ("shared_force", "kinematic")])
def test_a_pickled_shared_env_after_partial_resets_continues_with_the_right_bodies(physics, dynamics):
    # Partial resets permute pymunk's native body order, which unpickling does not restore: the
    # clone must locate its rows again (else it steers other robots' bodies, metres off).
    venv = swarm_env.vector_env(n_envs=3, max_cycles=40, physics=physics, dynamics=dynamics, disturbance_frac=0.3)
    venv.reset(seed=4)
    actions = np.random.default_rng(0).uniform(-1, 1, (12, 3, 10, 2))
    for t in range(4):
        venv.step(actions[t])
    venv.reset(seed=[9], copies=[0])
    venv.step(actions[4])
    venv.reset(seed=[10], copies=[1])  # two tracker groups in the dynamic model
    clone = pickle.loads(pickle.dumps(venv))
    np.testing.assert_array_equal(clone.positions_m, venv.positions_m)
    for t in range(5, 12):
        venv.step(actions[t])
        clone.step(actions[t])
    np.testing.assert_allclose(clone.positions_m, venv.positions_m, rtol=0, atol=1e-9)


@pytest.mark.usefixtures("space_size")
@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_shared_physics_tracks_the_exact_path_to_rounding_over_a_short_run(physics):
    # Only the region offsets and the solver's order differ (and, before any contact, nothing
    # else for the force drive): over a few steps the paths agree to far below a micrometre (a
    # wrong frame, a missed command or a wrong drive bound would be off by metres or mm).
    config = swarm_env.make_config("four_nodes_10", noise=False)
    actions = np.random.default_rng(3).uniform(-1, 1, (5, 4, config.n_robots, 2))
    exact = _positions_after("exact", config, [21, 22, 23, 24], actions)
    shared = _positions_after(physics, config, [21, 22, 23, 24], actions)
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


@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_robots_at_full_speed_stay_in_their_own_arena_reported_in_its_frame(physics):
    config = swarm_env.make_config("four_nodes_10", noise=False, activation="simultaneous", max_cycles=400)
    venv = SwarmVectorEnv(config, 4, physics=physics)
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
@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_head_on_contacts_are_counted_per_copy_and_per_robot(physics):
    # Three copies of the exact path's head-on test, one space: each copy's two robots meet once.
    config = line_config(activation="simultaneous", max_cycles=80)
    venv = SwarmVectorEnv(config, 3, physics=physics)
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
@pytest.mark.parametrize("physics, joints_per_robot", [("shared", 2), ("shared_force", 0)])
def test_repeated_partial_resets_keep_the_body_count_and_contacts_clean(physics, joints_per_robot):
    config = line_config(activation="simultaneous", max_cycles=200)
    venv = SwarmVectorEnv(config, 3, physics=physics)
    venv.reset(seed=[1, 2, 3])
    world = venv._shared_world
    bodies = sum(len(space.bodies) for space in world.spaces)
    for round_ in range(4):
        for _ in range(30):  # long enough for the pursuit to end in contact
            venv.step(pursuit_actions(venv.positions_m, venv.headings_rad))
        venv.reset(seed=[10 + round_], copies=[round_ % 3])
        assert sum(len(space.bodies) for space in world.spaces) == bodies
        assert sum(len(space.bodies) for space in world.spaces) == 3 * 2 * (1 + joints_per_robot // 2)
        assert sum(len(space.constraints) for space in world.spaces) == 3 * 2 * joints_per_robot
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


@functools.lru_cache(maxsize=None)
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


@pytest.mark.parametrize("physics", SHARED_PATHS)
def test_the_paper_controller_has_the_same_episode_statistics_on_both_paths(physics):
    # Copies in one space differ from the exact path in the last bits, which contacts and the
    # controller's switching amplify over an episode: per episode the numbers may move, but over
    # many seeds (tuning seeds 1000-1999) their distributions must agree.  The force drive is
    # another motor model in contact: its contacts slip and end sooner, and begin more often
    # (4.6 against 3.5 per episode over 96 seeds, docs/benchmarks.md), so its collision count is
    # not held to the exact path's; its deviation and settled fraction are.
    seeds = range(1000, 1032)
    exact = _controller_episodes("exact", seeds, 400)
    shared = _controller_episodes(physics, seeds, 400)

    def column(summaries, name):
        return np.array([getattr(s, name) for s in summaries], dtype=float)

    for name in ("deviation_m", "collisions") if physics == "shared" else ("deviation_m",):
        a, b = column(exact, name), column(shared, name)
        diff = b - a
        # Where the paths agree, p is uniform: 0.001 keeps false alarms rare even on a CPU whose
        # last bits differ; a wrong frame, a lost contact or another solver setting gives p ~ 0.
        if np.any(diff != 0):  # paired t-test of the per-seed differences
            assert stats.ttest_rel(a, b).pvalue > 0.001, (name, a.mean(), b.mean())
        # and the shared path's mean inside the exact path's 99 % confidence interval
        half = stats.t.ppf(0.995, len(a) - 1) * a.std(ddof=1) / np.sqrt(len(a))
        assert abs(b.mean() - a.mean()) <= half, (name, a.mean(), b.mean(), half)
    settled_exact, settled_shared = column(exact, "converged"), column(shared, "converged")
    table = [[settled_exact.sum(), len(seeds) - settled_exact.sum()],
             [settled_shared.sum(), len(seeds) - settled_shared.sum()]]
    assert stats.fisher_exact(table).pvalue > 0.001, table
    assert 0.0 < settled_exact.mean()  # the controller settles some episodes: the comparison means something


def test_torchrl_env_passes_physics_to_its_engine():
    pytest.importorskip("torchrl")
    assert swarm_env.torchrl_env(n_envs=2, physics="shared").engine.physics == "shared"
    with pytest.raises(ValueError, match="physics"):
        swarm_env.torchrl_env(n_envs=2, physics="bogus")


@pytest.mark.usefixtures("space_size")
def test_reading_some_copies_gives_their_rows_of_reading_all():
    venv = SwarmVectorEnv(swarm_env.make_config("four_nodes_10"), 5, physics="shared")
    venv.reset(seed=2)
    venv.step(np.random.default_rng(1).uniform(-1, 1, (5, 10, 2)))
    world = venv._shared_world
    positions, headings = world.read_pose()
    for first, stop in ((0, 1), (1, 2), (1, 4), (3, 5), (4, 5), (0, 5)):
        part_positions, part_headings = world.read_pose(first, stop)
        np.testing.assert_array_equal(part_positions, positions[first * 10 : stop * 10])
        np.testing.assert_array_equal(part_headings, headings[first * 10 : stop * 10])


def test_every_space_keeps_the_exact_paths_solver_settings():
    config = swarm_env.make_config("four_nodes_10")
    exact = swarm_env.vector_env(n_envs=1)
    exact.reset(seed=0)
    reference = exact._worlds[0].space
    world = world_module.SharedWorld(config.robot, config.arena, config.physics, config.control.dynamics, 5, 10,
                                     copies_per_space=2)
    assert len(world.spaces) == 3
    for space in world.spaces:
        assert (space.solver_mode, space.iterations, space.collision_slop, tuple(space.gravity)) == (
            reference.solver_mode, reference.iterations, reference.collision_slop, tuple(reference.gravity))
        assert space.iterations == config.physics.solver_iterations


@pytest.mark.usefixtures("space_size")
def test_head_on_contacts_resolve_as_on_the_exact_path():
    # Through a contact the solver's work shows: the same meeting point and resting gap as the
    # exact path, to rounding (another iteration count or slop moves them by far more).
    config = line_config(activation="simultaneous", max_cycles=80)
    finals = {}
    for physics in JOINT_PATHS:
        venv = SwarmVectorEnv(config, 3, physics=physics)
        venv.reset(seed=[1, 2, 3])
        for _ in range(40):
            venv.step(pursuit_actions(venv.positions_m, venv.headings_rad))
        finals[physics] = venv.positions_m
    np.testing.assert_allclose(finals["shared"], finals["exact"], rtol=0, atol=1e-9)


def test_head_on_contacts_on_the_force_drive_meet_where_the_joints_meet():
    # Head on, neither robot slides: the force drive ends where the joints do, far below a
    # millimetre (measured 8e-8 m); a wrong force bound or frame moves the meeting by centimetres.
    config = line_config(activation="simultaneous", max_cycles=80)
    finals = {}
    for physics in ("exact", "shared_force"):
        venv = SwarmVectorEnv(config, 3, physics=physics)
        venv.reset(seed=[1, 2, 3])
        for _ in range(40):
            venv.step(pursuit_actions(venv.positions_m, venv.headings_rad))
        finals[physics] = venv.positions_m
    np.testing.assert_allclose(finals["shared_force"], finals["exact"], rtol=0, atol=1e-6)


def _lone_robot(drive: str, heading_rad: float):
    config = swarm_env.make_config("four_nodes_10", noise=False)
    world = world_module.SharedWorld(config.robot, config.arena, config.physics, config.control.dynamics, 1, 1,
                                     drive=drive)
    world.reset_copies([0], np.array([[[1.6, 1.0]]]), np.array([[heading_rad]]))
    return world, config


@pytest.mark.parametrize("drive", world_module.SHARED_DRIVES)
def test_both_drives_reach_a_command_at_their_bounded_force_and_torque(drive):
    # Closed form, in free motion: v changes by at most F h / m per substep (0.2 m/s: full speed
    # from rest in one substep, a reversal in two), w by at most T h / I.  The force's bound is on
    # its length: clamped per component, the reversal at 45 degrees would overshoot by 0.06 m/s.
    world, config = _lone_robot(drive, np.pi / 4)
    robot, h = config.robot, config.physics.substep_s
    direction = np.array([np.cos(np.pi / 4), np.sin(np.pi / 4)])
    step = robot.max_drive_force_n * h / robot.mass_kg
    assert step == pytest.approx(robot.max_speed_mps)
    for speed, expected in ((robot.max_speed_mps, robot.max_speed_mps), (-robot.max_speed_mps, 0.0),
                            (-robot.max_speed_mps, -robot.max_speed_mps)):
        world.substep_kinematic(np.array([speed]), np.zeros(1))
        np.testing.assert_allclose(world.read_state().velocities_mps[0], expected * direction, rtol=0, atol=1e-12)
    world, _ = _lone_robot(drive, 0.0)
    turn_step = robot.max_drive_torque_nm * h / robot.moment_kgm2
    assert turn_step < robot.max_turn_rate_radps < 2 * turn_step
    for expected in (turn_step, robot.max_turn_rate_radps):
        world.substep_kinematic(np.zeros(1), np.array([robot.max_turn_rate_radps]))
        assert world.read_state().turn_rates_radps[0] == pytest.approx(expected, rel=1e-12)


def test_the_force_drive_leaves_the_dynamic_model_as_it_is_on_the_shared_path():
    # The dynamic model has no drive joints: its wheel forces are the motion model's on both.
    overrides = {"dynamics": "dynamic", "disturbance_frac": 0.3}
    assert _stream_digest("shared_force", 3, 5, 12, **overrides) == _stream_digest("shared", 3, 5, 12, **overrides)


def test_an_unknown_drive_is_refused_naming_the_field_and_the_values():
    config = swarm_env.make_config("four_nodes_10")
    with pytest.raises(ValueError, match=r"drive = 'spring' is invalid; allowed: 'joints', 'force'"):
        world_module.SharedWorld(config.robot, config.arena, config.physics, config.control.dynamics, 2, 10,
                                 drive="spring")


def test_obstacles_stand_in_every_copys_own_arena():
    # A disc and a rotated box in the arena, every robot steering at the disc at full speed: in
    # each copy robots reach the disc and stop at its rim, and they stay where the exact path's
    # robots are (a missing or misplaced obstacle would move them by centimetres).
    obstacles = (Obstacle(kind="circle", center_xy_m=(1.0, 1.0), radius_m=0.25),
                 Obstacle(kind="box", center_xy_m=(2.2, 1.0), size_xy_m=(0.3, 0.6), angle_rad=0.4))
    config = swarm_env.make_config("four_nodes_10", noise=False, activation="simultaneous",
                                   arena={"obstacles": obstacles})
    radius = config.robot.radius_m
    finals = {}
    for physics in PHYSICS_PATHS:  # the force drive too reaches the rim; its contacts slip more (below)
        venv = SwarmVectorEnv(config, 4, physics=physics)
        venv.reset(seed=[50, 51, 52, 53])
        nearest = np.full(4, np.inf)
        for _ in range(25):  # by then robots of every copy lean on the disc (later, crowding turns chaotic)
            to_disc = np.array([1.0, 1.0]) - venv.positions_m
            bearing = np.arctan2(to_disc[..., 1], to_disc[..., 0]) - venv.headings_rad
            turn = np.clip(2 * np.angle(np.exp(1j * bearing)), -1, 1)
            venv.step(np.stack([np.ones_like(turn), turn], axis=-1))
            gap = np.linalg.norm(venv.positions_m - [1.0, 1.0], axis=-1).min(axis=1) - 0.25
            nearest = np.minimum(nearest, gap)
        finals[physics] = venv.positions_m
        assert np.all(nearest < 1.05 * radius) and np.all(nearest > 0.8 * radius), (physics, nearest / radius)
    np.testing.assert_allclose(finals["shared"], finals["exact"], rtol=0, atol=1e-9)


def _dynamic_digest(batch_trackers: bool, **overrides) -> str:
    config = swarm_env.make_config("four_nodes_10", dynamics="dynamic", param_uncertainty=0.2,
                                   disturbance_frac=0.3, max_cycles=1000, **overrides)
    venv = SwarmVectorEnv(config, 5, physics="shared")
    venv._motion.batch_trackers = batch_trackers
    venv.reset(seed=3)
    rng = np.random.default_rng(0)
    digest = hashlib.sha256()
    partial_resets = {10: ([7, 8], [1, 3]), 17: ([9], [3]), 25: ([11, 12, 13], [0, 3, 4])}
    for step in range(35):
        if step in partial_resets:  # groups split and die: copy 3 leaves two groups
            seeds, copies = partial_resets[step]
            venv.reset(seed=seeds, copies=copies)
        obs, rewards, *_ = venv.step(rng.uniform(-1, 1, (5, 10, 2)))
        digest.update(obs.tobytes())
        digest.update(rewards.tobytes())
    # live: copy 2 of the first reset's group, 1 of the second's, all of the last; {3} died
    assert [group.live.sum() for group in venv._motion._groups] == [1, 1, 3]
    return digest.hexdigest()


@pytest.mark.parametrize("overrides", [{}, {"low_level": "nominal"}, {"rls_rate": "substep"}],
                         ids=["adaptive", "nominal", "rls-every-substep"])
def test_batched_trackers_compute_what_each_copys_own_tracker_does(overrides):
    # The shared path runs one tracking controller per group of copies reset together, and the
    # copies' disturbances stacked; bit for bit the per-copy drives, through partial resets.
    assert _dynamic_digest(True, **overrides) == _dynamic_digest(False, **overrides)
