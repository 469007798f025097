"""Tests of swarm_env.metrics: hand-computed cases first, then properties against brute force."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.distance import pdist

from swarm_env import metrics as m
from swarm_env.config import MetricsConfig

NEAR = MetricsConfig().near_miss_m  # 0.15 m
REARM = MetricsConfig().near_miss_rearm_m  # 0.17 m


def rotation(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s], [s, c]])


def brute_force_shape_error(positions, slots, n_angles=20_000):
    """Min over a fine grid of proper rotations of the RMS residual of the centred sets."""
    p = positions - positions.mean(axis=0)
    s = slots - slots.mean(axis=0)
    angles = np.linspace(0.0, 2 * np.pi, n_angles, endpoint=False)
    c, sn = np.cos(angles)[:, None], np.sin(angles)[:, None]
    rx = c * p[:, 0] - sn * p[:, 1]
    ry = sn * p[:, 0] + c * p[:, 1]
    rms = np.sqrt(np.mean((rx - s[:, 0]) ** 2 + (ry - s[:, 1]) ** 2, axis=1))
    return rms.min()


# ----------------------------------------------------------------------------------------------
# Deviation
# ----------------------------------------------------------------------------------------------


def test_deviation_fixed_three_robots_by_hand():
    slots = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    positions = slots + np.array([[0.3, 0.4], [0.0, 0.0], [-0.6, 0.8]])  # offsets 0.5, 0, 1.0
    np.testing.assert_allclose(m.slot_distances(positions, slots), [0.5, 0.0, 1.0])
    assert m.deviation_fixed(positions, slots) == pytest.approx(0.5)


def test_hungarian_finds_the_swap():
    slots = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.0, 2.0]])
    positions = slots[[1, 0, 3, 2]]  # every robot sits exactly on someone else's slot
    assert m.deviation_fixed(positions, slots) == pytest.approx((1 + 1 + 2 * math.sqrt(8)) / 4)
    assert m.deviation_optimal(positions, slots) == pytest.approx(0.0, abs=1e-12)


def test_hungarian_keeps_the_right_assignment_when_it_is_best():
    slots = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    positions = slots + [[0.0, 0.1], [0.0, -0.2], [0.0, 0.3]]
    assert m.deviation_optimal(positions, slots) == pytest.approx(0.2)


@settings(max_examples=60, deadline=None)
@given(
    arrays(float, (6, 2), elements=st.floats(-2, 2)),
    arrays(float, (6, 2), elements=st.floats(-2, 2)),
)
def test_optimal_deviation_never_exceeds_fixed(positions, slots):
    assert m.deviation_optimal(positions, slots) <= m.deviation_fixed(positions, slots) + 1e-12


def test_mismatched_shapes_are_rejected():
    with pytest.raises(ValueError, match="same shape"):
        m.deviation_fixed(np.zeros((3, 2)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        m.slot_distances(np.zeros(6), np.zeros(6))


# ----------------------------------------------------------------------------------------------
# Shape error (Kabsch, proper rotations only)
# ----------------------------------------------------------------------------------------------

TRIANGLE = np.array([[0.0, 0.0], [0.4, 0.0], [0.0, 0.2]])  # scalene: no mirror symmetry


def test_shape_error_zero_for_rotated_and_translated_copy():
    positions = TRIANGLE @ rotation(math.radians(37.0)).T + [1.3, -0.7]
    assert m.shape_error(positions, TRIANGLE) == pytest.approx(0.0, abs=1e-12)
    assert m.deviation_fixed(positions, TRIANGLE) > 0.5  # the deviation does see the offset


def test_shape_error_mirror_image_is_not_a_match():
    mirrored = TRIANGLE * [-1.0, 1.0]  # reflection about the y axis
    error = m.shape_error(mirrored, TRIANGLE)
    assert error > 0.05
    # it is the best a proper rotation can do, found by brute force over angles
    assert error == pytest.approx(brute_force_shape_error(mirrored, TRIANGLE), abs=1e-6)


def test_shape_error_penalises_scale():
    scaled = 2.0 * TRIANGLE
    centred = TRIANGLE - TRIANGLE.mean(axis=0)
    # best rotation is the identity; residual of robot i is |centred_i|
    expected = math.sqrt(np.mean(np.sum(centred**2, axis=1)))
    assert m.shape_error(scaled, TRIANGLE) == pytest.approx(expected)
    assert expected > 0.1


@settings(max_examples=60, deadline=None)
@given(
    arrays(float, (5, 2), elements=st.floats(-1, 1)),
    arrays(float, (5, 2), elements=st.floats(-1, 1)),
    st.floats(-math.pi, math.pi),
    st.tuples(st.floats(-5, 5), st.floats(-5, 5)),
)
def test_shape_error_is_the_best_proper_rotation(positions, slots, angle, shift):
    error = m.shape_error(positions, slots)
    # grid step 2 pi / 20000 moves a point at radius <= 1.5 by < 5e-4 m
    assert error == pytest.approx(brute_force_shape_error(positions, slots), abs=1e-3)
    assert error <= brute_force_shape_error(positions, slots) + 1e-9
    moved = positions @ rotation(angle).T + np.array(shift)
    assert m.shape_error(moved, slots) == pytest.approx(error, abs=1e-9)


def test_shape_error_series_matches_per_step():
    rng = np.random.default_rng(3)
    positions_t = rng.uniform(-1, 1, (7, 5, 2))
    slots_t = rng.uniform(-1, 1, (7, 5, 2))
    expected = [m.shape_error(p, s) for p, s in zip(positions_t, slots_t)]
    np.testing.assert_allclose(m.shape_error_series(positions_t, slots_t), expected)


def test_deviation_series_match_per_step_and_accept_static_slots():
    rng = np.random.default_rng(4)
    positions_t = rng.uniform(-1, 1, (6, 4, 2))
    slots = rng.uniform(-1, 1, (4, 2))
    np.testing.assert_allclose(
        m.deviation_series(positions_t, slots), [m.deviation_fixed(p, slots) for p in positions_t]
    )
    np.testing.assert_allclose(
        m.deviation_optimal_series(positions_t, np.broadcast_to(slots, positions_t.shape)),
        [m.deviation_optimal(p, slots) for p in positions_t],
    )
    with pytest.raises(ValueError, match="slots_t"):
        m.deviation_series(positions_t, slots[:3])


# ----------------------------------------------------------------------------------------------
# Convergence time
# ----------------------------------------------------------------------------------------------


def test_convergence_time_settles():
    deviation = [0.30, 0.20, 0.10, 0.04, 0.03, 0.02]
    assert m.convergence_time(deviation, 0.1, 0.05) == (pytest.approx(0.3), True)


def test_convergence_time_dip_then_leave_counts_the_later_entry():
    deviation = [0.30, 0.04, 0.03, 0.08, 0.04, 0.02, 0.01]
    time_s, ok = m.convergence_time(deviation, 0.5, 0.05)
    assert ok and time_s == pytest.approx(2.0)  # sample 4, not the dip at sample 1


def test_convergence_time_never_settles_is_censored():
    time_s, ok = m.convergence_time([0.3, 0.2, 0.04, 0.06], 0.1, 0.05)
    assert math.isnan(time_s) and ok is False


def test_convergence_time_at_the_last_sample_only():
    time_s, ok = m.convergence_time([0.3, 0.2, 0.1, 0.049], 0.1, 0.05)
    assert ok and time_s == pytest.approx(0.3)


def test_convergence_time_edges():
    assert m.convergence_time([0.01, 0.02], 0.1, 0.05) == (0.0, True)
    assert m.convergence_time([0.01, 0.05], 0.1, 0.05)[1] is False  # strict: = tol is not below
    assert m.convergence_time([0.01, math.nan, 0.01], 0.1, 0.05) == (pytest.approx(0.2), True)


# ----------------------------------------------------------------------------------------------
# Near misses and pair events
# ----------------------------------------------------------------------------------------------


def one_pair(d):
    return np.array([[0, 1]]), np.array([d])


def test_near_miss_one_event_per_entry_and_hysteresis():
    tracker = m.NearMissTracker(3, NEAR, REARM)
    sequence = [0.16, 0.14, 0.10, 0.16, 0.149, 0.169, 0.17, 0.14, 0.171, 0.12]
    per_step = [int(tracker.update(*one_pair(d))[0]) for d in sequence]
    # enter at 0.14; hovering in (0.15, 0.17], even dipping back below 0.15, is not recounted;
    # 0.17 itself does not re-arm; 0.171 re-arms, so 0.12 is a new event
    assert per_step == [0, 1, 0, 0, 0, 0, 0, 0, 0, 1]
    assert tracker.total_events == 2


def test_near_miss_event_counts_for_both_robots():
    tracker = m.NearMissTracker(4, NEAR, REARM)
    events = tracker.update(np.array([[1, 3]]), np.array([0.1]))
    np.testing.assert_array_equal(events, [0, 1, 0, 1])
    assert events.sum() // 2 == 1 == tracker.total_events


def test_near_miss_pair_absent_from_query_is_rearmed():
    tracker = m.NearMissTracker(3, NEAR, REARM)
    assert tracker.update(*one_pair(0.10)).sum() == 2
    assert tracker.update(*one_pair(0.16)).sum() == 0  # still disarmed
    empty = tracker.update(np.empty((0, 2), dtype=np.int64), np.empty(0))
    np.testing.assert_array_equal(empty, [0, 0, 0])
    assert tracker.n_disarmed == 0
    assert tracker.update(*one_pair(0.10)).sum() == 2  # new event
    assert tracker.total_events == 2


def test_near_miss_other_pairs_do_not_rearm_a_pair_and_reset_clears():
    tracker = m.NearMissTracker(3, NEAR, REARM)
    tracker.update(np.array([[0, 1], [1, 2]]), np.array([0.1, 0.16]))
    # pair (0, 1) hovers while (1, 2) enters; pair given as (j, i) and duplicated
    events = tracker.update(np.array([[1, 0], [2, 1], [1, 2]]), np.array([0.16, 0.1, 0.1]))
    np.testing.assert_array_equal(events, [0, 1, 1])
    assert tracker.total_events == 2
    tracker.reset()
    assert tracker.total_events == 0
    np.testing.assert_array_equal(tracker.update(*one_pair(0.1)), [1, 1, 0])


def test_near_miss_partial_rearm_rearms_exactly_the_pairs_of_the_listed_robots():
    tracker = m.NearMissTracker(6, NEAR, REARM)
    pairs = np.array([[0, 1], [1, 2], [3, 4]])
    close = np.array([0.1, 0.1, 0.1])
    assert tracker.update(pairs, close).tolist() == [1, 2, 1, 1, 1, 0]
    tracker.rearm(np.array([True, False, False, False, False, False]))  # robot 0 only
    assert tracker.n_disarmed == 2 and tracker.total_events == 3  # (0, 1) re-armed; the total is kept
    assert tracker.update(pairs, close).tolist() == [1, 1, 0, 0, 0, 0]
    tracker.rearm(np.array([False, False, True, False, True, False]))  # one robot of (1, 2) and of (3, 4)
    assert tracker.update(pairs, close).tolist() == [0, 1, 1, 1, 1, 0]
    assert tracker.total_events == 6
    tracker.rearm(np.zeros(6, dtype=bool))  # nobody: nothing changes
    assert tracker.update(pairs, close).tolist() == [0] * 6 and tracker.n_disarmed == 3
    tracker.rearm(np.ones(6, dtype=bool))  # everybody: a full reset, total included
    assert tracker.total_events == 0 and tracker.n_disarmed == 0


def test_a_vector_copy_reset_rearms_its_own_pairs_only():
    import swarm_env

    venv = swarm_env.vector_env("dense_20", n_envs=2, noise=False)
    venv.reset(seed=[3, 3])  # two identical packed copies: robots start 0.13 m apart
    still = np.zeros((2, 20, 2))
    first = venv.step(still).info["near_miss_events"]
    assert first[0].sum() > 0 and np.array_equal(first[0], first[1])
    assert venv.step(still).info["team_near_miss_events"].tolist() == [0, 0]  # no re-entry while still
    venv.reset(copies=[1], seed=[3])
    again = venv.step(still).info["near_miss_events"]
    assert again[0].sum() == 0 and np.array_equal(again[1], first[1])


def test_near_miss_rejects_bad_pairs():
    tracker = m.NearMissTracker(3, NEAR, REARM)
    with pytest.raises(ValueError):
        tracker.update(np.array([[0, 3]]), np.array([0.1]))
    with pytest.raises(ValueError):
        tracker.update(np.array([[1, 1]]), np.array([0.1]))
    with pytest.raises(ValueError):
        tracker.update(np.array([[0, 1]]), np.array([0.1, 0.2]))
    with pytest.raises(ValueError):
        m.NearMissTracker(3, 0.2, 0.1)


@settings(max_examples=60, deadline=None)
@given(st.lists(arrays(float, 6, elements=st.floats(0.05, 0.3)), min_size=1, max_size=25))
def test_near_miss_tracker_matches_a_per_pair_state_machine(distance_steps):
    n = 4
    codes = [(i, j) for i in range(n) for j in range(i + 1, n)]  # 6 pairs
    tracker = m.NearMissTracker(n, NEAR, REARM)
    armed = {pair: True for pair in codes}
    for dists in distance_steps:
        expected = np.zeros(n, dtype=int)
        for pair, d in zip(codes, dists):
            if armed[pair] and d < NEAR:
                armed[pair] = False
                expected[list(pair)] += 1
            elif d > REARM:
                armed[pair] = True
        listed = dists <= REARM  # what a query_pairs(REARM) would return
        got = tracker.update(np.array(codes)[listed], dists[listed])
        np.testing.assert_array_equal(got, expected)


def test_pair_events_counts_both_robots():
    pairs = np.array([[0, 1], [1, 2], [0, 2], [2, 3]])
    dist = np.array([0.05, 0.20, 0.08, 0.11])
    counts = m.pair_events(pairs, dist, 4, threshold_m=0.11)  # 0.11 itself is not below
    np.testing.assert_array_equal(counts, [2, 1, 1, 0])
    assert counts.sum() // 2 == 2
    np.testing.assert_array_equal(m.pair_events(np.empty((0, 2)), np.empty(0), 3, 0.11), [0, 0, 0])


# ----------------------------------------------------------------------------------------------
# Minimum separation
# ----------------------------------------------------------------------------------------------


@settings(max_examples=80, deadline=None)
@given(
    st.integers(2, 30).flatmap(
        lambda n: arrays(float, (n, 2), elements=st.floats(-3, 3, allow_subnormal=False))
    )
)
def test_min_separation_matches_brute_force(points):
    assert m.min_separation(points) == pytest.approx(pdist(points).min(), abs=1e-12)


def test_min_separation_fewer_than_two_robots():
    assert m.min_separation(np.zeros((1, 2))) == math.inf
    assert m.min_separation(np.zeros((0, 2))) == math.inf


# ----------------------------------------------------------------------------------------------
# Nodes
# ----------------------------------------------------------------------------------------------

NODE_POSITIONS = np.array(
    [[0.0, 0.0], [2.0, 0.0], [3.0, 1.0], [3.0, -1.0], [0.0, 5.0], [0.0, 3.0], [-1.0, 4.0]]
)
NODE_OF_ROBOT = np.array([0, 0, 1, 1, 2, 2, 2])


def test_node_centroids_and_inter_node_distances_by_hand():
    centroids = m.node_centroids(NODE_POSITIONS, NODE_OF_ROBOT, 3)
    np.testing.assert_allclose(centroids, [[1.0, 0.0], [3.0, 0.0], [-1 / 3, 4.0]])
    distances = m.inter_node_distances(NODE_POSITIONS, NODE_OF_ROBOT, 3)
    # order (0, 1), (0, 2), (1, 2)
    np.testing.assert_allclose(
        distances, [2.0, math.hypot(4 / 3, 4.0), math.hypot(10 / 3, 4.0)]
    )


def test_node_checks():
    with pytest.raises(ValueError, match="no robots"):
        m.node_centroids(NODE_POSITIONS, NODE_OF_ROBOT, 4)
    with pytest.raises(ValueError):
        m.node_centroids(NODE_POSITIONS, NODE_OF_ROBOT[:-1], 3)


def test_inter_node_stability_by_hand():
    # two one-robot nodes 1 m apart, then 3 m apart: distances (1, 3), std (ddof=0) = 1
    positions_t = np.array([[[0.0, 0.0], [1.0, 0.0]], [[0.0, 0.0], [0.0, 3.0]]])
    assert m.inter_node_stability(positions_t, np.array([0, 1]), 2) == pytest.approx(1.0)
    # a rigid motion of the whole formation keeps every inter-node distance: spread 0
    shifted = np.stack([NODE_POSITIONS @ rotation(a).T + a for a in (0.0, 0.5, 1.0)])
    assert m.inter_node_stability(shifted, NODE_OF_ROBOT, 3) == pytest.approx(0.0, abs=1e-12)
    assert m.inter_node_stability(shifted, np.zeros(7, dtype=int), 1) == 0.0


def test_inter_node_distance_series_matches_per_step():
    rng = np.random.default_rng(5)
    positions_t = rng.uniform(-1, 1, (4, 7, 2))
    expected = [m.inter_node_distances(p, NODE_OF_ROBOT, 3) for p in positions_t]
    series = m.inter_node_distance_series(positions_t, NODE_OF_ROBOT, 3)
    np.testing.assert_allclose(series, expected)


# ----------------------------------------------------------------------------------------------
# Path length and the episode summary
# ----------------------------------------------------------------------------------------------


def test_path_length_of_a_known_polyline():
    robot0 = [[0.0, 0.0], [3.0, 0.0], [3.0, 4.0], [0.0, 0.0]]  # 3 + 4 + 5
    robot1 = [[1.0, 1.0]] * 4  # stands still
    positions_t = np.stack([robot0, robot1], axis=1)
    np.testing.assert_allclose(m.path_length(positions_t), [12.0, 0.0])
    np.testing.assert_array_equal(m.path_length(positions_t[:1]), [0.0, 0.0])


def _feed(ledger, positions_t, slots_t, near_miss_t=None, collisions_t=None, nearest_t=None):
    """Feed a (T, N, 2) trajectory into copy 0 of a one-copy ledger, as the engine would."""
    t_len, n = positions_t.shape[:2]
    near_miss_t = np.zeros(t_len, dtype=int) if near_miss_t is None else near_miss_t
    collisions_t = np.zeros(t_len, dtype=int) if collisions_t is None else collisions_t
    nearest_t = np.full((t_len, n), np.inf) if nearest_t is None else nearest_t
    distance = np.linalg.norm(positions_t - slots_t, axis=2)
    ledger.start([0], positions_t[:1], slots_t[:1], distance[:1], nearest_t[:1])
    for k in range(1, t_len):
        step = positions_t[k] - positions_t[k - 1]
        ledger.record(positions_t[k][None], slots_t[k][None], distance[k][None], np.sqrt((step * step).sum(axis=1))[None],
                      near_miss_t[k:k + 1], collisions_t[k:k + 1], nearest_t[k][None])


def test_ledger_closed_form():
    dt = 0.1
    slots = np.array([[0.0, 0.0], [1.0, 0.0]])
    # the robots approach their slots along x from 1 m outside, 0.1 m per step, 20 samples
    offsets = np.clip(1.0 - 0.1 * np.arange(20), 0.0, None)
    positions_t = np.stack([slots + [[-o, 0.0], [o, 0.0]] for o in offsets])
    slots_t = np.broadcast_to(slots, positions_t.shape)
    events = np.zeros(20, dtype=int)
    events[[3, 4, 9]] = 1
    nearest = np.full((20, 2), 0.5)
    nearest[7] = 0.2
    ledger = m.EpisodeLedger(1, 2, 2, dt, 0.05)
    _feed(ledger, positions_t, slots_t, near_miss_t=events, collisions_t=events[::-1], nearest_t=nearest)
    summary = ledger.summary(0)
    assert summary.deviation_m == pytest.approx(0.0)
    assert summary.converged and summary.convergence_time_s == pytest.approx(1.0)  # sample 10
    assert summary.distance_travelled_m == pytest.approx(2.0)
    assert summary.near_miss_events == 3 and summary.collisions == 3
    assert summary.min_separation_m == 0.2
    assert math.isnan(summary.inter_node_stability_m)  # a whole-trajectory metric: not streamed
    # a 0.5 s window with a late disturbance: the mean of the last 5 samples
    disturbed = positions_t.copy()
    disturbed[-1, 0] += [0.5, 0.0]
    late = m.EpisodeLedger(1, 2, 2, dt, 0.05, final_window_s=0.5)
    _feed(late, disturbed, slots_t)
    summary = late.summary(0)
    assert summary.deviation_m == pytest.approx(0.25 / 5)
    assert not summary.converged and math.isnan(summary.convergence_time_s)
    with pytest.raises(ValueError, match="start"):
        m.EpisodeLedger(2, 2, 2, dt, 0.05).summary(1)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.integers(1, 40), st.integers(2, 6))
def test_ledger_matches_the_trajectory_definitions(seed, t_len, n):
    """Streaming gives exactly what the trajectory functions give on the whole episode."""
    rng = np.random.default_rng(seed)
    positions_t = rng.uniform(0, 1, (1, n, 2)) + np.cumsum(rng.normal(0, 0.02, (t_len, n, 2)), axis=0)
    slots_t = np.broadcast_to(rng.uniform(0, 1, (n, 2)), positions_t.shape)
    ledger = m.EpisodeLedger(1, n, 2, 0.1, 0.3, final_window_s=0.4)
    _feed(ledger, positions_t, slots_t)
    summary = ledger.summary(0)
    deviation_t = m.deviation_series(positions_t, slots_t)
    window = slice(max(0, t_len - 4), None)
    assert summary.deviation_m == float(deviation_t[window].mean())
    assert summary.deviation_opt_m == float(m.deviation_optimal_series(positions_t[window], slots_t[window]).mean())
    assert summary.shape_error_m == float(m.shape_error_series(positions_t[window], slots_t[window]).mean())
    time_s, converged = m.convergence_time(deviation_t, 0.1, 0.3)
    assert summary.converged == converged and repr(summary.convergence_time_s) == repr(time_s)
    assert summary.distance_travelled_m == float(m.path_length(positions_t).sum())


def test_ledger_copies_are_independent_across_partial_starts():
    """Copies restarted at different steps (as partial resets do) keep apart: each copy's summary
    is that of a one-copy ledger fed only its own episode."""
    rng = np.random.default_rng(3)
    n, t_len, last = 3, 30, 40
    trajectories = [rng.uniform(0, 1, (1, n, 2)) + np.cumsum(rng.normal(0, 0.03, (t_len, n, 2)), axis=0) for _ in range(3)]
    slots = rng.uniform(0, 1, (3, n, 2))
    starts = [0, 7, 12]  # copy k (re)starts at step starts[k], then follows trajectory k

    def positions_at(step):
        # before its restart a copy runs another episode (it moves, so a ledger that kept its
        # path, events or samples after the restart would show it)
        return np.stack([
            trajectories[k][min(step - s, t_len - 1)] if step >= s else trajectories[(k + 1) % 3][step] + 0.5
            for k, s in enumerate(starts)
        ])

    def distance(positions):
        return np.linalg.norm(positions - slots, axis=2)

    batch = m.EpisodeLedger(3, n, 2, 0.1, 0.2)
    positions = positions_at(0)
    batch.start([0, 1, 2], positions, slots, distance(positions), np.ones((3, n)))
    for step in range(1, last + 1):
        previous, positions = positions, positions_at(step)
        before_start = (step < np.array(starts))[:, None]
        batch.record(positions, slots, distance(positions), np.linalg.norm(positions - previous, axis=2),
                     np.ones(3, int), np.zeros(3, int), np.where(before_start, 0.3, 1.0) * np.ones((3, n)))
        for k in np.flatnonzero(np.array(starts) == step):  # reset after the step, as the engine does
            batch.start([k], positions[[k]], slots[[k]], distance(positions)[[k]], np.ones((1, n)))
    for k, s in enumerate(starts):
        alone = m.EpisodeLedger(1, n, 2, 0.1, 0.2)
        own = np.stack([trajectories[k][min(j, t_len - 1)] for j in range(last - s + 1)])
        _feed(alone, own, np.broadcast_to(slots[k], own.shape), near_miss_t=np.ones(len(own), int),
              nearest_t=np.ones((len(own), n)))
        # repr: nan == nan for a censored convergence time
        assert repr(batch.summary(k)) == repr(alone.summary(0)), k


def test_formation_error_and_settling_window():
    rng = np.random.default_rng(0)
    positions = rng.normal(size=(50, 4, 2))
    slots = rng.normal(size=(50, 4, 2))
    series = m.formation_tracking_error_series(positions, slots)
    assert np.allclose(series, np.linalg.norm(positions - slots, axis=2).mean(axis=1))
    assert np.array_equal(series, m.deviation_series(positions, slots))
    # samples before the window do not count, those from it on do
    values = np.concatenate([np.full(10, 100.0), np.full(40, 3.0)])
    assert m.rms_after(values, 0.1, 1.0) == pytest.approx(3.0)
    assert m.rms_after(values, 0.1, 0.9) > 3.0
    with pytest.raises(ValueError, match="settling window"):
        m.rms_after(values, 0.1, 5.0)


def test_near_miss_canonical_pairs_from_proximity_count_like_the_checked_path():
    from swarm_env import proximity

    rng = np.random.default_rng(5)
    checked, trusted = m.NearMissTracker(30, NEAR, REARM), m.NearMissTracker(30, NEAR, REARM)
    positions = rng.uniform(0.0, 1.2, (30, 2))
    for _ in range(60):
        positions = positions + rng.normal(0.0, 0.02, positions.shape)
        prox = proximity.query(positions, 6, 2.0, REARM)
        # shuffled and flipped rows are what the checked path exists for
        order = rng.permutation(len(prox.close_pairs))
        flipped = prox.close_pairs[order][:, ::-1]
        np.testing.assert_array_equal(
            checked.update(flipped, prox.close_dist_m[order]),
            trusted.update(prox.close_pairs, prox.close_dist_m, canonical=True),
        )
    assert checked.total_events == trusted.total_events > 0


# ----------------------------------------------------------------------------------------------
# The metric registry and the restricted convergence time
# ----------------------------------------------------------------------------------------------


def test_registry_names_every_summary_field_once_in_field_order():
    from dataclasses import fields

    from swarm_env.metrics import EPISODE_METRICS, SCORED_METRICS, EpisodeSummary

    # by_type holds the metrics by robot type (typed_episode_metrics), present only with several types
    assert [m.attribute for m in EPISODE_METRICS.values()] == [f.name for f in fields(EpisodeSummary) if f.name != "by_type"]
    assert all(name == m.name for name, m in EPISODE_METRICS.items())
    assert len({m.key for m in EPISODE_METRICS.values()}) == len(EPISODE_METRICS)
    assert {m.better for m in EPISODE_METRICS.values()} <= {"lower", "higher"}
    assert set(SCORED_METRICS) <= set(EPISODE_METRICS)
    assert all(EPISODE_METRICS[name].better == "lower" for name in SCORED_METRICS)
    summary = EpisodeSummary(0.1, 0.05, 0.02, 3.0, True, 4.5, 2, 1, 0.2, 0.01)
    assert EPISODE_METRICS["success_rate"].value(summary) is True
    assert EPISODE_METRICS["near_miss_events"].value(summary) == 2


def test_restricted_convergence_times_closed_form():
    from swarm_env.metrics import restricted_convergence_times

    # censored episodes count at their own horizon, whatever their (nan) time says
    times = restricted_convergence_times([2.5, math.nan, 7.0, math.nan], [True, False, True, False], [60.0, 60.0, 30.0, 45.0])
    assert times.tolist() == [2.5, 60.0, 7.0, 45.0]
    one_horizon = restricted_convergence_times([1.0, 99.0], [True, False], 60.0)
    assert one_horizon.tolist() == [1.0, 60.0]
    assert one_horizon.dtype == np.float64
    with pytest.raises(ValueError, match="horizon_s"):
        restricted_convergence_times([1.0, 2.0], [True, True], [60.0, 60.0, 60.0])
    with pytest.raises(ValueError, match="converged"):
        restricted_convergence_times([1.0], [True, False], 60.0)
