"""The declared stopping rule (training/stopping.py, issue 33 item 5): closed-form verdicts at
every boundary (window start inclusive, the minimum budget, the improvement threshold), the
option's validation, the run loop's record, and a tiny SB3 run that stops on a planted plateau."""

from __future__ import annotations

import argparse

import pytest
import yaml

from training.run_folder import RunFolder
from training.stopping import StopRule, StopRuleMet, parse_stop_rule, stop_verdict

STEPS = [100, 200, 300, 400, 500, 600, 700, 800, 900, 1000]
RULE = StopRule(min_timesteps=0, window_fraction=0.2, min_improvement=0.05)


def test_a_plateau_stops_and_the_verdict_has_the_window_figures():
    deviations = [2.0, 1.5, 1.2, 1.1, 1.05, 1.02, 1.01, 1.0, 0.99, 0.97]
    verdict = stop_verdict(STEPS, deviations, RULE)
    # window start 1000 - 0.2 * 1000 = 800; best up to 800 is 1.0, best now 0.97: 3 % < 5 %
    assert verdict["reason"] == "stop_rule" and verdict["at_timesteps"] == 1000
    assert verdict["window_from_timesteps"] == 800
    assert verdict["best_deviation_m_at_window_start"] == 1.0 and verdict["best_deviation_m"] == 0.97
    assert verdict["improvement"] == pytest.approx(0.03)


def test_an_improvement_of_exactly_the_threshold_goes_on_and_just_below_stops():
    base = [2.0, 1.5, 1.2, 1.1, 1.05, 1.02, 1.01, 1.0, 0.99]
    assert stop_verdict(STEPS, [*base, 0.9375], StopRule(0, 0.2, 0.0625)) is None  # 6.25 % == threshold: exact in binary
    assert stop_verdict(STEPS, [*base, 0.9375 + 2**-20], StopRule(0, 0.2, 0.0625)) is not None


def test_the_row_at_the_window_start_belongs_to_the_past():
    # the row at exactly 800 (= 1000 - 200) sets best(W) = 1.0; were it left out, best(W) = 3.0
    deviations = [3.0] * 7 + [1.0, 0.99, 0.98]
    assert stop_verdict(STEPS, deviations, RULE)["best_deviation_m_at_window_start"] == 1.0
    # and a row just after the window start is in the window: best(W) is the older 3.0, no stop
    late = [101, 200, 300, 400, 500, 600, 700, 801, 900, 1000]
    assert stop_verdict(late, deviations, RULE) is None


def test_the_rule_waits_for_the_minimum_budget():
    flat = [1.0] * len(STEPS)
    assert stop_verdict(STEPS, flat, StopRule(1001, 0.2, 0.05)) is None
    assert stop_verdict(STEPS, flat, StopRule(1000, 0.2, 0.05))["at_timesteps"] == 1000  # at the minimum: may stop


def test_without_a_row_before_the_window_the_rule_cannot_judge():
    assert stop_verdict([], [], RULE) is None
    assert stop_verdict([1000], [1.0], RULE) is None  # window start 800: no row at or before it
    assert stop_verdict([800, 1000], [1.0, 1.0], RULE)["improvement"] == 0.0


def test_the_best_so_far_counts_not_the_last_row():
    # the last row is worse than the window start's best, but the window's best improved by 20 %
    assert stop_verdict(STEPS, [1.0] * 8 + [0.8, 1.3], RULE) is None
    # a zero deviation cannot improve: stop
    assert stop_verdict(STEPS, [1.0] * 7 + [0.0, 0.0, 0.0], RULE)["improvement"] == 0.0


def test_mismatched_lengths_are_refused():
    with pytest.raises(ValueError, match="one each per evaluation"):
        stop_verdict([1, 2], [1.0], RULE)


@pytest.mark.parametrize(("value", "message"), [
    (5, "must be null or a mapping"),
    ({"window": 0.2}, "unknown key"),
    ({"min_timesteps": -1}, "min_timesteps = -1 is invalid"),
    ({"min_timesteps": 2.5}, "min_timesteps = 2.5 is invalid"),
    ({"window_fraction": 1.0}, r"window_fraction = 1.0 is invalid: must be a number in \(0, 1\)"),
    ({"window_fraction": 0}, "window_fraction = 0 is invalid"),
    ({"min_improvement": 1.0}, r"min_improvement = 1.0 is invalid: must be a number in \[0, 1\)"),
    ({"min_improvement": True}, "min_improvement = True is invalid"),
])
def test_bad_rules_are_refused_naming_the_key(value, message):
    with pytest.raises(ValueError, match=message):
        parse_stop_rule(value)


def test_rule_defaults_and_off():
    assert parse_stop_rule(None) is None
    assert parse_stop_rule({}) == StopRule(0, 0.2, 0.05)
    assert parse_stop_rule({"min_timesteps": 20_000_000}).min_timesteps == 20_000_000


def test_hyperparameter_checks_take_the_rule_per_backend():
    from training.hyperparameters import HYPERPARAMS_FILE, RLLIB_RULES, check_hyperparams, read_table

    sb3 = read_table(HYPERPARAMS_FILE, "one_node_4")
    sb3["eval"]["stop_rule"] = {"min_timesteps": 10}
    check_hyperparams(sb3)
    sb3["eval"]["stop_rule"] = 3
    with pytest.raises(ValueError, match="eval.stop_rule = 3 is invalid"):
        check_hyperparams(sb3)
    rllib = read_table(HYPERPARAMS_FILE.with_name("rllib.yml"), "one_node_4")
    rllib["eval"]["stop_rule"] = {}
    with pytest.raises(ValueError, match="the rllib backend evaluates only its final policy"):
        check_hyperparams(rllib, RLLIB_RULES)


# -- the run loop ---------------------------------------------------------------------------------


def _fake_run(tmp_path, hp, verdict_at=None):
    import swarm_env
    from training.run_loop import RunSpec, resolved_args, run
    from training.train import build_parser

    class Learner:
        saves_on_interrupt = False
        steps = 0

        @property
        def timesteps(self):
            return self.steps

        def learn(self, timesteps):
            while self.steps < timesteps:
                self.steps += 10
                if verdict_at is not None and self.steps >= verdict_at:
                    raise StopRuleMet({"reason": "stop_rule", "at_timesteps": self.steps})

        def save(self, folder):
            folder.write_text("model.txt", "x\n")
            folder.record_saved("model.txt")

        def timing(self, learn_wall_s, wall_s):
            return {"agent_steps": self.steps}

        def summary(self, timing, folder):
            return []

        def close(self):
            pass

    class Backend:
        name = "fake"

        def prepare(self, spec, folder):
            return Learner()

    argv = ["--timesteps", "100", "--out", str(tmp_path / "run")]
    args: argparse.Namespace = build_parser().parse_args(argv)
    spec = RunSpec(args=args, configs=[swarm_env.make_config("one_node_4")], hp=hp,
                   resolved_args=resolved_args(args), algo="fake")
    run(Backend(), spec, argv)
    return RunFolder.read(tmp_path / "run").status


def test_the_run_loop_records_why_the_run_stopped(tmp_path):
    status = _fake_run(tmp_path / "a", {"eval": {"stop_rule": {"min_timesteps": 0}}}, verdict_at=40)
    assert status["state"] == "complete" and status["timesteps"] == 40
    assert status["stop"] == {"reason": "stop_rule", "at_timesteps": 40}
    status = _fake_run(tmp_path / "b", {"eval": {"stop_rule": {"min_timesteps": 0}}})
    assert status["stop"] == {"reason": "cap", "at_timesteps": 100,
                              "rule": {"min_timesteps": 0, "window_fraction": 0.2, "min_improvement": 0.05}}
    assert "stop" not in _fake_run(tmp_path / "c", {"eval": {}})  # off: status.yml as before


# -- a tiny SB3 run on a planted plateau ------------------------------------------------------------


def test_a_tiny_sb3_run_with_the_rule_stops_on_a_plateau(tmp_path, monkeypatch):
    pytest.importorskip("stable_baselines3")
    from swarm_env.metrics import SCORED_METRICS
    from training import selection
    from training import train as train_cli
    from training.hyperparameters import HYPERPARAMS_FILE

    # every evaluation scores the same: a plateau from the first row on
    plateau = {**{name: 1.0 for name in SCORED_METRICS}, "deviation_m": 0.5, "min_separation_m": 1.0}
    monkeypatch.setattr(selection, "policy_scores", lambda config, controller, seeds, label: dict(plateau))
    table = yaml.safe_load(HYPERPARAMS_FILE.read_text())
    table["default"]["eval"]["stop_rule"] = {"min_timesteps": 256, "window_fraction": 0.2, "min_improvement": 0.05}
    hyperparams = tmp_path / "hp.yml"
    hyperparams.write_text(yaml.safe_dump(table))
    out = tmp_path / "run"
    train_cli.main(["--scenario", "one_node_4", "--timesteps", "6400", "--n-envs", "1", "--seed", "0", "--out", str(out),
                    "--set", "max_cycles=20", "--hyperparams", str(hyperparams), "--hp", "ppo.n_steps=16",
                    "--hp", "ppo.batch_size=64", "--hp", "ppo.n_epochs=1", "--hp", "eval.freq_timesteps=64",
                    "--hp", "eval.episodes=1", "--no-progress", "--no-tb"])
    records = RunFolder.read(out)
    # evaluations at 64, 128, 192, 256 robot-steps; at 256 (the minimum) the window starts at 204.8,
    # rows 64-192 are before it, and the flat deviation improved by 0 %: the rule stops the run there
    assert [row["timesteps"] for row in records.evaluations["evaluations"]] == [64, 128, 192, 256]
    assert records.status["state"] == "complete" and records.status["timesteps"] == 256
    assert records.status["stop"]["reason"] == "stop_rule" and records.status["stop"]["improvement"] == 0.0
    assert (out / "model.zip").is_file()


def test_a_tiny_benchmarl_run_with_the_rule_stops_on_a_plateau(tmp_path, monkeypatch):
    pytest.importorskip("benchmarl")
    from swarm_env.metrics import SCORED_METRICS
    from training import selection
    from training import train as train_cli
    from training.benchmarl_backend import HYPERPARAMS_FILE

    plateau = {**{name: 1.0 for name in SCORED_METRICS}, "deviation_m": 0.5, "min_separation_m": 1.0}
    monkeypatch.setattr(selection, "policy_scores", lambda config, controller, seeds, label: dict(plateau))
    table = yaml.safe_load(HYPERPARAMS_FILE.read_text())
    table["default"]["eval"]["stop_rule"] = {"min_timesteps": 960, "window_fraction": 0.2, "min_improvement": 0.05}
    hyperparams = tmp_path / "hp.yml"
    hyperparams.write_text(yaml.safe_dump(table))
    out = tmp_path / "run"
    # batches of 80 frames x 4 robots = 320 robot-steps, an evaluation after each
    assert train_cli.main([
        "--backend", "benchmarl", "--algo", "mappo", "--scenario", "one_node_4", "--timesteps", "6400", "--seed", "0",
        "--out", str(out), "--hyperparams", str(hyperparams), "--hp", "experiment.on_policy_collected_frames_per_batch=80",
        "--hp", "experiment.on_policy_minibatch_size=40", "--hp", "experiment.on_policy_n_minibatch_iters=1",
        "--hp", "experiment.evaluation=false", "--n-envs", "4", "--set", "max_cycles=20", "--no-progress", "--no-tb",
        "--hp", "eval.freq_timesteps=320", "--hp", "eval.episodes=1"]) == 0
    records = RunFolder.read(out)
    # rows at 320, 640, 960: at 960 the window starts at 768, two rows before it, 0 % better: stop
    assert [row["timesteps"] for row in records.evaluations["evaluations"]] == [320, 640, 960]
    assert records.status["state"] == "complete" and records.status["timesteps"] == 960
    assert records.status["stop"]["reason"] == "stop_rule"
    assert (out / "policy.pt").is_file()
