"""``swarm-eval study report``'s numbers: per track, the choice of the best method on the
selection seeds (each run's kept row in ``evaluations.yml``), then every run's kept model and the
reference once on the test seeds of the track's test scenarios (see docs/training.md, "The
study's pipeline")."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env.config import SwarmConfig
from training.selection import row_key

from ..frontier import PLANES, beyond_frontier, frontier_points
from ..jobs import CachedJob, Job, cache_name, cached_numbers, run_jobs
from ..seeds import seed_range_use
from ..stats import IQM_BOOTSTRAP_SEED, iqm_ci95, mean_ci95_band, paired_difference, stat, unpaired_bootstrap_difference
from .numbers import by_type_keys, cached_full_numbers, full_episodes_job
from .spec import METRICS, SCORED, Method, NamedConfig, Study
from .train import PROG, run_folder, run_state

__all__ = ["SB3_MODEL", "by_type_block", "choose", "complete_runs", "endpoints_met", "episodes_job", "goals_met", "kept_row", "learning_curves",
           "make_report", "policy_spec", "ratio", "read_evaluations", "run_hashes", "timing", "worse"]

SB3_MODEL = "best_model.zip"
"""The model file of an SB3 run folder that ``swarm-eval --policy ppo:PATH`` loads."""


# -- choice on the selection seeds ---------------------------------------------------------------


def read_evaluations(folder: Path) -> dict[str, Any]:
    path = folder / "evaluations.yml"
    if not path.is_file():
        raise ValueError(f"{folder}: no evaluations.yml (the run has not evaluated a checkpoint)")
    return yaml.safe_load(path.read_text())


def kept_row(evaluations: dict[str, Any]) -> dict[str, Any]:
    """The evaluation row of the checkpoint a run kept: the last row marked ``best``."""
    rows = [row for row in evaluations["evaluations"] if row.get("best")]
    if not rows:
        raise ValueError("evaluations.yml has no row marked best")
    return rows[-1]


def ratio(mine: float, reference: float) -> float | None:
    """``mine / reference``; None when the reference is 0 (a ratio to nothing is undefined)."""
    return None if reference == 0 else mine / reference


def _iqm_block(values: Sequence[float | None], reps: int) -> dict[str, Any] | None:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    if len(finite) != len(values) or not finite:
        return None
    return iqm_ci95(finite, reps=reps)


def goals_met(iqm: dict[str, dict[str, Any] | None], goal: dict[str, float]) -> list[str]:
    """The metrics whose IQM ratio is within its goal."""
    return [m for m, limit in goal.items() if iqm.get(m) is not None and iqm[m]["mean"] <= limit]


def worse(iqm: dict[str, dict[str, Any] | None]) -> list[str]:
    """The metrics on which a method is worse than the reference beyond doubt: the 95 % interval
    of its IQM ratio lies above 1 ("no worse on dense_20" means this list is empty)."""
    return [m for m, block in iqm.items() if block is not None and block["ci95"][0] > 1]


def choose(per_method: dict[str, dict[str, Any]], goal: dict[str, float], eligible_deviation_ratio: float) -> str:
    """The best method: among those whose IQM deviation ratio is at most
    ``eligible_deviation_ratio`` (a policy that barely moves meets the safety and distance goals
    without doing the task), the most goals met at the IQM ratio, ties broken by the lower
    deviation ratio; with none eligible, the lowest deviation ratio.  A method without a deviation
    ratio is never eligible and loses ties."""
    def deviation(name: str) -> float:
        block = per_method[name]["iqm_ratio"].get("deviation_m")
        return block["mean"] if block else math.inf

    eligible = [name for name in per_method if deviation(name) <= eligible_deviation_ratio]
    if not eligible:
        return min(per_method, key=deviation)
    return min(eligible, key=lambda name: (-len(goals_met(per_method[name]["iqm_ratio"], goal)), deviation(name)))


# -- episodes ------------------------------------------------------------------------------------


def policy_spec(method: Method, folder: Path) -> str:
    """The ``swarm-eval --policy`` spec of a run's kept model."""
    if method.backend == "sb3":
        return f"ppo:{folder / SB3_MODEL}"
    return f"{method.backend}:{folder}"


def run_hashes(folder: Path) -> Any:
    """The ``files`` hashes of a run folder's ``status.yml`` (None without one): what identifies its models."""
    status = folder / "status.yml"
    return (yaml.safe_load(status.read_text()) or {}).get("files") if status.is_file() else None


def _model_hashes(spec: str) -> Any:
    """What identifies the model behind a ``PREFIX:PATH`` spec (None for a scripted controller)."""
    if ":" not in spec:
        return None
    path = Path(spec.partition(":")[2])
    return run_hashes(path if path.is_dir() else path.parent)


def episodes_job(config: SwarmConfig, spec: str, seeds: range, cache_dir: Path | None, full: bool = False) -> CachedJob:
    """All of ``seeds`` for one policy in one job, cached by config, policy, seeds and the model's
    file hashes (a retrained run never reads a stale file); ``full``: every metric and the
    metrics by type (:func:`.numbers.full_episodes_job`, run by :func:`.numbers.cached_full_numbers`)."""
    if full:
        return full_episodes_job(config, spec, seeds, cache_dir, model=_model_hashes(spec))
    job = Job(config, spec, seeds.start, None, len(seeds))
    cache = None if cache_dir is None else str(cache_dir / cache_name(job, extra=_model_hashes(spec)))
    return CachedJob(job, cache)



# -- the report ----------------------------------------------------------------------------------



def complete_runs(study: Study, runs: Path) -> dict[str, dict[str, dict[int, Path]]]:
    """The finished run folders, by track, method and seed; a ValueError lists those that are not."""
    missing, folders = [], {}
    for track in study.tracks:
        folders[track.name] = {}
        for method in study.methods:
            folders[track.name][method.name] = {}
            for seed in study.train_seeds:
                folder = run_folder(runs, track, method, seed)
                if run_state(folder) != "complete":
                    missing.append(str(folder))
                folders[track.name][method.name][seed] = folder
    if missing:
        raise ValueError(f"runs not complete (run `{PROG} train` first): {', '.join(missing)}")
    return folders


def _selection_block(study: Study, folders: dict[str, dict[int, Path]], reference: dict[str, list[float]]) -> dict[str, Any]:
    """A track's choice: per method its runs' kept rows (the ``evaluations.yml`` rows name a
    metric by its registry name, the study by its key), ratios to the reference on the same
    selection seeds, their IQM and the goals met; the best method and the shipped seed."""
    ref_means = {m: float(np.mean(reference[m])) for m in METRICS}
    per_method = {}
    for name, by_seed in folders.items():
        runs = {}
        for seed, folder in by_seed.items():
            evaluations = read_evaluations(folder)
            row = kept_row(evaluations)
            runs[seed] = {
                "timesteps": int(row["timesteps"]),
                "means": {m.key: float(row[m.name]) for m in SCORED},
                "ratio": {m.key: ratio(float(row[m.name]), ref_means[m.key]) for m in SCORED},
                "checkpoint_key": list(row_key(row)),
            }
        iqm = {m: _iqm_block([r["ratio"][m] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        per_method[name] = {"runs": runs, "iqm_ratio": iqm, "goals_met": goals_met(iqm, study.goal)}
    best = choose(per_method, study.goal, study.eligible_deviation_ratio)
    shipped_seed = min(per_method[best]["runs"], key=lambda s: tuple(per_method[best]["runs"][s]["checkpoint_key"]))
    return {"reference_means": ref_means, "methods": per_method, "best_method": best, "shipped_seed": shipped_seed}


def _scenario_block(study: Study, numbers: dict[str, dict[int, dict[str, list[float]]]],
                    reference: dict[str, list[float]], frontier: dict[str, Any] | None) -> dict[str, Any]:
    block: dict[str, Any] = {"reference": {m: stat(reference[m]) for m in METRICS}, "methods": {}}
    ref_means = {m: float(np.mean(reference[m])) for m in METRICS}
    for name, by_seed in numbers.items():
        runs = {
            seed: {
                "means": {m: stat(values[m]) for m in METRICS},
                "ratio": {m: ratio(float(np.mean(values[m])), ref_means[m]) for m in METRICS},
                "difference": {m: paired_difference(values[m], reference[m]) for m in METRICS},
            }
            for seed, values in by_seed.items()
        }
        iqm = {m: _iqm_block([r["ratio"][m] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        iqm_means = {m: _iqm_block([r["means"][m]["mean"] for r in runs.values()], study.bootstrap_reps) for m in METRICS}
        method_block = {"runs": runs, "iqm_ratio": iqm, "iqm_means": iqm_means, "goals_met": goals_met(iqm, study.goal),
                        "worse": worse(iqm)}
        if frontier is not None:
            method_block["beyond_frontier"] = _beyond(frontier, iqm_means)
        block["methods"][name] = method_block
    if study.by_type:
        block["by_type"] = by_type_block(numbers, reference, study.bootstrap_reps)
    return block


def by_type_block(numbers: dict[str, dict[int, dict[str, list[float]]]], reference: dict[str, list[float]],
                  reps: int) -> dict[str, Any]:
    """A test scenario's metrics by robot type (``test.by_type``; :func:`.numbers.by_type_keys`:
    settled fraction, the team's deviation, the settled fraction of each type, the deviation of each type, contacts of each type pair,
    energy of each type), from every run's per-episode :func:`.numbers.full_numbers`:

    - ``reference``: the reference's mean over the test episodes with its t-interval (:func:`stat`);
    - ``methods.NAME.runs.SEED``: each run's mean over the test episodes; ``methods.NAME.iqm``:
      the IQM over runs with its 95 % bootstrap interval over runs (:func:`iqm_ci95`; None where a
      run has no finite value); ``methods.NAME.iqm_ratio``: the same of each run's mean over the
      reference's (None where the reference's mean is 0: a ratio to nothing is undefined);
    - ``difference.NAME``: for each method after the first, its IQM minus the first method's, with
      the unpaired percentile bootstrap over the two methods' runs
      (:func:`experiments.stats.unpaired_bootstrap_difference`, ``"iqm"``; hetero_v1: per-type
      minus shared; an interval that excludes 0 is a difference).

    Units: settled fraction 0-1, deviations m, contacts per episode, energy J."""
    keys = by_type_keys(reference)
    out: dict[str, Any] = {"metrics": keys, "reference": {k: stat(reference[k]) for k in keys}, "methods": {}, "difference": {}}
    run_means: dict[str, dict[str, list[float]]] = {}
    for name, by_seed in numbers.items():
        runs = {seed: {k: float(np.mean(values[k])) for k in keys} for seed, values in by_seed.items()}
        run_means[name] = {k: [r[k] for r in runs.values()] for k in keys}
        ratios = {k: [ratio(v, float(np.mean(reference[k]))) for v in run_means[name][k]] for k in keys}
        out["methods"][name] = {"runs": runs, "iqm": {k: _iqm_block(run_means[name][k], reps) for k in keys},
                                "iqm_ratio": {k: _iqm_block(ratios[k], reps) for k in keys}}
    names = list(numbers)
    for name in names[1:]:
        out["difference"][name] = {
            k: (unpaired_bootstrap_difference(run_means[name][k], run_means[names[0]][k], "iqm", reps, IQM_BOOTSTRAP_SEED)
                if all(math.isfinite(v) for v in run_means[name][k] + run_means[names[0]][k]) else None)
            for k in keys}
    out["difference_to"] = names[0] if len(names) > 1 else None
    return out


def _beyond(frontier: dict[str, Any], iqm_means: dict[str, Any]) -> dict[str, bool]:
    """For each plane of the frontier report, whether the method's IQM point (of the runs' test
    means) lies beyond the controller's front (:func:`experiments.frontier.beyond_frontier`)."""
    out = {}
    for plane, (x_name, y_name) in PLANES.items():
        if iqm_means.get(x_name) is None or iqm_means.get(y_name) is None:
            continue
        point = (iqm_means[x_name]["mean"], iqm_means[y_name]["mean"])
        out[plane] = bool(beyond_frontier(point, frontier_points(frontier, plane)))
    return out


def _frontier_matches(frontier: dict[str, Any] | None, scenario: NamedConfig, study: Study) -> bool:
    """Whether a frontier report was run on this test scenario (same scenario, no overrides) and on
    all of the study's test seeds, so its points are comparable with the runs' means."""
    if frontier is None:
        return False
    return (frontier["scenario"] == scenario.scenario and not scenario.overrides and not frontier["study"]["set"]
            and frontier["complete"] and frontier["seeds"] == [study.test_seeds.start, study.test_seeds.stop - 1])


def make_report(study: Study, runs: Path, cache_dir: Path | None, workers: int, progress: bool,
                frontier: dict[str, Any] | None) -> dict[str, Any]:
    """Per track: the choice on the selection seeds, then every run and the reference on the
    track's test scenarios."""
    folders = complete_runs(study, runs)
    jobs, keys = [], []
    full = study.by_type  # the test episodes' metrics by type too (the selection's choice reads the scored four)
    for track in study.tracks:
        jobs.append(episodes_job(track.train.config(), study.reference, study.selection_seeds, cache_dir, full))
        keys.append((track.name, "selection", "reference", None))
        for name in track.test:
            config = study.test_scenarios[name].config()
            jobs.append(episodes_job(config, study.reference, study.test_seeds, cache_dir, full))
            keys.append((track.name, name, "reference", None))
            for method in study.methods:
                for seed, folder in folders[track.name][method.name].items():
                    jobs.append(episodes_job(config, policy_spec(method, folder), study.test_seeds, cache_dir, full))
                    keys.append((track.name, name, method.name, seed))
    results = run_jobs(jobs, workers, progress=progress, desc="study episodes",
                       worker=cached_full_numbers if full else cached_numbers)
    by_key = dict(zip(keys, results))
    tracks = {}
    for track in study.tracks:
        track_folders = folders[track.name]
        selection = _selection_block(study, track_folders, by_key[(track.name, "selection", "reference", None)])
        test = {}
        for name in track.test:
            numbers = {m.name: {seed: by_key[(track.name, name, m.name, seed)] for seed in study.train_seeds}
                       for m in study.methods}
            matches = _frontier_matches(frontier, study.test_scenarios[name], study)
            test[name] = _scenario_block(study, numbers, by_key[(track.name, name, "reference", None)],
                                         frontier if matches else None)
        best = selection["best_method"]
        tracks[track.name] = {
            "train": {"scenario": track.train.scenario, "set": dict(track.train.overrides)},
            "selection": selection,
            "test": test,
            "best_method": best,
            "best_method_goals_met_on_test": test[track.test[0]]["methods"][best]["goals_met"],
            "best_run": str(run_folder(runs, track, study.method(best), selection["shipped_seed"])),
            "curves": learning_curves(track_folders),
            "timing": timing(track_folders),
        }
        if study.endpoints:
            tracks[track.name]["endpoints"] = endpoints_met(study, track, tracks[track.name])
    return {
        "study": {
            "reference": study.reference,
            "training": {"robot_steps": study.robot_steps, "seeds": list(study.train_seeds)},
            "methods": {m.name: dataclasses.asdict(m) for m in study.methods},
            "selection_seeds": [study.selection_seeds.start, study.selection_seeds.stop - 1],
            "test_seeds": [study.test_seeds.start, study.test_seeds.stop - 1],
            "test_scenarios": {s.name: {"scenario": s.scenario, "set": dict(s.overrides)}
                               for s in study.test_scenarios.values()},
            "goal": study.goal,
        },
        "seed_range": {
            "selection": seed_range_use(study.selection_seeds.start, study.selection_seeds.stop - 1),
            "test": seed_range_use(study.test_seeds.start, study.test_seeds.stop - 1),
        },
        "tracks": tracks,
        "shipped_run": tracks[study.tracks[0].name]["best_run"],
        "shipped_model_files": run_hashes(Path(tracks[study.tracks[0].name]["best_run"])),
    }


def endpoints_met(study: Study, track: Any, block: dict[str, Any]) -> dict[str, bool | None]:
    """The study's declared endpoints (``test.endpoints``, :data:`.spec.ENDPOINTS`) for a track's
    report ``block``: the best method's goals all met on the track's first test scenario; the
    best method no worse beyond doubt on ``test.zero_shot``; some method's IQM point beyond the
    controller's frontier on both planes of the first test scenario (None without a frontier)."""
    best, test = block["best_method"], block["test"]
    first = test[track.test[0]]["methods"]
    out: dict[str, bool | None] = {}
    if "goal_ratios" in study.endpoints:
        out["goal_ratios"] = set(first[best]["goals_met"]) == set(study.goal)
    if "no_worse_zero_shot" in study.endpoints:
        out["no_worse_zero_shot"] = test[study.zero_shot]["methods"][best]["worse"] == []
    if "beyond_frontier_both_planes" in study.endpoints:
        placed = [m["beyond_frontier"] for m in first.values() if "beyond_frontier" in m]
        out["beyond_frontier_both_planes"] = (any(all(p.get(plane, False) for plane in PLANES) for p in placed)
                                              if placed else None)
    return out


def learning_curves(folders: dict[str, dict[int, Path]]) -> dict[str, Any]:
    """Per method: the selection-seed evaluation rows of its runs against robot-steps, as the mean
    and 95 % band across training seeds at the robot-step counts every run evaluated."""
    curves = {}
    for name, by_seed in folders.items():
        rows = [read_evaluations(folder)["evaluations"] for folder in by_seed.values()]
        steps = sorted(set.intersection(*[{int(r["timesteps"]) for r in rs} for rs in rows]))
        curve: dict[str, Any] = {"robot_steps": steps}
        for m in SCORED:  # the rows name a metric by its registry name, the curves by its key
            table = np.array([[next(float(r[m.name]) for r in rs if int(r["timesteps"]) == t) for t in steps] for rs in rows])
            mean, low, high = mean_ci95_band(table) if steps else (np.array([]),) * 3
            curve[m.key] = {"mean": mean.tolist(), "low": low.tolist(), "high": high.tolist()}
        curves[name] = curve
    return curves


def timing(folders: dict[str, dict[int, Path]]) -> dict[str, Any]:
    """Per method: the mean over its runs of the wall time and the whole-loop env-steps/s, from the
    ``timing.yml`` every backend writes (``training.run_folder.timing_record``)."""
    out = {}
    for name, by_seed in folders.items():
        records = [yaml.safe_load((f / "timing.yml").read_text()) or {} for f in by_seed.values() if (f / "timing.yml").is_file()]
        out[name] = {"runs": len(records)}
        for key, label in (("wall_time_s", "wall_s"), ("env_steps_per_s", "env_steps_per_s")):
            values = [float(r[key]) for r in records if r.get(key) is not None]
            out[name][label] = float(np.mean(values)) if values else None
    return out

