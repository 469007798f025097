"""The activation schedule at every step boundary (``swarm_env/activation.py``, env contract).

Which node is active, and the timer phase, at each step ``k`` (time ``k dt``) for several
switching intervals (whole and fractional numbers of steps), orders (default, permuted, with a
node visited twice) and node counts, against exact rational arithmetic; the env's
``node_active`` and ``activation_phase`` observations and the inactive-command scaling of the
step that follows each observation; copies of the vector engine out of step with each other.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from helpers import line_config

import swarm_env
from swarm_env.activation import (
    AdaptiveSchedule,
    AlternatingSchedule,
    SimultaneousSchedule,
    TimerSchedule,
    copy_schedule,
    make_schedule,
)

DT = Fraction(1, 10)


def _expected(k: int, interval: Fraction, order: tuple[int, ...]) -> tuple[int, Fraction]:
    """(active node, phase) at step k, exactly: slot floor(k dt / interval) of the order."""
    ticks = k * DT / interval
    slot = math.floor(ticks)
    return order[slot % len(order)], ticks - slot


CASES = [
    (2, "0.1", ()),  # a switch at every step
    (3, "0.3", ()),
    (3, "0.3", (2, 0, 1)),
    (4, "0.7", (1, 3, 0, 2)),
    (3, "0.25", (0, 1, 0, 2)),  # 2.5 steps per slot; node 0 twice per cycle
    (1, "3.0", ()),
]


@pytest.mark.parametrize(("n_nodes", "interval", "order"), CASES)
def test_alternating_schedule_activates_one_node_of_the_order_per_interval(n_nodes, interval, order):
    interval_f = Fraction(interval)
    schedule = AlternatingSchedule(n_nodes, float(interval_f), order)
    walk = order or tuple(range(n_nodes))
    for k in range(int(3 * len(walk) * interval_f / DT) + 3):
        t = k * 0.1  # the engine's clock: step count times dt
        node, phase = _expected(k, interval_f, walk)
        active = schedule.active_nodes(t)
        assert active.dtype == bool and active.tolist() == [i == node for i in range(n_nodes)], (k, t)
        assert schedule.phase(t) == pytest.approx(float(phase), abs=1e-9), (k, t)
        assert 0.0 <= schedule.phase(t) < 1.0


def test_simultaneous_schedule_keeps_every_node_active_and_the_phase_on_the_timer():
    schedule = SimultaneousSchedule(3, 0.3, (2, 1, 0))
    for k in range(12):
        active = schedule.active_nodes(k * 0.1)
        assert active.dtype == bool and active.tolist() == [True, True, True]
        assert schedule.phase(k * 0.1) == pytest.approx(float(_expected(k, Fraction(3, 10), (0,))[1]), abs=1e-9)


@pytest.mark.parametrize(("interval", "order"), [("0.3", (2, 0, 1)), ("0.2", ()), ("0.25", (1, 2, 1, 0))])
def test_the_env_observes_and_applies_the_schedule_at_every_step_boundary(interval, order):
    cfg = line_config(3, 2, switch_interval_s=float(interval), activation_order=order, max_cycles=16,
                      inactive_command_scale=0.25)
    env = swarm_env.SwarmEnv(cfg)
    layout = env.obs_layout
    obs, _ = env.reset(seed=0)
    nodes = env.node_of_robot
    walk = order or (0, 1, 2)
    for k in range(16):
        node, phase = _expected(k, Fraction(interval), walk)
        rows = np.stack([obs[a] for a in env.possible_agents])
        assert env.active_nodes.tolist() == [n == node for n in range(3)], k
        assert layout.get(rows, "node_active").tolist() == (nodes == node).astype(float).tolist(), k
        np.testing.assert_allclose(layout.get(rows, "activation_phase"), float(phase), atol=1e-6, err_msg=str(k))
        obs, *_ = env.step({a: np.array([1.0, -1.0]) for a in env.agents})
        # the step's commands follow the activity observed before it
        scale = np.where(nodes == node, 1.0, 0.25)
        np.testing.assert_array_equal(env.commands.normalised, np.stack([scale, -scale], axis=1), err_msg=str(k))


def test_vector_copies_out_of_step_follow_their_own_clocks():
    cfg = line_config(3, 2, switch_interval_s=0.2, activation_order=(1, 0, 2), max_cycles=50)
    venv = swarm_env.SwarmVectorEnv(cfg, n_envs=3)
    venv.reset(seed=1)
    layout = venv.obs_layout
    nodes = venv.node_of_robot
    for t in range(14):
        if t in (3, 8):
            venv.reset(copies=[t // 4])  # copy 0 restarts at step 3, copy 2 at step 8
        steps = venv.step_count
        assert len(set(steps.tolist())) > 1 or t < 3
        for k in range(3):
            node, phase = _expected(int(steps[k]), Fraction(1, 5), (1, 0, 2))
            assert venv.active_nodes[k].tolist() == [n == node for n in range(3)], (t, k)
            obs = venv.observations[k]
            assert layout.get(obs, "node_active").tolist() == (nodes[k] == node).astype(float).tolist(), (t, k)
            np.testing.assert_allclose(layout.get(obs, "activation_phase"), float(phase), atol=1e-6)
        venv.step(np.ones((3, cfg.n_robots, 2)))


@pytest.mark.parametrize("order", [(), (2, 0, 1)])
def test_adaptive_turns_start_with_the_first_node_of_the_activation_order(order):
    # AdaptiveSchedule contract: "An episode starts with the first node of activation_order"
    # (node 0 without one), in the schedule and in the engine's first observation
    first = order[0] if order else 0
    cfg = line_config(3, 2, activation="adaptive", activation_order=order, max_cycles=5)
    schedule = AdaptiveSchedule(cfg.activation, n_nodes=3, n_copies=2)
    assert schedule.current.tolist() == [first, first]
    venv = swarm_env.SwarmVectorEnv(cfg, n_envs=2)
    venv.reset(seed=0)
    assert venv.active_nodes.tolist() == [[n == first for n in range(3)]] * 2
    rows = venv.observations.reshape(-1, venv.obs_layout.size)
    assert venv.obs_layout.get(rows, "node_active").tolist() == (venv.node_of_robot.reshape(-1) == first).astype(float).tolist()


@pytest.mark.parametrize(("n_nodes", "interval", "order"), CASES)
@pytest.mark.parametrize("kind", [AlternatingSchedule, SimultaneousSchedule])
def test_batched_timer_gives_the_scalar_schedule_bit_for_bit_at_every_copys_own_time(kind, n_nodes, interval, order):
    # copies out of lockstep: each copy at its own step k, times accumulated as k * dt
    timer = TimerSchedule(kind(n_nodes, float(Fraction(interval)), order))
    steps = np.array([0, 1, 2, 3, 5, 7, 10, 29, 30, 31, 299, 300])
    time_s = steps * 0.1
    active, phase = timer.active(time_s, 0, steps.size), timer.phase(time_s, 0, steps.size)
    assert active.shape == (steps.size, n_nodes) and phase.shape == (steps.size,)
    for row, t in enumerate(time_s.tolist()):
        assert active[row].tolist() == timer.timer.active_nodes(t).tolist(), t
        assert phase[row] == timer.timer.phase(t), t  # the same bits, not approximately


def test_copy_schedule_builds_the_adaptive_rule_or_a_timer_and_only_the_rule_reads_node_errors():
    adaptive = copy_schedule(line_config(3, 2, activation="adaptive").activation, 3, 4)
    timer = copy_schedule(line_config(3, 2, activation="alternating").activation, 3, 4)
    assert isinstance(adaptive, AdaptiveSchedule) and adaptive.reads_node_error
    assert isinstance(timer, TimerSchedule) and not timer.reads_node_error
    assert adaptive.active(np.zeros(4), 1, 3).shape == (2, 3)


def test_make_schedule_refuses_the_adaptive_mode_and_names_the_class_to_build():
    with pytest.raises(ValueError, match="AdaptiveSchedule"):
        make_schedule(line_config(3, 2, activation="adaptive").activation, 3)


def test_adaptive_copies_reset_on_their_own_restart_their_turn_and_phase():
    # turns of at most 0.5 s (far from their slots, no early hand-over): node 1
    # (activation_order[0]) first, phase = elapsed / adaptive_max_dwell_s; at 0.5 s the turn
    # passes on.  A partial reset starts that copy's first turn again at its time 0.
    cfg = line_config(3, 2, activation="adaptive", activation_order=(1, 0, 2), adaptive_min_dwell_s=0.3,
                      adaptive_max_dwell_s=0.5, max_cycles=50)
    venv = swarm_env.SwarmVectorEnv(cfg, n_envs=3)
    venv.reset(seed=0)
    layout = venv.obs_layout

    def phase(k: int) -> float:
        values = layout.get(venv.observations[k], "activation_phase")
        assert np.all(values == values[0])
        return float(values[0])

    for _ in range(3):
        venv.step(np.zeros((3, cfg.n_robots, 2)))
    assert venv.active_nodes.tolist() == [[False, True, False]] * 3
    assert [phase(k) for k in range(3)] == pytest.approx([0.6] * 3, abs=1e-6)
    for _ in range(3):
        venv.step(np.zeros((3, cfg.n_robots, 2)))  # t = 0.6 s: every copy handed over at 0.5 s
    assert not venv.active_nodes[:, 1].any()
    venv.reset(copies=[2])
    assert venv.active_nodes[2].tolist() == [False, True, False] and phase(2) == 0.0
    venv.step(np.zeros((3, cfg.n_robots, 2)))
    # copy 2 is 0.1 s into its new first turn, copies 0 and 1 0.2 s into their second
    assert [phase(k) for k in range(3)] == pytest.approx([0.4, 0.4, 0.2], abs=1e-6)
