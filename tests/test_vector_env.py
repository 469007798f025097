"""The vector env: M copies stepped as one batch, each exactly the single env with its seed."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from helpers import line_config, pursuit_actions

import swarm_env
from swarm_env.actuation import hold_backing_off
from swarm_env.config import Obstacle
from swarm_env.sensors import Readings
from swarm_env.vector import SwarmVectorEnv, copy_seeds

TEAM_KEYS = ("team_deviation_m", "team_min_separation_m", "team_near_miss_events", "team_collisions")


def _run_side_by_side(config, seeds, steps, partial_resets=None):
    """Step a vector env and one SwarmEnv per copy with the same actions; count disagreements.

    ``partial_resets`` maps a step index to the copies reset just before it (both sides).
    """
    partial_resets = partial_resets or {}
    venv = SwarmVectorEnv(config, n_envs=len(seeds))
    envs = [swarm_env.SwarmEnv(config) for _ in seeds]
    vobs, _ = venv.reset(seed=list(seeds))
    single_obs = [env.reset(seed=s)[0] for env, s in zip(envs, seeds)]
    for k, env in enumerate(envs):
        assert vobs[k].tobytes() == np.stack([single_obs[k][a] for a in env.possible_agents]).tobytes()
    rng = np.random.default_rng(0)
    compared = 0
    for t in range(steps):
        restart = set(partial_resets.get(t, [])) | set(np.flatnonzero(venv.ended).tolist())
        if restart:
            venv.reset(copies=sorted(restart))
            for k in restart:
                envs[k].reset()
        actions = rng.uniform(-1.2, 1.2, (len(seeds), config.n_robots, 2))
        outcome = venv.step(actions)
        vobs, vrew, vterm, vtrunc, vinfo = outcome  # a VectorStep unpacks as Gymnasium's five-tuple
        assert outcome.observations is vobs and outcome.info is vinfo
        state = venv.state()
        for k, env in enumerate(envs):
            obs, rew, term, trunc, info = env.step(dict(zip(env.agents, actions[k])))
            agents = env.possible_agents
            # bytes, not values: -0.0 and 0.0 must agree too
            assert vobs[k].tobytes() == np.stack([obs[a] for a in agents]).tobytes(), (t, k)
            assert vrew[k].tobytes() == np.array([rew[a] for a in agents]).tobytes(), (t, k)
            assert (vterm[k], vtrunc[k]) == (term[agents[0]], trunc[agents[0]])
            for name in info[agents[0]]:
                if name.startswith("team_"):
                    assert vinfo[name][k] == info[agents[0]][name], (t, k, name)
                else:
                    assert vinfo[name][k].tolist() == [info[a][name] for a in agents], (t, k, name)
            assert state[k].tobytes() == env.state().tobytes()
            assert repr(venv.episode_summaries([k])[0]) == repr(env.episode_summary()), (t, k)
            compared += 1
    return compared


@pytest.mark.parametrize(
    "overrides",
    [
        {"max_cycles": 25},
        {"scenario": "moving_four_nodes_10", "max_cycles": 30, "team_mix": 0.5, "heading_bias_rms_rad": 0.26},
        {"scenario": "one_node_4", "dynamics": "dynamic", "low_level": "adaptive", "max_cycles": 20},
        {"scenario": "dense_20", "noise": False, "max_cycles": 20},
        {"max_cycles": 20, "arena": {"obstacles": (Obstacle(kind="circle", center_xy_m=(1.5, 1.5), radius_m=0.2),)}},
        {"n_robots": 60, "max_cycles": 10},
        # loose enough that copies terminate on success at different steps, with a bonus
        {"terminate_on_success": True, "convergence_tol_m": 0.9, "success_bonus": 5.0, "max_cycles": 40},
    ],
    ids=["kinematic", "moving-bias-teammix", "dynamic", "dense-noiseless", "obstacle", "k-d-tree", "success-ends"],
)
def test_each_copy_is_the_single_env_bit_for_bit(overrides):
    config = swarm_env.make_config(**overrides)
    # Episodes roll over at max_cycles, and copies are restarted mid-episode, so the copies run
    # out of step with each other (different times, activation phases and filter ages).
    assert _run_side_by_side(config, seeds=(3, 14, 15), steps=60, partial_resets={7: [1], 16: [0, 2]}) == 180


@pytest.mark.parametrize(
    "overrides",
    [
        {"max_cycles": 25},
        {"radio_mac": "aloha", "radio_slots_per_step": 5, "max_cycles": 25},
        {"radio_mac": "tdma", "inactive_mode": "hold", "activation": "adaptive", "radio_inactive_tx_hz": 2.5,
         "max_cycles": 25},
        {"radio_mac": "aloha", "noise": False, "battery_depletion": True, "battery_capacity_j": 1.0, "max_cycles": 25},
    ],
    ids=["ideal", "aloha", "tdma-adaptive", "noiseless-depletion"],
)
def test_copies_sensed_in_blocks_are_each_the_single_env_bit_for_bit(overrides, monkeypatch):
    """Many copies are sensed a block of copies at a time (sensors.SENSE_BLOCK_ROWS): blocks of
    two copies here, the last one alone, and out of step after partial resets."""
    config = swarm_env.make_config(**overrides)
    monkeypatch.setattr(swarm_env.sensors, "SENSE_BLOCK_ROWS", 2 * config.n_robots)
    assert _run_side_by_side(config, seeds=(3, 14, 15), steps=40, partial_resets={7: [1], 16: [0, 2]}) == 120


def test_an_int_seed_seeds_the_copies_with_copy_seeds():
    venv = swarm_env.vector_env(n_envs=3, max_cycles=10)
    obs, _ = venv.reset(seed=7)
    for k, copy_seed in enumerate(copy_seeds(7, 3)):
        single, _ = swarm_env.parallel_env(max_cycles=10).reset(seed=copy_seed)
        assert np.array_equal(obs[k], np.stack(list(single.values())))
    assert not np.array_equal(obs[0], obs[1])


def test_resetting_some_copies_leaves_the_others_untouched():
    twins = [swarm_env.vector_env(n_envs=3), swarm_env.vector_env(n_envs=3)]
    for venv in twins:
        venv.reset(seed=1)
    actions = np.random.default_rng(2).uniform(-1, 1, (20, 3, 10, 2))
    for t in range(20):
        if t == 5:
            twins[1].reset(copies=[1], seed=[99])
        results = [venv.step(actions[t]) for venv in twins]
    (obs_a, rew_a, *_), (obs_b, rew_b, *_) = results
    assert np.array_equal(obs_a[[0, 2]], obs_b[[0, 2]]) and np.array_equal(rew_a[[0, 2]], rew_b[[0, 2]])
    assert not np.array_equal(obs_a[1], obs_b[1])
    assert twins[1].step_count.tolist() == [20, 15, 20]


def test_observations_lie_in_the_space_and_shapes_follow_the_batch():
    venv = swarm_env.vector_env("one_node_4", n_envs=5, max_cycles=8)
    obs, _ = venv.reset(seed=0)
    assert obs.shape == (5, 4, venv.obs_layout.size) and obs.dtype == np.float32
    for _ in range(8):
        obs, rewards, terminated, truncated, info = venv.step(np.ones((5, 4, 2)))
        assert all(venv.robot_observation_space.contains(row) for row in obs.reshape(-1, obs.shape[-1]))
        assert venv.observation_space.contains(obs)
    assert rewards.shape == (5, 4) and terminated.shape == truncated.shape == (5,)
    assert truncated.all() and venv.ended.all()
    assert info["slot_distance_m"].shape == (5, 4) and info["team_deviation_m"].shape == (5,)
    assert venv.state().shape == (5, 2 * 4 + 2 * 4 + 2)


def test_pickle_round_trip_continues_identically():
    venv = swarm_env.vector_env(n_envs=2, max_cycles=40)
    venv.reset(seed=4)
    actions = np.random.default_rng(0).uniform(-1, 1, (10, 2, 10, 2))
    for t in range(5):
        venv.step(actions[t])
    clone = pickle.loads(pickle.dumps(venv))
    for t in range(5, 10):
        a, b = venv.step(actions[t]), clone.step(actions[t])
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


# -- bad input -----------------------------------------------------------------------------


@pytest.mark.parametrize("n_envs", [0, -1, 2.0, True])
def test_bad_n_envs_names_the_argument(n_envs):
    with pytest.raises(ValueError, match="n_envs"):
        swarm_env.vector_env(n_envs=n_envs)


def test_step_before_reset_asks_for_reset():
    with pytest.raises(RuntimeError, match="reset"):
        swarm_env.vector_env(n_envs=2).step(np.zeros((2, 10, 2)))


@pytest.mark.parametrize(
    ("actions", "pattern"),
    [
        (np.zeros((2, 10)), r"shape \(2, 10\); expected \(n_envs, n_robots, 2\) = \(2, 10, 2\)"),
        (np.zeros((3, 10, 2)), "expected"),
        ("left", "numeric array"),
    ],
)
def test_bad_action_shapes_raise(actions, pattern):
    venv = swarm_env.vector_env(n_envs=2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=pattern):
        venv.step(actions)


def test_non_finite_actions_name_copy_and_robot_and_leave_the_state_unchanged():
    venv, twin = swarm_env.vector_env(n_envs=2), swarm_env.vector_env(n_envs=2)
    venv.reset(seed=0)
    twin.reset(seed=0)
    bad = np.zeros((2, 10, 2))
    bad[1, 3, 0] = np.nan
    bad[0, 7, 1] = np.inf
    with pytest.raises(ValueError, match=r"\(copy, robot\) \[\(0, 7\), \(1, 3\)\]"):
        venv.step(bad)
    assert venv.step_count.tolist() == [0, 0]
    good = np.full((2, 10, 2), 0.5)
    assert np.array_equal(venv.step(good)[0], twin.step(good)[0])


def test_stepping_an_ended_copy_asks_to_reset_it():
    venv = swarm_env.vector_env(n_envs=3, max_cycles=2)
    venv.reset(seed=0)
    venv.step(np.zeros((3, 10, 2)))
    venv.step(np.zeros((3, 10, 2)))
    venv.reset(copies=[0, 2])
    with pytest.raises(RuntimeError, match=r"copies \[1\] have ended"):
        venv.step(np.zeros((3, 10, 2)))


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"copies": [3]}, r"integers in \[0, 3\)"),
        ({"copies": [-1]}, r"integers in \[0, 3\)"),
        ({"copies": [1, 1]}, "twice"),
        ({"copies": np.array([True, False, True])}, "boolean mask"),
        ({"copies": [0, 1], "seed": [5]}, "1 seeds for 2 copies"),
        ({"seed": -3}, "seed = -3"),
        ({"copies": [0], "seed": [True]}, "seed = True"),
    ],
)
def test_bad_reset_arguments_raise_and_leave_the_state_unchanged(kwargs, pattern):
    venv = swarm_env.vector_env(n_envs=3)
    before = venv.reset(seed=0).observations.copy()
    with pytest.raises(ValueError, match=pattern):
        venv.reset(**kwargs)
    assert np.array_equal(venv.observations, before)


def test_resetting_no_copy_changes_nothing():
    venv = swarm_env.vector_env(n_envs=2)
    before = venv.reset(seed=0).observations.copy()
    venv.step(np.zeros((2, 10, 2)))
    after_step = venv.observations.copy()
    assert np.array_equal(venv.reset(copies=[]).observations, after_step) and not np.array_equal(before, after_step)
    assert np.array_equal(venv.reset(copies=np.flatnonzero([False, False])).observations, after_step)
    assert venv.step_count.tolist() == [1, 1]


def test_the_first_reset_must_start_every_copy():
    with pytest.raises(ValueError, match="first reset must start all 3 copies"):
        swarm_env.vector_env(n_envs=3).reset(copies=[0])


# -- the shared formulas against closed forms (the side-by-side test above runs them on both sides)


def test_step_metrics_match_a_hand_computation_from_the_true_positions():
    # Slot distances, deviation, minimum separation, path increments and near-miss events (below
    # 0.15 m once per entry, re-armed above 0.17 m), per copy, from positions alone.
    cfg = swarm_env.make_config("dense_20", noise=False, max_cycles=40)
    venv = SwarmVectorEnv(cfg, n_envs=2)
    venv.reset(seed=[1, 2])
    n = cfg.n_robots
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    armed = [dict.fromkeys(pairs, True) for _ in range(2)]
    positions = venv.positions_m
    rng = np.random.default_rng(5)
    events_seen = 0
    for t in range(30):
        if t == 12:
            venv.reset(copies=[1])
            armed[1] = dict.fromkeys(pairs, True)
            positions = venv.positions_m
        out = venv.step(rng.uniform(-1, 1, (2, n, 2)))
        now, slots = venv.positions_m, venv.slots_m
        for k in range(2):
            d = [float(np.hypot(*(now[k, i] - slots[k, i]))) for i in range(n)]
            assert out.info["slot_distance_m"][k].tolist() == pytest.approx(d, abs=1e-12)
            assert out.info["team_deviation_m"][k] == pytest.approx(sum(d) / n, abs=1e-12)
            step_m = [float(np.hypot(*(now[k, i] - positions[k, i]))) for i in range(n)]
            assert out.info["reward_distance"][k].tolist() == pytest.approx([-0.5 * s for s in step_m], abs=1e-12)
            gap = {p: float(np.hypot(*(now[k, p[0]] - now[k, p[1]]))) for p in pairs}
            assert out.info["team_min_separation_m"][k] == pytest.approx(min(gap.values()), abs=1e-12)
            events = np.zeros(n, dtype=int)
            for p, g in gap.items():
                if armed[k][p] and g < 0.15:
                    armed[k][p] = False
                    events[list(p)] += 1
                elif g > 0.17:
                    armed[k][p] = True
            assert out.info["near_miss_events"][k].tolist() == events.tolist(), (t, k)
            assert out.info["team_near_miss_events"][k] == events.sum() // 2
            events_seen += int(events.sum())
        positions = now
    assert events_seen > 0


def test_a_head_on_contact_counts_once_for_each_robot_and_once_for_its_copy_only():
    # copy 0's two robots drive at each other; copy 1's hold still: one contact begun in copy 0
    # (each robot's contacts 1 on that step, the team's collisions 1), none in copy 1
    venv = SwarmVectorEnv(line_config(activation="simultaneous", max_cycles=60), n_envs=2)
    venv.reset(seed=[1, 1])
    contacts, team = [], []
    for _ in range(60):
        actions = np.zeros((2, 2, 2))
        actions[0] = pursuit_actions(venv.positions_m[0], venv.headings_rad[0])
        info = venv.step(actions).info
        contacts.append(info["contacts"].tolist())
        team.append(info["team_collisions"].tolist())
    hits = [t for t, c in enumerate(contacts) if c != [[0, 0], [0, 0]]]
    assert len(hits) == 1 and 5 < hits[0] < 50, hits
    assert contacts[hits[0]] == [[1, 1], [0, 0]] and team[hits[0]] == [1, 0]
    assert np.sum(team) == 1


def test_success_terminates_once_the_deviation_is_strictly_below_the_tolerance():
    # env contract: terminates once the mean slot distance is *below* convergence_tol_m; held
    # still for a step, the deviation is the one after reset, so a tolerance equal to it must not
    # end the episode and the next float above it must (with the success bonus, for every robot)
    def first_step(tol_m: float):
        venv = SwarmVectorEnv(line_config(1, 3, terminate_on_success=True, convergence_tol_m=tol_m,
                                          success_bonus=4.0), n_envs=1)
        venv.reset(seed=3)
        return venv.step(np.zeros((1, 3, 2)))

    deviation = float(first_step(1.0).info["team_deviation_m"][0])
    assert 0.05 < deviation < 1.0
    at = first_step(deviation)
    assert at.info["team_deviation_m"][0] == deviation and not at.terminated[0]
    assert at.info["reward_success"].tolist() == [[0.0, 0.0, 0.0]]
    above = first_step(float(np.nextafter(deviation, np.inf)))
    assert above.terminated.tolist() == [True] and above.info["reward_success"].tolist() == [[4.0, 4.0, 4.0]]


def test_hold_mode_backs_an_inactive_robot_away_from_a_close_robot_in_front():
    # two one-robot nodes, node 0 active throughout (long interval), node 1 held (hold mode);
    # robot 0 drives at robot 1: once robot 1 senses it within hold_clearance_m in front, the
    # engine's next command for robot 1 is reverse at inactive_command_scale, otherwise 0
    cfg = line_config(2, 1, inactive_mode="hold", inactive_command_scale=0.3, switch_interval_s=100.0,
                      max_cycles=60)
    venv = SwarmVectorEnv(cfg, n_envs=4)
    venv.reset(seed=[1, 2, 3, 4])
    clearance = cfg.activation.hold_clearance_m
    backed = 0
    for _ in range(60):
        readings = venv.readings
        flag = hold_backing_off(readings.nbr_range_m, readings.nbr_bearing_rad, readings.nbr_valid, clearance)
        flag = flag.reshape(4, 2)[:, 1]
        actions = pursuit_actions(venv.positions_m, venv.headings_rad)
        actions[:, 1] = 1.0  # robot 1's own action (ignored while held)
        venv.step(actions)
        commands = venv.commands.normalised.reshape(4, 2, 2)[:, 1]
        np.testing.assert_array_equal(commands, np.where(flag[:, None], [[-0.3, 0.0]], [[0.0, 0.0]]))
        backed += int(flag.sum())
        if venv.ended.any():
            break
    assert backed > 0


def test_actions_are_clipped_scaled_for_inactive_nodes_and_mapped_to_the_si_limits():
    # env contract: a0 * 0.2 m/s forward, a1 * 3.6 rad/s counter-clockwise, values outside [-1, 1]
    # clipped, inactive robots' commands times inactive_command_scale (0.25)
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, noise=False)
    venv.reset(seed=0)
    actions = np.tile([[1.5, -2.0], [-0.4, 0.3], [-3.0, 0.9]], (2, 4, 1))[:, :10]
    active = venv.active_nodes[np.arange(2)[:, None], venv.node_of_robot].reshape(-1)
    venv.step(actions)
    scale = np.where(active, 1.0, 0.25)[:, None]
    expected = np.clip(actions.reshape(-1, 2), -1.0, 1.0) * scale
    commands = venv.commands
    np.testing.assert_array_equal(commands.normalised, expected)
    np.testing.assert_allclose(commands.speed_mps, expected[:, 0] * 0.2, rtol=1e-12)
    np.testing.assert_allclose(commands.turn_rate_radps, expected[:, 1] * 3.6, rtol=1e-12)
    assert active.any() and not active.all()


def test_a_partial_reset_of_several_copies_writes_each_copys_rows_and_pairs_as_alone():
    """Copies 3 and 1 (out of order) reset mid-episode: every per-robot field, neighbour index and
    pair list of the batch snapshot is, copy by copy, that of the copy run alone."""
    kwargs = dict(scenario="four_nodes_10", radio_mac="aloha", radio_slots_per_step=4, spawn_clearance_m=0.0)
    m = 4
    venv = swarm_env.vector_env(n_envs=m, **kwargs)
    seeds = copy_seeds(21, m)
    venv.reset(seed=21)
    alone = [swarm_env.vector_env(n_envs=1, **kwargs) for _ in range(m)]
    for env, seed in zip(alone, seeds):
        env.reset(seed=[seed])
    rng = np.random.default_rng(0)
    for _ in range(6):
        actions = rng.uniform(-1, 1, (m, venv.n_robots, 2))
        venv.step(actions)
        for k, env in enumerate(alone):
            env.step(actions[k : k + 1])
    venv.reset(copies=[3, 1], seed=[70, 80])
    alone[3].reset(seed=[70])
    alone[1].reset(seed=[80])
    n = venv.n_robots
    snap = venv._snap
    for k, env in enumerate(alone):
        rows = slice(k * n, (k + 1) * n)
        own = env._snap
        for name in ("positions_m", "headings_rad", "slots_m", "active", "obs"):
            assert np.array_equal(getattr(snap, name)[rows], getattr(own, name)), (k, name)
        assert np.array_equal(snap.beacons_m[k], own.beacons_m[0]) and np.array_equal(snap.active_nodes[k], own.active_nodes[0])
        for name in Readings.__dataclass_fields__:
            assert np.array_equal(getattr(snap.readings, name)[rows], getattr(own.readings, name)), (k, name)
        for name in ("neighbour_idx", "occluder_idx"):
            index = getattr(snap.proximity, name)[rows]
            assert np.array_equal(np.where(index >= 0, index - k * n, -1), getattr(own.proximity, name)), (k, name)
        assert np.array_equal(snap.proximity.nearest_dist_m[rows], own.proximity.nearest_dist_m)
        for name in ("close_pairs", "radio_pairs"):
            pairs = getattr(snap.proximity, name)
            mine = pairs[pairs[:, 0] // n == k] - k * n
            assert np.array_equal(mine, getattr(own.proximity, name)), (k, name)
        close = snap.proximity.close_pairs[:, 0] // n == k
        assert np.array_equal(snap.proximity.close_dist_m[close], own.proximity.close_dist_m)
    assert snap.proximity.close_pairs.shape[0] > 0 and snap.proximity.radio_pairs.shape[0] > 0
    pairs = snap.proximity.close_pairs
    assert np.array_equal(np.lexsort((pairs[:, 1], pairs[:, 0])), np.arange(len(pairs)))  # still sorted
    actions = rng.uniform(-1, 1, (m, n, 2))
    out = venv.step(actions)
    for k, env in enumerate(alone):
        single = env.step(actions[k : k + 1])
        assert np.array_equal(out.observations[k], single.observations[0])
        assert np.array_equal(out.rewards[k], single.rewards[0])
