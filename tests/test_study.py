"""The declared study (issue 19): its file, the training commands, the choice on the selection
seeds, the IQM aggregate and a whole report on fake runs (tiny episodes, in this process)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from experiments import study as study_mod
from experiments.study import report as study_report
from experiments.seeds import seed_range_use
from experiments.stats import iqm_ci95
from experiments.study import (
    DEFAULT_STUDY,
    METRICS,
    Method,
    choose,
    kept_row,
    load_study,
    ratio,
    run_folder,
    train_command,
)


def test_declared_study_ranges_and_equal_budgets():
    study = load_study(DEFAULT_STUDY)
    assert [m.name for m in study.methods] == ["ippo", "mappo", "ppo", "residual"]
    assert len(study.train_seeds) >= 5
    assert seed_range_use(study.selection_seeds.start, study.selection_seeds.stop - 1) == "model selection"
    assert seed_range_use(study.test_seeds.start, study.test_seeds.stop - 1) == "reported test set"
    assert len(study.test_seeds) >= 100
    ideal, radio = study.track("ideal"), study.track("radio")
    assert ideal.test == ("four_nodes_10", "square_10", "dense_20")
    for config in (radio.train.config(), study.test_scenarios[radio.test[0]].config()):
        channel = config.radio  # the radio track trains and is tested on the same constrained channel
        assert (channel.radio_mac.value, channel.radio_slots_per_step, channel.radio_inactive_tx_hz) == ("aloha", 5, 2.5)
    for track in study.tracks:
        budgets = set()
        for method in study.methods:
            args = train_command(study, track, method, 0, "R")
            budgets.add(args[args.index("--timesteps") + 1])
        assert budgets == {str(study.robot_steps)}
    # both backends run exactly this budget: whole SB3 rollouts and whole BenchMARL batches
    assert study.robot_steps % (128 * 4 * 10) == 0 and study.robot_steps % (6400 * 10) == 0


def test_train_command_carries_budget_seed_and_selection_seeds():
    study = load_study(DEFAULT_STUDY)
    args = train_command(study, study.track("ideal"), study.method("residual"), 3, "runs/study")
    joined = " ".join(args)
    assert "--backend sb3 --algo ppo --scenario four_nodes_10 --timesteps" in joined
    assert f"--timesteps {study.robot_steps} --seed 3 --out runs/study/ideal/residual/seed_3" in joined
    assert f"eval.seed={study.selection_seeds.start}" in joined
    assert f"eval.episodes={len(study.selection_seeds)}" in joined
    assert args[-1] == "--residual"
    mappo = train_command(study, study.track("radio"), study.method("mappo"), 0, "R")
    assert mappo[:4] == ["--backend", "benchmarl", "--algo", "mappo"] and "--residual" not in mappo
    assert "--set radio_mac=aloha --set radio_slots_per_step=5 --set radio_inactive_tx_hz=2.5" in " ".join(mappo)


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d["methods"]["ppo"].update(backend="keras"), "methods.ppo.backend"),
        (lambda d: d["methods"]["mappo"].update(residual=True), "methods.mappo.residual"),
        (lambda d: d["test"]["goal"].update(speed=1.0), "test.goal"),
        (lambda d: d["selection"].update(seeds={"first": 2000}), "selection.seeds"),
        (lambda d: d["training"].update(seeds=[1, 1]), "training.seeds"),
        (lambda d: d["test"]["scenarios"]["dense_20"].update(set={"no_such_field": 1}), "no_such_field"),
        (lambda d: d["tracks"]["radio"]["train"].update(set={"radio_mac": "carrier-pigeon"}), "radio_mac"),
        (lambda d: d["tracks"]["ideal"].update(test=["moon"]), "tracks.ideal.test"),
        (lambda d: d["test"].update(aggregate="mean"), "test.aggregate"),
        (lambda d: d["choice"].update(shipped="newest"), "choice.shipped"),
    ],
)
def test_bad_study_fields_are_named(tmp_path, edit, field):
    data = yaml.safe_load(DEFAULT_STUDY.read_text())
    edit(data)
    path = tmp_path / "study.yml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        load_study(path)


def test_unknown_method_is_named():
    with pytest.raises(ValueError, match="unknown method 'sac'.*ippo, mappo, ppo, residual"):
        load_study(DEFAULT_STUDY).method("sac")


def test_kept_row_is_the_last_row_marked_best():
    rows = [{"timesteps": 1, "best": True}, {"timesteps": 2, "best": True}, {"timesteps": 3, "best": False}]
    assert kept_row({"evaluations": rows})["timesteps"] == 2
    with pytest.raises(ValueError, match="no row marked best"):
        kept_row({"evaluations": [{"timesteps": 1, "best": False}]})


def test_worse_means_the_whole_interval_above_one():
    assert study_mod.worse({"deviation_m": {"mean": 1.3, "ci95": [1.01, 1.6]}, "collisions": {"mean": 1.3, "ci95": [0.9, 1.6]},
                            "near_misses": None}) == ["deviation_m"]


def test_ratio_of_zero_reference_is_undefined():
    assert ratio(2.0, 4.0) == 0.5
    assert ratio(1.0, 0.0) is None


def test_iqm_is_the_mean_of_the_middle_runs_and_reproducible():
    block = iqm_ci95([1.0, 2.0, 3.0, 4.0, 100.0], reps=2000)
    assert block["mean"] == pytest.approx(3.0)  # trim one run at each end of five
    low, high = block["ci95"]
    assert 1.0 <= low <= 3.0 <= high <= 100.0
    assert iqm_ci95([1.0, 2.0, 3.0, 4.0, 100.0], reps=2000) == block
    assert iqm_ci95([2.0] * 5, reps=500)["ci95"] == [2.0, 2.0]
    assert iqm_ci95([1.0, 2.0, 3.0, 4.0, 100.0], reps=2000, seed=20) != block  # the seed is used
    with pytest.raises(ValueError, match="finite"):
        iqm_ci95([1.0, math.nan])


def _iqm(value):
    return {"mean": value, "ci95": [value, value], "n": 5}


def test_choose_prefers_more_goals_then_lower_deviation():
    goal = {"deviation_m": 0.9, "collisions": 0.7}
    per_method = {
        "a": {"iqm_ratio": {"deviation_m": _iqm(0.5), "collisions": _iqm(0.9)}},  # 1 goal
        "b": {"iqm_ratio": {"deviation_m": _iqm(0.8), "collisions": _iqm(0.6)}},  # 2 goals
        "c": {"iqm_ratio": {"deviation_m": _iqm(0.7), "collisions": _iqm(0.5)}},  # 2 goals, lower deviation
    }
    assert choose(per_method, goal, 1.5) == "c"
    del per_method["c"]
    assert choose(per_method, goal, 1.5) == "b"
    per_method["b"]["iqm_ratio"]["collisions"] = None  # undefined ratio: not met
    assert choose(per_method, goal, 1.5) == "a"


def test_a_method_that_does_not_do_the_task_is_not_chosen():
    goal = {"deviation_m": 0.9, "near_misses": 0.7, "collisions": 0.7, "distance_m": 1.05}
    still = {"iqm_ratio": {"deviation_m": _iqm(12.0), "near_misses": _iqm(0.1), "collisions": _iqm(0.0), "distance_m": _iqm(0.3)}}
    close = {"iqm_ratio": {"deviation_m": _iqm(1.1), "near_misses": _iqm(0.9), "collisions": _iqm(1.0), "distance_m": _iqm(1.1)}}
    assert choose({"still": still, "close": close}, goal, 1.5) == "close"  # 3 goals against 0, but not eligible
    far = {"iqm_ratio": {**close["iqm_ratio"], "deviation_m": _iqm(3.0)}}
    assert choose({"still": still, "far": far}, goal, 1.5) == "far"  # none eligible: the lowest deviation ratio


def _tiny_study(tmp_path: Path) -> Path:
    data = yaml.safe_load(DEFAULT_STUDY.read_text())
    data["methods"] = {"still": {"backend": "sb3", "algo": "ppo"}, "same": {"backend": "sb3", "algo": "ppo", "residual": True}}
    data["training"]["seeds"] = [0, 1, 2]
    data["selection"]["seeds"] = {"first": 2000, "count": 2}
    data["test"]["seeds"] = {"first": 10000, "count": 3}
    data["test"]["scenarios"] = {"short": {"scenario": "four_nodes_10", "set": {"max_cycles": 40}}}
    data["tracks"] = {"only": {"train": {"scenario": "four_nodes_10", "set": {"max_cycles": 40}}, "test": ["short"]}}
    data["test"]["bootstrap_reps"] = 500
    path = tmp_path / "study.yml"
    path.write_text(yaml.safe_dump(data))
    return path


def _fake_run(folder: Path, deviation: float, collisions: float) -> None:
    folder.mkdir(parents=True)
    (folder / "status.yml").write_text(yaml.safe_dump({"state": "complete", "files": {"best_model.zip": folder.name}}))
    # as training.selection writes them (one config: the budget is not keyed by config)
    budget = {"collisions": 2.0, "near_miss_events": 3.0, "distance_travelled_m": 12.0, "deviation_m": 0.04}
    rows = [
        {"timesteps": 100, "deviation_m": 0.5, "near_miss_events": 9.0, "collisions": 9.0, "distance_travelled_m": 20.0,
         "excess_safety_events": 13.0, "excess_distance_m": 8.0, "best": True},
        {"timesteps": 200, "deviation_m": deviation, "near_miss_events": 1.0, "collisions": collisions,
         "distance_travelled_m": 8.0, "excess_safety_events": max(0.0, collisions - 2.0), "excess_distance_m": 0.0,
         "best": True},
    ]
    (folder / "evaluations.yml").write_text(yaml.safe_dump({"budget": budget, "evaluations": rows}))
    (folder / "timing.yml").write_text(yaml.safe_dump({"wall_time_s": 10.0, "env_steps_per_s": 50.0}))


def test_report_on_fake_runs(tmp_path, monkeypatch):
    """'still' plays the zero controller (it never moves), 'same' the reference itself: the
    report must give distance ratio 0 and zero paired differences for them, exactly."""
    study = load_study(_tiny_study(tmp_path))
    runs = tmp_path / "runs"
    for k, seed in enumerate(study.train_seeds):
        _fake_run(run_folder(runs, study.track("only"), study.method("still"), seed), deviation=0.02 + 0.01 * k, collisions=1.0)
        _fake_run(run_folder(runs, study.track("only"), study.method("same"), seed), deviation=0.2, collisions=9.0)
    monkeypatch.setattr(study_report, "policy_spec",
                        lambda method, folder: "zero" if method.name == "still" else "potential-field")
    cache = tmp_path / "cache"
    cache.mkdir()
    rep = study_mod.make_report(study, runs, cache, workers=1, progress=False, frontier=None)

    track = rep["tracks"]["only"]
    test = track["test"]["short"]["methods"]
    for run in test["same"]["runs"].values():
        assert all(run["ratio"][m] == pytest.approx(1.0) for m in METRICS if run["ratio"][m] is not None)
        assert all(run["difference"][m]["mean"] == 0.0 for m in METRICS)
    assert all(run["ratio"]["distance_m"] == 0.0 for run in test["still"]["runs"].values())
    assert test["same"]["worse"] == [] and "deviation_m" in test["still"]["worse"]  # the zero controller never arrives
    assert test["still"]["iqm_ratio"]["distance_m"]["mean"] == 0.0
    # the choice reads only evaluations.yml and the reference on the selection seeds
    selection = track["selection"]
    reference = selection["reference_means"]
    run0 = selection["methods"]["still"]["runs"][0]
    assert run0["timesteps"] == 200
    assert run0["ratio"]["deviation_m"] == pytest.approx(0.02 / reference["deviation_m"])
    assert selection["methods"]["still"]["iqm_ratio"]["deviation_m"]["mean"] == pytest.approx(0.03 / reference["deviation_m"])
    assert track["best_method"] == choose(selection["methods"], study.goal, study.eligible_deviation_ratio)
    assert rep["shipped_run"] == track["best_run"] == str(
        run_folder(runs, study.track("only"), study.method(track["best_method"]), selection["shipped_seed"]))
    if track["best_method"] == "still":
        assert selection["shipped_seed"] == 0  # the lowest deviation of equal excesses
    curves = track["curves"]["still"]
    assert curves["robot_steps"] == [100, 200]
    assert curves["deviation_m"]["mean"] == pytest.approx([0.5, 0.03])
    assert track["timing"]["still"] == {"runs": 3, "wall_s": 10.0, "env_steps_per_s": 50.0}
    # a second report reads every episode from the cache: identical numbers
    files = sorted(p.name for p in cache.iterdir())
    # selection reference, test reference (which 'same' shares: the same spec, config and seeds),
    # and 'still' (its three runs have one spec here: no model files to tell them apart)
    assert len(files) == 3
    again = study_mod.make_report(study, runs, cache, workers=1, progress=False, frontier=None)
    assert json.dumps(again["tracks"], sort_keys=True, default=str) == json.dumps(rep["tracks"], sort_keys=True, default=str)
    markdown = study_mod.format_markdown(rep)
    assert "model selection" in markdown and "reported test set" in markdown


def test_report_refuses_unfinished_runs(tmp_path):
    study = load_study(_tiny_study(tmp_path))
    runs = tmp_path / "runs"
    _fake_run(run_folder(runs, study.track("only"), study.method("still"), 0), 0.02, 1.0)
    with pytest.raises(ValueError, match=r"runs not complete.*only/still/seed_1"):
        study_mod.complete_runs(study, runs)


def test_train_dry_run_lists_only_missing_runs(tmp_path, capsys):
    path = _tiny_study(tmp_path)
    study = load_study(path)
    runs = tmp_path / "runs"
    _fake_run(run_folder(runs, study.track("only"), study.method("still"), 1), 0.02, 1.0)
    assert study_mod.main(["--study", str(path), "train", "--runs", str(runs), "--only", "still", "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert out.count("would run:") == 2 and "only/still/seed_1: complete, skipped" in out
    assert "seed_0" in out and "seed_2" in out


def test_train_resumes_an_sb3_run_from_its_checkpoint_and_starts_any_other_unfinished_run_again(tmp_path, capsys):
    path = _tiny_study(tmp_path)
    data = yaml.safe_load(path.read_text())
    data["methods"]["bm"] = {"backend": "benchmarl", "algo": "mappo"}
    data["training"]["seeds"] = [0]
    path.write_text(yaml.safe_dump(data))
    study = load_study(path)
    runs = tmp_path / "runs"
    checkpointed = {"state": "training", "timesteps": 256, "checkpoint": {"path": "checkpoints/256", "sha256": "ab"}}
    for name, status in [("still", checkpointed), ("same", {"state": "training", "timesteps": 0}), ("bm", checkpointed)]:
        folder = run_folder(runs, study.track("only"), study.method(name), 0)
        folder.mkdir(parents=True)
        (folder / "status.yml").write_text(yaml.safe_dump(status))
    assert study_mod.main(["--study", str(path), "train", "--runs", str(runs), "--dry-run"]) == 0
    lines = {line.split("--out ")[1].split()[0].split("/")[-2]: line for line in capsys.readouterr().out.splitlines()}
    assert "--resume" in lines["still"] and "--overwrite" not in lines["still"]  # SB3 resumes bit for bit
    assert "--overwrite" in lines["same"] and "--resume" not in lines["same"]  # killed before its first checkpoint
    assert "--overwrite" in lines["bm"] and "--resume" not in lines["bm"]  # BenchMARL's resume is not bit for bit


def _recording_python(tmp_path: Path) -> tuple[Path, Path]:
    """An 'interpreter' that logs its arguments (the run it was asked for) and exits 0."""
    log = tmp_path / "ran.txt"
    script = tmp_path / "fake_python"
    script.write_text(f'#!/bin/sh\necho "$@" >> {log}\n')
    script.chmod(0o755)
    return script, log


def test_train_skips_a_run_another_process_holds(tmp_path, capsys):
    path = _tiny_study(tmp_path)
    study = load_study(path)
    runs = tmp_path / "runs"
    python, log = _recording_python(tmp_path)
    held = run_folder(runs, study.track("only"), study.method("still"), 1)
    with study_mod.claimed(held) as mine:  # flock: a second open file conflicts, even in one process
        assert mine
        assert study_mod.main(["--study", str(path), "train", "--runs", str(runs), "--only", "still",
                               "--python", str(python)]) == 0
    ran = log.read_text().splitlines()
    assert len(ran) == 2 and all("--seed 1 " not in line for line in ran)
    assert "only/still/seed_1: in progress in another process, skipped" in capsys.readouterr().out
    with study_mod.claimed(held) as mine:  # released when the holder's block ended
        assert mine


def test_a_run_lock_ends_with_its_process(tmp_path):
    import subprocess
    import sys

    folder = tmp_path / "runs" / "only" / "still" / "seed_0"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time; from experiments import study; from pathlib import Path\n"
         "with study.claimed(Path(sys.argv[1])) as mine:\n    print(mine, flush=True); time.sleep(60)", str(folder)],
        stdout=subprocess.PIPE, text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "True"
        with study_mod.claimed(folder) as mine:
            assert not mine
    finally:
        holder.kill()
        holder.wait()
        holder.stdout.close()
    with study_mod.claimed(folder) as mine:  # killed, not released: the operating system let go
        assert mine


def test_cli_names_a_bad_method(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        study_mod.main(["train", "--runs", str(tmp_path), "--only", "sac", "--dry-run"])
    assert stop.value.code == 2
    assert "unknown method 'sac'" in capsys.readouterr().err


def test_iqm_of_test_means_orders_like_the_runs():
    values = np.array([0.1, 0.3, 0.2, 0.5, 0.4])
    assert iqm_ci95(values, reps=500)["mean"] == pytest.approx(np.mean(np.sort(values)[1:4]))


def _frontier_report(points, seeds=(10000, 10099), complete=True, scenario="four_nodes_10"):
    """A frontier JSON of settings at the given (distance, deviation, near-misses) means."""
    from experiments.frontier import planes

    settings = [{"index": k, "metrics": {"distance_m": {"mean": d}, "deviation_m": {"mean": v}, "near_misses": {"mean": n}}}
                for k, (d, v, n) in enumerate(points)]
    return {"scenario": scenario, "study": {"set": {}}, "complete": complete, "seeds": list(seeds),
            "settings": settings, "planes": planes(settings)}


def test_a_method_is_placed_against_the_frontier_of_its_own_scenario_and_seeds():
    study = load_study(DEFAULT_STUDY)
    frontier = _frontier_report([(10.0, 0.04, 9.0), (8.0, 0.10, 5.0), (5.0, 0.40, 1.0)])
    means = lambda d, v, n: {"distance_m": {"mean": d}, "deviation_m": {"mean": v}, "near_misses": {"mean": n}}  # noqa: E731
    # beyond on deviation-distance (nothing is as short and as accurate), not on near-misses-distance
    assert study_report._beyond(frontier, means(9.0, 0.05, 6.0)) == {"deviation_vs_distance": True, "near_misses_vs_distance": False}
    # a frontier point itself is not beyond; a dominated point is not either
    assert study_report._beyond(frontier, means(8.0, 0.10, 5.0)) == {"deviation_vs_distance": False, "near_misses_vs_distance": False}
    assert study_report._beyond(frontier, means(4.0, 0.5, 0.5)) == {"deviation_vs_distance": True, "near_misses_vs_distance": True}
    four, dense = study.test_scenarios["four_nodes_10"], study.test_scenarios["dense_20"]
    radio = study.test_scenarios["four_nodes_10_aloha5"]
    assert study_report._frontier_matches(frontier, four, study)
    assert not study_report._frontier_matches(frontier, dense, study)  # another scenario
    assert not study_report._frontier_matches(frontier, radio, study)  # same scenario, other channel
    assert not study_report._frontier_matches(_frontier_report([(1, 1, 1)], complete=False), four, study)
    assert not study_report._frontier_matches(_frontier_report([(1, 1, 1)], seeds=(10000, 10019)), four, study)
    assert not study_report._frontier_matches(None, four, study)


def test_figures_place_the_methods_on_the_committed_frontier(tmp_path):
    frontier = json.loads((Path(__file__).parents[1] / "docs/results/frontier.json").read_text())
    point = {m: {"mean": v, "ci95": [v * 0.9, v * 1.1]} for m, v in
             {"deviation_m": 0.05, "near_misses": 6.0, "collisions": 3.0, "distance_m": 9.0}.items()}
    rep = {"study": {"reference": "potential-field"},
           "tracks": {"ideal": {"curves": {}, "selection": {"reference_means": {m: 1.0 for m in METRICS}},
                                "test": {"four_nodes_10": {"methods": {"mappo": {"iqm_means": point, "beyond_frontier": {}}}},
                                         "dense_20": {"methods": {"mappo": {"iqm_means": point}}}}}}}
    written = study_mod.figures(rep, tmp_path, frontier)
    names = sorted(p.name for p in written)
    assert names == ["frontier_ideal_four_nodes_10_deviation_vs_distance.png",
                     "frontier_ideal_four_nodes_10_near_misses_vs_distance.png", "learning_curves_ideal.png"]
    assert all((tmp_path / n).stat().st_size > 10_000 for n in names)


def test_ship_copies_the_chosen_run_without_benchmarls_checkpoint(tmp_path, capsys):
    run = tmp_path / "runs" / "ideal" / "mappo" / "seed_3"
    _fake_run(run, 0.02, 1.0)
    (run / "best_policy.pt").write_bytes(b"weights")
    (run / "benchmarl").mkdir()
    (run / "benchmarl" / "checkpoint.pt").write_bytes(b"x" * 1000)
    report = tmp_path / "study.json"
    report.write_text(json.dumps({"shipped_run": str(run), "shipped_model_files": study_mod.run_hashes(run)}))
    to = tmp_path / "shipped"
    assert study_mod.main(["ship", "--report", str(report), "--to", str(to)]) == 0
    assert sorted(p.name for p in to.iterdir()) == sorted(p.name for p in run.iterdir() if p.name != "benchmarl")
    assert (to / "best_policy.pt").read_bytes() == b"weights"
    with pytest.raises(SystemExit):  # not empty: refused without --overwrite, and left as it was
        study_mod.main(["ship", "--report", str(report), "--to", str(to)])
    assert "not empty; give --overwrite" in capsys.readouterr().err
    assert study_mod.main(["ship", "--report", str(report), "--to", str(to), "--overwrite"]) == 0
    (run / "status.yml").write_text(yaml.safe_dump({"state": "complete", "files": {"best_policy.pt": "other"}}))
    with pytest.raises(SystemExit):  # retrained since the report: refused
        study_mod.main(["ship", "--report", str(report), "--to", str(tmp_path / "elsewhere")])
    assert "changed since the report" in capsys.readouterr().err


@pytest.mark.parametrize(("text", "message"), [
    ("training: [unclosed\n", "cannot read the study"),  # not YAML
    ("- a list\n- not a mapping\n", "expected a mapping with a 'frontier' section"),
])
def test_a_study_file_that_is_not_a_study_is_refused_naming_the_file(tmp_path, text, message):
    path = tmp_path / "broken.yml"
    path.write_text(text)
    with pytest.raises(ValueError, match="^" + re.escape(f"{path}: {message}")):
        load_study(path)
    with pytest.raises(ValueError, match="^" + re.escape(f"{tmp_path / 'absent.yml'}: cannot read the study")):
        load_study(tmp_path / "absent.yml")


def test_the_study_file_is_read_once_for_both_its_sections(monkeypatch):
    reads = []
    original = Path.read_text

    def counting(self, *args, **kwargs):
        if self == DEFAULT_STUDY:
            reads.append(self)
        return original(self, *args, **kwargs)

    monkeypatch.setattr(Path, "read_text", counting)
    study = load_study(DEFAULT_STUDY)
    assert len(reads) == 1
    assert study.frontier.scenario == "four_nodes_10" and study.test_seeds == range(10000, 10100)


def test_the_study_reads_rows_by_registry_name_and_writes_registry_keys():
    from swarm_env.metrics import EPISODE_METRICS, SCORED_METRICS

    assert [m.name for m in study_mod.SCORED] == list(SCORED_METRICS)
    assert METRICS == tuple(EPISODE_METRICS[name].key for name in SCORED_METRICS)
    # the two differ for two metrics: a row keyed by key, not name, would not be found
    assert {m.name: m.key for m in study_mod.SCORED if m.name != m.key} == {
        "near_miss_events": "near_misses", "distance_travelled_m": "distance_m"}


def test_the_markdown_is_made_again_from_the_committed_json_byte_for_byte():
    results = Path(__file__).parents[1] / "docs" / "results"
    rep = json.loads((results / "study.json").read_text())
    assert study_mod.format_markdown(rep) == (results / "study.md").read_text()
