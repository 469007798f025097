"""Large swarms: the sparse O(N K) link tables read what the dense ones read, the counter-based
pair shadowing is a symmetric N(0, 1) draw, memory grows as N K, the radio's robot-beacon pairs
and the blockwise assignment agree with their dense versions, and 10,000 robots build and step."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from scipy import stats
from scipy.optimize import linear_sum_assignment

import swarm_env
from swarm_env import assignment, metrics, radio, sensors, vector
from swarm_env.config import MAX_ROBOTS, SensorConfig

RADIO = {"radio_mac": "aloha", "radio_slots_per_step": 10}


def _observation_stream(n_robots: int, steps: int, seed: int, **overrides) -> np.ndarray:
    env = swarm_env.parallel_env("four_nodes_10", n_robots=n_robots, **overrides)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    stream = [np.stack([obs[a] for a in env.agents])]
    for _ in range(steps):
        obs, *_ = env.step({a: rng.uniform(-1.0, 1.0, 2).astype(np.float32) for a in env.agents})
        stream.append(np.stack([obs[a] for a in env.possible_agents]))
    return np.stack(stream)


def _force_sparse(monkeypatch, capacity: int) -> None:
    """Make every env reset build sparse link tables of ``capacity`` slots (with the dense draw of
    the pair shadowing, so that both read the same values)."""
    monkeypatch.setattr(vector, "init_sensor_state", functools.partial(sensors.init_sensor_state, link_capacity=capacity))


@pytest.mark.parametrize("overrides", [{}, RADIO, {"noise": False, **RADIO}], ids=["ideal", "aloha", "exact-aloha"])
def test_sparse_tables_read_exactly_what_dense_tables_read(monkeypatch, overrides):
    # 50 robots, the default 18 slots per robot: no slot is evicted while a link is still in
    # the filter's memory, so every observation is the dense tables' one, bit for bit.
    dense = _observation_stream(50, 60, 3, **overrides)
    _force_sparse(monkeypatch, sensors.default_link_capacity(SensorConfig()))
    sparse = _observation_stream(50, 60, 3, **overrides)
    np.testing.assert_array_equal(sparse, dense)


def test_sparse_tables_in_the_vector_env_with_a_copy_reset(monkeypatch):
    def run() -> list[np.ndarray]:
        env = swarm_env.vector_env("four_nodes_10", n_envs=2, n_robots=60, **RADIO)
        obs, _ = env.reset(seed=5)
        rng = np.random.default_rng(1)
        out = [obs]
        for step in range(25):
            obs, *_ = env.step(rng.uniform(-1.0, 1.0, (2, 60, 2)))
            out.append(obs)
            if step == 10:  # one copy starts over: assign_copy on the stacked tables
                out.append(env.reset(seed=[9], copies=[1]).observations)
        return out

    dense = run()
    _force_sparse(monkeypatch, 18)
    for a, b in zip(run(), dense):
        np.testing.assert_array_equal(a, b)


def _one_link_state(capacity: int) -> tuple[SensorConfig, sensors.SensorState]:
    cfg = SensorConfig(n_neighbours=1, n_sensed_extra=0, rssi_fading_db=0.0)
    return cfg, sensors.init_sensor_state(cfg, 6, np.random.default_rng(0), link_capacity=capacity)


def _list(state: sensors.SensorState, cfg: SensorConfig, partner: int, step: int) -> np.ndarray:
    """Robot 0 lists ``partner`` (the others list nobody) and hears it: one Kalman update."""
    positions = np.column_stack([np.arange(6) * 0.2, np.zeros(6)])
    neighbours = np.full((6, 1), -1)
    neighbours[0, 0] = partner
    links = sensors.sight_links(state, positions, positions, neighbours, cfg.comm_range_m)
    observed = links.valid.copy()
    observed[:, -1] = False
    sensors.filtered_rssi(cfg, state, links, observed, np.zeros(links.valid.shape), step)
    return links.columns[0, 0]


def test_a_new_partner_takes_the_least_recently_listed_slot_and_starts_fresh():
    cfg, state = _one_link_state(capacity=2)
    assert state.sparse and state.link_capacity == 2
    slot_1 = _list(state, cfg, 1, 0)
    slot_2 = _list(state, cfg, 2, 1)
    assert slot_1 != slot_2  # a free slot before any eviction
    estimate_2 = state.rssi_estimate_dbm[0, slot_2]
    assert _list(state, cfg, 2, 2) == slot_2  # a partner that holds a slot keeps it, and its filter
    assert state.rssi_variance_db2[0, slot_2] < cfg.kalman_meas_var_db2  # two updates: P below R
    assert _list(state, cfg, 3, 3) == slot_1  # robot 1 was listed longest ago: evicted
    assert state.link_partner[0].tolist().count(1) == 0
    assert state.rssi_variance_db2[0, slot_1] == cfg.kalman_meas_var_db2  # restarted: P = R
    assert state.rssi_estimate_dbm[0, slot_2] != 0.0 and estimate_2 != 0.0
    # robot 1 comes back: it evicts robot 2 (listed at step 2, before robot 3) and restarts too
    assert _list(state, cfg, 1, 4) == slot_2
    assert state.rssi_variance_db2[0, slot_2] == cfg.kalman_meas_var_db2
    assert state.pair_variance_db2[0, 2] == np.inf  # the dense view: robot 2 holds no slot now
    np.testing.assert_array_equal(state.link_partner[1:], -1)  # the other robots listed nobody


def test_too_few_slots_for_the_listed_links_is_an_error():
    cfg = SensorConfig()
    with pytest.raises(ValueError, match="link_capacity = 4 must be >= n_neighbours"):
        sensors.init_sensor_state(cfg, 10, np.random.default_rng(0), link_capacity=4)


def test_pair_shadowing_is_a_symmetric_reproducible_standard_normal():
    key = np.array([0x1234_5678_9ABC_DEF0, 0x0FED_CBA9_8765_4321], dtype=np.uint64)
    rng = np.random.default_rng(7)
    a, b = rng.integers(0, 10**6, size=(2, 200_000))
    draw = sensors.pair_shadowing_normal(key, a, b)
    np.testing.assert_array_equal(draw, sensors.pair_shadowing_normal(key, b, a))  # symmetric
    np.testing.assert_array_equal(draw, sensors.pair_shadowing_normal(key.copy(), a.copy(), b.copy()))
    # 200,000 draws: the standard error of the mean is 0.0022, of the std 0.0016
    assert abs(draw.mean()) < 0.01
    assert draw.std() == pytest.approx(1.0, abs=0.008)
    assert stats.kstest(draw, "norm").pvalue > 1e-3
    other_key = sensors.pair_shadowing_normal(key ^ np.uint64(1), a, b)
    assert abs(np.corrcoef(draw, other_key)[0, 1]) < 0.01  # another episode, another draw
    neighbour_pairs = sensors.pair_shadowing_normal(key, a, a + 1)
    assert abs(np.corrcoef(neighbour_pairs[:-1], neighbour_pairs[1:])[0, 1]) < 0.01


def test_large_swarms_get_sparse_tables_whose_memory_grows_as_n_k():
    cfg = SensorConfig()
    small = sensors.init_sensor_state(cfg, sensors.DENSE_LINK_MAX_ROBOTS, np.random.default_rng(0))
    assert not small.sparse  # the default stays dense up to 4,096 robots
    per_robot = []
    for n in (sensors.DENSE_LINK_MAX_ROBOTS + 1, 20_000):
        state = sensors.init_sensor_state(cfg, n, np.random.default_rng(0))
        assert state.sparse and state.drawn_pair_shadowing_db is None
        arrays = [getattr(state, name) for name in sensors._STATE_ARRAYS if getattr(state, name) is not None]
        per_robot.append((sum(a.nbytes for a in arrays) - state.shadowing_key.nbytes - 3 * 8 * 8 * 2) / n)
    slots = sensors.default_link_capacity(cfg) + 2
    # six 8-byte tables of C + 2 columns, the partner (4-byte) and listing tables of C, the clock
    expected = 8 * (6 * slots + 1) + 12 * (slots - 2)
    assert per_robot == [pytest.approx(expected, abs=1.0)] * 2


def test_robot_beacon_pairs_from_the_tree_equal_the_dense_table():
    rng = np.random.default_rng(3)
    positions = rng.uniform(0, 30, size=(2, 600, 2))
    beacons = rng.uniform(0, 30, size=(2, 200, 2))
    beacons[0, 0] = positions[0, 0] + [2.0, 0.0]  # exactly at the reach
    pairs = radio.robot_beacon_pairs(positions, beacons, 2.0)  # 120,000 distances: the tree
    dist = np.linalg.norm(positions[:, :, None, :] - beacons[:, None, :, :], axis=3)
    copy, robot, beacon = np.nonzero(dist <= 2.0)
    expected = np.stack([copy * 600 + robot, copy * 200 + beacon], axis=1)
    assert sorted(map(tuple, pairs.tolist())) == sorted(map(tuple, expected.tolist()))
    assert (0, 0) in set(map(tuple, pairs.tolist()))
    small = radio.robot_beacon_pairs(positions[:, :50], beacons[:, :4], 2.0)  # the dense way
    copy, robot, beacon = np.nonzero(dist[:, :50, :4] <= 2.0)
    assert sorted(map(tuple, small.tolist())) == sorted(zip((copy * 50 + robot).tolist(), (copy * 4 + beacon).tolist()))
    # with the proximity query's trees of the robots (balanced, unlike the radio's own): the same pairs
    from swarm_env import proximity

    prox = proximity.query(positions, 6, 2.0, 0.17, interference_radius_m=2.0)
    assert len(prox.trees) == 2 and all(np.array_equal(t.data, p) for t, p in zip(prox.trees, positions))
    reused = radio.robot_beacon_pairs(positions, beacons, 2.0, prox.trees)
    assert sorted(map(tuple, reused.tolist())) == sorted(map(tuple, expected.tolist()))
    moved = beacons.copy()
    moved[1, 5] += 0.5  # a new layout of copy 1's beacons: a new beacon tree, not the cached one
    dist = np.linalg.norm(positions[:, :, None, :] - moved[:, None, :, :], axis=3)
    copy, robot, beacon = np.nonzero(dist <= 2.0)
    again = radio.robot_beacon_pairs(positions, moved, 2.0, prox.trees)
    assert sorted(map(tuple, again.tolist())) != sorted(map(tuple, reused.tolist()))  # the move mattered
    assert sorted(map(tuple, again.tolist())) == sorted(zip((copy * 600 + robot).tolist(), (copy * 200 + beacon).tolist()))


def test_blocked_assignment_is_a_permutation_and_exact_within_one_block():
    rng = np.random.default_rng(4)
    points, targets = rng.uniform(0, 10, size=(2, 300, 2))
    cost = np.linalg.norm(points[:, None] - targets[None], axis=2)
    _, exact = linear_sum_assignment(cost)
    np.testing.assert_array_equal(assignment.blocked_assignment(points, targets, block=300), exact)
    # lopsided layouts: all points in one corner, all targets in the other; still one each
    far = assignment.blocked_assignment(points * 0.1, targets * 0.1 + 50.0, block=16)
    np.testing.assert_array_equal(np.sort(far), np.arange(300))


def test_blocked_assignment_finds_each_robot_its_own_nearby_slot():
    # slots on a 0.3 m grid, robots within 0.05 m of a shuffled copy of them: the optimal
    # assignment gives every robot the slot it sits next to, and so does every block
    rng = np.random.default_rng(5)
    grid = np.stack(np.meshgrid(np.arange(100), np.arange(50)), axis=2).reshape(-1, 2) * 0.3
    order = rng.permutation(len(grid))
    robots = grid[order] + rng.uniform(-0.05, 0.05, size=grid.shape)
    np.testing.assert_array_equal(assignment.blocked_assignment(robots, grid), order)
    expected = np.linalg.norm(robots - grid[order], axis=1).mean()
    assert metrics.deviation_optimal(robots, grid) == pytest.approx(expected, rel=1e-12)  # 5,000 > 4,096


def test_ten_thousand_robots_build_and_step_with_the_radio():
    env = swarm_env.parallel_env("four_nodes_10", n_robots=10_000, **RADIO)
    env.reset(seed=0)
    state = env._engine._sensor_state
    assert state.sparse and state.link_capacity == 18
    obs, *_ = env.step({a: np.zeros(2, np.float32) for a in env.agents})
    batch = np.stack([obs[a] for a in env.agents])
    assert batch.shape[0] == 10_000 and np.isfinite(batch).all()
    readings = env.readings
    beacon_dist = np.linalg.norm(env.positions_m - env.ghost_m[env.node_of_robot], axis=1)
    assert (beacon_dist[readings.beacon_valid] <= env.config.sensors.comm_range_m).all()
    assert (readings.packets_offered > 0).mean() > 0.9
    # every robot in a neighbour table holds a slot in its receiver's link table
    table = env.sensed_neighbours
    receiver, column = np.nonzero(table >= 0)
    assert receiver.size > 10_000
    held = (state.link_partner[receiver] == table[receiver, column][:, None]).any(axis=1)
    assert held.all()


def test_too_many_robots_is_a_clear_error():
    with pytest.raises(ValueError, match=rf"n_robots = {MAX_ROBOTS + 1} is invalid: must be an integer in 1\.\.{MAX_ROBOTS:,}"):
        swarm_env.parallel_env("four_nodes_10", n_robots=MAX_ROBOTS + 1)


def test_hashed_shadowing_tables_are_symmetric_and_reproducible(monkeypatch):
    # Above DENSE_LINK_MAX_ROBOTS the pair shadowing comes from the counter-based draw: lower the
    # bound so that 50 robots take that path.
    monkeypatch.setattr(sensors, "DENSE_LINK_MAX_ROBOTS", 0)
    first = _observation_stream(50, 20, 11, **RADIO)
    np.testing.assert_array_equal(_observation_stream(50, 20, 11, **RADIO), first)  # same seed, same episode
    assert np.isfinite(first).all()
    state = sensors.init_sensor_state(SensorConfig(), 50, np.random.default_rng(2))
    assert state.sparse and state.drawn_pair_shadowing_db is None
    pair = state.pair_shadowing_db
    np.testing.assert_array_equal(pair, pair.T)
    np.testing.assert_array_equal(np.diag(pair), 0.0)  # no link to oneself, as in the dense draw
    assert np.std(pair[np.triu_indices(50, 1)]) == pytest.approx(SensorConfig().rssi_shadowing_db, rel=0.1)
    # a slot takes its pair's value
    positions = np.column_stack([np.arange(50) * 0.1, np.zeros(50)])
    neighbours = np.stack([(np.arange(50) + 1) % 50, (np.arange(50) + 7) % 50], axis=1)
    links = sensors.sight_links(state, positions, positions, neighbours, 10.0)
    rows = np.arange(50)[:, None]
    np.testing.assert_array_equal(state.shadowing_db[rows, links.columns[:, :2]], pair[rows, neighbours])
