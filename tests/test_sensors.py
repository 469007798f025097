"""Tests of swarm_env.sensors: the RSSI / Kalman / IR / fusion / bearing / magnetometer model."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swarm_env import sensors as s
from swarm_env.config import ArenaConfig, Fusion, Obstacle, SensorConfig

RADIUS = 0.055  # robot body radius, m (0.11 m diameter)
NO_GEOMETRY = s.OcclusionGeometry(np.zeros((0, 4)), np.zeros(0), np.zeros((0, 3)))
FAR_BEACON = (50.0, 50.0)  # out of radio range: the beacon link is invalid

# IR without random effects and eq. (1) with alpha = 0: the fused range *is* D_IR wherever IR is
# valid and D_RSSI wherever it is not.
CLEAN_IR = SensorConfig(
    ir_noise_frac=0.0,
    ir_dropout_prob=0.0,
    ir_outlier_prob=0.0,
    fusion_gate_sigma=0.0,
    fusion=Fusion.FIXED,
    fusion_alpha=0.0,
)


def wrapped(angle):
    return np.arctan2(np.sin(angle), np.cos(angle))


def nearest(positions: np.ndarray, k: int, comm_range_m: float = 2.0) -> np.ndarray:
    """(N, k) indices of the k nearest other robots within range, nearest first, -1 padded."""
    dist = np.linalg.norm(positions[:, None] - positions[None], axis=2)
    np.fill_diagonal(dist, np.inf)
    order = np.argsort(dist, axis=1, kind="stable")[:, :k]
    idx = np.where(np.take_along_axis(dist, order, axis=1) <= comm_range_m, order, -1)
    return np.pad(idx, ((0, 0), (0, max(0, k - idx.shape[1]))), constant_values=-1)


def sense_once(cfg, state, rng, positions, *, step=0, headings=None, beacons=None,
               neighbours=None, occluders=None, geometry=NO_GEOMETRY, k=None, ir_emitting=None):
    positions = np.asarray(positions, dtype=float)
    n = len(positions)
    if neighbours is None:
        neighbours = nearest(positions, cfg.n_neighbours if k is None else k, cfg.comm_range_m)
    if occluders is None:
        occluders = np.tile(np.arange(n), (n, 1))  # everyone, including i and the targets
    return s.sense(
        cfg,
        state,
        rng,
        positions_m=positions,
        headings_rad=np.zeros(n) if headings is None else np.asarray(headings, dtype=float),
        beacon_m=np.tile(FAR_BEACON, (n, 1)) if beacons is None else np.asarray(beacons, float),
        neighbour_idx=np.asarray(neighbours),
        occluder_idx=np.asarray(occluders),
        robot_radius_m=RADIUS,
        geometry=geometry,
        step=step,
        dt_s=0.1,
        ir_emitting=ir_emitting,
    )


def fresh(cfg, n, seed=0):
    rng = np.random.default_rng(seed)
    return s.init_sensor_state(cfg, n, rng), rng


def grid(nx: int, ny: int, spacing: float, origin=(0.5, 0.5)) -> np.ndarray:
    xs, ys = np.meshgrid(np.arange(nx), np.arange(ny))
    return np.column_stack([xs.ravel(), ys.ravel()]) * spacing + origin


# ----------------------------------------------------------------------------------------------
# Geometry
# ----------------------------------------------------------------------------------------------


def test_occlusion_geometry_from_arena_has_boxes_and_circles_but_no_walls():
    arena = ArenaConfig(
        width_m=3.0,
        height_m=2.0,
        wall_thickness_m=0.04,
        obstacles=(
            Obstacle(kind="box", center_xy_m=(1.0, 1.0), size_xy_m=(0.4, 0.2), angle_rad=0.3),
            Obstacle(kind="circle", center_xy_m=(2.0, 0.5), radius_m=0.15),
        ),
    )
    geometry = s.occlusion_geometry(arena)
    # Walls sit outside the convex arena: no line of sight between two inside points meets them.
    assert geometry.segments.shape == (4, 4)
    np.testing.assert_array_equal(geometry.segment_radius_m, [0.0] * 4)
    np.testing.assert_array_equal(geometry.circles, [[2.0, 0.5, 0.15]])
    assert s.occlusion_geometry(ArenaConfig()).segments.shape == (0, 4)
    box = geometry.segments
    lengths = np.hypot(box[:, 2] - box[:, 0], box[:, 3] - box[:, 1])
    np.testing.assert_allclose(lengths, [0.4, 0.2, 0.4, 0.2])
    np.testing.assert_allclose(np.hypot(box[:, 0] - 1.0, box[:, 1] - 1.0), math.hypot(0.2, 0.1))
    first_edge_angle = math.atan2(box[0, 3] - box[0, 1], box[0, 2] - box[0, 0])
    assert first_edge_angle == pytest.approx(0.3)


def test_occlusion_geometry_rejects_bad_shapes():
    with pytest.raises(ValueError, match="segment_radius_m"):
        s.OcclusionGeometry(np.zeros((2, 4)), np.zeros(3), np.zeros((0, 3)))
    with pytest.raises(ValueError, match="circles"):
        s.OcclusionGeometry(np.zeros((0, 4)), np.zeros(0), np.zeros((2, 2)))


# ----------------------------------------------------------------------------------------------
# RSSI, eq. (2), and the Kalman filter, eq. (3)
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("ref_dbm", "exponent"), [(-59.0, 2.0), (-45.0, 3.3), (-70.0, 1.6)])
def test_eq2_inverts_the_path_loss_model_exactly(ref_dbm, exponent):
    distance = np.geomspace(0.011, 20.0, 200)
    rssi = s.path_loss_rssi_dbm(distance, ref_dbm, exponent)
    np.testing.assert_allclose(s.rssi_distance_m(rssi, ref_dbm, exponent), distance, rtol=1e-12)
    assert s.rssi_distance_m(np.array(ref_dbm), ref_dbm, exponent) == pytest.approx(1.0)


def test_rssi_range_exact_without_shadowing_and_fading():
    cfg = dataclasses.replace(CLEAN_IR, rssi_shadowing_db=0.0, rssi_fading_db=0.0)
    positions = grid(3, 2, 0.47)
    state, rng = fresh(cfg, len(positions))
    true = np.linalg.norm(positions[:, None] - positions[None], axis=2)
    for step in range(5):
        readings = sense_once(cfg, state, rng, positions, step=step, k=3)
    idx = nearest(positions, 3)
    expected = np.take_along_axis(true, idx, axis=1)
    np.testing.assert_allclose(readings.nbr_rssi_range_m, expected, rtol=1e-12)


def steady_state_gain(q: float, r: float) -> float:
    """Gain of the scalar random-walk filter at steady state, by iterating the Riccati recursion."""
    predicted = r
    for _ in range(5_000):
        predicted = predicted * r / (predicted + r) + q
    return predicted / (predicted + r)


@pytest.mark.parametrize(("q", "r"), [(0.01, 9.0), (1.0, 0.25), (0.5, 4.0)])
def test_kalman_gain_converges_to_the_steady_state_of_q_and_r(q, r):
    estimate, variance = np.zeros(1), np.full(1, np.inf)
    for _ in range(2000):
        estimate, variance, gain = s.kalman_update(estimate, variance, np.ones(1), np.ones(1), q, r)
    assert gain[0] == pytest.approx(steady_state_gain(q, r), rel=1e-9)
    # Q and R swapped would give a very different filter: this catches a swap.
    assert abs(gain[0] - steady_state_gain(r, q)) > 0.2
    assert variance[0] == pytest.approx(gain[0] * r, rel=1e-12)


def test_kalman_first_sighting_restart_and_variance_growth():
    q, r = 0.01, 9.0
    z = np.array([-70.0])
    x, p, gain = s.kalman_update(np.zeros(1), np.full(1, np.inf), z, np.ones(1), q, r)
    assert (x[0], p[0], gain[0]) == (-70.0, r, 1.0)
    # Unseen for 40 steps: predict P + 40 Q before the update.
    x2, p2, gain2 = s.kalman_update(x, np.array([0.3]), np.array([-64.0]), np.array([20]), q, r)
    k = (0.3 + 20 * q) / (0.3 + 20 * q + r)
    assert gain2[0] == pytest.approx(k)
    assert x2[0] == pytest.approx(-70.0 + k * 6.0)
    assert p2[0] == pytest.approx((1 - k) * (0.3 + 20 * q))
    # Unseen for longer than the filter's memory (1 / K = 30.5 steps here): restart at the sample.
    memory = s.kalman_memory_steps(q, r)
    assert memory == pytest.approx(1 / steady_state_gain(q, r)) and 30 < memory < 31
    x3, p3, gain3 = s.kalman_update(x, np.array([0.3]), np.array([-64.0]), np.array([31]), q, r)
    assert (x3[0], p3[0], gain3[0]) == (-64.0, r, 1.0)
    assert s.kalman_memory_steps(0.0, r) == math.inf  # a static model never forgets


def test_kalman_filter_reduces_the_spread_of_rssi_distance():
    positions = grid(4, 4, 0.35)  # static robots, fixed distances
    raw_cfg = SensorConfig(kalman_meas_var_db2=1e-6)  # gain ~ 1: the raw inverted RSSI
    spreads = {}
    for name, cfg in {"filtered": SensorConfig(), "raw": raw_cfg}.items():
        state, rng = fresh(cfg, len(positions), seed=3)
        history = [sense_once(cfg, state, rng, positions, step=t) for t in range(400)]
        # (T, N, K) after the filters have settled
        settled = np.array([r.nbr_rssi_range_m for r in history[100:]])
        spreads[name] = np.median(np.std(np.log(settled), axis=0))
    # Steady-state theory: sqrt(K / (2 - K)) = 0.13 of the fading spread.
    assert spreads["filtered"] < 0.25 * spreads["raw"]
    assert spreads["raw"] == pytest.approx(math.log(10) / 20 * 3.0, rel=0.1)  # 3 dB fading


def test_kalman_state_persists_and_grows_for_links_not_seen():
    cfg = SensorConfig()
    positions = np.array([[1.0, 1.0], [1.4, 1.0]])
    state, rng = fresh(cfg, 2)
    for step in range(200):
        sense_once(cfg, state, rng, positions, step=step, k=1)
    k_inf = steady_state_gain(cfg.kalman_process_var_db2, cfg.kalman_meas_var_db2)
    np.testing.assert_allclose(state.pair_variance_db2[[0, 1], [1, 0]], k_inf * 9.0, rtol=1e-4)
    before = state.pair_variance_db2[0, 1]
    hidden = np.array([[-1], [-1]])
    sense_once(cfg, state, rng, positions, step=200, neighbours=hidden)
    assert state.pair_variance_db2[0, 1] == before  # not observed: not updated
    sense_once(cfg, state, rng, positions, step=220, k=1)  # seen again 21 steps after the last
    predicted = before + 21 * cfg.kalman_process_var_db2
    expected = predicted * 9.0 / (predicted + 9.0)
    assert state.pair_variance_db2[0, 1] == pytest.approx(expected, rel=1e-12)
    sense_once(cfg, state, rng, positions, step=260, k=1)  # 40 steps: longer than its memory
    assert state.pair_variance_db2[0, 1] == 9.0


def test_shadowing_is_static_symmetric_with_the_configured_spread():
    cfg = SensorConfig(rssi_shadowing_db=4.0)
    state, _ = fresh(cfg, 150)
    pair = state.pair_shadowing_db
    np.testing.assert_array_equal(pair, pair.T)
    np.testing.assert_array_equal(np.diag(pair), 0.0)
    assert np.std(pair[np.triu_indices(150, 1)]) == pytest.approx(4.0, rel=0.03)
    assert np.std(state.beacon_shadowing_db) == pytest.approx(4.0, rel=0.25)


# ----------------------------------------------------------------------------------------------
# IR range sensor
# ----------------------------------------------------------------------------------------------


def pair_reading(cfg, centre_distance, steps=1, seed=0, with_state=False):
    state, rng = fresh(cfg, 2, seed)
    positions = np.array([[1.0, 1.0], [1.0 + centre_distance, 1.0]])
    for step in range(steps):
        readings = sense_once(cfg, state, rng, positions, step=step, k=1)
    return (readings, state) if with_state else readings


def test_ir_in_band_reads_the_centre_distance():
    readings = pair_reading(CLEAN_IR, 0.43)
    assert readings.nbr_ir_valid.all()
    np.testing.assert_allclose(readings.nbr_range_m, 0.43, rtol=1e-12)


def test_ir_gap_below_minimum_folds_back_and_reads_far():
    gap = 0.05  # below the 0.10 m minimum
    readings = pair_reading(CLEAN_IR, 2 * RADIUS + gap)
    assert readings.nbr_ir_valid.all()  # the folded reading is in band: the sensor cannot know
    np.testing.assert_allclose(readings.nbr_range_m, 0.10**2 / gap + 2 * RADIUS, rtol=1e-12)
    assert s.ir_gap_reading_m(np.array([0.05, 0.2]), CLEAN_IR) == pytest.approx([0.2, 0.2])


def test_ir_very_close_folds_out_of_band_and_falls_back_to_rssi():
    readings = pair_reading(CLEAN_IR, 2 * RADIUS + 0.005)  # folds back to 2 m > 0.8 m maximum
    assert not readings.nbr_ir_valid.any()
    np.testing.assert_array_equal(readings.nbr_alpha, 1.0)
    np.testing.assert_array_equal(readings.nbr_range_m, readings.nbr_rssi_range_m)


def test_ir_without_foldback_is_invalid_below_minimum():
    readings = pair_reading(dataclasses.replace(CLEAN_IR, ir_foldback=False), 2 * RADIUS + 0.05)
    assert not readings.nbr_ir_valid.any()


def test_ir_above_maximum_is_invalid():
    assert pair_reading(CLEAN_IR, 2 * RADIUS + 0.79).nbr_ir_valid.all()
    assert not pair_reading(CLEAN_IR, 2 * RADIUS + 0.81).nbr_ir_valid.any()


def test_ir_to_a_beacon_measures_from_the_robot_surface():
    cfg = dataclasses.replace(CLEAN_IR, bearing_noise_rad=0.0)
    state, rng = fresh(cfg, 1)
    readings = sense_once(cfg, state, rng, [[1.0, 1.0]], beacons=[[1.0, 1.0 + RADIUS + 0.05]], k=1)
    # gap 0.05 m from the body surface to the point beacon folds back to 0.2 m
    assert readings.beacon_valid.all()
    assert readings.beacon_range_m[0] == pytest.approx(0.2 + RADIUS)
    assert readings.beacon_bearing_rad[0] == pytest.approx(math.pi / 2)


def ir_statistics(cfg, steps=60, seed=1):
    """IR-valid fraction and, among valid readings, fraction that are not the true distance."""
    positions = grid(10, 10, 0.4)  # every listed neighbour 0.4 to 0.8 m away: in band
    cfg = dataclasses.replace(cfg, ir_occlusion=False)  # a corner robot's 4th neighbour is hidden
    state, rng = fresh(cfg, len(positions), seed)
    neighbours = nearest(positions, 4)
    true = np.take_along_axis(
        np.linalg.norm(positions[:, None] - positions[None], axis=2), neighbours, axis=1
    )
    valid, wrong = [], []
    for step in range(steps):
        readings = sense_once(cfg, state, rng, positions, step=step, neighbours=neighbours)
        valid.append(readings.nbr_ir_valid)
        wrong.append(readings.nbr_ir_valid & ~np.isclose(readings.nbr_range_m, true, rtol=1e-9))
    valid, wrong = np.array(valid), np.array(wrong)
    return valid.mean(), wrong.sum() / valid.sum(), valid.size


@pytest.mark.parametrize(("dropout", "outlier"), [(0.2, 0.1), (0.035, 0.014)])
def test_ir_dropout_and_outlier_rates_match_their_probabilities(dropout, outlier):
    cfg = dataclasses.replace(CLEAN_IR, ir_dropout_prob=dropout, ir_outlier_prob=outlier)
    valid_rate, outlier_rate, n = ir_statistics(cfg)
    # 5 binomial standard errors
    assert abs((1 - valid_rate) - dropout) < 5 * math.sqrt(dropout * (1 - dropout) / n)
    n_valid = valid_rate * n
    assert abs(outlier_rate - outlier) < 5 * math.sqrt(outlier * (1 - outlier) / n_valid)


def test_crosstalk_counts_the_other_active_emitters_in_ir_range():
    # robot 0 senses robots 1, 2, 3 (gaps 0.2, 0.5 and 1.0 m; 3 is beyond the 0.8 m IR range);
    # 1 and 3 emit: the reading of 1 sees no other emitter in range, that of 2 sees robot 1,
    # that of 3 sees robot 1, the beacon's sees robot 1
    positions = np.array([[0.0, 0.0], [0.2 + 2 * RADIUS, 0.0], [0.0, 0.5 + 2 * RADIUS], [-1.0 - 2 * RADIUS, 0.0]])
    state, _ = fresh(CLEAN_IR, 4)
    neighbours = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
    links = s.sight_links(state, positions, np.tile([0.0, 0.3], (4, 1)), neighbours, CLEAN_IR.comm_range_m)
    true_gap = links.dist_m - s._surface_offsets_m(3, RADIUS)
    emitting = np.array([False, True, False, True])
    counts = s.crosstalk_emitters(links, true_gap, emitting, CLEAN_IR.ir_max_range_m)
    np.testing.assert_array_equal(counts[0], [0, 1, 1, 1])


@pytest.mark.parametrize("every_other", [False, True])
def test_crosstalk_adds_dropout_and_outliers_per_emitter(every_other):
    # 3 x 3 robots 0.3 m apart: every robot has the 8 others within IR range (largest gap
    # 0.85 - 0.11 m); each other emitter adds c to both probabilities of a reading
    c = 0.04
    cfg = dataclasses.replace(CLEAN_IR, ir_occlusion=False, n_neighbours=8, n_sensed_extra=0,
                              ir_crosstalk_per_emitter=c)
    positions = grid(3, 3, 0.3)
    emitting = np.arange(9) % 2 == 0 if every_other else np.ones(9, bool)
    neighbours = nearest(positions, 8)
    others = emitting[neighbours].sum(axis=1, keepdims=True) - emitting[neighbours]
    expected = (c * others).mean()  # the mean added probability over the readings
    state, rng = fresh(cfg, 9, 3)
    true = np.take_along_axis(np.linalg.norm(positions[:, None] - positions[None], axis=2), neighbours, axis=1)
    read, wrong = [], []
    for step in range(400):
        readings = sense_once(cfg, state, rng, positions, step=step, neighbours=neighbours, ir_emitting=emitting)
        read.append(readings.nbr_ir_read)
        wrong.append(readings.nbr_ir_read & ~np.isclose(readings.nbr_ir_range_m, true, rtol=1e-9))
    read, wrong = np.array(read), np.array(wrong)
    n = read.size
    assert abs((1 - read.mean()) - expected) < 5 * math.sqrt(expected * (1 - expected) / n)
    assert abs(wrong.sum() / read.sum() - expected) < 5 * math.sqrt(expected * (1 - expected) / read.sum())
    # without emitters (or with c = 0) the clean sensor reads every link
    quiet = sense_once(cfg, state, rng, positions, step=400, neighbours=neighbours, ir_emitting=np.zeros(9, bool))
    assert quiet.nbr_ir_read.all()


def test_ir_noise_is_proportional_to_the_gap():
    cfg = dataclasses.replace(CLEAN_IR, ir_noise_frac=0.05)
    readings = [pair_reading(cfg, 0.5, seed=seed).nbr_range_m[0, 0] for seed in range(400)]
    gap = 0.5 - 2 * RADIUS
    assert np.std(np.array(readings)) == pytest.approx(0.05 * gap, rel=0.15)
    assert np.mean(readings) == pytest.approx(0.5, abs=4 * 0.05 * gap / 20)


# ----------------------------------------------------------------------------------------------
# Line of sight
# ----------------------------------------------------------------------------------------------

A, C = (1.0, 1.0), (1.6, 1.0)  # 0.6 m apart: 0.49 m gap, in band


def ir_valid_a_to_c(*, blocker=None, geometry=NO_GEOMETRY, cfg=CLEAN_IR, occluders=None):
    """Whether A's IR reading of C (and C's of A) is valid, optionally with a robot B."""
    positions = [A, C] if blocker is None else [A, C, blocker]
    n = len(positions)
    neighbours = np.array([[1], [0]] + ([[0]] if blocker is not None else []))
    state, rng = fresh(cfg, n)
    readings = sense_once(
        cfg, state, rng, positions, neighbours=neighbours, occluders=occluders, geometry=geometry
    )
    return bool(readings.nbr_ir_valid[0, 0]), bool(readings.nbr_ir_valid[1, 0])


def test_robot_on_the_line_of_sight_blocks_ir():
    assert ir_valid_a_to_c() == (True, True)
    assert ir_valid_a_to_c(blocker=(1.3, 1.0)) == (False, False)
    assert ir_valid_a_to_c(blocker=(1.3, 1.0 + 0.9 * RADIUS)) == (False, False)
    no_occlusion = dataclasses.replace(CLEAN_IR, ir_occlusion=False)
    assert ir_valid_a_to_c(cfg=no_occlusion, blocker=(1.3, 1.0)) == (True, True)


def test_robot_off_the_line_or_beyond_the_target_does_not_block():
    assert ir_valid_a_to_c(blocker=(1.3, 1.0 + 1.1 * RADIUS)) == (True, True)
    assert ir_valid_a_to_c(blocker=(1.3, 1.2)) == (True, True)
    assert ir_valid_a_to_c(blocker=(1.6 + 2.2 * RADIUS, 1.0)) == (True, True)  # just behind C


def test_occluder_padding_and_listed_self_and_target_are_ignored():
    padded = np.array([[-1, 0, 1, -1], [1, -1, 0, -1], [-1, -1, -1, -1]])
    assert ir_valid_a_to_c(blocker=(1.3, 1.2), occluders=padded) == (True, True)
    listed_blocker = np.array([[2, -1], [2, 1], [0, 1]])
    assert ir_valid_a_to_c(blocker=(1.3, 1.0), occluders=listed_blocker) == (False, False)


def test_static_segment_blocks_ir():
    wall = s.OcclusionGeometry(np.array([[1.3, 0.5, 1.3, 1.5]]), np.array([0.01]), np.zeros((0, 3)))
    assert ir_valid_a_to_c(geometry=wall) == (False, False)
    stub = np.array([[1.3, 0.5, 1.3, 0.9]])  # ends 0.1 m short of the line of sight
    thin = s.OcclusionGeometry(stub, np.array([0.05]), np.zeros((0, 3)))
    thick = s.OcclusionGeometry(stub, np.array([0.15]), np.zeros((0, 3)))
    assert ir_valid_a_to_c(geometry=thin) == (True, True)
    assert ir_valid_a_to_c(geometry=thick) == (False, False)  # its round end reaches the line
    parallel = np.array([[1.15, 1.03, 1.45, 1.03]])  # alongside the line of sight, 3 cm off
    wide = s.OcclusionGeometry(parallel, np.array([0.05]), np.zeros((0, 3)))
    narrow = s.OcclusionGeometry(parallel, np.array([0.02]), np.zeros((0, 3)))
    assert ir_valid_a_to_c(geometry=wide) == (False, False)
    assert ir_valid_a_to_c(geometry=narrow) == (True, True)


def test_static_circle_blocks_ir_only_on_the_line():
    def circle(x, y, r):
        return s.OcclusionGeometry(np.zeros((0, 4)), np.zeros(0), np.array([[x, y, r]]))

    assert ir_valid_a_to_c(geometry=circle(1.3, 1.0, 0.05)) == (False, False)
    assert ir_valid_a_to_c(geometry=circle(1.3, 1.04, 0.05)) == (False, False)
    assert ir_valid_a_to_c(geometry=circle(1.3, 1.2, 0.05)) == (True, True)


def test_arena_walls_do_not_block_but_a_box_obstacle_does():
    empty = s.occlusion_geometry(ArenaConfig(width_m=3.0, height_m=2.0))
    assert ir_valid_a_to_c(geometry=empty) == (True, True)
    boxed = ArenaConfig(
        width_m=3.0,
        height_m=2.0,
        obstacles=(
            Obstacle(kind="box", center_xy_m=(1.3, 1.0), size_xy_m=(0.1, 0.3), angle_rad=0.5),
        ),
    )
    assert ir_valid_a_to_c(geometry=s.occlusion_geometry(boxed)) == (False, False)


def test_robot_between_robot_and_beacon_blocks_the_beacon_ir():
    cfg = dataclasses.replace(CLEAN_IR, rssi_shadowing_db=10.0)  # D_RSSI far from the truth
    for blocker, ir_used in [((1.3, 1.0), False), ((1.3, 1.3), True)]:
        state, rng = fresh(cfg, 2, seed=4)
        readings = sense_once(
            cfg, state, rng, [A, blocker], beacons=[C, C], neighbours=np.array([[-1], [-1]])
        )
        assert bool(readings.beacon_range_m[0] == pytest.approx(0.6)) == ir_used


# ----------------------------------------------------------------------------------------------
# Fusion, eq. (1)
# ----------------------------------------------------------------------------------------------


def test_fusion_falls_back_to_rssi_when_ir_is_invalid():
    cfg = SensorConfig(ir_dropout_prob=1.0)
    positions = grid(3, 3, 0.3)
    state, rng = fresh(cfg, len(positions))
    for step in range(3):
        readings = sense_once(cfg, state, rng, positions, step=step)
    assert not readings.nbr_ir_valid.any()
    np.testing.assert_array_equal(readings.nbr_alpha[readings.nbr_valid], 1.0)
    np.testing.assert_array_equal(readings.nbr_range_m, readings.nbr_rssi_range_m)


def test_fixed_fusion_uses_the_configured_alpha():
    cfg = dataclasses.replace(CLEAN_IR, fusion_alpha=0.3)
    positions = grid(3, 3, 0.3)
    true = np.linalg.norm(positions[:, None] - positions[None], axis=2)
    state, rng = fresh(cfg, len(positions))
    readings = sense_once(cfg, state, rng, positions, k=4)
    ir = readings.nbr_ir_valid
    assert ir.any()
    np.testing.assert_array_equal(readings.nbr_alpha[ir], 0.3)
    true_listed = np.take_along_axis(true, nearest(positions, 4), axis=1)
    expected = 0.3 * readings.nbr_rssi_range_m + 0.7 * true_listed
    np.testing.assert_allclose(readings.nbr_range_m[ir], expected[ir], rtol=1e-12)


def test_inverse_variance_alpha_is_small_at_short_range_and_matches_its_formula():
    cfg = SensorConfig(fusion_gate_sigma=0.0, ir_dropout_prob=0.0, ir_outlier_prob=0.0)
    alphas = {}
    for distance in (0.25, 0.85):
        readings, state = pair_reading(cfg, distance, steps=30, with_state=True)
        assert readings.nbr_ir_valid.all()
        alpha = readings.nbr_alpha[:, 0]
        assert np.all((alpha > 0) & (alpha < 1))
        alphas[distance] = alpha
        # alpha = var_IR / (var_IR + var_RSSI): recover the IR reading from eq. (1) and recompute.
        d_rssi = readings.nbr_rssi_range_m[:, 0]
        d_ir = (readings.nbr_range_m[:, 0] - alpha * d_rssi) / (1 - alpha)
        var_ir = (cfg.ir_noise_frac * (d_ir - 2 * RADIUS)) ** 2
        log_scale = math.log(10) / (10 * cfg.rssi_path_loss_exp)
        kalman_var = state.pair_variance_db2[[0, 1], [1, 0]]
        var_rssi = d_rssi**2 * log_scale**2 * (cfg.rssi_shadowing_db**2 + kalman_var)
        np.testing.assert_allclose(alpha, var_ir / (var_ir + var_rssi), rtol=1e-9)
    assert np.all(alphas[0.25] < 0.02)
    assert np.all(alphas[0.85] > alphas[0.25])


def test_gate_rejects_ir_readings_that_disagree_with_rssi():
    base = SensorConfig(
        ir_outlier_prob=1.0, ir_dropout_prob=0.0, rssi_shadowing_db=0.0,
        rssi_fading_db=1.0, kalman_meas_var_db2=1.0, fusion_gate="rssi",
    )
    gated = ir_statistics(base, steps=20)[0]
    ungated = ir_statistics(dataclasses.replace(base, fusion_gate_sigma=0.0), steps=20)[0]
    assert ungated == 1.0  # every outlier lies in the valid band
    assert gated < 0.3


# ----------------------------------------------------------------------------------------------
# Bearing, eq. (4), and heading
# ----------------------------------------------------------------------------------------------


def test_bearing_is_relative_to_the_true_heading_in_the_body_frame():
    cfg = SensorConfig(noise=False)
    state, rng = fresh(cfg, 2)
    readings = sense_once(
        cfg, state, rng, [A, (1.0, 1.5)], headings=[math.pi / 2, 3.0], beacons=[C, C], k=1
    )
    assert readings.nbr_bearing_rad[0, 0] == pytest.approx(0.0, abs=1e-12)  # straight ahead
    assert readings.nbr_bearing_rad[1, 0] == pytest.approx(wrapped(-math.pi / 2 - 3.0))
    assert readings.beacon_bearing_rad[0] == pytest.approx(-math.pi / 2)  # on the right


def test_bearing_noise_has_the_configured_spread():
    cfg = SensorConfig(bearing_noise_rad=0.05)
    positions = grid(6, 6, 0.3)
    state, rng = fresh(cfg, len(positions))
    readings = sense_once(cfg, state, rng, positions, headings=np.full(36, 1.0))
    delta = positions[nearest(positions, 6)] - positions[:, None]
    true = np.arctan2(delta[..., 1], delta[..., 0]) - 1.0
    error = wrapped(readings.nbr_bearing_rad - true)
    assert np.std(error) == pytest.approx(0.05, rel=0.15)


def test_bias_field_rms_matches_the_configured_value():
    cfg = SensorConfig(heading_bias_rms_rad=0.26, heading_bias_wavelength_m=1.5)
    xs = np.linspace(0.0, 60.0, 240)
    plane = np.stack(np.meshgrid(xs, xs), axis=-1).reshape(-1, 2)
    for seed in range(4):
        state, _ = fresh(cfg, 3, seed)
        bias = s.heading_bias_rad(state, plane)
        assert np.sqrt(np.mean(bias**2)) == pytest.approx(0.26, rel=0.1)
        # smooth: over 1 cm (1/150 of a wavelength) it changes by a few percent of its RMS
        line = np.column_stack([np.arange(0.0, 10.0, 0.01), np.full(1000, 0.3)])
        assert np.std(np.diff(s.heading_bias_rad(state, line))) < 0.1 * 0.26


def test_magnetometer_reads_heading_plus_bias_plus_noise():
    positions = grid(5, 4, 0.3)
    headings = np.linspace(-3.0, 3.0, 20)
    cfg = SensorConfig(heading_bias_rms_rad=0.26, heading_noise_rad=0.0)
    state, rng = fresh(cfg, 20)
    readings = sense_once(cfg, state, rng, positions, headings=headings)
    expected = wrapped(headings + s.heading_bias_rad(state, positions))
    np.testing.assert_allclose(readings.heading_rad, expected, atol=1e-12)
    cfg = SensorConfig(heading_bias_rms_rad=0.0, heading_noise_rad=0.05)
    state, rng = fresh(cfg, 20)
    assert np.all(state.bias_amplitudes_rad == 0)
    sensed = [sense_once(cfg, state, rng, positions, headings=headings, step=t) for t in range(30)]
    errors = [wrapped(r.heading_rad - headings) for r in sensed]
    assert np.std(errors) == pytest.approx(0.05, rel=0.1)
    assert abs(np.mean(errors)) < 0.005


# ----------------------------------------------------------------------------------------------
# Ideal sensors, validity, determinism
# ----------------------------------------------------------------------------------------------


def test_noise_false_is_exact_and_draws_no_random_numbers():
    cfg = SensorConfig(noise=False, heading_bias_rms_rad=0.3)
    positions = np.vstack([grid(3, 3, 0.14), [[2.5, 1.9]]])  # includes fold-back-close pairs
    headings = np.linspace(-7.0, 7.0, 10)
    beacons = np.tile([0.7, 0.6], (10, 1))
    beacons[-1] = FAR_BEACON
    rng = np.random.default_rng(11)
    before = rng.bit_generator.state
    state = s.init_sensor_state(cfg, 10, rng)
    for step in range(3):
        readings = sense_once(
            cfg, state, rng, positions, step=step, headings=headings, beacons=beacons
        )
    assert rng.bit_generator.state == before
    neighbours = nearest(positions, cfg.n_neighbours)
    delta = positions[neighbours] - positions[:, None]
    valid = neighbours >= 0
    true_range = np.hypot(delta[..., 0], delta[..., 1])
    np.testing.assert_allclose(readings.nbr_range_m, np.where(valid, true_range, 0.0), rtol=1e-12)
    true_bearing = wrapped(np.arctan2(delta[..., 1], delta[..., 0]) - headings[:, None])
    np.testing.assert_allclose(
        readings.nbr_bearing_rad, np.where(valid, true_bearing, 0.0), atol=1e-12
    )
    np.testing.assert_allclose(readings.heading_rad, wrapped(headings), atol=1e-12)
    np.testing.assert_array_equal(readings.nbr_ir_valid, valid)
    np.testing.assert_array_equal(readings.beacon_valid, [True] * 9 + [False])
    beacon_range = np.linalg.norm(beacons[:9] - positions[:9], axis=1)
    np.testing.assert_allclose(readings.beacon_range_m[:9], beacon_range, rtol=1e-12)
    assert readings.beacon_range_m[9] == 0.0


def test_same_seed_gives_bitwise_identical_readings():
    cfg = SensorConfig(heading_bias_rms_rad=0.2)
    positions = grid(4, 3, 0.3)
    beacons = np.tile([0.9, 0.8], (12, 1))

    def run(seed):
        state, rng = fresh(cfg, 12, seed)
        out = []
        for step in range(20):
            moved = positions + 0.01 * step
            out.append(sense_once(cfg, state, rng, moved, step=step, beacons=beacons,
                                  headings=np.full(12, 0.1 * step)))
        return out, state

    (first, state_a), (second, state_b), (other, _) = run(5), run(5), run(6)
    fields = [f.name for f in dataclasses.fields(s.Readings)]
    for a, b in zip(first, second):
        for name in fields:
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    np.testing.assert_array_equal(state_a.rssi_estimate_dbm, state_b.rssi_estimate_dbm)
    assert not np.array_equal(first[-1].nbr_range_m, other[-1].nbr_range_m)


def test_random_stream_does_not_depend_on_which_links_are_valid():
    cfg = SensorConfig()
    positions = grid(3, 3, 0.3)
    states = []
    for neighbours in (nearest(positions, 6), np.full((9, 6), -1)):
        state, rng = fresh(cfg, 9)
        sense_once(cfg, state, rng, positions, neighbours=neighbours)
        states.append(rng.bit_generator.state)
    assert states[0] == states[1]


def test_padding_and_out_of_range_beacons_read_zero_and_leave_filters_alone():
    cfg = SensorConfig()
    positions = grid(3, 1, 0.3)
    neighbours = np.array([[1, -1, -1], [0, 2, -1], [-1, -1, -1]])
    beacons = np.array([[0.5, 0.8], FAR_BEACON, [0.9, 0.4]])
    state, rng = fresh(cfg, 3)
    readings = sense_once(cfg, state, rng, positions, neighbours=neighbours, beacons=beacons,
                          headings=[0.3, -2.0, 1.0])
    valid = neighbours >= 0
    np.testing.assert_array_equal(readings.nbr_valid, valid)
    np.testing.assert_array_equal(readings.beacon_valid, [True, False, True])
    for name in ("nbr_range_m", "nbr_bearing_rad", "nbr_rssi_range_m", "nbr_alpha"):
        assert np.all(getattr(readings, name)[~valid] == 0.0), name
        assert np.all(getattr(readings, name)[valid] != 0.0), name
    assert not readings.nbr_ir_valid[~valid].any()
    assert readings.beacon_range_m[1] == 0.0 and readings.beacon_bearing_rad[1] == 0.0
    observed = np.isfinite(state.pair_variance_db2)
    expected = [[False, True, False], [True, False, True], [False, False, False]]
    np.testing.assert_array_equal(observed, expected)
    np.testing.assert_array_equal(np.isfinite(state.beacon_variance_db2), [True, False, True])


def test_mismatched_inputs_are_rejected():
    cfg = SensorConfig()
    state, rng = fresh(cfg, 3)
    with pytest.raises(ValueError, match="must agree"):
        sense_once(cfg, state, rng, grid(2, 1, 0.3))
    with pytest.raises(ValueError, match="n_robots"):
        s.init_sensor_state(cfg, 0, rng)


# ----------------------------------------------------------------------------------------------
# Properties
# ----------------------------------------------------------------------------------------------


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 8),
    k=st.integers(1, 7),
    seed=st.integers(0, 2**32 - 1),
    spread=st.floats(0.0, 3.0),
    heading_scale=st.floats(0.0, 100.0),
    noise=st.booleans(),
    bias=st.sampled_from([0.0, 0.26]),
)
def test_readings_are_finite_wrapped_and_zero_where_invalid(
    n, k, seed, spread, heading_scale, noise, bias
):
    cfg = SensorConfig(noise=noise, heading_bias_rms_rad=bias, n_neighbours=k)
    data = np.random.default_rng(seed)
    positions = 1.0 + spread * data.random((n, 2))
    if n > 1 and data.random() < 0.3:
        positions[1] = positions[0]  # coincident robots must not produce nan
    headings = heading_scale * data.standard_normal(n)
    beacons = 1.0 + 2.0 * spread * data.random((n, 2))
    neighbours = np.full((n, k), -1)
    for i in range(n):
        others = data.permutation(np.delete(np.arange(n), i))[: data.integers(0, k + 1)]
        neighbours[i, : len(others)] = others
    occluders = data.integers(-1, n, size=(n, data.integers(0, 6)))
    geometry = s.occlusion_geometry(
        ArenaConfig(obstacles=(Obstacle(center_xy_m=(1.5, 1.5), radius_m=0.2),
                               Obstacle(kind="box", center_xy_m=(2.0, 1.0), size_xy_m=(0.3, 0.1))))
    )
    state = s.init_sensor_state(cfg, n, data)
    for step in range(3):
        readings = sense_once(
            cfg, state, data, positions, step=step, headings=headings, beacons=beacons,
            neighbours=neighbours, occluders=occluders, geometry=geometry,
        )
    valid = neighbours >= 0
    np.testing.assert_array_equal(readings.nbr_valid, valid)
    for name in ("heading_rad", "beacon_bearing_rad", "nbr_bearing_rad"):
        angle = getattr(readings, name)
        assert np.all(np.isfinite(angle)) and np.all((angle > -math.pi) & (angle <= math.pi)), name
    for name in ("beacon_range_m", "nbr_range_m", "nbr_rssi_range_m", "nbr_alpha"):
        value = getattr(readings, name)
        assert np.all(np.isfinite(value)) and np.all(value >= 0), name
    assert np.all(readings.nbr_alpha <= 1.0)
    for name in ("nbr_range_m", "nbr_bearing_rad", "nbr_rssi_range_m", "nbr_alpha"):
        assert np.all(getattr(readings, name)[~valid] == 0), name
    assert np.all(readings.beacon_range_m[~readings.beacon_valid] == 0)
    assert not np.any(readings.nbr_ir_valid & ~valid)
    assert readings.nbr_range_m.shape == readings.nbr_bearing_rad.shape == (n, k)


@given(st.floats(-1e6, 1e6, allow_nan=False))
def test_wrap_angle_lands_in_the_half_open_interval_and_keeps_the_direction(angle):
    w = float(s.wrap_angle(np.array(angle)))
    assert -math.pi < w <= math.pi
    assert math.cos(w) == pytest.approx(math.cos(angle), abs=1e-9)
    assert math.sin(w) == pytest.approx(math.sin(angle), abs=1e-9)


@pytest.mark.parametrize("cfg", [SensorConfig(n_neighbours=4, n_sensed_extra=3), SensorConfig(noise=False, n_neighbours=3)])
def test_sense_table_is_sensed_order_of_sense_bit_for_bit(cfg):
    """The engine's one-pass table (sense_table) equals sorting sense's links afterwards, in
    every field and in the indices, including padding (a robot with fewer candidates)."""
    positions = np.vstack([grid(3, 3, 0.25), [[1.9, 1.9]]])  # the last robot is alone
    beacons = np.tile([0.7, 0.6], (10, 1))
    candidates = nearest(positions, cfg.n_neighbours + cfg.n_sensed_extra, 1.0)
    inputs = dict(
        positions_m=positions, headings_rad=np.linspace(-3.0, 3.0, 10), beacon_m=beacons, neighbour_idx=candidates,
        occluder_idx=np.tile(np.arange(10), (10, 1)), robot_radius_m=RADIUS, geometry=NO_GEOMETRY, step=0, dt_s=0.1,
    )
    (state_a, rng_a), (state_b, rng_b) = fresh(cfg, 10, 3), fresh(cfg, 10, 3)
    for step in range(3):
        inputs["step"] = step
        expected, expected_index = s.sensed_order(s.sense(cfg, state_a, rng_a, **inputs), candidates, cfg.n_neighbours)
        table, index = s.sense_table(cfg, state_b, rng_b, cfg.n_neighbours, **inputs)
        np.testing.assert_array_equal(index, expected_index)
        assert (index[9] == -1).all() and (index[0] >= 0).all()
        for name in (f.name for f in dataclasses.fields(s.Readings)):
            a, b = getattr(expected, name), getattr(table, name)
            assert a.dtype == b.dtype and a.shape == b.shape, name
            assert a.tobytes() == b.tobytes(), name  # bit for bit, signed zeros included


@pytest.mark.parametrize("n_robots, n_copies", [(10, 40), (4, 3), (1, 5)])
def test_heading_bias_of_stacked_copies_is_each_copy_alone_bit_for_bit(n_robots, n_copies):
    cfg = SensorConfig(heading_bias_rms_rad=0.26)
    states = [s.init_sensor_state(cfg, n_robots, np.random.default_rng(seed)) for seed in range(n_copies)]
    stacked = s.stack_sensor_states(states)
    positions = np.random.default_rng(1).uniform(-1.0, 5.0, (n_copies * n_robots, 2))
    alone = [s.heading_bias_rad(states[m], positions[m * n_robots : (m + 1) * n_robots]) for m in range(n_copies)]
    assert s._copies_heading_bias_rad(stacked, positions).tobytes() == np.concatenate(alone).tobytes()
    assert np.ptp(np.concatenate(alone)) > 0.01  # the fields differ between copies and places
