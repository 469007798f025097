"""Estimation fidelity: a fusion gate that static shadowing cannot lock out, and a neighbour
table in sensed (fused-range) order."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import swarm_env
from swarm_env import sensors as s
from swarm_env.config import Fusion, SensorConfig
from test_sensors import NO_GEOMETRY, RADIUS, fresh, sense_once

# Two robots 0.5 m apart, beacon far away; IR exact and always read, RSSI almost noiseless.
PAIR = np.array([[1.0, 1.0], [1.5, 1.0]])
QUIET = SensorConfig(
    ir_noise_frac=0.01, ir_dropout_prob=0.0, ir_outlier_prob=0.0, rssi_shadowing_db=3.0,
    rssi_fading_db=0.5, kalman_meas_var_db2=0.25,
)


def _shadowed_pair(cfg: SensorConfig, shadowing_db: float, steps: int):
    """IR entered / fused range per step of robot 0's link to robot 1, with a static shadowing of
    ``shadowing_db`` on the pair (positive: RSSI reads strong, i.e. near)."""
    state, rng = fresh(cfg, 2, seed=3)
    state.pair_shadowing_db[0, 1] = state.pair_shadowing_db[1, 0] = shadowing_db
    entered, fused = [], []
    for step in range(steps):
        r = sense_once(cfg, state, rng, PAIR, step=step, neighbours=np.array([[1], [0]]))
        entered.append(bool(r.nbr_ir_valid[0, 0]))
        fused.append(float(r.nbr_range_m[0, 0]))
    return np.array(entered), np.array(fused)


def test_rssi_gate_locks_a_heavily_shadowed_link_out_for_good():
    # +9 dB of shadowing: RSSI reads 0.5 / 10**(9 / 20) = 0.18 m, far outside 3 sigmas of IR.
    entered, fused = _shadowed_pair(dataclasses.replace(QUIET, fusion_gate="rssi"), 9.0, 30)
    assert not entered.any()
    assert fused[-1] < 0.3  # the robot believes the RSSI distance


def test_history_gate_lets_correct_ir_in_after_one_reading_whatever_rssi_says():
    entered, fused = _shadowed_pair(dataclasses.replace(QUIET, fusion_gate="history"), 9.0, 30)
    assert not entered[0]  # no history yet: RSSI decides the first reading
    assert entered[1:].all()
    # inverse-variance fusion: IR (1 % noise) dominates, so the range is close to the truth
    assert abs(fused[-1] - 0.5) < 0.05


def test_history_gate_without_a_recent_reading_is_the_rssi_gate():
    base = SensorConfig(ir_outlier_prob=0.5, ir_dropout_prob=0.2, rssi_fading_db=1.0)
    ranges = {}
    for gate, window_s in (("rssi", 0.5), ("history", 0.0)):
        cfg = dataclasses.replace(base, fusion_gate=gate, fusion_history_s=window_s)
        state, rng = fresh(cfg, 4, seed=5)
        positions = np.array([[1.0, 1.0], [1.45, 1.0], [1.0, 1.6], [1.7, 1.5]])
        ranges[gate] = [sense_once(cfg, state, rng, positions, step=t, k=3).nbr_range_m for t in range(0, 40, 10)]
    # readings 1 s apart, window 0 s: the history never counts, so every step is identical
    np.testing.assert_array_equal(np.array(ranges["rssi"]), np.array(ranges["history"]))


def test_history_gate_enters_a_superset_and_outliers_rarely_agree():
    base = SensorConfig(ir_outlier_prob=1.0, ir_dropout_prob=0.0, rssi_shadowing_db=0.0,
                        rssi_fading_db=1.0, kalman_meas_var_db2=1.0)
    positions = np.array([[1.0, 1.0], [1.5, 1.0]])
    entered = {}
    for gate in ("rssi", "history"):
        cfg = dataclasses.replace(base, fusion_gate=gate)
        state, rng = fresh(cfg, 2, seed=11)
        entered[gate] = np.array([
            sense_once(cfg, state, rng, positions, step=t, neighbours=np.array([[1], [0]])).nbr_ir_valid
            for t in range(400)
        ])
    assert (entered["history"] >= entered["rssi"]).all()
    extra = (entered["history"] & ~entered["rssi"]).mean()
    # two independent uniform draws over the 0.7 m band agree within about +-0.1 m
    # (3 sqrt(2) 3 % of the gap + 0.4 m/s x 0.1 s): at most ~ 2 x 0.1 / 0.7 of the time
    assert 0.0 < extra < 0.3


def test_fusion_gate_is_validated():
    with pytest.raises(ValueError, match="fusion_gate"):
        SensorConfig(fusion_gate="innovation")
    with pytest.raises(ValueError, match="n_sensed_extra"):
        SensorConfig(n_sensed_extra=-1)
    with pytest.raises(ValueError, match="fusion_history_s"):
        SensorConfig(fusion_history_s=-0.1)


# -- the neighbour table in sensed order ----------------------------------------------------


def test_sensed_order_sorts_by_fused_range_and_selects_among_candidates():
    cfg = SensorConfig(noise=False)
    state, rng = fresh(cfg, 4)
    positions = np.array([[1.0, 1.0], [1.3, 1.0], [1.0, 1.5], [1.8, 1.0]])
    # candidates listed in a scrambled order, one padded
    candidates = np.array([[3, 1, 2], [0, -1, 2], [3, 0, 1], [0, 1, 2]])
    r = sense_once(cfg, state, rng, positions, neighbours=candidates)
    fake_range = np.where(r.nbr_valid, r.nbr_range_m, 0.0)
    fake_range[0] = [0.2, 0.9, 0.4]  # robot 0's sensed ranges disagree with the truth
    r = dataclasses.replace(r, nbr_range_m=fake_range)
    table, index = s.sensed_order(r, candidates, 2)
    np.testing.assert_array_equal(index[0], [3, 2])  # by sensed range, not by true distance
    np.testing.assert_allclose(table.nbr_range_m[0], [0.2, 0.4])
    np.testing.assert_array_equal(index[1], [0, 2])  # padding goes last and is dropped
    assert table.nbr_valid[1].all()
    # every per-link field travels with its link
    np.testing.assert_allclose(table.nbr_bearing_rad[0], r.nbr_bearing_rad[0, [0, 2]])


def _table_ranges(env, obs):
    layout = env.obs_layout
    rows = np.stack([obs[a] for a in env.agents])
    return layout.get(rows, "nbr_range_m"), layout.get(rows, "nbr_valid") > 0.5


def test_observation_lists_neighbours_nearest_first_by_sensed_range():
    env = swarm_env.parallel_env("four_nodes_10")
    obs, _ = env.reset(seed=1000)
    disagreements = 0
    for _ in range(30):
        obs, *_ = env.step({a: env.action_space(a).sample() * 0 for a in env.agents})
        ranges, valid = _table_ranges(env, obs)
        for row_ranges, row_valid in zip(ranges, valid):
            kept = row_ranges[row_valid]
            assert (np.diff(kept) >= 0).all()
            assert row_valid[: row_valid.sum()].all()  # filled slots first
        table = env.sensed_neighbours
        true = np.linalg.norm(env.positions_m[np.maximum(table, 0)] - env.positions_m[:, None], axis=2)
        true = np.where(table >= 0, true, 1e9)
        disagreements += int((np.diff(true, axis=1) < 0).sum())
    # with noisy ranges the sensed order is not the true order somewhere
    assert disagreements > 0
    env.close()


def test_exact_sensors_keep_the_true_distance_order():
    env = swarm_env.parallel_env("four_nodes_10", noise=False)
    obs, _ = env.reset(seed=1000)
    table = env.sensed_neighbours
    true = np.linalg.norm(env.positions_m[np.maximum(table, 0)] - env.positions_m[:, None], axis=2)
    assert (np.diff(np.where(table >= 0, true, 1e9), axis=1) >= 0).all()
    env.close()


def test_on_a_shared_channel_the_table_holds_only_robots_in_the_radio_table():
    env = swarm_env.parallel_env("four_nodes_10", radio_mac="aloha", radio_slots_per_step=3, radio_expire_s=0.2)
    obs, _ = env.reset(seed=1000)
    short = 0
    for _ in range(20):
        obs, *_ = env.step({a: np.zeros(env.action_space(a).shape, np.float32) for a in env.agents})
        ranges, valid = _table_ranges(env, obs)
        assert (valid == (env.sensed_neighbours >= 0)).all()
        for row_valid in valid:
            assert row_valid[: row_valid.sum()].all()
        short += int((valid.sum(axis=1) < env.config.sensors.n_neighbours).sum())
    assert short > 0  # a saturated channel leaves tables short: nothing fills them by truth
    env.close()


def test_sensors_read_the_extra_candidates():
    # n_sensed_extra = 0 senses only the K true-nearest; more candidates can only add links
    counts = {}
    for extra in (0, 3):
        env = swarm_env.parallel_env("dense_20", n_sensed_extra=extra)
        env.reset(seed=1000)
        counts[extra] = int(env.readings.packets_received.sum())
        env.close()
    n, k = 20, 6
    assert counts[0] == n * k + n  # every listed link and the own beacon on the ideal channel
    assert counts[3] == n * (k + 3) + n
