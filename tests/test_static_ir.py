"""The static IR rays (swarm_env/static_ir.py, ``ir_static_rays``): closed-form ranges, the IR
noise model on them, the layout and spaces, the default untouched, and the CBF filter's wall and
obstacle barriers (against quadprog, and in closed loop)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import swarm_env
from swarm_env.config import ArenaConfig, Obstacle, SafetyConfig, SensorConfig
from swarm_env.observation import obs_layout
from swarm_env.safety import cbf_filter, static_barrier_constraints
from swarm_env.static_ir import (
    StaticIrNoise,
    draw_static_ir_noise,
    ray_bearings_rad,
    ray_ranges_m,
    static_ir_readings,
    static_scene,
)

quadprog = pytest.importorskip("quadprog")

ARENA = ArenaConfig(width_m=3.2, height_m=2.0)


def _ranges(arena: ArenaConfig, xy: tuple[float, float], heading: float, k: int) -> np.ndarray:
    return ray_ranges_m(static_scene(arena), np.array([xy], dtype=float), np.array([heading]), k)[0]


# -- closed-form ranges ---------------------------------------------------------------------------


def test_bearings_are_evenly_spaced_from_straight_ahead() -> None:
    np.testing.assert_allclose(ray_bearings_rad(4), [0.0, np.pi / 2, np.pi, -np.pi / 2], atol=1e-15)
    assert ray_bearings_rad(0).shape == (0,)


def test_walls_facing_each_direction() -> None:
    np.testing.assert_allclose(_ranges(ARENA, (1.0, 0.5), 0.0, 4), [2.2, 1.5, 1.0, 0.5], atol=1e-12)
    # heading 45 degrees: the top wall (1.5 / sin 45) comes before the right one (2.2 / cos 45)
    assert _ranges(ARENA, (1.0, 0.5), np.pi / 4, 1)[0] == pytest.approx(1.5 * np.sqrt(2), abs=1e-12)
    # turned by a quarter: ray 0 now reads what ray 1 read
    np.testing.assert_allclose(_ranges(ARENA, (1.0, 0.5), np.pi / 2, 4), [1.5, 1.0, 0.5, 2.2], atol=1e-12)


def test_circle_head_on_offset_and_missed() -> None:
    def with_circle(cx: float, cy: float) -> ArenaConfig:
        return dataclasses.replace(ARENA, obstacles=(Obstacle(kind="circle", center_xy_m=(cx, cy), radius_m=0.1),))

    assert _ranges(with_circle(1.5, 1.0), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(0.4, abs=1e-12)
    assert _ranges(with_circle(1.5, 1.06), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(0.5 - np.sqrt(0.01 - 0.06**2), abs=1e-12)
    assert _ranges(with_circle(1.5, 1.2), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(2.2, abs=1e-12)  # the wall
    assert _ranges(with_circle(0.5, 1.0), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(2.2, abs=1e-12)  # behind
    # seen by the backward ray instead: 1.0 - 0.5 - 0.1
    assert _ranges(with_circle(0.5, 1.0), (1.0, 1.0), 0.0, 2)[1] == pytest.approx(0.4, abs=1e-12)


def test_rotated_boxes() -> None:
    def with_box(size: tuple[float, float], angle: float, centre: tuple[float, float] = (2.0, 1.0)) -> ArenaConfig:
        return dataclasses.replace(ARENA, obstacles=(Obstacle(kind="box", center_xy_m=centre, size_xy_m=size, angle_rad=angle),))

    # a 0.4 x 0.2 box turned a quarter: 0.1 deep along x
    assert _ranges(with_box((0.4, 0.2), np.pi / 2), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(0.9, abs=1e-12)
    assert _ranges(with_box((0.4, 0.2), 0.0), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(0.8, abs=1e-12)
    # a square turned 45 degrees points a vertex at the robot: 0.1 sqrt 2 from its centre
    assert _ranges(with_box((0.2, 0.2), np.pi / 4), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(1.0 - 0.1 * np.sqrt(2), abs=1e-12)
    # the same square seen by a ray that passes above its top vertex misses it
    assert _ranges(with_box((0.2, 0.2), np.pi / 4, (2.0, 0.85)), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(2.2, abs=1e-12)
    # a ray along a face's line (parallel to a slab, on its edge) still hits the near face
    assert _ranges(with_box((0.2, 0.5), 0.0, (2.0, 1.25)), (1.0, 1.0), 0.0, 1)[0] == pytest.approx(0.9, abs=1e-12)


def test_hit_points_lie_on_a_surface_with_free_space_before_them() -> None:
    """Property on random scenes: the reported point is on a wall, circle or box boundary, and
    no sample of the ray before it lies inside an obstacle."""
    rng = np.random.default_rng(4)
    obstacles = (
        Obstacle(kind="circle", center_xy_m=(0.8, 0.7), radius_m=0.2),
        Obstacle(kind="circle", center_xy_m=(2.2, 1.4), radius_m=0.12),
        Obstacle(kind="box", center_xy_m=(1.6, 1.0), size_xy_m=(0.5, 0.15), angle_rad=0.7),
        Obstacle(kind="box", center_xy_m=(2.6, 0.5), size_xy_m=(0.2, 0.3), angle_rad=-1.1),
    )
    arena = dataclasses.replace(ARENA, obstacles=obstacles)
    scene = static_scene(arena)

    def inside(points: np.ndarray) -> np.ndarray:  # (P, 2) -> (P,) signed: < 0 inside an obstacle
        d = [np.hypot(points[:, 0] - c[0], points[:, 1] - c[1]) - c[2] for c in scene.circles]
        for cx, cy, hx, hy, a in scene.boxes:
            rx, ry = points[:, 0] - cx, points[:, 1] - cy
            lx, ly = np.cos(a) * rx + np.sin(a) * ry, -np.sin(a) * rx + np.cos(a) * ry
            qx, qy = np.abs(lx) - hx, np.abs(ly) - hy
            d.append(np.hypot(np.maximum(qx, 0), np.maximum(qy, 0)) + np.minimum(np.maximum(qx, qy), 0))
        walls = np.minimum.reduce([points[:, 0], points[:, 1], 3.2 - points[:, 0], 2.0 - points[:, 1]])
        return np.minimum(np.min(d, axis=0), walls)

    positions = rng.uniform((0.1, 0.1), (3.1, 1.9), (400, 2))
    positions = positions[inside(positions) > 0.01]
    headings = rng.uniform(-np.pi, np.pi, positions.shape[0])
    k = 12
    ranges = ray_ranges_m(scene, positions, headings, k)
    angle = headings[:, None] + ray_bearings_rad(k)
    direction = np.stack([np.cos(angle), np.sin(angle)], axis=-1)
    hits = positions[:, None, :] + ranges[..., None] * direction
    np.testing.assert_allclose(inside(hits.reshape(-1, 2)), 0.0, atol=1e-9)
    for fraction in np.linspace(0.0, 0.999, 40):
        before = positions[:, None, :] + (fraction * ranges)[..., None] * direction
        assert (inside(before.reshape(-1, 2)) > -1e-12).all()


# -- the IR model on the rays ---------------------------------------------------------------------

R = 0.055
QUIET = SensorConfig(ir_noise_frac=0.0, ir_dropout_prob=0.0, ir_outlier_prob=0.0, ir_foldback=False)


def _noise(shape: tuple[int, int], seed: int = 0) -> StaticIrNoise:
    return draw_static_ir_noise([np.random.default_rng(seed)], shape[0], shape[1])


def _read(cfg: SensorConfig, true_range: np.ndarray, noise: StaticIrNoise | None) -> tuple[np.ndarray, np.ndarray]:
    return static_ir_readings(cfg, true_range, noise, radius_m=R, ir_min_range_m=cfg.ir_min_range_m,
                              ir_max_range_m=cfg.ir_max_range_m)


def test_ideal_rays_read_exact_ranges_within_reach() -> None:
    true_range = np.array([[0.06, 0.3, R + 0.8, R + 0.81, 2.0]])
    ranges, valid = _read(SensorConfig(noise=False), true_range, None)
    np.testing.assert_array_equal(valid, [[1, 1, 1, 0, 0]])
    np.testing.assert_array_equal(ranges, [[0.06, 0.3, R + 0.8, 0.0, 0.0]])


def test_quiet_sensor_reads_exact_in_band_and_nothing_outside() -> None:
    true_range = np.array([[R + 0.05, R + 0.1, R + 0.5, R + 0.8, R + 0.9]])
    ranges, valid = _read(QUIET, true_range, _noise(true_range.shape))
    np.testing.assert_array_equal(valid, [[0, 1, 1, 1, 0]])
    np.testing.assert_allclose(ranges, [[0.0, R + 0.1, R + 0.5, R + 0.8, 0.0]], atol=1e-15)


def test_foldback_reads_far_when_close() -> None:
    cfg = dataclasses.replace(QUIET, ir_foldback=True)
    ranges, valid = _read(cfg, np.array([[R + 0.05, R + 0.02]]), _noise((1, 2)))
    # gap 0.05 reads 0.1^2 / 0.05 = 0.2 (in band: the sensor cannot tell); gap 0.02 reads 0.5
    np.testing.assert_array_equal(valid, [[1, 1]])
    np.testing.assert_allclose(ranges, [[R + 0.2, R + 0.5]], atol=1e-12)


def test_dropout_reads_the_no_reading_value() -> None:
    cfg = dataclasses.replace(QUIET, ir_dropout_prob=1.0)
    ranges, valid = _read(cfg, np.full((50, 8), R + 0.4), _noise((50, 8)))
    assert not valid.any() and not ranges.any()  # no reading: range 0, valid 0


def test_outliers_are_uniform_over_the_band() -> None:
    cfg = dataclasses.replace(QUIET, ir_outlier_prob=1.0)
    ranges, valid = _read(cfg, np.full((400, 8), R + 0.4), _noise((400, 8), seed=2))
    assert valid.all()
    gaps = ranges - R
    assert gaps.min() >= 0.1 and gaps.max() <= 0.8
    assert abs(gaps.mean() - 0.45) < 0.02  # uniform over [0.1, 0.8]


def test_noise_is_multiplicative_with_the_configured_fraction() -> None:
    cfg = dataclasses.replace(QUIET, ir_noise_frac=0.03)
    ranges, valid = _read(cfg, np.full((500, 10), R + 0.4), _noise((500, 10), seed=3))
    gaps = (ranges - R)[valid > 0]
    assert abs(gaps.mean() - 0.4) < 0.002
    assert gaps.std() == pytest.approx(0.03 * 0.4, rel=0.1)


def test_copies_draw_from_their_own_generators() -> None:
    together = draw_static_ir_noise([np.random.default_rng(1), np.random.default_rng(2)], 3, 4)
    alone = draw_static_ir_noise([np.random.default_rng(2)], 3, 4)
    for both, one in zip(together, alone):
        np.testing.assert_array_equal(both[3:], one)


# -- layout, spaces, the default untouched --------------------------------------------------------


def test_layout_names_sizes_and_bounds() -> None:
    plain = obs_layout(swarm_env.make_config())
    rays = obs_layout(swarm_env.make_config(ir_static_rays=8))
    assert plain.size == 12 + 5 * 6 and plain.static_names == () and "static_range_m" not in plain.slices
    assert rays.size == plain.size + 2 * 8 and rays.static_names == ("static_range_m", "static_valid")
    assert rays.slices["static_range_m"] == slice(plain.size, plain.size + 8)
    assert rays.slices["static_valid"] == slice(plain.size + 8, plain.size + 16)
    np.testing.assert_allclose(rays.static_bearings_rad, ray_bearings_rad(8))
    low, high = rays.bounds
    assert (low[plain.size:] == 0).all() and (high[plain.size + 8:] == 1).all() and (high[plain.size:plain.size + 8] == 4.0).all()
    np.testing.assert_array_equal(rays.bounds[0][:plain.size], plain.bounds[0])
    obs = np.zeros((3, rays.size), dtype=np.float32)
    assert rays.get(obs, "static_range_m").shape == (3, 8)
    assert obs_layout(swarm_env.make_config(ir_static_rays=1)).get(obs[:, :44], "static_valid").shape == (3, 1)


def test_bad_ray_count_is_refused() -> None:
    with pytest.raises(ValueError, match="ir_static_rays"):
        swarm_env.make_config(ir_static_rays=-1)
    with pytest.raises(ValueError, match="ir_static_rays"):
        swarm_env.make_config(ir_static_rays=2.5)


def test_spaces_of_every_api_grow_by_the_ray_fields() -> None:
    env = swarm_env.parallel_env("four_nodes_10", ir_static_rays=6)
    assert env.observation_space(env.possible_agents[0]).shape == (42 + 12,)
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, ir_static_rays=6)
    assert venv.single_observation_space.shape == (10, 54)
    torchrl = pytest.importorskip("swarm_env.torchrl")
    tenv = torchrl.SwarmTorchRLEnv(swarm_env.make_config("four_nodes_10", ir_static_rays=6), n_envs=2)
    assert tuple(tenv.observation_spec["robots", "observation"].shape) == (2, 10, 54)


OBSTACLES = (
    Obstacle(kind="circle", center_xy_m=(0.7, 1.0), radius_m=0.15),
    Obstacle(kind="box", center_xy_m=(2.3, 1.55), size_xy_m=(0.5, 0.12), angle_rad=0.4),
)


def test_rays_change_nothing_but_their_own_fields() -> None:
    """The rays draw from a stream of their own: every other field, reward and info is the same
    bit for bit under a policy that ignores them (random actions from a fixed generator)."""
    base = swarm_env.vector_env("four_nodes_10", n_envs=2, obstacles=OBSTACLES, max_cycles=40)
    rays = swarm_env.vector_env("four_nodes_10", n_envs=2, obstacles=OBSTACLES, max_cycles=40, ir_static_rays=8)
    size = base.obs_layout.size
    obs_a, _ = base.reset(seed=[5, 6])
    obs_b, _ = rays.reset(seed=[5, 6])
    np.testing.assert_array_equal(obs_a, obs_b[..., :size])
    rng = np.random.default_rng(0)
    for _ in range(40):
        actions = rng.uniform(-1, 1, (2, 10, 2))
        step_a, step_b = base.step(actions), rays.step(actions)
        np.testing.assert_array_equal(step_a[0], step_b[0][..., :size])
        np.testing.assert_array_equal(step_a[1], step_b[1])
        for key, value in step_a[4].items():
            np.testing.assert_array_equal(value, step_b[4][key])
    assert rays.obs_layout.get(step_b[0], "static_valid").any()


def test_env_rays_read_the_true_ranges_with_ideal_sensors() -> None:
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, obstacles=OBSTACLES, ir_static_rays=8, noise=False)
    obs, _ = venv.reset(seed=[1, 2])
    rng = np.random.default_rng(1)
    for _ in range(20):
        obs = venv.step(rng.uniform(-1, 1, (2, 10, 2)))[0]
    state = venv._snap
    true = ray_ranges_m(static_scene(venv.config.arena), state.positions_m, state.headings_rad, 8).reshape(2, 10, 8)
    within = true - venv.config.robot.diameter_m / 2 <= venv.config.sensors.ir_max_range_m
    layout = venv.obs_layout
    np.testing.assert_allclose(layout.get(obs, "static_range_m"), np.where(within, true, 0.0), atol=1e-6)
    np.testing.assert_array_equal(layout.get(obs, "static_valid"), within)


# -- the filter's static barriers -----------------------------------------------------------------

CONFIG = swarm_env.make_config("four_nodes_10", ir_static_rays=8)
LAYOUT = obs_layout(CONFIG)
PARAMS = SafetyConfig()
BOX_G = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])


def _scene_obs(rng: np.random.Generator, b: int, with_neighbours: bool) -> np.ndarray:
    obs = np.zeros((b, LAYOUT.size), dtype=np.float32)
    k, ks = LAYOUT.n_neighbours, LAYOUT.n_static_rays
    static_valid = (rng.random((b, ks)) < 0.5).astype(np.float32)
    obs[:, LAYOUT.slices["static_range_m"]] = rng.uniform(0.1, 0.6, (b, ks)) * static_valid
    obs[:, LAYOUT.slices["static_valid"]] = static_valid
    if with_neighbours:
        valid = (rng.random((b, k)) < 0.4).astype(np.float32)
        bearing = rng.uniform(-np.pi, np.pi, (b, k))
        obs[:, LAYOUT.slices["nbr_range_m"]] = rng.uniform(0.12, 0.6, (b, k)) * valid
        obs[:, LAYOUT.slices["nbr_bearing_sin"]] = np.sin(bearing) * valid
        obs[:, LAYOUT.slices["nbr_bearing_cos"]] = np.cos(bearing) * valid
        obs[:, LAYOUT.slices["nbr_valid"]] = valid
    return obs


def test_static_barrier_is_the_closed_form_one() -> None:
    """One wall point straight ahead at 0.5 m: 2 (0.5 - l) v <= gamma ((0.5 - l)^2 - (D + l)^2)."""
    obs = np.zeros((1, LAYOUT.size), dtype=np.float32)
    obs[0, LAYOUT.slices["static_range_m"].start] = 0.5
    obs[0, LAYOUT.slices["static_valid"].start] = 1.0
    g, h = static_barrier_constraints(LAYOUT, obs, PARAMS, CONFIG.robot)
    look, d = PARAMS.cbf_lookahead_m, PARAMS.cbf_static_safe_distance_m
    np.testing.assert_allclose(g[0, 0], [2 * (0.5 - look) * CONFIG.robot.max_speed_mps, 0.0], atol=1e-7)
    assert h[0, 0] == pytest.approx(PARAMS.cbf_gamma_per_s * ((0.5 - look) ** 2 - (d + look) ** 2), rel=1e-6)
    np.testing.assert_array_equal(g[0, 1:], 0.0)  # rays without a reading
    np.testing.assert_array_equal(h[0, 1:], 1.0)


def test_never_moves_toward_a_sensed_static_point_inside_the_safe_distance() -> None:
    """Property on random scenes (noise off: the readings are the truth): the filtered action
    keeps every static barrier, so the projected point never closes on a sensed wall or obstacle
    point it is already too near (unless the QP had to relax)."""
    rng = np.random.default_rng(6)
    obs = _scene_obs(rng, 3000, with_neighbours=False)
    actions = rng.uniform(-1.2, 1.2, (3000, 2))
    result = cbf_filter(LAYOUT, obs, actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    g, h = static_barrier_constraints(LAYOUT, obs, PARAMS, CONFIG.robot)
    kept = ~result.relaxed
    slack = np.einsum("bkj,bj->bk", g, result.actions.astype(np.float64)) - h
    assert (slack[kept] <= 1e-6 * (1 + np.abs(h[kept]))).all()
    # toward each point closer than the safe distance (h < 0) the point moves away or stands
    look = PARAMS.cbf_lookahead_m
    ranges, valid = LAYOUT.get(obs, "static_range_m"), LAYOUT.get(obs, "static_valid") > 0
    qx = ranges * np.cos(LAYOUT.static_bearings_rad) - look
    qy = ranges * np.sin(LAYOUT.static_bearings_rad)
    too_near = valid & (qx**2 + qy**2 < (PARAMS.cbf_static_safe_distance_m + look) ** 2) & kept[:, None]
    closing = qx * result.actions[:, 0:1] * CONFIG.robot.max_speed_mps + qy * result.actions[:, 1:2] * look * CONFIG.robot.max_turn_rate_radps
    assert too_near.sum() > 300
    assert (closing[too_near] <= 1e-9).all()
    assert result.correction.any() and kept.sum() > 1500  # most scenes are not hemmed in


def test_filter_with_static_points_matches_quadprog() -> None:
    rng = np.random.default_rng(9)
    obs = _scene_obs(rng, 600, with_neighbours=True)
    actions = rng.uniform(-1.0, 1.0, (600, 2))
    result = cbf_filter(LAYOUT, obs, actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    from swarm_env.safety import barrier_constraints

    g_n, h_n = barrier_constraints(
        LAYOUT.get(obs, "nbr_range_m").astype(np.float64), LAYOUT.get(obs, "nbr_bearing_sin").astype(np.float64),
        LAYOUT.get(obs, "nbr_bearing_cos").astype(np.float64), LAYOUT.get(obs, "nbr_valid"), PARAMS, CONFIG.robot,
    )
    g_s, h_s = static_barrier_constraints(LAYOUT, obs, PARAMS, CONFIG.robot)
    compared = 0
    for i in np.flatnonzero(~result.relaxed):
        g = np.vstack([g_n[i], g_s[i], BOX_G])
        h = np.concatenate([h_n[i], h_s[i], np.ones(4)])
        reference = quadprog.solve_qp(np.eye(2), actions[i], -g.T, -h)[0]
        np.testing.assert_allclose(result.actions[i], reference, atol=1e-5)  # float32 actions
        compared += 1
    assert compared > 300 and result.correction[~result.relaxed].astype(bool).sum() > 100


def test_filter_without_rays_ignores_nothing_new() -> None:
    """The layout without rays gives the filter's old problem: the same actions as building the
    neighbour constraints alone (the static path adds nothing when ``n_static_rays`` is 0)."""
    plain = obs_layout(swarm_env.make_config("four_nodes_10"))
    rng = np.random.default_rng(12)
    obs = _scene_obs(rng, 500, with_neighbours=True)
    actions = rng.uniform(-1.0, 1.0, (500, 2))
    with_rays = cbf_filter(LAYOUT, obs, actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    without = cbf_filter(plain, obs[:, :plain.size], actions, PARAMS, CONFIG.robot, CONFIG.sensors)
    # rows with no static reading agree bit for bit
    none = LAYOUT.get(obs, "static_valid").sum(axis=1) == 0
    assert none.sum() > 0
    np.testing.assert_array_equal(with_rays.actions[none], without.actions[none])


def test_closed_loop_random_actions_touch_no_wall_with_ideal_rays() -> None:
    """Random actions for 200 steps in an arena with obstacles, ideal sensors, 16 rays: the
    filter leaves no wall or obstacle contact (without it, random actions touch them)."""
    from baselines import make_controller
    from swarm_env.safety import safe

    def static_contacts(filtered: bool) -> int:
        venv = swarm_env.vector_env("four_nodes_10", n_envs=4, obstacles=OBSTACLES, ir_static_rays=16, noise=False,
                                    max_cycles=200)
        controller = make_controller("random", venv.obs_layout, venv.config)
        if filtered:
            controller = safe(controller, venv.obs_layout, venv.config)
        obs, _ = venv.reset(seed=[20, 21, 22, 23])
        controller.reset(40, seed=20)
        total = 0
        for _ in range(200):
            obs = venv.step(controller.act(obs.reshape(40, -1)).reshape(4, 10, 2))[0]
            total += int(venv.static_contacts.sum())
        return total

    assert static_contacts(False) > 0
    assert static_contacts(True) == 0


def test_binding_columns_keep_the_optimum() -> None:
    """Dropping the constraints no action in the box can break changes no solution."""
    from swarm_env.safety import binding_columns, solve_qp_2d

    rng = np.random.default_rng(14)
    g = rng.normal(size=(500, 8, 2))
    h = np.where(rng.random((500, 8)) < 0.7, 10.0, rng.uniform(-0.5, 1.5, (500, 8)))  # 70 % out of the box's reach
    u0 = rng.uniform(-1.5, 1.5, (500, 2))
    g_cut, h_cut = binding_columns(g, h)
    assert g_cut.shape[1] < 8
    np.testing.assert_array_equal((np.abs(g).sum(-1) > h).sum(1), (np.abs(g_cut).sum(-1) > h_cut).sum(1))
    box_g = np.broadcast_to(BOX_G, (500, 4, 2))
    full = solve_qp_2d(u0, np.concatenate([g, box_g], 1), np.concatenate([h, np.ones((500, 4))], 1))
    cut = solve_qp_2d(u0, np.concatenate([g_cut, box_g], 1), np.concatenate([h_cut, np.ones((500, 4))], 1))
    np.testing.assert_array_equal(full[1], cut[1])
    np.testing.assert_allclose(full[0][full[1]], cut[0][cut[1]], atol=1e-9)


def test_static_contacts_count_a_robot_driven_into_a_wall() -> None:
    """Every robot drives straight on: those that reach a wall or the circle count a contact begun
    (once per contact, not per step pressed), and a reset starts the count at zero."""
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, obstacles=OBSTACLES, max_cycles=300, activation="simultaneous")
    venv.reset(seed=[3, 4])
    total = np.zeros((2, 10), dtype=np.int64)
    for _ in range(150):  # 15 s at 0.2 m/s: 3 m, nearly every robot reaches a wall or an obstacle
        venv.step(np.tile([1.0, 0.0], (2, 10, 1)))
        total += venv.static_contacts
    assert (total >= 1).mean() >= 0.8 and total.max() < 10
    venv.reset(seed=[5, 6])
    assert not venv.static_contacts.any()
