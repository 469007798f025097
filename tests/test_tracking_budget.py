"""The moving formation's error budget: its ablations (experiments/tracking/budget.py, the oracle
feed-forward, config overrides), the slot-error measurements and the known-speed feed-forward."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from baselines.potential_field import known_beacon_speed_mps, to_known_speed
from experiments.tracking import budget, episodes
from swarm_env.scenarios import scenario_config

SHORT = episodes.Settings(formation_duration_s=3.0, formation_settle_s=1.0)


def test_to_known_speed_keeps_the_direction_and_drops_estimates_without_one():
    velocity = np.array([[0.003, 0.004], [0.001, 0.0], [0.0, 0.0], [-0.06, 0.08]])
    out = to_known_speed(velocity, 0.03, 0.002)
    np.testing.assert_allclose(out, [[0.018, 0.024], [0.0, 0.0], [0.0, 0.0], [-0.018, 0.024]])


def test_known_beacon_speed_is_the_configs_one_speed():
    assert known_beacon_speed_mps(scenario_config("moving_four_nodes_10")) == 0.03
    assert known_beacon_speed_mps(scenario_config("four_nodes_10")) == 0.0
    config = scenario_config("moving_four_nodes_10")
    nodes = (dataclasses.replace(config.formation.nodes[0], beacon_speed_mps=0.05), *config.formation.nodes[1:])
    mixed = dataclasses.replace(config, formation=dataclasses.replace(config.formation, nodes=nodes))
    with pytest.raises(ValueError, match="feedforward_known_speed"):
        known_beacon_speed_mps(mixed)


def test_the_oracle_feeds_the_true_slot_velocity():
    estimated = episodes.run_formation(0.0, 0.0, "adaptive", 1000, settings=SHORT, controller="potential-field")
    oracle = episodes.run_formation(0.0, 0.0, "adaptive", 1000, settings=SHORT, controller="potential-field",
                                    oracle_feedforward=True)
    assert oracle["slot_velocity_error_mps"] == 0.0 and oracle["oracle_feedforward"] is True
    assert estimated["slot_velocity_error_mps"] > 0.001
    assert oracle["error_pct"] != estimated["error_pct"]
    with pytest.raises(ValueError, match="no slot-velocity estimator"):
        episodes.run_formation(0.0, 0.0, "adaptive", 1000, settings=SHORT, controller="behavior-based",
                               oracle_feedforward=True)


def test_without_noise_the_observed_slot_vector_is_the_true_one():
    ideal = episodes.run_formation(0.0, 0.0, "adaptive", 1000, settings=SHORT, controller="potential-field",
                                   config_overrides={"noise": False})
    noisy = episodes.run_formation(0.0, 0.0, "adaptive", 1000, settings=SHORT, controller="potential-field")
    assert ideal["sensed_slot_error_m"] < 1e-6 and ideal["config_overrides"] == {"noise": False}
    assert noisy["sensed_slot_error_m"] > 0.005


def test_budget_summarises_every_row_and_resumes_without_rerunning(tmp_path, monkeypatch):
    out = tmp_path / "budget.json"
    argv = ["--out", str(out), "--rows", "base,static", "--episodes", "2", "--duration-s", "2", "--settle-s", "1"]
    assert budget.main(argv) == 0
    doc = json.loads(out.read_text())
    assert [(r["row"], r["error_pct"]["n"], r["seeds"]) for r in doc["rows"]] == [("base", 2, [1000, 1001]), ("static", 2, [1000, 1001])]
    assert "tuning" in doc["meta"]["seeds"]
    for row in doc["rows"]:
        per_seed = [doc["episodes"][f"potential-field@tuned|{row['row']}|{s}"]["error_pct"] for s in (1000, 1001)]
        assert row["error_pct_per_seed"] == per_seed and row["error_pct"]["mean"] == pytest.approx(np.mean(per_seed))

    def no_new_episodes(*args, **kwargs):
        raise AssertionError("a finished episode ran again")

    monkeypatch.setattr(budget, "run_formation", no_new_episodes)
    assert budget.main(argv) == 0
    with pytest.raises(SystemExit):
        budget.main(["--out", str(out), "--rows", "nonsense"])


def test_budget_file_collects_several_runs_of_one_window(tmp_path):
    out = tmp_path / "budget.json"
    common = ["--out", str(out), "--rows", "base", "--episodes", "1", "--duration-s", "2", "--settle-s", "1"]
    assert budget.main(common) == 0
    assert budget.main([*common, "--controllers", "potential-field"]) == 0
    doc = json.loads(out.read_text())
    assert [r["controller"] for r in doc["rows"]] == ["potential-field@tuned", "potential-field"]
    assert len(doc["meta"]["commands"]) == 2
    with pytest.raises(SystemExit):  # another window would mix two experiments in one file
        budget.main(["--out", str(out), "--rows", "base", "--episodes", "1", "--duration-s", "3", "--settle-s", "1"])


def _lockstep(scenario: str, variant: dict, steps: int, noise: bool = False):
    """Actions of the tuned controller and of it with ``variant``, on one observation stream
    (the env driven by the first); the controllers' state is built from observations only."""
    from baselines.potential_field import PotentialFieldController
    from experiments.policies import preset_gains
    from swarm_env.env import SwarmEnv

    config = scenario_config(scenario).with_overrides(noise=noise)
    env = SwarmEnv(config)
    gains = preset_gains("potential-field", "tuned")
    plain = PotentialFieldController(env.obs_layout, config, gains)
    other = PotentialFieldController(env.obs_layout, config, dataclasses.replace(gains, **variant))
    obs, _ = env.reset(seed=1000)
    plain.reset(config.n_robots, 1000)
    other.reset(config.n_robots, 1000)
    for _ in range(steps):
        rows = np.stack([obs[a] for a in env.possible_agents])
        a, b = plain.act(rows), other.act(rows)
        active = np.asarray(env.obs_layout.get(rows, "node_active")) > 0.5
        yield a, b, active, plain.feedforward_world_mps
        obs, *_ = env.step(dict(zip(env.possible_agents, a)))


def test_known_speed_on_static_beacons_is_the_controller_without_feed_forward():
    # Static beacons have a known speed of 0: the feed-forward is then exactly off, even where
    # the noisy estimate passes the dead band (as it does for the plain controller here).
    off = list(_lockstep("four_nodes_10", {"feedforward_gain": 0.0}, 300, noise=True))
    known = list(_lockstep("four_nodes_10", {"feedforward_known_speed": True}, 300, noise=True))
    for (_, b_off, _, _), (_, b_known, _, _) in zip(off, known):
        np.testing.assert_array_equal(b_off, b_known)
    assert any(np.any(ff != 0.0) for _, _, _, ff in known)


def test_turn_compensation_divides_inactive_robots_turns_only():
    seen_inactive = False
    for a, b, active, ff in _lockstep("moving_four_nodes_10", {"feedforward_compensate_turn": True}, 80):
        carried = np.hypot(ff[:, 0], ff[:, 1]) > 0
        np.testing.assert_array_equal(a[:, 0], b[:, 0])  # speeds unchanged
        np.testing.assert_array_equal(a[active | ~carried], b[active | ~carried])
        rows = ~active & carried
        np.testing.assert_allclose(b[rows, 1], np.clip(a[rows, 1] / 0.25, -1.0, 1.0), rtol=1e-6, atol=1e-7)
        seen_inactive |= bool(np.any(rows & (np.abs(a[:, 1]) > 1e-3)))
    assert seen_inactive
