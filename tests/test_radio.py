"""The radio stage: the ideal channel is today's engine, ALOHA and TDMA deliver what their
formulas say, lost packets make the filters predict and old neighbours expire."""

from __future__ import annotations

import dataclasses
import hashlib
import math

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import swarm_env
from baselines import make_controller
from swarm_env import radio, sensors
from swarm_env.config import RadioConfig, SensorConfig


def _stream_hash(scenario: str, steps: int, seed: int, **overrides) -> str:
    env = swarm_env.parallel_env(scenario, **overrides)
    ctrl = make_controller("potential-field", env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    ctrl.reset(len(env.agents), seed=seed)
    digest = hashlib.sha256()
    for _ in range(steps):
        batch = np.stack([obs[a] for a in env.agents])
        digest.update(batch.tobytes())
        obs, rewards, *_ = env.step(dict(zip(env.agents, ctrl.act(batch))))
        digest.update(np.array([rewards[a] for a in env.possible_agents]).tobytes())
    return digest.hexdigest()[:16]


def test_the_ideal_channel_is_the_engine_before_the_radio_stage():
    # Hash of an observation and reward stream recorded with the commit before the radio stage
    # (0bbad60), with exact sensors: that engine had pymunk's one-substep lag, which
    # physics.substep_lag = True reproduces.  (Its noisy streams moved on purpose since: the
    # fusion gate and the sensed-order neighbour table, issue 16.)
    lag = {"physics": {"substep_lag": True}}
    assert _stream_hash("four_nodes_10", 60, 10008, noise=False, **lag) == "621a4a47db489686"


def test_golden_streams_of_the_default_engine():
    # The default engine's streams, recorded at the deliberate default changes of issue 16 (the
    # history fusion gate, the neighbour table in sensed order, the substep lag fixed, and the
    # potential-field controller's slot-velocity feed-forward): the
    # default channel with and without noise, and a dense simultaneous swarm.
    assert _stream_hash("four_nodes_10", 120, 10007) == "838add6b9cbbc166"
    assert _stream_hash("four_nodes_10", 60, 10008, noise=False) == "db53537a9dbe1c54"
    assert _stream_hash("dense_20", 40, 10009, activation="simultaneous") == "86d2a3bc7bbfc8c9"


# -- the channel on synthetic layouts ------------------------------------------------------


def _clique(copies: int, n: int, n_beacons: int = 1, spacing_m: float = 0.15):
    """``copies`` copies of n <= 13 robots on a line (all within 2 m of each other), each listing all
    the others, one beacon per copy at the line's start."""
    rows = copies * n
    local = np.arange(n)
    others = np.stack([np.delete(local, i) for i in range(n)])  # (n, n - 1)
    neighbour_idx = (np.arange(copies)[:, None, None] * n + others[None]).reshape(rows, n - 1)
    x = np.tile(local * spacing_m, copies)
    nbr_x = x[neighbour_idx]
    dist = np.concatenate([np.abs(nbr_x - x[:, None]), (x + 0.1)[:, None]], axis=1)
    pairs = np.array([(c * n + i, c * n + j) for c in range(copies) for i in range(n) for j in range(i + 1, n)])
    beacon_dist = np.repeat((x + 0.1)[:, None], n_beacons, axis=1)
    return neighbour_idx, dist, pairs, beacon_dist


def _pairs_within(robot_beacon_dist_m: np.ndarray, reach_m: float, n: int) -> np.ndarray:
    """(Q, 2) (robot row, beacon index) pairs within ``reach_m`` of a (M N, B) distance table
    (copies of n robots, B beacons each)."""
    robot, beacon = np.nonzero(robot_beacon_dist_m <= reach_m)
    return np.stack([robot, beacon + robot // n * robot_beacon_dist_m.shape[1]], axis=1)


def _run_channel(cfg: RadioConfig, copies: int, n: int, robot_active: np.ndarray, beacon_active: np.ndarray, seed=0):
    neighbour_idx, dist, pairs, beacon_dist = _clique(copies, n, beacon_active.size // copies)
    rngs = [np.random.default_rng([seed, c]) for c in range(copies)]
    noise = radio.draw_radio_noise(rngs, n, beacon_active.size // copies, n)
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=robot_active, beacon_active=beacon_active, silent=None,
                        n_copies=copies)
    step = radio.deliver(
        cfg, tx, noise, link_valid=np.ones_like(dist, dtype=bool), link_dist_m=dist,
        link_rssi_dbm=np.full(dist.shape, -40.0), neighbour_idx=neighbour_idx,
        own_beacon=np.repeat(np.arange(copies) * (beacon_active.size // copies), n), robot_pairs=pairs,
        robot_beacon_pairs=_pairs_within(beacon_dist, cfg.radio_interference_range_m, n),
    )
    return tx, step


@pytest.mark.parametrize("slots, contenders", [(10, 4), (5, 6), (3, 3), (20, 10)])
def test_aloha_delivery_ratio_is_one_minus_one_over_s_to_the_k_minus_one(slots, contenders):
    # Every robot sends every step, all within interference range, beacons on their own
    # channel, a strong link budget: a packet survives iff none of the k - 1 other robots
    # (the receiver included, half duplex) picked its slot.
    cfg = RadioConfig(radio_mac="aloha", radio_slots_per_step=slots, radio_beacons_share_channel=False,
                      radio_sensitivity_dbm=-90.0, radio_sensitivity_width_db=0.5)
    copies = 3000
    active = np.ones(copies * contenders, dtype=bool)
    _, step = _run_channel(cfg, copies, contenders, active, np.ones(copies, dtype=bool))
    robot_links = step.heard[:, :-1]
    measured = robot_links.mean()
    expected = radio.aloha_delivery_ratio(slots, contenders)
    # the links of one copy are dependent; 3000 independent copies bound the error well below this
    assert measured == pytest.approx(expected, abs=0.015)
    assert step.heard[:, -1].all()  # the beacon's own channel never collides


def test_tdma_gives_the_active_node_zero_collisions():
    # 10 robots in mutual range; node 0 (robots 0-2) and its beacon active; S = 5 slots: the
    # four active packets own slots 0-3, the seven inactive ones fight for slot 4.
    cfg = RadioConfig(radio_mac="tdma", radio_slots_per_step=5, radio_sensitivity_dbm=-90.0,
                      radio_sensitivity_width_db=0.5)
    copies, n = 500, 10
    robot_active = np.tile(np.arange(n) < 3, copies)
    beacon_active = np.ones(copies, dtype=bool)  # one beacon per copy here, node 0's
    tx, step = _run_channel(cfg, copies, n, robot_active, beacon_active)
    neighbour_idx, *_ = _clique(copies, n)
    from_active = robot_active[neighbour_idx]
    assert step.heard[:, :-1][from_active].all()
    assert step.heard[:, -1].all()  # the active node's beacon too
    slots = tx.robot_slot.reshape(copies, n)
    assert sorted(set(slots[:, :3].ravel().tolist())) == [1, 2, 3]  # the beacon took slot 0
    assert (slots[:, 3:] == 4).all()
    # seven inactive robots in one slot: every inactive packet collides
    assert not step.heard[:, :-1][~from_active].any()


def test_an_over_full_tdma_frame_spans_several_steps_without_collisions():
    # every node active: 10 robots and 1 beacon, 6 slots; step k rotates the order by k: six
    # packets go out, in distinct slots, the other five wait, and over 11 steps every packet
    # goes out exactly 6 times (a fixed order would starve the same five at every step)
    cfg = RadioConfig(radio_mac="tdma", radio_slots_per_step=6)
    n = 10
    noise = radio.draw_radio_noise([np.random.default_rng(0)], n, 1, 1)
    sent = np.zeros(11, dtype=int)
    for step in range(11):
        tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=np.ones(n, bool), beacon_active=np.ones(1, bool),
                            silent=None, n_copies=1, step=np.array([step]))
        going = np.concatenate([tx.beacon_tx, tx.robot_tx])
        slots = np.concatenate([tx.beacon_slot, tx.robot_slot])[going]
        assert going.sum() == 6 and sorted(slots.tolist()) == list(range(6))
        assert tx.robot_slot.max() < 6 and tx.beacon_slot.max() < 6  # waiting packets too: valid indices
        np.testing.assert_array_equal(going, (np.arange(11) + step) % 11 < 6)
        sent += going
    np.testing.assert_array_equal(sent, 6)


def test_tdma_inactive_packets_wait_when_the_active_ones_fill_the_frame():
    cfg = RadioConfig(radio_mac="tdma", radio_slots_per_step=4)
    active = np.arange(8) < 4  # four active robots and the active beacon: 5 packets, 4 slots
    noise = radio.draw_radio_noise([np.random.default_rng(1)], 8, 1, 1)
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=active, beacon_active=np.ones(1, bool), silent=None,
                        n_copies=1)
    assert not tx.robot_tx[~active].any()
    assert tx.robot_tx[active].sum() + tx.beacon_tx.sum() == 4


@pytest.mark.parametrize("n_active, inactive_wait", [(3, True), (2, False)])
def test_a_tdma_frame_exactly_full_leaves_no_slot_to_the_inactive_nodes(n_active, inactive_wait):
    # 4 slots: three active robots and the beacon fill the frame exactly (nobody active waits,
    # every inactive packet does); with two active robots one slot is left to the inactive ones
    cfg = RadioConfig(radio_mac="tdma", radio_slots_per_step=4)
    active = np.arange(8) < n_active
    noise = radio.draw_radio_noise([np.random.default_rng(2)], 8, 1, 1)
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=active, beacon_active=np.ones(1, bool), silent=None,
                        n_copies=1, step=np.array([3]))
    assert tx.robot_tx[active].all() and tx.beacon_tx.all()
    assert sorted(np.concatenate([tx.beacon_slot, tx.robot_slot[active]]).tolist()) == list(range(n_active + 1))
    assert tx.robot_tx[~active].any() != inactive_wait
    if not inactive_wait:
        assert (tx.robot_slot[~active] == 3).all()  # the one slot left


def test_weak_links_fail_through_the_soft_threshold():
    cfg = RadioConfig(radio_mac="aloha", radio_slots_per_step=1, radio_beacons_share_channel=False,
                      radio_sensitivity_dbm=-70.0, radio_sensitivity_width_db=2.0)
    rows = 20000
    rngs = [np.random.default_rng(5)]
    noise = radio.draw_radio_noise(rngs, rows, 1, 2)
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=np.ones(rows, bool), beacon_active=np.ones(1, bool),
                        silent=None, n_copies=1)
    rssi = np.full((rows, 2), -72.0)  # 1 dB... 2 dB below the sensitivity
    step = radio.deliver(
        cfg, tx, noise, link_valid=np.ones((rows, 2), bool), link_dist_m=np.ones((rows, 2)), link_rssi_dbm=rssi,
        neighbour_idx=np.full((rows, 1), -1), own_beacon=np.zeros(rows, dtype=np.intp),
        robot_pairs=np.zeros((0, 2), dtype=np.intp), robot_beacon_pairs=_pairs_within(np.ones((rows, 1)), 2.0, rows),
    )
    # the beacon link (own channel, no contention): P(ok) = 1 / (1 + e^(2 / 2))
    assert step.heard[:, 1].mean() == pytest.approx(1.0 / (1.0 + math.e), abs=0.01)


def test_transmit_rates_follow_activity_and_silence():
    cfg = RadioConfig(radio_mac="aloha", radio_active_tx_hz=10.0, radio_inactive_tx_hz=2.5, radio_beacon_tx_hz=5.0)
    rows = 40000
    noise = radio.draw_radio_noise([np.random.default_rng(1)], rows, 4, 1)
    active = np.arange(rows) % 2 == 0
    silent = np.arange(rows) % 4 == 0
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=active, beacon_active=np.ones(4, bool), silent=silent,
                        n_copies=1)
    assert not tx.robot_tx[silent].any()
    assert tx.robot_tx[active & ~silent].all()  # 10 Hz x 0.1 s: every step
    assert tx.robot_tx[~active].mean() == pytest.approx(0.25, abs=0.01)


# -- what the sensors make of it ----------------------------------------------------------


def test_unheard_links_predict_only_their_variance_grows_by_q_per_step():
    cfg = SensorConfig()
    state = sensors.init_sensor_state(cfg, 2, np.random.default_rng(0))
    positions = np.array([[0.0, 0.0], [0.5, 0.0]])
    links = sensors.sight_links(state, positions, positions + [0.3, 0.0], np.array([[1], [0]]), cfg.comm_range_m)
    fading = np.zeros((2, 2))
    all_links = np.ones((2, 2), dtype=bool)
    sensors.filtered_rssi(cfg, state, links, all_links, fading, 0)  # heard once: P = R
    estimate_after_packet = state.rssi_estimate_dbm.copy()
    scale = (math.log(10) / (10 * cfg.rssi_path_loss_exp)) ** 2
    for step in (1, 2, 5):
        rssi_range, rssi_var = sensors.filtered_rssi(cfg, state, links, ~all_links, fading, step, all_links)
        expected_p = cfg.kalman_meas_var_db2 + cfg.kalman_process_var_db2 * step
        np.testing.assert_allclose(rssi_var, rssi_range**2 * scale * (cfg.rssi_shadowing_db**2 + expected_p))
        np.testing.assert_array_equal(state.rssi_estimate_dbm[:, :3], estimate_after_packet[:, :3])  # no update


def _sense_with_radio(state, cfg, radio_cfg, step, positions, beacons):
    n = positions.shape[0]
    neighbour_idx = np.stack([np.delete(np.arange(n), i) for i in range(n)])
    pairs = np.array([(i, j) for i in range(n) for j in range(i + 1, n)])
    inputs = radio.RadioInputs(
        config=radio_cfg, rngs=[np.random.default_rng(step)], dt_s=0.1, robot_active=np.ones(n, bool),
        beacon_active=np.ones(1, bool), own_beacon=np.zeros(n, dtype=np.intp), silent=None, step=np.array([step]),
        robot_pairs=pairs,
        robot_beacon_pairs=_pairs_within(
            np.linalg.norm(positions - beacons[0], axis=1)[:, None], radio_cfg.radio_interference_range_m, n
        ),
    )
    return sensors.sense(
        cfg, state, np.random.default_rng(100 + step), positions_m=positions, headings_rad=np.zeros(n),
        beacon_m=np.repeat(beacons, n, axis=0), neighbour_idx=neighbour_idx, occluder_idx=np.full((n, 0), -1),
        robot_radius_m=0.055, geometry=sensors.occlusion_geometry(swarm_env.make_config("one_node_4").arena),
        step=step, dt_s=0.1, radio=inputs,
    )


@pytest.mark.parametrize("noise", [True, False])
def test_neighbours_unheard_for_the_expiry_leave_the_table_and_ages_count_up(noise):
    # One step with every packet delivered (50 slots for 3 robots and a beacon... all heard with
    # this seed), then silence (0 Hz): the ages grow by dt per step while the links stay in the
    # table, and the links leave it once unheard for longer than radio_expire_s.
    cfg = SensorConfig(noise=noise, ir_occlusion=False)
    positions = np.array([[1.0, 1.0], [1.4, 1.0], [1.0, 1.5]])
    beacons = np.array([[1.2, 1.2]])
    state = sensors.init_sensor_state(cfg, 3, np.random.default_rng(0))
    loud = RadioConfig(radio_mac="aloha", radio_slots_per_step=1000, radio_sensitivity_dbm=-90.0,
                       radio_sensitivity_width_db=0.5, radio_expire_s=0.35)
    silent = dataclasses.replace(loud, radio_active_tx_hz=0.0, radio_beacon_tx_hz=0.0)
    first = _sense_with_radio(state, cfg, loud, 0, positions, beacons)
    assert first.nbr_valid.all() and first.beacon_valid.all()
    assert (first.nbr_age_s == 0).all() and (first.packets_received == 3).all()
    for step, age in ((1, 0.1), (2, 0.2), (3, 0.3)):
        later = _sense_with_radio(state, cfg, silent, step, positions, beacons)
        assert later.nbr_valid.all() and later.beacon_valid.all()
        np.testing.assert_allclose(later.nbr_age_s, age)
        np.testing.assert_allclose(later.beacon_age_s, age)
        assert (later.packets_received == 0).all() and (later.packets_offered == 0).all()
        assert (later.nbr_range_m > 0).all()  # still ranged: stale RSSI fused with fresh IR
    gone = _sense_with_radio(state, cfg, silent, 4, positions, beacons)
    assert not gone.nbr_valid.any() and not gone.beacon_valid.any()
    assert (gone.nbr_range_m == 0).all() and (gone.nbr_age_s == 0).all()


def test_packet_infos_and_team_ratios_are_consistent():
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, radio_mac="aloha", radio_slots_per_step=5)
    venv.reset(seed=4)
    for _ in range(5):
        info = venv.step(np.zeros((2, 10, 2))).info
    received, sent = info["packets_received"], info["packets_sent"]
    assert set(np.unique(sent).tolist()) <= {0, 1}
    assert (received >= 0).all() and (received <= venv.config.sensors.n_neighbours + 1).all()
    ratio = info["team_packet_delivery_ratio"]
    assert ((ratio > 0) & (ratio < 1)).all()  # 14 transmitters in 5 slots: some lost, some heard
    assert (info["team_age_of_information_s"] > 0).all()
    summary = venv.episode_summaries()[0]
    assert 0 < summary.packet_delivery_ratio < 1 and summary.age_of_information_s > 0


@pytest.mark.parametrize("mac", ["aloha", "tdma"])
def test_vector_copies_are_single_envs_on_radio_channels(mac):
    overrides = {"radio_mac": mac, "radio_slots_per_step": 6, "max_cycles": 40}
    venv = swarm_env.vector_env("four_nodes_10", n_envs=3, **overrides)
    seeds = [21, 22, 23]
    venv.reset(seed=seeds)
    singles = [swarm_env.parallel_env("four_nodes_10", **overrides) for _ in seeds]
    for env, seed in zip(singles, seeds):
        env.reset(seed=seed)
    rng = np.random.default_rng(0)
    for _ in range(40):
        actions = rng.uniform(-1, 1, (3, 10, 2))
        out = venv.step(actions)
        for copy, env in enumerate(singles):
            obs, rewards, *_ = env.step({a: actions[copy, i] for i, a in enumerate(env.agents)})
            np.testing.assert_array_equal(np.stack([obs[a] for a in env.possible_agents]), out.observations[copy])


@pytest.mark.parametrize("overrides", [
    {"radio_mac": "aloha", "radio_slots_per_step": 5},
    {"radio_mac": "tdma", "inactive_mode": "hold", "activation": "adaptive"},
])
def test_pettingzoo_api_on_radio_channels(overrides):
    env = swarm_env.parallel_env("four_nodes_10", max_cycles=30, **overrides)
    parallel_api_test(env, num_cycles=30)
    obs, _ = env.reset(seed=1)
    layout = env.obs_layout
    assert "nbr_age_s" in layout.names and "beacon_age_s" in layout.names
    assert env.observation_space("robot_0").contains(obs["robot_0"])


@pytest.mark.parametrize("field, value, words", [
    ("radio_mac", "csma", "allowed values"),
    ("radio_slots_per_step", 0, "integer >= 1"),
    ("radio_interference_range_m", -1.0, "positive"),
    ("radio_active_tx_hz", -2.0, ">= 0"),
    ("radio_expire_s", 0.0, "positive"),
    ("radio_beacons_share_channel", "yes", "bool"),
    ("radio_sensitivity_dbm", float("nan"), "finite"),
])
def test_bad_radio_values_name_the_field(field, value, words):
    with pytest.raises(ValueError, match=field) as error:
        swarm_env.make_config("four_nodes_10", **{field: value})
    assert words in str(error.value)


def test_ir_crosstalk_hears_the_emitters_of_the_active_nodes(monkeypatch):
    # the env tells the sensors whose IR emitters are on: the robots of the active node
    seen = []
    count = sensors.crosstalk_emitters

    def spy(links, true_gap_m, ir_emitting, ir_max_range_m):
        seen.append(ir_emitting.copy())
        return count(links, true_gap_m, ir_emitting, ir_max_range_m)

    monkeypatch.setattr(sensors, "crosstalk_emitters", spy)
    env = swarm_env.vector_env("four_nodes_10", n_envs=2, ir_crosstalk_per_emitter=0.05)
    env.reset(seed=10020)
    turns = set()
    for _ in range(200):  # 20 s: every node gets its turn
        env.step(np.zeros((2, env.n_robots, 2), np.float32))
        active = np.take_along_axis(env.active_nodes, env.node_of_robot, axis=1).reshape(-1)  # after the step
        np.testing.assert_array_equal(seen[-1], active)
        turns.add(int(np.flatnonzero(env.active_nodes[0])[0]))
    assert turns == {0, 1, 2, 3}


def test_a_simultaneous_swarm_meets_more_ir_crosstalk():
    read_fraction = {}
    for schedule in ("alternating", "simultaneous"):
        env = swarm_env.vector_env("four_nodes_10", n_envs=2, ir_crosstalk_per_emitter=0.2, activation=schedule)
        env.reset(seed=10020)
        fractions = []
        for _ in range(50):
            env.step(np.zeros((2, env.n_robots, 2), np.float32))
            fractions.append(env.readings.nbr_ir_read[env.readings.nbr_valid > 0].mean())
        read_fraction[schedule] = np.mean(fractions)
    assert read_fraction["simultaneous"] < read_fraction["alternating"] - 0.1, read_fraction


def test_a_block_of_copies_gets_the_same_pairs_from_the_starts_as_from_masks():
    # Pairs listed copy by copy (unordered within a copy, as the trees give them): a block's
    # slices by pair_starts are its masked pairs, entry for entry; copies 1 and 4 have none.
    rng = np.random.default_rng(2)
    copies, n, n_beacons = 6, 30, 4
    robot_pairs, beacon_pairs = [], []
    for copy in range(copies):
        count = 0 if copy in (1, 4) else int(rng.integers(5, 40))
        i = rng.integers(0, n - 1, count)
        robot_pairs.append(np.stack([i, rng.integers(i + 1, n)], axis=1) + copy * n)
        beacon_pairs.append(np.stack([rng.integers(0, n, count) + copy * n, rng.integers(0, n_beacons, count)
                                      + copy * n_beacons], axis=1))
    robot_pairs, beacon_pairs = np.concatenate(robot_pairs), np.concatenate(beacon_pairs)
    first_rows = np.arange(copies + 1) * n
    inputs = radio.RadioInputs(
        config=RadioConfig(radio_mac="aloha"), rngs=[np.random.default_rng(c) for c in range(copies)], dt_s=0.1,
        robot_active=np.ones(copies * n, bool), beacon_active=np.ones(copies * n_beacons, bool),
        own_beacon=np.repeat(np.arange(copies) * n_beacons, n), silent=None, step=np.zeros(copies, np.int64),
        robot_pairs=robot_pairs, robot_beacon_pairs=beacon_pairs,
    )
    sliced = inputs._replace(pair_starts=(np.searchsorted(robot_pairs[:, 0], first_rows),
                                          np.searchsorted(beacon_pairs[:, 0], first_rows)))
    for first, stop in ((0, 6), (0, 2), (1, 2), (2, 5), (4, 6), (5, 6)):
        masked, block = inputs.copies(first, stop, n), sliced.copies(first, stop, n)
        assert np.array_equal(block.robot_pairs, masked.robot_pairs)
        assert np.array_equal(block.robot_beacon_pairs, masked.robot_beacon_pairs)
        assert block.robot_pairs.size == 0 or block.robot_pairs.min() >= 0 and block.robot_pairs.max() < (stop - first) * n
        # a block of the block: its starts were carried along
        if stop - first > 1:
            inner, inner_masked = block.copies(1, stop - first, n), masked.copies(1, stop - first, n)
            assert np.array_equal(inner.robot_pairs, inner_masked.robot_pairs)
            assert np.array_equal(inner.robot_beacon_pairs, inner_masked.robot_beacon_pairs)


def _deliver_by_definition(cfg, tx, noise, *, dist_rr, dist_rb, neighbour_idx, own_beacon, link_dist, link_rssi,
                           link_valid):
    """The module docstring's loss rules link by link over dense (receiver, transmitter) tables:
    collision with another transmitter in range, half duplex, the link budget."""
    rows, k = neighbour_idx.shape
    reach = cfg.radio_interference_range_m
    shares = cfg.radio_beacons_share_channel
    sent = np.concatenate([tx.robot_tx, tx.beacon_tx])
    slot_of = np.concatenate([tx.robot_slot, tx.beacon_slot])
    near = np.concatenate([dist_rr <= reach, (dist_rb <= reach) & shares], axis=1)  # (rows, rows + B)
    np.fill_diagonal(near[:, :rows], False)
    sender = np.concatenate([neighbour_idx, own_beacon[:, None] + rows], axis=1)
    heard = np.zeros(sender.shape, bool)
    for column in range(k + 1):  # a reference: a loop over the K + 1 link columns is fine here
        s = sender[:, column]
        others = near & sent & (slot_of == slot_of[s][:, None])
        others[np.arange(rows), s] = False  # the sender is not its own collision
        collided = others.any(axis=1)
        half_duplex = tx.robot_tx & (tx.robot_slot == slot_of[s])
        if column == k and not shares:
            collided = half_duplex = np.zeros(rows, bool)
        budget = 1.0 / (1.0 + np.exp((cfg.radio_sensitivity_dbm - link_rssi[:, column]) / cfg.radio_sensitivity_width_db))
        heard[:, column] = link_valid[:, column] & sent[s] & ~collided & ~half_duplex & (noise.link[:, column] < budget)
    return heard


@pytest.mark.parametrize("mac", ["aloha", "tdma"])
@pytest.mark.parametrize("shares", [True, False])
@pytest.mark.parametrize("seed", range(6))
def test_delivery_equals_the_loss_rules_link_by_link(mac, shares, seed):
    # Random copies of robots and beacons in a 5 x 3 m area (some pairs beyond the 2 m
    # interference range), random listed links: the pair-counting delivery (and its pairs from
    # robot_beacon_pairs) must equal the rules applied one link at a time.
    rng = np.random.default_rng(seed)
    copies, n, n_beacons, k = 3, int(rng.integers(2, 12)), 4, 5
    cfg = RadioConfig(radio_mac=mac, radio_slots_per_step=int(rng.integers(2, 8)), radio_beacons_share_channel=shares,
                      radio_active_tx_hz=8.0, radio_inactive_tx_hz=6.0)
    rows = copies * n
    positions = rng.uniform((0, 0), (5, 3), (copies, n, 2))
    beacons = rng.uniform((0, 0), (5, 3), (copies, n_beacons, 2))
    flat = positions.reshape(rows, 2)
    copy_of = np.arange(rows) // n
    dist_rr = np.sqrt(((flat[:, None] - flat[None]) ** 2).sum(-1))
    dist_rr[copy_of[:, None] != copy_of[None]] = np.inf  # copies do not hear each other
    all_beacons = beacons.reshape(-1, 2)
    dist_rb = np.sqrt(((flat[:, None] - all_beacons[None]) ** 2).sum(-1))
    dist_rb[copy_of[:, None] != np.arange(copies * n_beacons)[None] // n_beacons] = np.inf
    upper = np.triu(dist_rr <= cfg.radio_interference_range_m, 1)
    robot_pairs = np.argwhere(upper)
    beacon_pairs = radio.robot_beacon_pairs(positions, beacons, cfg.radio_interference_range_m)
    assert np.array_equal(beacon_pairs, np.argwhere(dist_rb <= cfg.radio_interference_range_m))
    neighbour_idx = np.where(rng.random((rows, k)) < 0.8, copy_of[:, None] * n + rng.integers(0, n, (rows, k)), -1)
    neighbour_idx[neighbour_idx == np.arange(rows)[:, None]] = -1
    own_beacon = copy_of * n_beacons + rng.integers(0, n_beacons, rows)
    link_dist = np.concatenate([np.take_along_axis(dist_rr, np.maximum(neighbour_idx, 0), 1),
                                dist_rb[np.arange(rows), own_beacon][:, None]], axis=1)
    link_valid = np.concatenate([neighbour_idx >= 0, np.ones((rows, 1), bool)], axis=1)
    link_rssi = rng.uniform(-95, -60, link_dist.shape)
    noise = radio.draw_radio_noise([np.random.default_rng([seed, c]) for c in range(copies)], n, n_beacons, k + 1)
    tx = radio.transmit(cfg, noise, dt_s=0.1, robot_active=rng.random(rows) < 0.4,
                        beacon_active=rng.random(copies * n_beacons) < 0.4, silent=rng.random(rows) < 0.1,
                        n_copies=copies, step=rng.integers(0, 50, copies))
    step = radio.deliver(cfg, tx, noise, link_valid=link_valid, link_dist_m=link_dist, link_rssi_dbm=link_rssi,
                         neighbour_idx=neighbour_idx, own_beacon=own_beacon, robot_pairs=robot_pairs,
                         robot_beacon_pairs=beacon_pairs)
    expected = _deliver_by_definition(cfg, tx, noise, dist_rr=dist_rr, dist_rb=dist_rb, neighbour_idx=neighbour_idx,
                                      own_beacon=own_beacon, link_dist=link_dist, link_rssi=link_rssi,
                                      link_valid=link_valid)
    assert np.array_equal(step.heard, expected)
    assert 0 < expected.sum() < expected.size  # some links heard, some lost
