"""Inactive-node modes, energy bookkeeping, the adaptive schedule and schedules chosen from outside."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
from swarm_env import energy
from swarm_env.activation import AdaptiveSchedule, node_slot_error_m
from swarm_env.actuation import hold_backing_off, inactive_commands
from swarm_env.config import ActivationConfig, EnergyConfig

ACTIONS = np.array([[0.8, -0.6], [-0.4, 1.0], [1.5, 0.5], [0.2, -1.2]])  # the last two get clipped
ACTIVE = np.array([True, False, False, True])


# -- inactive modes -------------------------------------------------------------------------


def _clipped() -> np.ndarray:
    return np.clip(ACTIONS, -1, 1)


def test_scale_mode_multiplies_both_commands_of_inactive_robots():
    out = inactive_commands(_clipped(), ACTIVE, ActivationConfig(inactive_command_scale=0.25), None)
    np.testing.assert_array_equal(out[ACTIVE], _clipped()[ACTIVE])
    np.testing.assert_array_equal(out[~ACTIVE], 0.25 * _clipped()[~ACTIVE])


def test_turn_only_mode_turns_at_the_scaled_rate_and_never_drives():
    out = inactive_commands(_clipped(), ACTIVE, ActivationConfig(inactive_mode="turn_only", inactive_command_scale=0.5), None)
    np.testing.assert_array_equal(out[ACTIVE], _clipped()[ACTIVE])
    np.testing.assert_array_equal(out[~ACTIVE, 0], [0.0, 0.0])
    np.testing.assert_array_equal(out[~ACTIVE, 1], [0.5, 0.25])


def test_hold_mode_stands_still_except_to_back_away():
    backing = np.array([True, True, False, False])
    out = inactive_commands(_clipped(), ACTIVE, ActivationConfig(inactive_mode="hold", inactive_command_scale=0.3), backing)
    np.testing.assert_array_equal(out[ACTIVE], _clipped()[ACTIVE])  # robot 0 backs off only when inactive
    np.testing.assert_array_equal(out[1], [-0.3, 0.0])
    np.testing.assert_array_equal(out[2], [0.0, 0.0])


def test_backing_off_needs_the_nearest_sensed_robot_close_and_in_front():
    ranges = np.array([[0.12, 0.5], [0.5, 0.12], [0.12, 0.1], [0.3, 0.4]])
    bearings = np.array([[0.2, 3.0], [0.0, 2.5], [0.0, 0.0], [0.0, 0.0]])
    valid = np.array([[True, True], [True, True], [True, False], [True, True]])
    # robot 0: nearest (0.12 m) straight ahead; robot 1: nearest behind (2.5 rad); robot 2:
    # the 0.10 m entry is invalid, the 0.12 m one in front; robot 3: nobody within 0.15 m
    np.testing.assert_array_equal(hold_backing_off(ranges, bearings, valid, 0.15), [True, False, True, False])


@pytest.mark.parametrize("mode", ["hold", "turn_only"])
def test_inactive_robots_do_not_drive_in_hold_and_turn_only(mode):
    env = swarm_env.vector_env("four_nodes_10", n_envs=1, noise=False, inactive_mode=mode)
    env.reset(seed=5)
    layout = env.obs_layout
    rng = np.random.default_rng(0)
    for _ in range(20):
        active = layout.get(env.observations[0], "node_active") > 0
        before = env.positions_m[0].copy()
        heading = env.headings_rad[0].copy()
        obs = env.step(rng.uniform(-1, 1, (1, 10, 2))).observations[0]
        speed = layout.get(obs, "command_speed")
        if mode == "turn_only":
            assert (speed[~active] == 0).all()
        else:
            assert (speed[~active] <= 0).all()  # zero, or backing away
        moved = np.linalg.norm(env.positions_m[0] - before, axis=1)
        forward = ((env.positions_m[0] - before) * np.stack([np.cos(heading), np.sin(heading)], 1)).sum(1)
        # inactive robots do not drive forward (contacts may still push them a little)
        assert (forward[~active] < 0.004).all(), (forward[~active], moved[~active])


# -- energy ---------------------------------------------------------------------------------


def test_step_energy_is_the_documented_sum():
    cfg = EnergyConfig(energy_per_metre_j=2.0, energy_drive_power_w=0.5, energy_idle_power_w=0.2,
                       energy_per_packet_sent_j=0.01, energy_per_packet_received_j=0.001)
    used = energy.step_energy_j(
        cfg, path_increment_m=np.array([0.0, 0.02, 0.01]), commanded=np.array([[0.0, 0.0], [0.5, 0.0], [0.0, -0.1]]),
        packets_sent=np.array([1, 0, 1]), packets_received=np.array([3, 7, 0]), dt_s=0.1,
    )
    np.testing.assert_allclose(used, [0.02 + 0.01 + 0.003, 0.04 + 0.05 + 0.02 + 0.007, 0.02 + 0.05 + 0.02 + 0.01])


def test_energy_infos_accumulate_the_step_energies_and_the_summary_agrees():
    cfg_overrides = {"energy_per_packet_sent_j": 0.003, "energy_per_packet_received_j": 0.0005, "max_cycles": 30}
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, radio_mac="aloha", **cfg_overrides)
    venv.reset(seed=8)
    cfg = venv.config.energy
    rng = np.random.default_rng(3)
    total = np.zeros((2, 10))
    for _ in range(30):
        before = venv.positions_m.copy()
        out = venv.step(rng.uniform(-1, 1, (2, 10, 2)))
        path = np.linalg.norm(venv.positions_m - before, axis=2)
        driving = (venv.commands.normalised.reshape(2, 10, 2) != 0).any(axis=2)
        total += (cfg.energy_per_metre_j * path + cfg.energy_drive_power_w * 0.1 * driving
                  + cfg.energy_idle_power_w * 0.1 + 0.003 * out.info["packets_sent"] + 0.0005 * out.info["packets_received"])
        np.testing.assert_allclose(out.info["energy_j"], total, rtol=1e-12)
        np.testing.assert_allclose(out.info["battery_frac"], 1 - total / cfg.battery_capacity_j, rtol=1e-12)
        np.testing.assert_allclose(out.info["team_energy_j"], total.sum(axis=1), rtol=1e-12)
    summaries = venv.episode_summaries()
    np.testing.assert_allclose([s.energy_j for s in summaries], total.sum(axis=1), rtol=1e-12)


def test_a_reset_leaves_the_last_steps_energy_infos_alone():
    venv = swarm_env.vector_env("one_node_4", n_envs=2, max_cycles=3)
    venv.reset(seed=1)
    for _ in range(3):
        out = venv.step(np.full((2, 4, 2), 0.5))
    final = out.info["energy_j"].copy()
    assert (final > 0).all()
    venv.reset(copies=[0])
    np.testing.assert_array_equal(out.info["energy_j"], final)  # the ended episode's record stands
    venv.reset(copies=[1])
    after = venv.step(np.full((2, 4, 2), 0.5)).info["energy_j"]
    assert (after < final).all()  # one step's energy: the count started again at the reset


def test_a_flat_battery_stops_the_robot_and_silences_it():
    # 0.2 W idle + 0.5 W driving for 0.1 s steps: 0.07 J per step; 0.2 J lasts three steps
    venv = swarm_env.vector_env("one_node_4", n_envs=1, battery_depletion=True, battery_capacity_j=0.2,
                                energy_per_metre_j=0.0, energy_per_packet_sent_j=0.0, energy_per_packet_received_j=0.0)
    venv.reset(seed=2)
    for step in range(6):
        out = venv.step(np.full((1, 4, 2), 0.5))
        if step < 3:
            assert (np.abs(venv.commands.normalised) > 0).all()
            assert (out.info["packets_sent"] == 1).all()
        if step >= 3:  # flat after the third step: no command, no packet, not sensed by others
            assert (venv.commands.normalised == 0).all()
            assert (out.info["packets_sent"] == 0).all()
            assert not venv.readings.nbr_valid.any()
    assert (out.info["battery_frac"] == 0).all()


def test_the_energy_reward_term_is_minus_weight_times_joules():
    venv = swarm_env.vector_env("one_node_4", n_envs=1, energy_weight=2.0)
    venv.reset(seed=1)
    previous = np.zeros((1, 4))
    for _ in range(3):
        info = venv.step(np.full((1, 4, 2), 0.3)).info
        np.testing.assert_allclose(info["reward_energy"], -2.0 * (info["energy_j"] - previous), rtol=1e-12)
        previous = info["energy_j"].copy()


# -- the adaptive schedule ------------------------------------------------------------------


def test_adaptive_turns_go_to_the_largest_error_within_the_dwell_bounds():
    cfg = ActivationConfig(activation="adaptive", adaptive_min_dwell_s=1.0, adaptive_max_dwell_s=3.0,
                           adaptive_settled_m=0.05)
    schedule = AdaptiveSchedule(cfg, n_nodes=3, n_copies=2)
    errors = np.array([[0.01, 0.30, 0.20], [0.50, 0.10, 0.40]])
    schedule.update(np.array([0.5, 0.5]), errors)  # before the minimum dwell: nobody switches
    np.testing.assert_array_equal(schedule.current, [0, 0])
    schedule.update(np.array([1.0, 1.0]), errors)  # copy 0 settled (0.01 < 0.05): to node 1
    np.testing.assert_array_equal(schedule.current, [1, 0])
    np.testing.assert_allclose(schedule.turn_start_s, [1.0, 0.0])
    schedule.update(np.array([3.0, 3.0]), errors)  # copy 1 hits the maximum dwell: to node 2
    np.testing.assert_array_equal(schedule.current, [1, 2])
    np.testing.assert_allclose(schedule.phase(np.array([3.5, 3.5]), 0, 2), [2.5 / 3.0, 0.5 / 3.0])
    schedule.reset([1])
    np.testing.assert_array_equal(schedule.current, [1, 0])


def test_node_slot_error_is_the_mean_over_robots_that_sense_their_beacon():
    vectors = np.array([[[0.3, 0.4], [0.0, 0.1], [1.0, 0.0], [0.6, 0.8]]])
    valid = np.array([[True, True, False, True]])
    nodes = np.array([[0, 0, 1, 1]])
    np.testing.assert_allclose(node_slot_error_m(vectors, valid, nodes, 3), [[0.3, 1.0, 0.0]])


def test_adaptive_episodes_keep_every_turn_within_its_dwell_bounds():
    env = swarm_env.vector_env("four_nodes_10", n_envs=2, activation="adaptive", adaptive_min_dwell_s=0.5,
                               adaptive_max_dwell_s=2.0, max_cycles=200)
    env.reset(seed=6)
    turns = [[], []]
    current = [env.active_nodes[c].argmax() for c in range(2)]
    start = [0, 0]
    for step in range(1, 200):
        env.step(np.zeros((2, 10, 2)))
        for copy in range(2):
            active = env.active_nodes[copy]
            assert active.sum() == 1
            if active.argmax() != current[copy]:
                turns[copy].append(step - start[copy])
                current[copy], start[copy] = active.argmax(), step
    for lengths in turns:
        assert lengths, "the schedule never switched"
        assert min(lengths) >= 5 and max(lengths) <= 20  # 0.5 s and 2 s in 0.1 s steps


# -- schedules chosen from outside ----------------------------------------------------------


def test_external_active_nodes_replace_the_schedule_for_the_step():
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2, noise=False)
    venv.reset(seed=3)
    choice = np.array([[False, True, True, False], [True, True, True, True]])
    out = venv.step(np.ones((2, 10, 2)), active_nodes=choice)
    node = venv.node_of_robot
    expected_rows = choice[np.arange(2)[:, None], node]
    np.testing.assert_array_equal(venv.commands.normalised.reshape(2, 10, 2)[..., 0], np.where(expected_rows, 1.0, 0.25))
    np.testing.assert_array_equal(venv.obs_layout.get(out.observations, "node_active") > 0, expected_rows)
    np.testing.assert_array_equal(venv.active_nodes, choice)


def test_bad_active_nodes_are_refused_before_anything_moves():
    venv = swarm_env.vector_env("four_nodes_10", n_envs=2)
    venv.reset(seed=3)
    before = venv.positions_m.copy()
    with pytest.raises(ValueError, match=r"active_nodes has shape \(4,\); expected \(n_envs, n_nodes\) = \(2, 4\)"):
        venv.step(np.zeros((2, 10, 2)), active_nodes=np.ones(4, bool))
    with pytest.raises(ValueError, match="booleans"):
        venv.step(np.zeros((2, 10, 2)), active_nodes=np.full((2, 4), 0.5))
    np.testing.assert_array_equal(venv.positions_m, before)
    venv.step(np.zeros((2, 10, 2)))  # still usable


def test_the_parallel_env_takes_active_nodes_too():
    env = swarm_env.parallel_env("four_nodes_10", noise=False)
    obs, _ = env.reset(seed=1)
    obs, *_ = env.step({a: np.ones(2, np.float32) for a in env.agents}, active_nodes=[False, False, True, False])
    flags = env.obs_layout.get(np.stack([obs[a] for a in env.possible_agents]), "node_active")
    np.testing.assert_array_equal(flags > 0, env._engine.node_of_robot[0] == 2)


@pytest.mark.parametrize("field, value, words", [
    ("inactive_mode", "sleep", "allowed values"),
    ("adaptive_max_dwell_s", 0.5, "adaptive_min_dwell_s"),
    ("battery_capacity_j", 0.0, "positive"),
    ("energy_idle_power_w", -1.0, ">= 0"),
    ("battery_depletion", 1, "bool"),
    ("energy_weight", -0.1, ">= 0"),
])
def test_bad_mechanism_values_name_the_field(field, value, words):
    with pytest.raises(ValueError, match=field) as error:
        swarm_env.make_config("four_nodes_10", **{field: value})
    assert words in str(error.value)
