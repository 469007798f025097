"""The seed ranges of experiments.seeds are the defaults of the CLIs: model selection for
swarm-train's evaluations (the hyperparameter tables), the reported test set for swarm-eval,
swarm-eval paper and swarm-eval mechanisms; and every experiment's JSON says its range."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from experiments import evaluate, mechanisms, paper
from experiments.tracking import cli as tracking_cli
from experiments.seeds import SEED_RANGES, first_seed, seed_range_use, seed_ranges_help
from swarm_env import SCENARIOS
from training.hyperparameters import read_table

REPO = Path(__file__).resolve().parents[1]
HYPERPARAMS = REPO / "training" / "hyperparams"
RANGES = {use: (low, high) for low, high, use in SEED_RANGES}


def _inside(use: str, first: int, last: int) -> bool:
    low, high = RANGES[use]
    return first >= low and (high is None or last <= high)


def _help(parser) -> str:
    return re.sub(r"\s+", " ", parser.format_help())  # argparse wraps lines anywhere


def test_the_documented_ranges():
    assert RANGES == {"tuning": (1000, 1999), "model selection": (2000, 2999), "reported test set": (10000, None)}
    assert first_seed("model selection") == 2000 and first_seed("reported test set") == 10000
    with pytest.raises(KeyError, match="tuning"):
        first_seed("testing")
    assert seed_range_use(10000, 10019) == "reported test set"
    assert seed_range_use(2000, 2019) == "model selection"
    assert seed_range_use(1990, 2010) == "unreserved seeds"  # straddles two ranges
    assert seed_range_use(0, 19) == "unreserved seeds"


@pytest.mark.parametrize("name, parser, argv", [
    ("swarm-eval", evaluate._parser(), ["--policy", "zero"]),
    ("swarm-eval paper", paper._parser(), ["--json", "out.json"]),
    ("swarm-tracking", tracking_cli._parser(), ["--json", "out.json"]),
])
def test_reporting_clis_default_to_the_reported_test_set(name, parser, argv):
    args = parser.parse_args(argv)
    episodes = args.episodes
    assert args.seed == first_seed("reported test set"), name
    assert _inside("reported test set", args.seed, args.seed + episodes - 1), name
    text = _help(parser)
    for low, high, use in SEED_RANGES:  # --help says what each range is for
        assert use in text and str(low) in text, (name, use)
    assert seed_ranges_help() in text, name


def test_mechanisms_runs_the_declared_grid_on_the_reported_test_set():
    parser = mechanisms._parser()
    args = parser.parse_args([])
    assert args.seed is None  # the grid file's seeds, unless --seed
    grid = mechanisms.load_grid(args.grid)
    assert grid.seeds.start == first_seed("reported test set")
    assert _inside("reported test set", grid.seeds.start, grid.seeds.stop - 1)
    assert seed_ranges_help() in _help(parser)


@pytest.mark.parametrize("table", ["ppo.yml", "rllib.yml"])
def test_training_evaluations_use_the_model_selection_range(table):
    for scenario in ["default", *sorted(SCENARIOS)]:
        hp = read_table(HYPERPARAMS / table, scenario)
        first, count = int(hp["eval"]["seed"]), int(hp["eval"]["episodes"])
        assert first == first_seed("model selection"), (table, scenario)
        assert _inside("model selection", first, first + count - 1), (table, scenario)


def test_no_hyperparameter_table_evaluates_outside_the_model_selection_range():
    for path in sorted(HYPERPARAMS.glob("*.yml")):
        for scenario in ["default", *sorted(SCENARIOS)]:
            evaluation = read_table(path, scenario).get("eval") or {}
            if "seed" in evaluation:
                first = int(evaluation["seed"])
                last = first + int(evaluation.get("episodes", 1)) - 1
                assert _inside("model selection", first, last), (path.name, scenario)


def test_swarm_eval_json_carries_its_seed_range(tmp_path):
    out = tmp_path / "out.json"
    assert evaluate.main(["--policy", "zero", "--policy", "random", "--scenario", "one_node_4", "--episodes", "2",
                          "--set", "max_cycles=10", "--json", str(out), "--no-progress"]) == 0
    data = json.loads(out.read_text())
    assert (data["seed"], data["seed_range"]) == (10000, "reported test set")
    # a multi-policy run carries the paired differences against the first policy
    assert data["paired_differences"]["reference"] == "zero"
    assert data["paired_differences"]["policies"]["random"]["convergence_time_s"]["method"] == "paired bootstrap"
    out2 = tmp_path / "tuning.json"
    assert evaluate.main(["--policy", "zero", "--scenario", "one_node_4", "--episodes", "2", "--seed", "1000",
                          "--set", "max_cycles=10", "--json", str(out2), "--no-progress"]) == 0
    assert json.loads(out2.read_text())["seed_range"] == "tuning"


def test_paper_json_carries_its_seed_range(tmp_path):
    out, md = tmp_path / "paper.json", tmp_path / "paper.md"
    assert evaluate.main(["paper", "--json", str(out), "--markdown", str(md), "--episodes", "2", "--reduced",
                          "--no-progress", "--proposed", "zero", "--behavior-based", "zero",
                          "--leader-follower", "zero"]) == 0
    data = json.loads(out.read_text())
    assert (data["seed"], data["seed_range"]) == (10000, "reported test set")
    for claim in data["claims"].values():
        assert claim["setup"]["seed_range"] == "reported test set"
    assert "10000-10001 (reported test set)" in md.read_text()  # the table states its range


def test_mechanisms_json_carries_its_seed_range(tmp_path):
    grid = tmp_path / "grid.yml"
    grid.write_text(
        "policy: zero\nseeds: {first: 2000, count: 2}\nscenarios:\n  - {scenario: one_node_4, horizon_s: 1}\n"
        "channels:\n  ideal: {radio_mac: ideal}\ninactive_modes:\n  scale0.25: {inactive_mode: scale}\n"
        "inactive_tx_duty: [1.0]\nschedules: [alternating, simultaneous]\n"
    )
    out, md = tmp_path / "m.json", tmp_path / "m.md"
    argv = ["mechanisms", "--grid", str(grid), "--json", str(out), "--markdown", str(md), "--no-progress"]
    assert evaluate.main(argv) == 0
    data = json.loads(out.read_text())
    assert data["seed_range"] == data["grid"]["seed_range"] == "model selection"
    assert "(model selection)" in md.read_text()
    assert evaluate.main([*argv, "--seed", "10000"]) == 0
    data = json.loads(out.read_text())
    assert data["grid"]["seeds"] == [10000, 10001] and data["seed_range"] == "reported test set"
    # each cell: success fraction beside the Kaplan-Meier median
    cell = data["cells"][0]["convergence"]
    assert set(cell) == {"success_rate", "km_median_s"} and cell["km_median_s"]["median"] is None
