"""Learned schedules (training/scheduler.py, experiments/schedules_learned.py): the scheduler's
choice reaches the env through ``step(actions, active_nodes=...)``, training is deterministic
and resumable, the features and the bandit have their closed forms, bad input is refused."""

from __future__ import annotations

import json

import numpy as np
import pytest

from experiments.configs import build_config
from experiments.mechanisms_v2 import CellV2, config_channel_load, load_grid_v2
from experiments.schedules_learned import DEFAULT_DECLARATION, SCHEDULES, cell_config, load_declaration
from swarm_env.vector import SwarmVectorEnv
from training import scheduler as sched
from training.scheduler import (
    FEATURES,
    BanditScheduler,
    LinearThompsonBandit,
    SchedulerSettings,
    decision_steps,
    node_features,
    node_means,
    nodes_mask,
    run_scheduled_episodes,
    top_nodes,
    train_bandit,
)

STEPS = 20


def saturated_config(max_cycles: int = STEPS):
    """A small saturated cell: four_nodes_10 on ALOHA with 3 slots, inactive robots at 2.5 Hz."""
    return build_config("four_nodes_10", [("radio_mac", "aloha"), ("radio_slots_per_step", 3), ("activation", "alternating"),
                                          ("radio_active_tx_hz", 10.0), ("radio_inactive_tx_hz", 2.5), ("max_cycles", max_cycles)])


def random_choice(seed: int):
    """A scheduler that activates a random non-empty node set per copy, and the record of its choices."""
    rng = np.random.default_rng(seed)
    chosen = []

    def choose(features):
        mask = rng.random(features.shape[:2]) < 0.5
        mask[np.arange(mask.shape[0]), rng.integers(0, mask.shape[1], mask.shape[0])] = True
        chosen.append(mask)
        return mask

    return choose, chosen


def test_the_chosen_nodes_are_the_active_ones_in_the_step():
    """Property over random node sets: after ``step(actions, active_nodes=mask)`` the env reports
    the mask (``active_nodes``, each robot's ``node_active``), every robot of an active node sent
    its 10 Hz packet in the step's infos, and every robot of an inactive node got commands scaled
    to at most ``inactive_command_scale``."""
    config = saturated_config()
    venv = SwarmVectorEnv(config, n_envs=3)
    venv.reset(seed=[5, 6, 7])
    rng = np.random.default_rng(1)
    node_of_robot = venv.node_of_robot
    scale = config.activation.inactive_command_scale
    for _ in range(10):
        mask = rng.random((3, config.n_nodes)) < 0.5
        obs, _, _, _, info = venv.step(rng.uniform(-1, 1, (3, config.n_robots, 2)), active_nodes=mask)
        robot_active = np.take_along_axis(mask, node_of_robot, axis=1)
        np.testing.assert_array_equal(venv.active_nodes, mask)
        np.testing.assert_array_equal(venv.obs_layout.get(obs, "node_active") > 0.5, robot_active)
        assert (info["packets_sent"][robot_active] == 1).all()
        commands = np.abs(venv.commands.normalised.reshape(3, config.n_robots, 2))
        assert (commands[~robot_active] <= scale + 1e-12).all()


def test_the_parallel_env_takes_the_chosen_nodes_too():
    """The same through ``SwarmEnv.step(actions, active_nodes=...)``: per-agent infos and observations."""
    from swarm_env.env import SwarmEnv

    env = SwarmEnv(saturated_config())
    env.reset(seed=3)
    rng = np.random.default_rng(4)
    for _ in range(6):
        mask = rng.random(4) < 0.5
        obs, _, _, _, infos = env.step({a: rng.uniform(-1, 1, 2) for a in env.agents}, active_nodes=mask)
        np.testing.assert_array_equal(env.active_nodes, mask)
        for agent, node in zip(env.possible_agents, env.node_of_robot):
            assert (env.obs_layout.get(obs[agent], "node_active") > 0.5) == mask[node]
            if mask[node]:
                assert infos[agent]["packets_sent"] == 1
    with pytest.raises(ValueError, match="active_nodes"):
        env.step({a: np.zeros(2) for a in env.agents}, active_nodes=[True, False])


def test_run_scheduled_episodes_steps_with_what_the_scheduler_chose():
    choose, chosen = random_choice(3)
    run = run_scheduled_episodes(saturated_config(), [11, 12], choose, decision_period_s=0.5)
    period = decision_steps(0.5, 0.1)
    assert period == 5 and run.active_nodes.shape == (STEPS, 2, 4) and run.decisions == STEPS // period
    # each decision holds for its period, step by step
    np.testing.assert_array_equal(run.active_nodes, np.repeat(np.array(chosen), period, axis=0))
    assert len(run.summaries) == 2


def test_training_is_deterministic_given_its_seed_and_resumes_bit_for_bit(tmp_path, monkeypatch):
    config, settings = saturated_config(), SchedulerSettings(decision_period_s=0.5)
    first, curve = train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=7)
    again, curve_again = train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=7)
    other, _ = train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=8)
    assert first.bandit.n_updates == 2 * 2 * (STEPS // 5) and len(curve) == 2
    np.testing.assert_array_equal(first.bandit.precision, again.bandit.precision)
    np.testing.assert_array_equal(first.bandit.moment, again.bandit.moment)
    assert curve == curve_again
    assert not np.array_equal(first.bandit.moment, other.bandit.moment)  # the seed drives the draws
    # interrupted after the first batch, then resumed from the checkpoint: the same scheduler
    real, calls = sched.run_scheduled_episodes, []

    def crash_on_second(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    checkpoint = tmp_path / "checkpoint.json"
    monkeypatch.setattr(sched, "run_scheduled_episodes", crash_on_second)
    with pytest.raises(KeyboardInterrupt):
        train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=7, checkpoint=checkpoint)
    assert json.loads(checkpoint.read_text())["batches_done"] == 1
    monkeypatch.setattr(sched, "run_scheduled_episodes", real)
    resumed, resumed_curve = train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=7, checkpoint=checkpoint)
    np.testing.assert_array_equal(resumed.bandit.moment, first.bandit.moment)
    np.testing.assert_array_equal(resumed.bandit.precision, first.bandit.precision)
    assert resumed_curve == curve
    with pytest.raises(ValueError, match="another training run"):
        train_bandit(config, settings, [1, 2, 3, 4], batch=2, seed=9, checkpoint=checkpoint)
    # a saved scheduler loads to the same greedy choice
    first.save(tmp_path / "scheduler.json")
    loaded = BanditScheduler.load(tmp_path / "scheduler.json")
    features = np.random.default_rng(0).normal(size=(5, 4, len(FEATURES)))
    np.testing.assert_array_equal(loaded.choose(features), first.choose(features))


def test_bandit_posterior_mean_is_ridge_regression():
    rng = np.random.default_rng(2)
    x, weights = rng.normal(size=(200, 3)), np.array([0.5, -1.0, 2.0])
    y = x @ weights + 0.01 * rng.normal(size=200)
    bandit = LinearThompsonBandit(3, prior_precision=2.0, noise_scale=0.1)
    bandit.update(x[:120], y[:120])
    bandit.update(x[120:], y[120:])
    ridge = np.linalg.solve(x.T @ x + 2.0 * np.eye(3), x.T @ y)
    np.testing.assert_allclose(bandit.mean, ridge, rtol=1e-10)
    draws = bandit.draw(4000, np.random.default_rng(3))
    covariance = 0.1**2 * np.linalg.inv(x.T @ x + 2.0 * np.eye(3))
    np.testing.assert_allclose(np.cov(draws.T), covariance, rtol=0, atol=0.08 * covariance.diagonal().max())
    with pytest.raises(ValueError, match="finite"):
        bandit.update(x[:1], [np.nan])


def test_node_features_closed_form():
    """Node 1's robots see their slot 0.3 m away, the others on it: node 1's error is 0.3 m and
    its share 1; the current node, the waiting times and the delivery ratio pass through."""
    config = saturated_config()
    venv = SwarmVectorEnv(config, n_envs=1)
    obs, _ = venv.reset(seed=[4])
    layout, node_of_robot = venv.obs_layout, venv.node_of_robot
    obs = obs.copy()
    obs[..., layout.slices["slot_body_x_m"]] = np.where(node_of_robot == 1, 0.3, 0.0)[..., None]
    obs[..., layout.slices["slot_body_y_m"]] = 0.0
    obs[..., layout.slices["beacon_valid"]] = 1.0
    current = np.array([[False, False, True, False]])
    waited = np.array([[10.0, 20.0, 0.0, 5.0]])
    features = node_features(layout, obs, node_of_robot, 4, current, waited, np.array([0.25]))
    column = {name: features[0, :, i] for i, name in enumerate(FEATURES)}
    np.testing.assert_allclose(column["node_error_m"], [0.0, 0.3, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(column["error_share"], [0.0, 1.0, 0.0, 0.0], atol=1e-6)
    np.testing.assert_array_equal(column["current"], [0, 0, 1, 0])
    np.testing.assert_allclose(column["waited_s"], [1.0, 2.0, 0.0, 0.5])
    np.testing.assert_allclose(column["delivery_ratio"], 0.25)
    np.testing.assert_allclose(column["beacon_seen"], 1.0)
    np.testing.assert_array_equal(column["bias"], 1.0)


def test_node_means_and_top_nodes():
    values = np.array([[1.0, 2.0, 3.0, 10.0]])
    nodes = np.array([[0, 0, 1, 2]])
    np.testing.assert_allclose(node_means(values, np.ones((1, 4)), nodes, 4), [[1.5, 3.0, 10.0, 0.0]])
    np.testing.assert_allclose(node_means(values, np.array([[1.0, 0.0, 1.0, 0.0]]), nodes, 4), [[1.0, 3.0, 0.0, 0.0]])
    scores = np.array([[0.1, 0.9, 0.5, 0.9], [3.0, 2.0, 1.0, 0.0]])
    np.testing.assert_array_equal(top_nodes(scores, 1), [[0, 1, 0, 0], [1, 0, 0, 0]])  # a tie: the lowest index
    np.testing.assert_array_equal(top_nodes(scores, 2), [[0, 1, 0, 1], [1, 1, 0, 0]])


def test_bad_input_gets_a_clear_error():
    with pytest.raises(ValueError, match=r"node 4 of copy 1 is not a node; allowed: 0\.\.3"):
        nodes_mask([[0], [4]], 2, 4)
    with pytest.raises(ValueError, match="must be integers"):
        nodes_mask([[0.5], [1.0]], 2, 4)
    with pytest.raises(ValueError, match=r"shape \(2, k >= 1\)"):
        nodes_mask([0, 1, 2], 2, 4)
    np.testing.assert_array_equal(nodes_mask([[0, 2], [3, 3]], 2, 4), [[1, 0, 1, 0], [0, 0, 0, 1]])
    with pytest.raises(ValueError, match="n_active = 5 must be in 1..4"):
        top_nodes(np.zeros((1, 4)), 5)
    with pytest.raises(ValueError, match="whole multiple"):
        decision_steps(0.25, 0.1)
    with pytest.raises(ValueError, match="decision_period_s"):
        SchedulerSettings(decision_period_s=0.0)
    with pytest.raises(ValueError, match=r"expected \(n_envs, n_nodes\) = \(1, 4\)"):
        run_scheduled_episodes(saturated_config(), [1], lambda f: np.ones((1, 3), dtype=bool), decision_period_s=0.5)
    venv = SwarmVectorEnv(saturated_config(), n_envs=1)
    venv.reset(seed=[1])
    with pytest.raises(ValueError, match="active_nodes"):
        venv.step(np.zeros((1, 10, 2)), active_nodes=np.array([[0, 1, 2, 0]]))
    with pytest.raises(ValueError, match="batch = 3 must be in 1..len"):
        train_bandit(saturated_config(), SchedulerSettings(), [1, 2], batch=3, seed=0)


def test_declaration_cells_are_v2s_saturated_60s_groups():
    declaration = load_declaration(DEFAULT_DECLARATION)
    grid = load_grid_v2()
    saturated = []
    for scenario, horizon, channel in grid.groups:
        load = config_channel_load(grid.config(CellV2(scenario, horizon, channel, "simultaneous", None)))
        if horizon == 60.0 and load >= grid.saturated_at:
            saturated.append((scenario, horizon, channel))
    # every cell is a saturated 60 s group, every scenario of those is in, on its fewest slots
    assert set(declaration.cells) <= set(saturated)
    assert {c[0] for c in declaration.cells} == {c[0] for c in saturated}
    slots = {name: grid.channels[name]["radio_slots_per_step"] for name in grid.channels}
    for scenario, _, channel in declaration.cells:
        assert slots[channel] == min(slots[c] for s, _, c in saturated if s == scenario)
    from experiments.seeds import seed_range_use

    uses = {name: seed_range_use(r.start, r.stop - 1) for name, r in declaration.seeds.items()}
    assert uses == {"tuning": "tuning", "training": "tuning", "selection": "model selection", "test": "reported test set"}
    assert declaration.seeds["test"] == range(10200, 10220)  # v2's test seeds
    # the learned scheduler (one node at a time) and its baselines load the channel equally
    for cell in declaration.cells:
        loads = {s: config_channel_load(cell_config(declaration, cell, s)) for s in SCHEDULES}
        assert len({round(v, 9) for v in loads.values()}) == 1, loads


def test_a_bad_declaration_names_the_key(tmp_path):
    text = DEFAULT_DECLARATION.read_text().replace("objective: time_s", "objective: energy_j")
    (tmp_path / "bad.yml").write_text(text)
    with pytest.raises(ValueError, match="objective"):
        load_declaration(tmp_path / "bad.yml")


def test_the_example_trains_and_compares_in_seconds(capsys):
    """examples/train_scheduler.py runs as documented (tiny settings) and compares its three schedules."""
    import runpy
    from pathlib import Path

    example = runpy.run_path(str(Path(__file__).resolve().parents[1] / "examples" / "train_scheduler.py"))
    final = example["main"](["--steps", "20", "--train-episodes", "2"])
    assert set(final) == {"worst node first", "learned", "alternating timer"}
    assert all(0.0 < value < 5.0 for value in final.values())
    assert "learned weights" in capsys.readouterr().out


def test_report_runs_the_declared_family_with_bh(tmp_path):
    """On planted per-seed numbers: 1 cell x 3 tests x 5 endpoints = 15 tests; a large, steady
    time advantage of the learned scheduler survives BH, a zero difference does not."""
    from pathlib import Path

    from experiments.schedules_learned import cell_name, format_markdown, report
    from training.scheduler import write_json_atomic

    text = DEFAULT_DECLARATION.read_text()
    start = text.index("cells:\n")
    stop = text.index("inactive_mode:")
    text = text[:start] + "cells:\n  - {scenario: four_nodes_10, horizon_s: 60, channel: aloha3}\n" + text[stop:]
    (tmp_path / "declaration.yml").write_text(text)
    (tmp_path / "mechanisms_v2.yml").write_text(Path(load_grid_v2().path).read_text())  # v2's configs, beside it
    declaration = load_declaration(tmp_path / "declaration.yml")
    cell = declaration.cells[0]
    rng = np.random.default_rng(0)
    base = {"time_s": 50 + rng.normal(0, 2, 20), "deviation_m": 0.04 + rng.normal(0, 0.005, 20),
            "distance_m": 11 + rng.normal(0, 1, 20), "near_misses": 12 + rng.normal(0, 2, 20),
            "energy_j": 300 + rng.normal(0, 5, 20), "success": (rng.random(20) < 0.5).astype(float),
            "packet_delivery_ratio": np.full(20, 0.05)}
    numbers = {s: {k: v.tolist() for k, v in base.items()} for s in SCHEDULES}
    numbers["learned"]["time_s"] = (np.array(base["time_s"]) - 10 + rng.normal(0, 0.5, 20)).tolist()
    out = tmp_path / "out"
    name = cell_name(cell)
    entry = {"objective": [50.0, 0.04]}
    write_json_atomic(out / f"tune_{name}.json", {str(x): entry for x in declaration.intervals_s})
    write_json_atomic(out / f"select_{name}.json", {str(x): entry for x in declaration.periods_s})
    tested = {s: {"numbers": numbers[s], "load": 2.79, "wall_s": 1.0} for s in SCHEDULES}
    tested["learned"]["decision_period_s"] = declaration.periods_s[0]
    tested["tuned_timer"]["switch_interval_s"] = declaration.intervals_s[0]
    write_json_atomic(out / f"test_{name}.json", tested)
    BanditScheduler(SchedulerSettings(decision_period_s=declaration.periods_s[0])).save(
        out / f"scheduler_{name}_{declaration.periods_s[0]:g}s.json")
    result = report(declaration, out)
    assert result["multiplicity"]["tests"] == 15
    time_tests = [c["difference"]["time_s"] for c in result["comparisons"]]
    assert all(block["bh"] and block["mean"] < -8 for block in time_tests)
    energy_tests = [c["difference"]["energy_j"] for c in result["comparisons"]]
    assert not any(block["bh"] for block in energy_tests)  # identical numbers: difference 0
    assert result["multiplicity"]["survive"] == 3
    assert "learned - tuned_timer" in format_markdown(result)
