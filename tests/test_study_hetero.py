"""The heterogeneous learned study's declaration (experiments/grids/hetero_v1.yml): loaded and
checked by the study code, its runs' swarm-train commands, and the checks a typed study adds
(group_by, the hyperparameter table with learning v2's stop rule, slots per type)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import swarm_env

pytest.importorskip("torch")
pytest.importorskip("benchmarl")

import swarm_env.torchrl  # noqa: E402,F401 - torchrl's import-time deprecation warnings, outside the tests
from experiments.study import load_study, train_command  # noqa: E402
from training.benchmarl_backend import load_hyperparams  # noqa: E402
from training.stopping import parse_stop_rule  # noqa: E402

HETERO_STUDY = Path(__file__).resolve().parents[1] / "experiments" / "grids" / "hetero_v1.yml"

STAND_IN = {  # a 3-type four_nodes_10 (hetero_10's types in its slots) for a branch without the scenario
    "types": [{"name": "large", "diameter_m": 0.16, "max_speed_mps": 0.12},
              {"name": "small", "diameter_m": 0.09, "max_speed_mps": 0.26}, {"name": "leader", "comm_range_m": 3.0}],
}


def _stand_in_nodes() -> list[dict]:
    nodes = swarm_env.make_config("four_nodes_10").to_dict()["formation"]["nodes"]
    kinds = [[["large", 1], ["small", 2]], [["small", 1], ["large", 1], ["small", 1]], [["small", 2], ["large", 1]],
             [["leader", 1]]]
    for node, robot_types in zip(nodes, kinds):
        node["robot_types"] = robot_types
    return nodes


def _study_file(tmp_path: Path, edit=None) -> Path:
    """The declared file (hetero_10 replaced by the stand-in where the scenario does not exist), edited by ``edit``."""
    data = yaml.safe_load(HETERO_STUDY.read_text())
    if "hetero_10" not in swarm_env.SCENARIOS:
        stand_in = {**STAND_IN, "formation": {"nodes": _stand_in_nodes()}}
        data["tracks"]["hetero"]["train"] = {"scenario": "four_nodes_10", "set": {"reward_preset": "v2", **stand_in}}
        data["test"]["scenarios"]["hetero_10"] = {"scenario": "four_nodes_10", "set": stand_in}
        data["frontier"]["scenario"] = "four_nodes_10"
        data["frontier"]["set"] = stand_in
    (tmp_path / data["training"]["hyperparams"]).write_text((HETERO_STUDY.parent / "hetero_v1_benchmarl.yml").read_text())
    if edit is not None:
        edit(data)
    path = tmp_path / "hetero_v1.yml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_the_declared_file_loads_as_it_is():
    if "hetero_10" not in swarm_env.SCENARIOS:
        pytest.skip("hetero_10 is not a scenario on this branch (the typed-slots work adds it); the stand-in test runs")
    study = load_study(HETERO_STUDY)
    assert study.track("hetero").train.config().scenario == "hetero_10"


def test_the_study_declares_shared_against_per_type_mappo_on_its_ranges(tmp_path):
    study = load_study(_study_file(tmp_path))
    assert [(m.name, m.backend, m.algo, m.group_by) for m in study.methods] == [
        ("mappo_shared", "benchmarl", "mappo", "all"), ("mappo_per_type", "benchmarl", "mappo", "type")]
    assert study.train_seeds == (0, 1, 2, 3, 4)
    assert study.selection_seeds.start >= 2000 and study.selection_seeds.stop - 1 <= 2999
    assert study.test_seeds == range(10500, 10600)
    assert study.by_type and study.machine_hours is not None and study.machine_hours > 0
    track = study.track("hetero")
    assert track.train.config().reward.reward_preset.value == "v2"
    # learning v2's budget: the stop rule (20M at least) in the table every run trains with, the cap above it
    hp = load_hyperparams(study.hyperparams, track.train.scenario, "mappo")
    rule = parse_stop_rule(hp["eval"]["stop_rule"])
    assert (rule.min_timesteps, rule.window_fraction, rule.min_improvement) == (20_000_000, 0.2, 0.05)
    assert study.robot_steps >= rule.min_timesteps
    assert study.robot_steps % (6400 * 10) == 0  # whole BenchMARL batches of 10 robots
    # the rest of the table is the packaged one, as declared
    packaged = load_hyperparams(Path("training/hyperparams/benchmarl.yml").resolve(), track.train.scenario, "mappo")
    hp["eval"].pop("stop_rule")
    assert hp == packaged


def test_each_run_trains_with_its_groups_the_budget_and_the_table(tmp_path):
    study = load_study(_study_file(tmp_path))
    track = study.track("hetero")
    per_type = train_command(study, track, study.method("mappo_per_type"), 3, "R")
    shared = train_command(study, track, study.method("mappo_shared"), 3, "R")
    assert per_type[per_type.index("--group-by") + 1] == "type" and "--group-by" not in shared
    for args in (per_type, shared):
        assert args[args.index("--timesteps") + 1] == "40000000"
        assert args[args.index("--hyperparams") + 1] == str(study.hyperparams)
        assert "--set" in args and "reward_preset=v2" in args
        assert args[args.index("--out") + 1].endswith("seed_3")
    # the commands parse as swarm-train's (each --set value a YAML the config reads)
    from training.train import build_parser

    parsed = build_parser().parse_args(per_type)
    assert parsed.group_by == "type" and parsed.backend == "benchmarl"


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["methods"]["mappo_per_type"].update(group_by="robot"), "methods.mappo_per_type.group_by 'robot'"),
    (lambda d: d["methods"].update(ppo={"backend": "sb3", "algo": "ppo", "group_by": "type"}),
     "methods.ppo.group_by 'type' needs backend benchmarl"),
    (lambda d: d["training"].update(hyperparams="nowhere.yml"), "training.hyperparams .*nowhere.yml' is not a file"),
    (lambda d: d.update(machine_hours=0), "machine_hours = 0.0; must be a number of hours > 0"),
])
def test_bad_typed_study_fields_are_named(tmp_path, edit, message):
    with pytest.raises(ValueError, match=message):
        load_study(_study_file(tmp_path, edit))


def test_a_per_type_method_cannot_be_tested_on_other_slots(tmp_path):
    def other_slots(data):
        data["test"]["scenarios"]["four_nodes_10"] = {"scenario": "four_nodes_10"}
        data["tracks"]["hetero"]["test"].append("four_nodes_10")

    with pytest.raises(ValueError, match=r"tracks.hetero.test: four_nodes_10 has other robot types in its slots"):
        load_study(_study_file(tmp_path, other_slots))


def test_a_bad_stop_rule_in_the_table_is_named(tmp_path):
    path = _study_file(tmp_path)
    table = path.parent / "hetero_v1_benchmarl.yml"
    table.write_text(table.read_text().replace("window_fraction: 0.2", "window_fraction: 1.5"))
    with pytest.raises(ValueError, match=r"training.hyperparams, method mappo_shared, track hetero: .*window_fraction"):
        load_study(path)


def _plant_states(root, study, states):
    from experiments.study import run_folder

    track, method = study.track("hetero"), study.method("mappo_per_type")
    for seed, status in states.items():
        folder = run_folder(root, track, method, seed)
        folder.mkdir(parents=True)
        (folder / "status.yml").write_text(yaml.safe_dump(status))


def _planned(capsys) -> dict[str, str]:
    return {line.split("--seed ")[1].split()[0]: line for line in capsys.readouterr().out.splitlines()
            if line.startswith("would run:")}


CHECKPOINTED = {"state": "training", "checkpoint": {"path": "checkpoints/640", "sha256": "0" * 64}}


def test_study_run_resumes_an_unfinished_benchmarl_run_from_its_checkpoint(tmp_path, capsys):
    # the long studies' runner (swarm-eval study run): a run goes on from its periodic checkpoint
    # (not bit for bit on BenchMARL: docs/training.md), one killed before it starts again
    from experiments import study as study_mod

    path = _study_file(tmp_path)
    runs = tmp_path / "runs"
    _plant_states(runs / ".work", load_study(path), {0: CHECKPOINTED, 1: {"state": "training"}})
    assert study_mod.main(["--study", str(path), "run", "--runs", str(runs), "--only", "mappo_per_type", "--dry-run"]) == 0
    lines = _planned(capsys)
    assert lines["0"].endswith("--resume") and lines["1"].endswith("--overwrite")
    assert not lines["2"].endswith(("--resume", "--overwrite"))  # not started


def test_study_train_starts_an_unfinished_benchmarl_run_again(tmp_path, capsys):
    # v1's swarm-eval study train resumes only what resumes bit for bit (SB3), so its numbers do
    # not depend on where a run was stopped
    from experiments import study as study_mod

    path = _study_file(tmp_path)
    runs = tmp_path / "runs"
    _plant_states(runs, load_study(path), {0: CHECKPOINTED, 1: {"state": "training"}, 2: {"state": "complete"}})
    assert study_mod.main(["--study", str(path), "train", "--runs", str(runs), "--only", "mappo_per_type",
                           "--dry-run"]) == 0
    lines = _planned(capsys)
    assert lines["0"].endswith("--overwrite") and lines["1"].endswith("--overwrite")
    assert "2" not in lines and not lines["3"].endswith(("--resume", "--overwrite"))  # complete; not started

