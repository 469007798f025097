"""The communication study's report (issue 34 item 5; experiments/study/communication_report.py):
the declared plan read from experiments/grids/communication.yml, the numbers on synthetic run
records whose IQMs, differences, BH decisions and verdict are known, and the whole command on
tiny fake runs of the first tier (episodes of a few steps, in this process)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from experiments import study as study_mod
from experiments.stats import benjamini_hochberg, unpaired_bootstrap_difference
from experiments.study import load_study, run_folder
from experiments.study import report as study_report
from experiments.study.communication_report import (
    communication_figures,
    communication_report,
    declares_comparisons,
    format_communication_markdown,
    load_plan,
)

STUDY = Path(__file__).resolve().parents[1] / "experiments" / "grids" / "communication.yml"
FIRST = ("ideal_alt_msg0", "ideal_alt_msg4", "aloha3_alt_msg0", "aloha3_alt_msg4")


def test_the_plan_is_the_declared_one():
    study = load_study(STUDY)
    assert declares_comparisons(study) and not declares_comparisons(load_study(study_mod.DEFAULT_STUDY))
    plan = load_plan(study)
    assert plan.endpoints == ("deviation_opt_m", "deviation_m", "collisions", "near_misses")
    assert plan.tiers["first"] == FIRST and len(plan.tiers["second"]) == 8
    assert [(t.compared, t.baseline) for t in plan.tests if t.tier == "first"] == [
        ("ideal_alt_msg4", "ideal_alt_msg0"), ("aloha3_alt_msg4", "aloha3_alt_msg0"), ("aloha3_alt_msg4", "ideal_alt_msg4")]
    assert len(plan.tests) == 9 and plan.q == 0.05
    assert (plan.verdict.compared, plan.verdict.baseline, plan.verdict_endpoint) == ("aloha3_alt_msg4", "aloha3_sim_msg4", "deviation_opt_m")
    assert {cell: (e["schedule"], e["load"]) for cell, e in plan.cells.items()} == {
        "ideal_alt": ("alternating", 0.0), "aloha3_alt": ("alternating", 2.79), "aloha20_alt": ("alternating", 0.42),
        "ideal_sim": ("simultaneous", 0.0), "aloha3_sim": ("simultaneous", 4.67), "aloha20_sim": ("simultaneous", 0.70)}


def _edited(tmp_path: Path, edit) -> Path:
    data = yaml.safe_load(STUDY.read_text())
    edit(data)
    path = tmp_path / "communication.yml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["comparisons"]["benefit_of_communication"]["loads"].update(aloha3_alt=3.5),
     r"loads.aloha3_alt = 3.5, but the tracks' configs load the channel at 2.792"),
    (lambda d: d["comparisons"]["tiers"]["second"].pop(), r"tiers must list every track once"),
    (lambda d: d["comparisons"]["first_tier"].append({"compared": "aloha3_sim_msg4", "baseline": "ideal_alt_msg4"}),
     r"first_tier: aloha3_sim_msg4 - ideal_alt_msg4: 'aloha3_sim_msg4' is not a track of tier first"),
    (lambda d: d["comparisons"]["endpoints"].append("speed"), r"endpoints \['speed'\] are not per-episode keys"),
    (lambda d: d["comparisons"]["verdict_rule"].update(baseline="ideal_sim_msg4"), r"verdict_rule must name a declared test"),
    (lambda d: d["methods"].update(ippo={"backend": "benchmarl", "algo": "ippo"}), r"tracks of one method; the study has 2"),
])
def test_a_bad_plan_is_named(tmp_path, edit, message):
    with pytest.raises(ValueError, match=message):
        load_plan(load_study(_edited(tmp_path, edit)))


def _numbers(run_means: dict[str, list[float]], reference: dict[str, float]) -> dict[str, object]:
    """One track's numbers: per run two episodes whose mean is the given run mean (+- 0.01, and
    for 0 / 1 flags the value twice), the reference at its value twice."""
    def episodes(value, key):
        return [value, value] if key == "success" else [value - 0.01, value + 0.01]

    seeds = range(len(next(iter(run_means.values()))))
    return {"reference": {k: [v, v] for k, v in reference.items()},
            "runs": {seed: {k: episodes(values[seed], k) for k, values in run_means.items()} for seed in seeds}}


BASE = {"deviation_opt_m": [0.30, 0.31, 0.32, 0.33, 0.90], "deviation_m": [0.4] * 5, "collisions": [2.0] * 5,
        "near_misses": [3.0] * 5, "success": [0.0] * 5, "distance_m": [9.0] * 5, "energy_j": [100.0] * 5}
TALKING = {**BASE, "deviation_opt_m": [0.10, 0.11, 0.12, 0.13, 0.25]}  # below every BASE run
REFERENCE = {"deviation_opt_m": 0.32, "deviation_m": 0.4, "collisions": 2.0, "near_misses": 4.0, "success": 0.0,
             "distance_m": 9.0, "energy_j": 90.0}


def _tiers(plan, run: tuple[str, ...]) -> dict[str, dict[str, object]]:
    return {name: {"tracks": list(tracks), "run": name in run, "missing": [] if name in run else ["x"]}
            for name, tracks in plan.tiers.items()}


def _study_with_reps(reps: int):
    import dataclasses

    return dataclasses.replace(load_study(STUDY), bootstrap_reps=reps)


def test_the_first_tier_alone_on_synthetic_runs():
    study = _study_with_reps(2000)
    plan = load_plan(study)
    numbers = {name: _numbers(TALKING if name.endswith("msg4") else BASE, REFERENCE) for name in FIRST}
    rep = communication_report(study, plan, numbers, _tiers(plan, ("first",)))
    assert list(rep["tracks"]) == list(FIRST)
    # IQM of five runs is the mean of the middle three: 0.32 and 0.12
    assert rep["tracks"]["ideal_alt_msg0"]["iqm"]["deviation_opt_m"]["mean"] == pytest.approx(0.32)
    assert rep["tracks"]["ideal_alt_msg4"]["iqm"]["deviation_opt_m"]["mean"] == pytest.approx(0.12)
    assert rep["tracks"]["ideal_alt_msg0"]["reference"]["near_misses"]["mean"] == 4.0
    # the IQM ratio to the reference and the goals: deviation 0.4 / 0.4 = 1 > 0.9, near-misses 3 / 4 = 0.75 > 0.7,
    # collisions 2 / 2 = 1 > 0.7 miss; distance 9 / 9 = 1 <= 1.05 is met
    ratios = rep["tracks"]["ideal_alt_msg0"]["iqm_ratio"]
    assert ratios["deviation_m"]["mean"] == pytest.approx(1.0) and ratios["near_misses"]["mean"] == pytest.approx(0.75)
    assert rep["tracks"]["ideal_alt_msg0"]["goals_met"] == ["distance_m"]
    # benefit: IQM(msg0) - IQM(msg4) = 0.32 - 0.12, on both channels of the first tier, the load the file declares
    benefit = rep["benefit"]["cells"]
    assert set(benefit) == {"ideal_alt", "aloha3_alt"} and benefit["aloha3_alt"]["load"] == 2.79
    block = benefit["ideal_alt"]["endpoints"]["deviation_opt_m"]
    assert block["mean"] == pytest.approx(0.20) and block["ci95"][0] > 0 and block["statistic"] == "iqm"
    assert benefit["ideal_alt"]["endpoints"]["collisions"] == {**block, "mean": 0.0, "ci95": [0.0, 0.0], "p": 1.0,
                                                               "significant": False}
    # the first tier's three tests on four endpoints: 12 in the family
    assert [(t["compared"], t["baseline"]) for t in rep["tests"]] == [
        ("ideal_alt_msg4", "ideal_alt_msg0"), ("aloha3_alt_msg4", "aloha3_alt_msg0"), ("aloha3_alt_msg4", "ideal_alt_msg4")]
    assert rep["multiplicity"] == {"method": "benjamini-hochberg", "q": 0.05, "tests": 12, "survive": 2}
    message = rep["tests"][0]["endpoints"]["deviation_opt_m"]
    # every resampled difference is negative (the two groups do not overlap): p = 0, BH keeps it, it favours the message
    assert message["mean"] == pytest.approx(np.mean(TALKING["deviation_opt_m"]) - np.mean(BASE["deviation_opt_m"]))
    assert message["p"] == 0.0 and message["bh"] and message["favours"] == "compared"
    same = rep["tests"][2]["endpoints"]["deviation_opt_m"]  # aloha3 msg4 - ideal msg4: the same runs
    assert same["mean"] == 0.0 and same["p"] == 1.0 and not same["bh"] and same["favours"] is None
    # the BH decisions are experiments.stats.benjamini_hochberg's on the family's p-values
    family = [b for t in rep["tests"] for b in t["endpoints"].values()]
    assert [b["bh"] for b in family] == benjamini_hochberg([b["p"] for b in family], 0.05).tolist()
    assert rep["verdict"]["answer"] == "not run"
    text = format_communication_markdown(rep)
    assert "Not run: tier(s) second" in text and "over the 12 tests" in text and "**not run**" in text


def _both_tiers(talking_alt: dict[str, list[float]]):
    study = _study_with_reps(2000)
    plan = load_plan(study)
    numbers = {}
    for tracks in plan.tiers.values():
        for name in tracks:
            numbers[name] = _numbers(talking_alt if name == "aloha3_alt_msg4" else TALKING if name.endswith("msg4") else BASE,
                                     REFERENCE)
    return communication_report(study, plan, numbers, _tiers(plan, ("first", "second")))


def test_both_tiers_answer_the_verdict():
    helps = {**TALKING, "deviation_opt_m": [0.01, 0.02, 0.03, 0.04, 0.05]}  # below every other talking run
    rep = _both_tiers(helps)
    assert rep["multiplicity"]["tests"] == 36
    assert len(rep["benefit"]["cells"]) == 6
    verdict_test = next(t for t in rep["tests"] if (t["compared"], t["baseline"]) == ("aloha3_alt_msg4", "aloha3_sim_msg4"))
    assert verdict_test["endpoints"]["deviation_opt_m"]["favours"] == "compared"
    assert rep["verdict"]["answer"] == "yes"
    # the same, but alternation costs contacts beyond doubt: "no endpoint worse" fails
    worse = {**helps, "collisions": [5.0, 5.1, 5.2, 5.3, 5.4]}
    rep = _both_tiers(worse)
    assert rep["verdict"]["answer"] == "no" and "collisions" in rep["verdict"]["why"]


def test_the_unpaired_bootstrap_on_known_groups():
    apart = unpaired_bootstrap_difference([10.0, 10.5, 11.0, 10.2, 10.8], [0.0, 0.5, 1.0, 0.2, 0.8], reps=2000)
    assert apart["mean"] == pytest.approx(10.0) and apart["p"] == 0.0 and apart["significant"]
    assert 9.0 < apart["ci95"][0] < 10.0 < apart["ci95"][1] < 11.0
    iqm = unpaired_bootstrap_difference([1.0, 2.0, 3.0, 4.0, 100.0], [0.0] * 5, "iqm", reps=2000)
    assert iqm["mean"] == pytest.approx(3.0)  # the middle three of five
    assert unpaired_bootstrap_difference([1.0, 2.0], [1.0, 2.0], reps=2000)["p"] == 1.0  # symmetric about 0
    assert unpaired_bootstrap_difference([2.0, 2.0], [1.0, 1.0])["p"] == 0.0  # nothing to resample
    one = unpaired_bootstrap_difference([1.0, 3.0], [0.0], reps=500)  # a group of one value resamples to itself
    assert one == unpaired_bootstrap_difference([1.0, 3.0], [0.0], reps=500) and one["n"] == [2, 1]
    assert one["mean"] == 2.0 and one["ci95"] == [1.0, 3.0]
    with pytest.raises(ValueError, match="statistic 'median'"):
        unpaired_bootstrap_difference([1.0], [2.0], "median")
    with pytest.raises(ValueError, match="non-empty groups of finite values"):
        unpaired_bootstrap_difference([], [2.0])


def test_benjamini_hochberg_on_known_p_values():
    # ranks 1-4 at q = 0.05: thresholds 0.0125, 0.025, 0.0375, 0.05; only the smallest passes its own
    assert benjamini_hochberg([0.04, 0.01, 0.03, 0.2]).tolist() == [False, True, False, False]
    # a larger rank that passes carries the smaller ones with it (0.04 <= 0.05 * 4 / 4)
    assert benjamini_hochberg([0.04, 0.01, 0.03, 0.04]).tolist() == [True, True, True, True]


def _tiny_study(tmp_path: Path) -> Path:
    data = yaml.safe_load(STUDY.read_text())
    data["training"]["seeds"] = [0, 1, 2]
    data["test"]["seeds"] = {"first": 10300, "count": 2}
    data["test"]["bootstrap_reps"] = 300
    for block in [*(t["train"] for t in data["tracks"].values()), *data["test"]["scenarios"].values()]:
        block["set"]["max_cycles"] = 15
    path = tmp_path / "communication.yml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _fake_run(folder: Path) -> None:
    folder.mkdir(parents=True)
    (folder / "status.yml").write_text(yaml.safe_dump({"state": "complete", "files": {"best_model.zip": folder.name}}))


def test_the_command_reports_the_first_tier_of_fake_runs(tmp_path, monkeypatch, capsys):
    """msg0 runs play the zero controller, msg4 runs the reference: each msg4 track has the
    reference's numbers exactly, and the benefit is the zero controller's IQM minus the reference's."""
    path = _tiny_study(tmp_path)
    study = load_study(path)
    runs = tmp_path / "runs"
    for name in FIRST:
        for seed in study.train_seeds:
            _fake_run(run_folder(runs, study.track(name), study.method("mappo"), seed))
    monkeypatch.setattr(study_report, "policy_spec",
                        lambda method, folder: "zero" if "_msg0" in str(folder) else "potential-field")
    out = tmp_path / "out"
    argv = ["--study", str(path), "report", "--runs", str(runs), "--cache", str(tmp_path / "cache"), "--no-progress",
            "--json", str(out / "communication.json"), "--markdown", str(out / "communication.md"), "--figures", str(out)]
    assert study_mod.main(argv) == 0
    rep = json.loads((out / "communication.json").read_text())
    assert rep["tiers"]["first"]["run"] and not rep["tiers"]["second"]["run"]
    assert rep["multiplicity"]["tests"] == 12 and rep["verdict"]["answer"] == "not run"
    for name in ("ideal_alt_msg4", "aloha3_alt_msg4"):
        track = rep["tracks"][name]
        for key in rep["study"]["endpoints"]:
            assert track["iqm"][key]["mean"] == pytest.approx(track["reference"][key]["mean"], rel=1e-12, abs=1e-15)
    ideal = rep["benefit"]["cells"]["ideal_alt"]["endpoints"]["deviation_opt_m"]
    assert ideal["mean"] == pytest.approx(rep["tracks"]["ideal_alt_msg0"]["iqm"]["deviation_opt_m"]["mean"]
                                          - rep["tracks"]["ideal_alt_msg4"]["iqm"]["deviation_opt_m"]["mean"])
    assert (out / "benefit_vs_load.png").stat().st_size > 10_000
    assert (out / "communication.md").read_text() == format_communication_markdown(rep)
    assert rep["command"].startswith("swarm-eval study --study")
    # the figure is made again from the JSON alone
    again = tmp_path / "again"
    again.mkdir()
    assert [p.name for p in communication_figures(rep, again)] == ["benefit_vs_load.png"]


def test_the_command_refuses_a_study_whose_first_tier_has_not_run(tmp_path, capsys):
    path = _tiny_study(tmp_path)
    with pytest.raises(SystemExit):
        study_mod.main(["--study", str(path), "report", "--runs", str(tmp_path / "runs")])
    assert "no tier has run; tier first misses" in capsys.readouterr().err


def test_the_reference_runs_once_per_config_it_can_tell_apart_with_the_same_numbers(tmp_path, monkeypatch):
    """The scripted reference reads no message: a ``_msg4`` track shares its ``_msg0`` twin's
    reference episodes.  The first tier's four tracks take two reference jobs (one per channel)
    instead of four, and the report is the one made from the reference run on every track's own
    config (the earlier rule), number for number."""
    from experiments.policies import is_scripted
    from experiments.study import communication_report as module
    from experiments.study.numbers import cached_full_numbers, full_episodes_job

    path = _tiny_study(tmp_path)
    study = load_study(path)
    runs = tmp_path / "runs"
    for name in FIRST:
        for seed in study.train_seeds:
            _fake_run(run_folder(runs, study.track(name), study.method("mappo"), seed))
    monkeypatch.setattr(study_report, "policy_spec", lambda method, folder: "zero")  # the runs: not the reference
    ran: list = []
    real_run_jobs = module.run_jobs

    def counting_run_jobs(jobs, *args, **kwargs):
        ran.extend(jobs)
        return real_run_jobs(jobs, *args, **kwargs)

    monkeypatch.setattr(module, "run_jobs", counting_run_jobs)
    rep = module.make_communication_report(study, runs, None, 1, False)
    reference_jobs = [job.job for job in ran if job.job.policy == study.reference]
    assert [job.config.control.message_dim for job in reference_jobs] == [0, 0]  # ideal_alt, aloha3_alt: each msg0's
    assert len(ran) == 2 + len(FIRST) * len(study.train_seeds)
    # the earlier rule: the reference on every track's own test config
    own = {}
    for name in FIRST:
        (scenario,) = study.track(name).test
        config = study.test_scenarios[scenario].config()
        own[name] = cached_full_numbers(full_episodes_job(config, study.reference, study.test_seeds, None))
    assert own["ideal_alt_msg4"] == own["ideal_alt_msg0"] and own["aloha3_alt_msg4"] == own["aloha3_alt_msg0"]
    assert own["ideal_alt_msg0"] != own["aloha3_alt_msg0"]  # the channel does change the reference's episodes
    runs_numbers = {name: {seed: cached_full_numbers(full_episodes_job(
        study.test_scenarios[study.track(name).test[0]].config(), "zero", study.test_seeds, None))
        for seed in study.train_seeds} for name in FIRST}
    plan = load_plan(study)
    before = communication_report(study, plan, {name: {"reference": own[name], "runs": runs_numbers[name]} for name in FIRST},
                                  module.tier_status(study, plan, runs))
    assert json.dumps(rep, sort_keys=True) == json.dumps(before, sort_keys=True)
    for name in FIRST:
        assert rep["tracks"][name]["reference"] == before["tracks"][name]["reference"]
    # a saved model may read the messages: its configs stay apart
    assert not is_scripted("sb3:/no/such/model.zip") and is_scripted("potential-field+cbf")
    msg4 = study.test_scenarios[study.track("ideal_alt_msg4").test[0]].config()
    assert module.reference_play_config("sb3:/no/such/model.zip", msg4) is msg4
    assert module.reference_play_config("potential-field", msg4).control.message_dim == 0
