"""Evaluation machinery: policy specs and episodes of them, jobs, swarm-eval CLI, plots, animation, paper runner."""

from __future__ import annotations

import csv
import dataclasses
import json
import subprocess
import sys
import time
from importlib.metadata import EntryPoint
from pathlib import Path

import numpy as np
import pytest

import swarm_env
from experiments import evaluate as ev
from experiments import paper, policies
from experiments.configs import build_config
from experiments.jobs import split_jobs
from experiments.policies import run_episode

REPO = Path(__file__).resolve().parents[1]
METRIC_KEYS = [
    "deviation_m",
    "deviation_opt_m",
    "shape_error_m",
    "convergence_time_s",
    "success_rate",
    "distance_travelled_m",
    "near_miss_events",
    "collisions",
    "min_separation_m",
    "inter_node_stability_m",
    "energy_j",
    "packet_delivery_ratio",
    "age_of_information_s",
]


def _strict_json(text: str):
    def reject(name):
        raise AssertionError(f"non-standard JSON constant {name}")

    return json.loads(text, parse_constant=reject)


# ----------------------------------------------------------------------------------------------
# episodes of policy specs
# ----------------------------------------------------------------------------------------------


def test_episode_is_deterministic_and_seed_dependent():
    config = swarm_env.make_config("four_nodes_10", max_cycles=80)
    a = run_episode(config, "random", 7)
    b = run_episode(config, "random", 7)
    c = run_episode(config, "random", 8)
    assert a.equals(b)
    assert not a.equals(c)
    assert not np.array_equal(a.positions_m, c.positions_m)
    n, nodes = config.n_robots, config.n_nodes
    assert a.positions_m.shape == (81, n, 2) and a.slots_m.shape == (81, n, 2)
    assert a.headings_rad.shape == (81, n) and a.ghost_m.shape == (81, nodes, 2)
    assert a.commands.shape == (80, n, 2) and a.active_nodes.shape == (80, nodes)
    assert a.near_miss_t.shape == (80,) and a.min_separation_t.shape == (81,)
    assert a.links_start.ndim == 2 and a.links_start.shape[1] == 2
    assert np.all(a.links_start[:, 0] < a.links_start[:, 1])
    # alternating activation: exactly one node active per step, and commands stay in [-1, 1]
    assert np.all(a.active_nodes.sum(axis=1) == 1)
    assert np.all(np.abs(a.commands) <= 1.0)
    # the summary is computed from the recorded arrays
    assert a.summary.distance_travelled_m == pytest.approx(
        np.linalg.norm(np.diff(a.positions_m, axis=0), axis=2).sum()
    )
    assert a.summary.near_miss_events == a.near_miss_t.sum()
    assert a.summary.min_separation_m == a.min_separation_t.min()


@pytest.mark.parametrize(
    "scenario, policy, overrides",
    [
        ("four_nodes_10", "potential-field", {}),
        ("dense_20", "leader-follower", {}),
        ("four_nodes_10", "random", {}),  # rows share a stream: run one by one
        ("four_nodes_10", "potential-field", {"terminate_on_success": True, "convergence_tol_m": 0.08}),
        ("moving_four_nodes_10", "potential-field", {"dynamics": "dynamic"}),
    ],
)
def test_batched_episodes_are_the_single_episodes(scenario, policy, overrides):
    config = swarm_env.make_config(scenario, **overrides)
    seeds = [0, 1, 5]
    batched = policies.run_episodes(config, policy, seeds, max_steps=300)
    assert [r.seed for r in batched] == seeds
    for seed, result in zip(seeds, batched):
        assert result.equals(run_episode(config, policy, seed, max_steps=300))
    if "terminate_on_success" in overrides:  # copies that end early stop recording there
        assert len({r.n_steps for r in batched}) > 1, [r.n_steps for r in batched]


def test_split_jobs_covers_the_seeds_once_in_order():
    config = swarm_env.make_config("one_node_4")
    jobs = split_jobs(config, "zero", 5, 7, workers=3)
    assert [list(job.seeds) for job in jobs] == [[5, 6], [7, 8], [9, 10, 11]]
    assert [list(job.seeds) for job in split_jobs(config, "zero", 0, 2, workers=4)] == [[0], [1]]


def test_episode_max_steps_and_frames():
    config = swarm_env.make_config("one_node_4")
    r = run_episode(config, "zero", 0, max_steps=5, record_frames=True)
    assert r.n_steps == 5 and r.duration_s == pytest.approx(0.5)
    assert len(r.frames) == 6 and r.frames[0].dtype == np.uint8 and r.frames[0].ndim == 3
    # zero commands: nobody moves
    assert r.summary.distance_travelled_m == 0.0


def test_unknown_policy_lists_valid_forms():
    config = swarm_env.make_config("one_node_4", max_cycles=5)
    with pytest.raises(ValueError, match=r"valid policies: .*random.*zero.*ppo:PATH"):
        run_episode(config, "no-such-controller", 0)
    with pytest.raises(ValueError, match="unknown policy prefix 'sac'"):
        run_episode(config, "sac:/tmp", 0)


def test_ppo_hook_errors_clearly(tmp_path, monkeypatch):
    config = swarm_env.make_config("one_node_4", max_cycles=5)
    missing = tmp_path / "nope.zip"
    with pytest.raises(FileNotFoundError, match="nope.zip.*does not exist"):
        run_episode(config, f"ppo:{missing}", 0)
    model = tmp_path / "model.zip"
    model.write_bytes(b"not really a model")
    # an entry point whose module is missing (e.g. a loader package uninstalled)
    broken = EntryPoint(name="ppo", value="training._no_such_loader_module:load_policy", group=policies.LOADER_GROUP)
    monkeypatch.setattr(policies, "_registered", {})
    monkeypatch.setattr(policies, "_entry_points", lambda: {"ppo": broken})
    with pytest.raises(ValueError, match=r"prefix 'ppo'.*training._no_such_loader_module:load_policy.*failed to load"):
        run_episode(config, f"ppo:{model}", 0)
    # no loader at all for the prefix: the spec is refused before anything runs
    monkeypatch.setattr(policies, "_entry_points", dict)
    with pytest.raises(ValueError, match=r"unknown policy prefix 'ppo'.*valid policies: a controller name \(.*zero\)"):
        run_episode(config, f"ppo:{model}", 0)


def test_ppo_prefix_comes_from_the_entry_point_group():
    from importlib.metadata import entry_points

    (point,) = [p for p in entry_points(group=policies.LOADER_GROUP) if p.name == "ppo"]
    assert point.value == "training.policies:load_policy"
    assert "ppo" in policies.loader_prefixes() and "ppo:PATH" in policies.policy_forms()


def test_register_loader_checks_its_arguments(monkeypatch):
    monkeypatch.setattr(policies, "_registered", {})
    with pytest.raises(ValueError, match="without ':'"):
        policies.register_loader("a:b", lambda path, env: None)
    with pytest.raises(ValueError, match="not callable"):
        policies.register_loader("sac", "not a function")
    policies.register_loader("sac", lambda path, env: None)
    assert "sac" in policies.loader_prefixes()


def test_ppo_hook_uses_registered_loader(tmp_path, monkeypatch):
    from baselines.trivial import ZeroController

    model = tmp_path / "model.zip"
    model.write_bytes(b"x")
    seen = []

    def loader(path, env):
        seen.append((path, env.num_agents_total))
        return ZeroController(env.obs_layout, env.config)

    monkeypatch.setattr(policies, "_registered", {})
    policies.register_loader("ppo", loader)
    r = run_episode(swarm_env.make_config("one_node_4", max_cycles=5), f"ppo:{model}", 3)
    assert seen == [(str(model), 4)]
    assert r.policy == f"ppo:{model}" and r.summary.distance_travelled_m == 0.0


# ----------------------------------------------------------------------------------------------
# NAME[FIELD=VALUE,...]: gains of a scripted controller
# ----------------------------------------------------------------------------------------------


def _same_episode(a, b) -> bool:
    """Bitwise equality of two episodes whose labels (the specs as typed) differ."""
    return a.equals(dataclasses.replace(b, policy=a.policy))


def test_gains_spec_parses_onto_the_controllers_defaults():
    from baselines.potential_field import PotentialFieldGains

    name, gains = policies.policy_gains("potential-field[cruise_speed_mps=0.08, clearance_m=0.15]")
    assert name == "potential-field"
    assert gains == PotentialFieldGains(cruise_speed_mps=0.08, clearance_m=0.15)
    # values take the field's type: 1 -> 1.0 (float field), 20.0 -> 20 (int), YAML booleans
    _, gains = policies.policy_gains("potential-field[cruise_speed_mps=1,memory_hold_steps=20.0,feedforward_compensate_inactive=false]")
    assert type(gains.cruise_speed_mps) is float and gains.cruise_speed_mps == 1.0
    assert type(gains.memory_hold_steps) is int and gains.memory_hold_steps == 20
    assert gains.feedforward_compensate_inactive is False
    # the cautious variant keeps its own caution_start_m unless it is given
    _, cautious = policies.policy_gains("potential-field-cautious[clearance_m=0.09]")
    assert cautious == PotentialFieldGains(caution_start_m=0.35, clearance_m=0.09)
    assert policies.policy_gains("potential-field-cautious[caution_start_m=0.5]")[1].caution_start_m == 0.5
    # other forms are not gains specs
    for spec in ("potential-field", "ppo:runs/x[1]/model.zip"):
        assert policies.policy_gains(spec) is None
    for spec in ("potential-field[clearance_m=0.15]", "leader-follower[memory_hold_steps=0]", "potential-field[]"):
        policies.validate_policy_spec(spec)
        assert policies.policy_spec_error(spec) is None
    # gains_spec writes what policy_gains reads back exactly
    spec = policies.gains_spec("potential-field", cruise_speed_mps=0.1 + 0.2, clearance_m=0.12, tracker_gate_m=float("inf"))
    assert spec == "potential-field[cruise_speed_mps=0.30000000000000004,clearance_m=0.12,tracker_gate_m=.inf]"
    _, gains = policies.policy_gains(spec)
    assert (gains.cruise_speed_mps, gains.clearance_m, gains.tracker_gate_m) == (0.1 + 0.2, 0.12, float("inf"))
    # with config overrides after it: the gains stay in the policy, the overrides in the entry
    entry = ev.parse_policy("potential-field[clearance_m=0.15,cruise_speed_mps=0.08]@activation=simultaneous,max_cycles=30")
    assert entry.policy == "potential-field[clearance_m=0.15,cruise_speed_mps=0.08]"
    assert dict(entry.overrides) == {"activation": "simultaneous", "max_cycles": 30}


@pytest.mark.parametrize(
    "spec, named",
    [
        ("potential-feld[clearance_m=0.1]", ["unknown controller 'potential-feld'", "potential-field-cautious"]),
        ("zero[clearance_m=0.1]", ["'zero' has no gains", "controllers with gains: behavior-based"]),
        ("potential-field[clearence_m=0.1]", ["'clearence_m' is not a gain of potential-field", "allowed: cruise_speed_mps",
                                              "clearance_m", "caution_start_m"]),
        ("potential-field[clearance_m=abc]", ["clearance_m = 'abc' is invalid", "expected a number"]),
        ("potential-field[clearance_m=true]", ["clearance_m = True is invalid"]),
        ("potential-field[clearance_m=.nan]", ["clearance_m = nan is invalid"]),
        ("potential-field[memory_hold_steps=1.5]", ["memory_hold_steps = 1.5 is invalid", "whole number"]),
        ("potential-field[feedforward_compensate_inactive=1]", ["feedforward_compensate_inactive = 1", "true or false"]),
        ("potential-field[clearance_m=0.1,clearance_m=0.2]", ["clearance_m is given twice"]),
        ("potential-field[clearance_m]", ["'clearance_m' is not KEY=VALUE"]),
        ("potential-field[caution_start_m=0.1]", ["caution_start_m = 0.1", "caution_stop_m"]),
        ("potential-field[clearance_m=0.1", ["must end with ']'"]),
        ("[clearance_m=0.1]", ["names no controller"]),
    ],
)
def test_bad_gains_spec_is_one_line_naming_the_field(spec, named):
    with pytest.raises(ValueError) as info:
        policies.validate_policy_spec(spec)
    message = str(info.value)
    assert "\n" not in message and spec in message
    for text in named:
        assert text in message
    assert policies.policy_spec_error(spec) == message


def test_bad_gains_spec_stops_the_cli_before_any_episode(capsys, monkeypatch):
    monkeypatch.setattr(ev, "evaluate", lambda *a, **k: pytest.fail("episodes ran despite a bad gains spec"))
    with pytest.raises(SystemExit) as info:
        ev.main(["--policy", "potential-field", "--policy", "potential-field[cruise_speed=0.1]", "--episodes", "1"])
    assert info.value.code == 2
    assert "'cruise_speed' is not a gain of potential-field" in capsys.readouterr().err


def test_gains_spec_at_the_defaults_is_the_plain_controller_bit_for_bit():
    config = swarm_env.make_config("four_nodes_10", max_cycles=60)
    for plain, spelled in (
        ("potential-field", "potential-field[cruise_speed_mps=0.1,clearance_m=0.12]"),
        ("potential-field-cautious", "potential-field-cautious[clearance_m=0.12,caution_start_m=0.35]"),
    ):
        assert _same_episode(run_episode(config, plain, 10000), run_episode(config, spelled, 10000)), spelled
    # and batched (the path swarm-eval frontier's jobs take)
    plain = policies.run_episodes(config, "potential-field", [10000, 10001])
    spelled = policies.run_episodes(config, "potential-field[cruise_speed_mps=0.1]", [10000, 10001])
    assert all(_same_episode(a, b) for a, b in zip(plain, spelled))


def test_gains_spec_reaches_the_controller_and_changes_the_episode():
    from baselines.potential_field import CautiousPotentialFieldController

    config = swarm_env.make_config("four_nodes_10", max_cycles=40)
    env = swarm_env.SwarmEnv(config)
    try:
        controller = policies.make_policy("potential-field-cautious[clearance_m=0.09,cruise_speed_mps=0.13]", env)
    finally:
        env.close()
    assert isinstance(controller, CautiousPotentialFieldController)
    assert (controller.gains.clearance_m, controller.gains.cruise_speed_mps, controller.gains.caution_start_m) == (0.09, 0.13, 0.35)
    slow = run_episode(config, "potential-field[cruise_speed_mps=0.06]", 10000)
    fast = run_episode(config, "potential-field[cruise_speed_mps=0.16]", 10000)
    assert fast.summary.distance_travelled_m > 1.5 * slow.summary.distance_travelled_m
    assert slow.policy == "potential-field[cruise_speed_mps=0.06]"  # the label is the spec as typed


# ----------------------------------------------------------------------------------------------
# parsing
# ----------------------------------------------------------------------------------------------


def test_parse_policy_overrides():
    e = ev.parse_policy("potential-field@activation=simultaneous,switch_interval_s=2.5,activation_order=[0, 2, 1, 3]")
    assert e.policy == "potential-field"
    assert e.label == "potential-field@activation=simultaneous,switch_interval_s=2.5,activation_order=[0, 2, 1, 3]"
    assert dict(e.overrides) == {"activation": "simultaneous", "switch_interval_s": 2.5, "activation_order": [0, 2, 1, 3]}
    assert ev.parse_policy("ppo:runs/a@b/model.zip") == ev.PolicyEntry("ppo:runs/a@b/model.zip", "ppo:runs/a@b/model.zip")
    config = build_config("four_nodes_10", [("activation", "alternating"), *e.overrides])
    assert config.activation.activation.value == "simultaneous"  # the later override wins
    # the config holds the tuple (SwarmConfig.with_overrides converts the list) and stays hashable
    assert config.activation.switch_interval_s == 2.5 and config.activation.activation_order == (0, 2, 1, 3)
    assert hash(config) == hash(build_config("four_nodes_10", [("activation_order", (0, 2, 1, 3)), *e.overrides]))
    assert build_config("four_nodes_10", [("n_robots", 20)]).n_robots == 20
    with pytest.raises(ValueError, match="unknown config field 'bogus'"):
        build_config("one_node_4", [("bogus", 1)])


# ----------------------------------------------------------------------------------------------
# the CLI
# ----------------------------------------------------------------------------------------------


def test_cli_end_to_end(tmp_path):
    out_json, out_csv = tmp_path / "out.json", tmp_path / "sub" / "out.csv"
    cmd = [
        sys.executable, "-m", "experiments.evaluate",
        "--policy", "zero", "--policy", "random", "--policy", "zero@max_cycles=30",
        "--scenario", "one_node_4", "--episodes", "2", "--seed", "5",
        "--json", str(out_json), "--csv", str(out_csv), "--no-progress",
    ]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "deviation, own slot (m)" in proc.stdout and "converged fraction" in proc.stdout

    data = _strict_json(out_json.read_text())
    assert list(data)[:5] == ["scenario", "episodes", "seed", "command", "overrides"]
    assert "baselines/trivial.py" in data["provenance"]["source_sha256_16"]
    assert (data["scenario"], data["episodes"], data["seed"]) == ("one_node_4", 2, 5)
    assert data["command"].startswith("swarm-eval --policy zero")
    assert list(data["policies"]) == ["zero", "random", "zero@max_cycles=30"]
    for label, block in data["policies"].items():
        assert [k for k in block if k != "spec"] == METRIC_KEYS, label
        for key in METRIC_KEYS:
            assert set(block[key]) >= {"mean", "ci95"} and len(block[key]["ci95"]) == 2
    zero = data["policies"]["zero"]
    assert zero["distance_travelled_m"]["mean"] == 0.0
    # nobody moves, nobody converges: censored, never dropped
    assert zero["success_rate"]["mean"] == 0.0 and zero["convergence_time_s"]["mean"] is None
    assert zero["convergence_time_s"]["restricted_mean"] == pytest.approx(60.0)
    assert zero["convergence_time_s"]["median"] is None  # nobody converged: the median is beyond the horizon
    assert data["policies"]["zero@max_cycles=30"]["convergence_time_s"]["horizon_s"] == pytest.approx(3.0)
    assert data["policies"]["random"]["distance_travelled_m"]["mean"] > 0

    with open(out_csv) as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 3 * 2
    assert [r["seed"] for r in rows[:2]] == ["5", "6"]  # paired seeds: seed + k
    assert {r["steps"] for r in rows if r["policy"] == "zero@max_cycles=30"} == {"30"}
    assert {r["policy"] for r in rows} == {"zero", "random", "zero@max_cycles=30"}


def test_workers_give_identical_results():
    entries = [ev.parse_policy("random"), ev.parse_policy("random@activation=simultaneous")]
    kwargs = dict(episodes=2, seed=11, overrides=[("max_cycles", 60)], progress=False)
    serial = ev.evaluate(entries, "four_nodes_10", workers=1, **kwargs)
    parallel = ev.evaluate(entries, "four_nodes_10", workers=2, **kwargs)
    assert list(serial) == list(parallel)
    for label in serial:
        assert [r.seed for r in serial[label]] == [11, 12]
        for a, b in zip(serial[label], parallel[label]):
            assert a.equals(b)
    # the two entries really differ (the override reached the env)
    assert not serial["random"][0].equals(serial["random@activation=simultaneous"][0])


@pytest.mark.parametrize(
    "args, names",
    [
        (["--policy", "nonexistent"], ["zero", "random"]),
        (["--policy", "zero", "--scenario", "nowhere"], ["one_node_4", "four_nodes_10", "dense_20"]),
        (["--policy", "zero", "--set", "bogus_field=1"], ["switch_interval_s"]),
        (["--policy", "zero", "--policy", "zero"], ["more than once"]),
    ],
)
def test_bad_input_exits_2_listing_valid_names(args, names, capsys, monkeypatch):
    monkeypatch.setattr(ev, "evaluate", lambda *a, **k: pytest.fail("episodes ran despite bad input"))
    with pytest.raises(SystemExit) as info:
        ev.main([*args, "--episodes", "1"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    for name in names:
        assert name in err


def test_cli_bad_policy_in_subprocess_exits_nonzero():
    proc = subprocess.run(
        [sys.executable, "-m", "experiments.evaluate", "--policy", "nonexistent", "--episodes", "1"],
        cwd=REPO, capture_output=True, text=True, timeout=60,
    )
    assert proc.returncode == 2
    assert "zero" in proc.stderr and "random" in proc.stderr and "usage:" in proc.stderr


def test_unwritable_output_fails_before_running(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(ev, "evaluate", lambda *a, **k: pytest.fail("episodes ran despite a bad output path"))
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for flag, target in (("--json", blocker / "out.json"), ("--csv", blocker / "x.csv"), ("--plots", blocker / "d"),
                         ("--gif", tmp_path / "anim.png")):
        start = time.perf_counter()
        with pytest.raises(SystemExit) as info:
            ev.main(["--policy", "zero", "--scenario", "one_node_4", "--episodes", "50", flag, str(target)])
        assert info.value.code == 2
        assert time.perf_counter() - start < 5.0
        assert str(target.name) in capsys.readouterr().err


def test_plots_and_gif(tmp_path):
    import imageio.v3 as iio

    plots, gif = tmp_path / "plots", tmp_path / "anim.gif"
    code = ev.main([
        "--policy", "random", "--policy", "zero@activation=simultaneous", "--scenario", "four_nodes_10",
        "--episodes", "2", "--set", "max_cycles=25", "--plots", str(plots), "--gif", str(gif), "--no-progress",
    ])
    assert code == 0
    expected = ["deviation.png", "inter_node_distance.png"] + [
        f"{kind}_{name}.png" for kind in ("positions", "trajectories", "commands")
        for name in ("random", "zero_activation_simultaneous")
    ]
    for name in expected:
        data = (plots / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", name
        assert len(data) > 5000, name
    frames = iio.imread(gif, index=None)
    assert frames.ndim == 4 and frames.shape[0] > 1 and frames.shape[-1] in (3, 4)
    # the first frame is the rendered reset state of episode 0 of the first policy (its size does not depend on the seed)
    first = run_episode(swarm_env.make_config("four_nodes_10", max_cycles=1), "random", 0, record_frames=True)
    assert frames.shape[1:3] == first.frames[0].shape[:2]


def test_plots_one_node(tmp_path):
    from experiments.plots import make_all

    import imageio.v3 as iio

    r = ev.evaluate([ev.parse_policy("random")], "one_node_4", episodes=1, overrides=[("max_cycles", 10)], progress=False)
    written = make_all(r, tmp_path)
    # the files the plots module's contract names, each a decodable, non-blank picture
    assert [p.name for p in written] == ["deviation.png", "inter_node_distance.png", "positions_random.png",
                                         "trajectories_random.png", "commands_random.png"]
    for path in written:
        image = iio.imread(path)
        assert image.ndim == 3 and min(image.shape[:2]) > 200, path.name
        assert len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) > 10, path.name  # more than axes on white


# ----------------------------------------------------------------------------------------------
# paper runner
# ----------------------------------------------------------------------------------------------


def test_paper_reduced_smoke(tmp_path):
    out, md = tmp_path / "paper.json", tmp_path / "paper.md"
    code = ev.main([
        "paper", "--json", str(out), "--markdown", str(md), "--episodes", "2", "--reduced", "--no-progress",
        "--proposed", "random", "--behavior-based", "zero", "--leader-follower", "zero",
    ])
    assert code == 0
    data = _strict_json(out.read_text())
    assert data["reduced"] is True
    assert list(data["claims"]) == list(paper.CLAIM_KEYS) == [
        "static_deviation", "square_convergence", "distance_5min", "dense_near_miss", "scaling", "method_comparison",
    ]
    for key, claim in data["claims"].items():
        assert {"ours", "paper"} <= set(claim), key
        assert claim["paper"], key
    c = data["claims"]
    for key, published in paper.PAPER.items():
        assert (c[key]["claim"], c[key]["paper"]) == (published.text, published.figures), key
    assert set(c["static_deviation"]["ours"]) >= {"alternating", "simultaneous", "paired_difference"}
    assert c["static_deviation"]["ours"]["alternating"]["deviation_cm"]["n"] == 2
    assert c["scaling"]["ours"]["sizes"] == [4, 10]
    assert set(c["scaling"]["ours"]["alternating"]) == {"4", "10"}
    assert c["distance_5min"]["setup"]["cells"]["alternating"]["overrides"]["max_cycles"] == 30
    mc = c["method_comparison"]["ours"]
    assert {"proposed_alternating", "behavior_based_simultaneous", "leader_follower_alternating"} <= set(mc)
    table = md.read_text()
    assert table.startswith("| claim | paper | ours") and "static_deviation" in table
