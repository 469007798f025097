"""The study report's metrics by robot type (issue 35 item 6; ``test.by_type`` of
experiments/grids/hetero_v1.yml): the deviation of each type on known arrays, the per-episode
numbers' sums and weighted means against the team's, and a whole report on fake runs of
hetero_10 whose values are known (a method that plays the reference has the reference's numbers)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from experiments import study as study_mod
from experiments.study import load_study, run_folder
from experiments.study import report as study_report
from experiments.study.numbers import (
    by_type_keys,
    deviation_by_type,
    final_window_samples,
    full_episodes_job,
    full_numbers,
)

HETERO_STUDY = Path(__file__).resolve().parents[1] / "experiments" / "grids" / "hetero_v1.yml"


def test_the_final_window_counts_samples_as_the_ledger_does():
    assert final_window_samples(601, 0.1) == 10  # 600 steps: the last 10 step samples
    assert final_window_samples(11, 0.1) == 10  # 10 steps: exactly the window
    assert final_window_samples(6, 0.1) == 6  # 5 steps: every sample, sample 0 too
    assert final_window_samples(3, 2.0) == 1  # a window shorter than a step: one sample


def test_deviation_by_type_on_known_arrays():
    # 3 robots: type 0 robots 0 and 2, type 1 robot 1; 12 samples, dt 0.1 s: the window is the last 10
    t, n = 12, 3
    slots = np.zeros((t, n, 2))
    positions = np.zeros((t, n, 2))
    positions[:, 0, 0] = 0.3  # robot 0 always 0.3 m off
    positions[:, 2, 1] = np.r_[np.full(2, 99.0), np.full(10, 0.1)]  # robot 2: 0.1 m off in the window, far before it
    positions[:, 1, 0] = np.r_[np.full(2, 99.0), np.linspace(0.0, 0.9, 10)]  # robot 1: 0, 0.1, ..., 0.9 in the window
    out = deviation_by_type(positions, slots, np.array([0, 1, 0]), ("big", "small"), 0.1)
    assert out == {"deviation_m_type_big": pytest.approx(0.2), "deviation_m_type_small": pytest.approx(0.45)}
    # a type without robots has no deviation
    empty = deviation_by_type(positions, slots, np.array([0, 0, 0]), ("big", "small"), 0.1)
    assert empty["deviation_m_type_big"] == pytest.approx((0.3 + 0.1 + 0.45) / 3) and math.isnan(empty["deviation_m_type_small"])


def test_full_numbers_by_type_add_up_to_the_team(tmp_path):
    from experiments.configs import build_config
    from experiments.policies import run_episodes

    config = build_config("hetero_10", [("max_cycles", 30)])
    results = run_episodes(config, "potential-field", [10100, 10101])
    numbers = full_numbers(results)
    kinds = results[0].type_names
    counts = np.bincount(results[0].robot_type, minlength=len(kinds))
    for k in range(len(results)):
        contacts = sum(numbers[key][k] for key in numbers if key.startswith("collisions_type_"))
        energy = sum(numbers[f"energy_j_type_{name}"][k] for name in kinds)
        deviation = sum(c * numbers[f"deviation_m_type_{name}"][k] for c, name in zip(counts, kinds)) / counts.sum()
        assert contacts == numbers["collisions"][k]
        assert energy == pytest.approx(numbers["energy_j"][k], rel=1e-12)
        assert deviation == pytest.approx(numbers["deviation_m"][k], rel=1e-12)  # each robot on its own slot
        assert numbers["success"][k] == numbers["converged"][k]
    assert all(set(numbers[f"success_type_{name}"]) <= {0.0, 1.0} for name in kinds)  # each type's settled flag
    assert by_type_keys(numbers) == ["success", "deviation_m", *(f"success_type_{n}" for n in kinds),
                                     *(f"deviation_m_type_{n}" for n in kinds),
                                     *(k for k in numbers if k.startswith("collisions_type_")),
                                     *(f"energy_j_type_{n}" for n in kinds)]
    # one type: no keys by type
    homogeneous = full_numbers(run_episodes(build_config("four_nodes_10", [("max_cycles", 5)]), "zero", [10100]))
    assert by_type_keys(homogeneous) == ["success", "deviation_m"]
    assert not any("_type_" in key for key in homogeneous)
    # its cache names are not the four figures' (an entry of those is never read for these)
    from experiments.study.report import episodes_job

    seeds = range(10100, 10102)
    assert full_episodes_job(config, "zero", seeds, tmp_path).cache != episodes_job(config, "zero", seeds, tmp_path).cache


def _tiny_hetero_study(tmp_path: Path) -> Path:
    data = yaml.safe_load(HETERO_STUDY.read_text())
    data["methods"] = {"still": {"backend": "sb3", "algo": "ppo"}, "same": {"backend": "sb3", "algo": "ppo"}}
    data["training"].pop("hyperparams")
    data["training"]["seeds"] = [0, 1, 2]
    data["selection"]["seeds"] = {"first": 2000, "count": 2}
    data["test"]["seeds"] = {"first": 10500, "count": 2}
    data["test"]["scenarios"] = {"short": {"scenario": "hetero_10", "set": {"max_cycles": 30}}}
    data["tracks"] = {"hetero": {"train": {"scenario": "hetero_10", "set": {"max_cycles": 30}}, "test": ["short"]}}
    data["test"]["bootstrap_reps"] = 500
    path = tmp_path / "hetero.yml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))  # the methods in their order: the first is the difference's base
    return path


def _fake_run(folder: Path) -> None:
    folder.mkdir(parents=True)
    (folder / "status.yml").write_text(yaml.safe_dump({"state": "complete", "files": {"best_model.zip": folder.name}}))
    row = {"timesteps": 100, "deviation_m": 0.1, "near_miss_events": 1.0, "collisions": 1.0, "distance_travelled_m": 8.0,
           "excess_safety_events": 0.0, "excess_distance_m": 0.0, "best": True}
    (folder / "evaluations.yml").write_text(yaml.safe_dump({"budget": {}, "evaluations": [row]}))


def test_the_hetero_report_gives_each_method_its_metrics_by_type(tmp_path, monkeypatch):
    """'still' plays the zero controller, 'same' the reference: 'same' has the reference's means
    exactly, its IQM over identical runs has no width, and 'same' - 'still' is the difference of
    the two controllers' means."""
    study = load_study(_tiny_hetero_study(tmp_path))
    assert study.by_type
    runs = tmp_path / "runs"
    for seed in study.train_seeds:
        for name in ("still", "same"):
            _fake_run(run_folder(runs, study.track("hetero"), study.method(name), seed))
    monkeypatch.setattr(study_report, "policy_spec", lambda method, folder: "zero" if method.name == "still" else "potential-field")
    cache = tmp_path / "cache"
    cache.mkdir()
    rep = study_mod.make_report(study, runs, cache, workers=1, progress=False, frontier=None)
    block = rep["tracks"]["hetero"]["test"]["short"]["by_type"]
    kinds = ("large", "small", "leader")
    assert block["metrics"][:8] == ["success", "deviation_m", *(f"success_type_{k}" for k in kinds),
                                    *(f"deviation_m_type_{k}" for k in kinds)]
    assert sum(k.startswith("collisions_type_") for k in block["metrics"]) == 6  # the 3 x 4 / 2 type pairs
    assert block["difference_to"] == "still" and list(block["difference"]) == ["same"]
    for key in block["metrics"]:
        reference = block["reference"][key]["mean"]
        same = block["methods"]["same"]["iqm"][key]
        assert same["mean"] == pytest.approx(reference, rel=1e-12, abs=1e-15) and same["ci95"][0] == same["ci95"][1]
        same_ratio = block["methods"]["same"]["iqm_ratio"][key]
        assert same_ratio is None if reference == 0 else same_ratio["mean"] == pytest.approx(1.0, rel=1e-12)
        still = block["methods"]["still"]["iqm"][key]["mean"]
        difference = block["difference"]["same"][key]
        assert difference["mean"] == pytest.approx(reference - still, abs=1e-12)
        assert difference["p"] == (1.0 if difference["mean"] == 0.0 else 0.0)  # identical runs: nothing to resample
    # the zero controller never settles and spends less than the one that drives to the slots
    still_runs = block["methods"]["still"]["runs"]
    assert all(run[key] == 0.0 for run in still_runs.values() for key in ("success", *(f"success_type_{k}" for k in kinds)))
    assert all(run[f"energy_j_type_{k}"] < block["reference"][f"energy_j_type_{k}"]["mean"]
               for run in still_runs.values() for k in kinds)
    # the team's figures as before, beside
    assert set(rep["tracks"]["hetero"]["test"]["short"]["methods"]["same"]["iqm_means"]) == set(study_mod.METRICS)
    text = study_mod.format_markdown(rep)
    assert "By robot type" in text and "| energy_j_type_leader |" in text and "same - still" in text
    assert "| success_type_leader |" in text


def test_a_study_without_types_reports_no_block_by_type():
    assert not load_study(study_mod.DEFAULT_STUDY).by_type
