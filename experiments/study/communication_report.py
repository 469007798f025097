"""The communication study's report (issue 34 item 5; experiments/grids/communication.yml):
from the finished runs of the study folder, the benefit of a message (``message_dim`` 4 against
0) on each channel and schedule, how it falls with channel load (a figure), and the declared
tests of "does alternating activation help talking robots", under Benjamini-Hochberg.

Everything it computes was declared in the file's ``comparisons`` section before any run
(:func:`load_plan` reads and checks it):

- a **tier** (``comparisons.tiers``) is run when every run of its tracks is complete; the report
  tests the first tier alone while the second has not run, and says so;
- each **track**: per run, the mean over its test episodes of every endpoint (primary and
  secondary); per track their IQM over runs with the bootstrap interval
  (:func:`experiments.stats.iqm_ci95`), the reference's mean over the same episodes, and the
  IQM ratio to it on ``test.goal``'s metrics (the reference is run once per config it can tell
  apart, :func:`reference_play_config`: a ``_msg4`` track shares its ``_msg0`` twin's episodes);
- the **benefit** of each channel and schedule: IQM(msg0 runs) - IQM(msg4 runs), positive when
  the message helps, with the unpaired bootstrap over runs
  (:func:`experiments.stats.unpaired_bootstrap_difference`, ``"iqm"``, seed
  :data:`experiments.stats.IQM_BOOTSTRAP_SEED`), against the channel load (``loads``, checked
  against :func:`experiments.mechanisms_v2.config_channel_load`; the ideal channel at 0);
- each **declared test** (``first_tier``, ``second_tier``) on each primary endpoint: compared -
  baseline of the means over runs, the unpaired bootstrap's interval and two-sided p-value (seed
  :data:`experiments.stats.BOOTSTRAP_SEED`), Benjamini-Hochberg at ``q`` over every test of the
  tiers run (:func:`experiments.stats.benjamini_hochberg`); a surviving test favours compared
  (negative: every primary endpoint is smaller-is-better) or baseline;
- the **verdict** (``verdict_rule``): "yes" when its test favours compared on its endpoint and
  favours baseline on none, "no" otherwise, "not run" while its tier is not.

:func:`make_communication_report` runs the test episodes (the cache and the workers of the
study's other reports); :func:`communication_report` is the pure part, from per-episode numbers;
:func:`format_communication_markdown` and :func:`communication_figures` render its JSON.
``swarm-eval study --study experiments/grids/communication.yml report --runs DIR ...`` writes them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env.config import ControlConfig, SwarmConfig
from swarm_env.metrics import episode_metrics

from ..jobs import run_jobs
from ..mechanisms_v2 import config_channel_load
from ..policies import is_scripted
from ..seeds import seed_range_use
from ..stats import BOOTSTRAP_SEED, IQM_BOOTSTRAP_SEED, benjamini_hochberg, iqm_ci95, stat, unpaired_bootstrap_difference
from . import report as study_report
from .numbers import cached_full_numbers, full_episodes_job
from .spec import Study
from .train import run_folder, run_state

__all__ = ["LOAD_TOLERANCE", "CommunicationPlan", "DeclaredTest", "communication_figures", "communication_report",
           "declares_comparisons", "format_communication_markdown", "load_plan", "make_communication_report",
           "reference_play_config", "tier_status"]

LOAD_TOLERANCE = 0.005
"""How far a declared load may be from the computed one, transmitters per slot (the file states two decimals)."""


@dataclass(frozen=True)
class DeclaredTest:
    """One declared comparison of two tracks: ``compared - baseline`` on every primary endpoint."""

    compared: str
    baseline: str
    tier: str
    """The tier that declares it (``first_tier`` -> ``first``)."""


@dataclass(frozen=True)
class CommunicationPlan:
    """The ``comparisons`` section of a communication study file, checked against its tracks."""

    endpoints: tuple[str, ...]
    """Primary endpoints (per-episode keys, smaller is better): each declared test on each is one test of the family."""
    secondary: tuple[str, ...]
    """Reported with intervals, not in the family."""
    tiers: dict[str, tuple[str, ...]]
    """Tier name -> its tracks, in the declared order."""
    tests: tuple[DeclaredTest, ...]
    benefit_endpoint: str
    """The figure's y: the benefit on this endpoint."""
    cells: dict[str, dict[str, Any]]
    """Channel and schedule (``ideal_alt``...) -> ``{"msg0", "msg4": track names, "schedule",
    "channel", "load": declared load (transmitters per slot, 0 on the ideal channel)}``."""
    q: float
    """Benjamini-Hochberg's false-discovery rate."""
    verdict: DeclaredTest
    """The verdict's test (``verdict_rule``; its ``tier`` is the tier of that declared test)."""
    verdict_endpoint: str


def declares_comparisons(study: Study) -> bool:
    """Whether the study file declares a ``comparisons`` section (the communication study's report)."""
    if not study.path:
        return False
    data = yaml.safe_load(Path(study.path).read_text()) or {}
    return isinstance(data, dict) and "comparisons" in data


def _cell_name(track: str) -> tuple[str, int]:
    """``ideal_alt_msg4`` -> (``ideal_alt``, 4)."""
    cell, sep, dim = track.rpartition("_msg")
    if not sep or not dim.isdigit():
        raise ValueError(f"track {track!r}: a communication track's name ends in _msg<message_dim>")
    return cell, int(dim)


def load_plan(study: Study) -> CommunicationPlan:
    """The study file's ``comparisons`` section, checked: the study has one method, endpoints are per-episode keys of the
    registry, the tiers hold every track once, the tests name tracks of their tier or an earlier
    one, each channel and schedule has a msg0 and a message track whose configs differ only in
    ``message_dim``, and every declared load is the computed one (:data:`LOAD_TOLERANCE`).
    ValueError naming ``comparisons.FIELD`` otherwise."""
    where = f"{study.path}: comparisons"
    if len(study.methods) != 1:
        raise ValueError(f"{where}: the tests compare tracks of one method; the study has {len(study.methods)} "
                         f"({', '.join(m.name for m in study.methods)})")
    data = yaml.safe_load(Path(study.path).read_text()) or {}
    block = data.get("comparisons") if isinstance(data, dict) else None
    if not isinstance(block, dict):
        raise ValueError(f"{where}: missing (a communication study declares its tests there)")
    try:
        endpoints = tuple(str(e) for e in block["endpoints"])
        secondary = tuple(str(e) for e in block.get("secondary") or ())
        tiers = {str(name): tuple(str(t) for t in tracks) for name, tracks in block["tiers"].items()}
        declared = {name: block[f"{name}_tier"] for name in tiers}
        benefit = block["benefit_of_communication"]
        multiplicity, rule = block["multiplicity"], block["verdict_rule"]
        tests = tuple(DeclaredTest(str(t["compared"]), str(t["baseline"]), name)
                      for name, entries in declared.items() for t in entries)
    except (KeyError, TypeError, AttributeError) as exc:
        raise ValueError(f"{where}: missing or malformed field {exc}") from None
    keys = {m.key for m in episode_metrics().values()}
    unknown = [e for e in (*endpoints, *secondary, str(benefit.get("endpoint"))) if e not in keys]
    if unknown:
        raise ValueError(f"{where}: endpoints {unknown} are not per-episode keys; allowed: {', '.join(sorted(keys))}")
    if str(benefit["endpoint"]) not in endpoints:
        raise ValueError(f"{where}.benefit_of_communication.endpoint {benefit['endpoint']!r} must be a primary endpoint {list(endpoints)}")
    names = [t.name for t in study.tracks]
    listed = [t for tracks in tiers.values() for t in tracks]
    if sorted(listed) != sorted(names):
        raise ValueError(f"{where}.tiers must list every track once: {sorted(listed)} against the study's {sorted(names)}")
    order = list(tiers)
    tier_of = {t: name for name, tracks in tiers.items() for t in tracks}
    for test in tests:
        for track in (test.compared, test.baseline):
            if track not in tier_of or order.index(tier_of[track]) > order.index(test.tier):
                raise ValueError(f"{where}.{test.tier}_tier: {test.compared} - {test.baseline}: {track!r} is not a track "
                                 f"of tier {test.tier} or an earlier one")
    if multiplicity.get("method") != "benjamini-hochberg" or not 0 < float(multiplicity.get("q", 0)) < 1:
        raise ValueError(f"{where}.multiplicity must be {{method: benjamini-hochberg, q: Q in (0, 1)}}, got {multiplicity!r}")
    verdict = next((t for t in tests if (t.compared, t.baseline) == (rule.get("compared"), rule.get("baseline"))), None)
    if verdict is None or str(rule.get("endpoint")) not in endpoints:
        raise ValueError(f"{where}.verdict_rule must name a declared test (compared, baseline) and a primary endpoint, got {rule!r}")
    cells = _cells(study, benefit.get("loads") or {}, where)
    return CommunicationPlan(endpoints, secondary, tiers, tests, str(benefit["endpoint"]), cells, float(multiplicity["q"]),
                             verdict, str(rule["endpoint"]))


def _cells(study: Study, loads: dict[str, Any], where: str) -> dict[str, dict[str, Any]]:
    """Each channel and schedule's msg0 and message tracks, schedule, channel and declared load (checked)."""
    cells: dict[str, dict[str, Any]] = {}
    for track in study.tracks:
        cell, dim = _cell_name(track.name)
        config = track.train.config()
        if config.control.message_dim != dim:
            raise ValueError(f"{where}: track {track.name} trains with message_dim {config.control.message_dim}, its name says {dim}")
        entry = cells.setdefault(cell, {})
        entry["msg0" if dim == 0 else "msg4"] = track.name
        schedule = str(getattr(config.activation.activation, "value", config.activation.activation))
        load = config_channel_load(config)
        if entry.setdefault("schedule", schedule) != schedule or not math.isclose(entry.setdefault("computed", load or 0.0), load or 0.0):
            raise ValueError(f"{where}: the tracks of {cell} differ in more than message_dim (schedule or channel load)")
        entry["channel"] = cell.rpartition("_")[0]
    for cell, entry in cells.items():
        if set(entry) < {"msg0", "msg4"}:
            raise ValueError(f"{where}: {cell} needs a track with message_dim 0 and one with messages, has {entry}")
        if cell not in loads:
            raise ValueError(f"{where}.benefit_of_communication.loads has no load for {cell} (computed {entry['computed']:.3f})")
        if abs(float(loads[cell]) - entry["computed"]) > LOAD_TOLERANCE:
            raise ValueError(f"{where}.benefit_of_communication.loads.{cell} = {loads[cell]}, but the tracks' configs "
                             f"load the channel at {entry['computed']:.3f} transmitters per slot")
        entry["load"] = float(loads[cell])
        del entry["computed"]
    return cells


def tier_status(study: Study, plan: CommunicationPlan, runs: Path) -> dict[str, dict[str, Any]]:
    """Per tier: its tracks, whether it is run (every run of its tracks complete) and the runs missing."""
    out = {}
    for name, tracks in plan.tiers.items():
        missing = [str(run_folder(runs, study.track(t), method, seed)) for t in tracks for method in study.methods
                   for seed in study.train_seeds if run_state(run_folder(runs, study.track(t), method, seed)) != "complete"]
        out[name] = {"tracks": list(tracks), "run": not missing, "missing": missing}
    return out


def _means(numbers: dict[str, list[float]], keys: tuple[str, ...]) -> dict[str, float]:
    return {k: float(np.mean(numbers[k])) for k in keys}


def _iqm(values: list[float], reps: int) -> dict[str, Any] | None:
    return iqm_ci95(values, reps=reps) if values and all(math.isfinite(v) for v in values) else None


def communication_report(study: Study, plan: CommunicationPlan, numbers: dict[str, dict[str, Any]],
                         tiers: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """The report from per-episode numbers: ``numbers[TRACK] = {"reference": NUMBERS, "runs":
    {SEED: NUMBERS}}`` (:func:`.numbers.full_numbers` of the track's test episodes) for every track
    of the tiers run, ``tiers`` as :func:`tier_status` gives it (module docstring for what it holds)."""
    reps = study.bootstrap_reps
    keys = (*plan.endpoints, *plan.secondary)
    run_tiers = [name for name, status in tiers.items() if status["run"]]
    tracks_run = [t for name in run_tiers for t in plan.tiers[name]]
    tracks: dict[str, Any] = {}
    run_means: dict[str, dict[str, list[float]]] = {}
    for name in tracks_run:
        block = numbers[name]
        runs = {seed: _means(values, keys) for seed, values in block["runs"].items()}
        run_means[name] = {k: [r[k] for r in runs.values()] for k in keys}
        reference = {k: float(np.mean(block["reference"][k])) for k in study.goal}
        ratios = {m: [r_mean / reference[m] if reference[m] else math.nan for r_mean in
                      (float(np.mean(v[m])) for v in block["runs"].values())] for m in study.goal}
        iqm_ratio = {m: _iqm(v, reps) for m, v in ratios.items()}
        cell, dim = _cell_name(name)
        tracks[name] = {
            "cell": cell, "message_dim": dim, "schedule": plan.cells[cell]["schedule"], "load": plan.cells[cell]["load"],
            "runs": runs, "iqm": {k: _iqm(run_means[name][k], reps) for k in keys},
            "reference": {k: stat(block["reference"][k]) for k in keys},
            "iqm_ratio": iqm_ratio,
            "goals_met": [m for m, limit in study.goal.items() if iqm_ratio[m] is not None and iqm_ratio[m]["mean"] <= limit],
        }
    benefit = {}
    for cell, entry in plan.cells.items():
        if entry["msg0"] in run_means and entry["msg4"] in run_means:
            silent, talking = run_means[entry["msg0"]], run_means[entry["msg4"]]
            benefit[cell] = {**{k: entry[k] for k in ("schedule", "channel", "load", "msg0", "msg4")},
                             "endpoints": {e: unpaired_bootstrap_difference(silent[e], talking[e], "iqm", reps, IQM_BOOTSTRAP_SEED)
                                           for e in plan.endpoints}}
    tests = []
    for test in plan.tests:
        if test.tier not in run_tiers:
            continue
        mine, base = run_means[test.compared], run_means[test.baseline]
        tests.append({"compared": test.compared, "baseline": test.baseline, "tier": test.tier,
                      "endpoints": {e: unpaired_bootstrap_difference(mine[e], base[e], "mean", reps, BOOTSTRAP_SEED)
                                    for e in plan.endpoints},
                      "secondary": {e: unpaired_bootstrap_difference(mine[e], base[e], "mean", reps, BOOTSTRAP_SEED)
                                    for e in plan.secondary}})
    family = [block for t in tests for block in t["endpoints"].values()]
    survive = benjamini_hochberg([b["p"] for b in family], plan.q) if family else np.zeros(0, dtype=bool)
    for block, kept in zip(family, survive.tolist()):
        block["bh"] = bool(kept)
        block["favours"] = None if not kept or block["mean"] == 0 else ("compared" if block["mean"] < 0 else "baseline")
    return {
        "study": {"path": study.path, "reference": study.reference, "methods": [m.name for m in study.methods],
                  "training_seeds": list(study.train_seeds), "robot_steps": study.robot_steps,
                  "selection_seeds": [study.selection_seeds.start, study.selection_seeds.stop - 1],
                  "test_seeds": [study.test_seeds.start, study.test_seeds.stop - 1], "bootstrap_reps": reps,
                  "endpoints": list(plan.endpoints), "secondary": list(plan.secondary), "goal": study.goal},
        "seed_range": {"selection": seed_range_use(study.selection_seeds.start, study.selection_seeds.stop - 1),
                       "test": seed_range_use(study.test_seeds.start, study.test_seeds.stop - 1)},
        "tiers": tiers,
        "tracks": tracks,
        "benefit": {"endpoint": plan.benefit_endpoint, "cells": benefit},
        "tests": tests,
        "multiplicity": {"method": "benjamini-hochberg", "q": plan.q, "tests": len(family), "survive": int(np.sum(survive))},
        "verdict": _verdict(plan, tests),
    }


def _verdict(plan: CommunicationPlan, tests: list[dict[str, Any]]) -> dict[str, Any]:
    """``verdict_rule``: yes / no / not run, with the test it reads."""
    rule = plan.verdict
    question = f"does alternating activation help talking robots ({rule.compared} against {rule.baseline})?"
    found = next((t for t in tests if (t["compared"], t["baseline"]) == (rule.compared, rule.baseline)), None)
    if found is None:
        return {"question": question, "answer": "not run", "why": f"tier {rule.tier} has not run"}
    helps = found["endpoints"][plan.verdict_endpoint]["favours"] == "compared"
    worse = [e for e, b in found["endpoints"].items() if b["favours"] == "baseline"]
    answer = "yes" if helps and not worse else "no"
    why = (f"{plan.verdict_endpoint}: {'favours' if helps else 'does not favour'} {rule.compared} under BH; "
           f"endpoints favouring {rule.baseline} under BH: {', '.join(worse) or 'none'}")
    return {"question": question, "answer": answer, "why": why}


def make_communication_report(study: Study, runs: Path, cache_dir: Path | None, workers: int, progress: bool) -> dict[str, Any]:
    """Run every finished track's test episodes (each run's kept model and the reference, on the
    track's test scenario and the test seeds; cached; the reference once per
    :func:`reference_play_config`) and make :func:`communication_report`."""
    plan = load_plan(study)
    tiers = tier_status(study, plan, runs)
    if not any(status["run"] for status in tiers.values()):
        first = next(iter(tiers))
        raise ValueError(f"no tier of {study.path} has run: tier {first} misses {', '.join(tiers[first]['missing'])} "
                         "(run `swarm-eval study run` first)")
    jobs, keys = [], []
    reference_job: dict[SwarmConfig, int] = {}  # reference_play_config -> the index of its one job
    for name in (t for tier, status in tiers.items() if status["run"] for t in plan.tiers[tier]):
        track = study.track(name)
        (scenario,) = track.test
        config = study.test_scenarios[scenario].config()
        played = reference_play_config(study.reference, config)
        if played not in reference_job:  # the first track of these episodes runs them, on its own config
            reference_job[played] = len(jobs)
            jobs.append(full_episodes_job(config, study.reference, study.test_seeds, cache_dir))
        keys.append((name, None, reference_job[played]))
        for method in study.methods:
            for seed in study.train_seeds:
                spec = study_report.policy_spec(method, run_folder(runs, track, method, seed))
                keys.append((name, seed, len(jobs)))
                jobs.append(full_episodes_job(config, spec, study.test_seeds, cache_dir, model=study_report._model_hashes(spec)))
    results = run_jobs(jobs, workers, progress=progress, desc="communication episodes", worker=cached_full_numbers)
    numbers: dict[str, dict[str, Any]] = {}
    for name, seed, job in keys:
        entry = numbers.setdefault(name, {"reference": None, "runs": {}})
        if seed is None:
            entry["reference"] = results[job]
        else:
            entry["runs"][seed] = results[job]
    return communication_report(study, plan, numbers, tiers)


def reference_play_config(spec: str, config: SwarmConfig) -> SwarmConfig:
    """The part of ``config`` that the episodes of the reference ``spec`` can depend on, as a
    config (tracks whose test configs give the same one share one run of the reference): for a
    scripted controller (:func:`experiments.policies.is_scripted`), which reads no message and
    sends none, ``config`` with the message fields (``message_dim``, ``message_levels``) at their
    defaults, so a track ``_msg4`` shares the reference episodes of its ``_msg0`` twin (the same
    numbers, tested); for any other policy ``config`` itself."""
    if not is_scripted(spec):
        return config
    silent = ControlConfig()
    return config.with_overrides(message_dim=silent.message_dim, message_levels=silent.message_levels)


# -- text and figure -------------------------------------------------------------------------


def _cell_text(block: dict[str, Any] | None, digits: int = 3, signed: bool = False, scale: float = 1.0) -> str:
    if block is None or block.get("mean") is None:
        return "n/a"
    low, high = block["ci95"]
    sign = "+" if signed else ""
    return f"{block['mean'] * scale:{sign}.{digits}f} [{low * scale:{sign}.{digits}f}, {high * scale:{sign}.{digits}f}]"


def _digits(key: str) -> int:
    """Decimals of a per-episode key in the tables: its registry metric's (deviations 3, counts 1-2, energy 1)."""
    return next((m.digits for m in episode_metrics().values() if m.key == key), 3)


def _test_cell(block: dict[str, Any], key: str) -> str:
    mark = "*" if block["significant"] else ""
    mark += " BH" if block.get("bh") else ""
    return f"{_cell_text(block, _digits(key), signed=True)}{mark} (p {block['p']:.3g})"


def format_communication_markdown(rep: dict[str, Any]) -> str:
    """The report's tables: the tiers, each track's IQM over runs, the benefit per channel and
    schedule, the declared tests with BH, the verdict."""
    study = rep["study"]
    endpoints, secondary = study["endpoints"], study["secondary"]
    lines = [
        "# The communication study: does a message over the radio help, and does taking turns help robots that talk?",
        "",
        f"`{Path(study['path']).name}`; method(s) {', '.join(study['methods'])}, training seeds {study['training_seeds']}, "
        f"at most {study['robot_steps']:,} robot-steps per run; selection seeds {study['selection_seeds'][0]}-"
        f"{study['selection_seeds'][1]} ({rep['seed_range']['selection']}), test seeds {study['test_seeds'][0]}-"
        f"{study['test_seeds'][1]} ({rep['seed_range']['test']}), the reference `{study['reference']}` on the same episodes. "
        f"Per run the mean over its test episodes; per track the IQM over runs with its 95 % bootstrap interval over runs "
        f"({study['bootstrap_reps']:,} resamples).",
        "",
        "## Tiers",
        "",
        "| tier | tracks | run |",
        "|---|---|---|",
    ]
    for name, status in rep["tiers"].items():
        run = "yes" if status["run"] else f"no ({len(status['missing'])} runs missing)"
        lines.append(f"| {name} | {', '.join(status['tracks'])} | {run} |")
    not_run = [name for name, status in rep["tiers"].items() if not status["run"]]
    if not_run:
        lines += ["", f"Not run: tier(s) {', '.join(not_run)}; their tracks, benefits and tests are not in this report, "
                  "and the BH family holds the tests of the tiers run only."]
    keys = [*endpoints, *secondary]
    lines += ["", "## Tracks (IQM over runs [95 % bootstrap interval]; the reference: mean [95 % t-interval] over episodes)", "",
              "| track | load | " + " | ".join(keys) + " | goals met |", "|---|---|" + "---|" * (len(keys) + 1)]
    for name, track in rep["tracks"].items():
        lines.append(f"| {name} | {track['load']:.2f} | " + " | ".join(_cell_text(track["iqm"][k], _digits(k)) for k in keys)
                     + f" | {len(track['goals_met'])} of {len(study['goal'])} |")
        lines.append(f"| reference on {name} | | " + " | ".join(_cell_text(track["reference"][k], _digits(k)) for k in keys) + " | |")
    benefit = rep["benefit"]
    lines += ["", "## Benefit of communication: IQM(msg0) - IQM(msg4) (positive: the message helps), unpaired bootstrap over runs",
              "", "| channel, schedule | load | " + " | ".join(endpoints) + " |", "|---|---|" + "---|" * len(endpoints)]
    for cell, entry in sorted(benefit["cells"].items(), key=lambda kv: (kv[1]["schedule"], kv[1]["load"])):
        lines.append(f"| {cell} | {entry['load']:.2f} | " + " | ".join(_cell_text(entry["endpoints"][e], _digits(e), signed=True)
                                                                       for e in endpoints) + " |")
    multiplicity = rep["multiplicity"]
    lines += ["", f"## Declared tests: compared - baseline (means over runs), unpaired bootstrap interval; `*` excludes 0, "
              f"`BH` survives Benjamini-Hochberg at q = {multiplicity['q']:g} over the {multiplicity['tests']} tests of the "
              f"tiers run ({multiplicity['survive']} survive)", "",
              "| tier | compared - baseline | " + " | ".join(endpoints) + " |", "|---|---|" + "---|" * len(endpoints)]
    for test in rep["tests"]:
        lines.append(f"| {test['tier']} | {test['compared']} - {test['baseline']} | "
                     + " | ".join(_test_cell(test["endpoints"][e], e) for e in endpoints) + " |")
    if secondary and rep["tests"]:
        lines += ["", "Secondary endpoints (reported, not in the family): compared - baseline, unpaired bootstrap interval", "",
                  "| tier | compared - baseline | " + " | ".join(secondary) + " |", "|---|---|" + "---|" * len(secondary)]
        for test in rep["tests"]:
            lines.append(f"| {test['tier']} | {test['compared']} - {test['baseline']} | "
                         + " | ".join(_cell_text(test["secondary"][e], _digits(e), signed=True) for e in secondary) + " |")
    verdict = rep["verdict"]
    lines += ["", "## Verdict", "", f"{verdict['question']} **{verdict['answer']}** ({verdict['why']})."]
    return "\n".join(lines) + "\n"


def communication_figures(rep: dict[str, Any], directory: str | Path) -> list[Path]:
    """``benefit_vs_load.png``: the benefit on the declared endpoint against the channel load, one
    line per schedule, with each point's 95 % bootstrap interval (written atomically)."""
    from matplotlib.figure import Figure

    from swarm_env.files import AtomicGroup

    endpoint = rep["benefit"]["endpoint"]
    fig = Figure(figsize=(5.6, 3.8), layout="constrained")
    ax = fig.subplots()
    by_schedule: dict[str, list[dict[str, Any]]] = {}
    for entry in rep["benefit"]["cells"].values():
        by_schedule.setdefault(entry["schedule"], []).append(entry)
    for schedule, entries in sorted(by_schedule.items()):
        entries.sort(key=lambda e: e["load"])
        loads = np.array([e["load"] for e in entries])
        blocks = [e["endpoints"][endpoint] for e in entries]
        means = np.array([b["mean"] for b in blocks])
        below = means - np.array([b["ci95"][0] for b in blocks])
        above = np.array([b["ci95"][1] for b in blocks]) - means
        ax.errorbar(loads, means, yerr=[below, above], marker="o", capsize=3, label=schedule)
    ax.axhline(0.0, color="k", linewidth=0.8)
    ax.set_xlabel("channel load (transmitters per slot in range; ideal channel at 0)")
    ax.set_ylabel(f"IQM(msg0) - IQM(msg4) of {endpoint}")
    ax.set_title("benefit of a message against channel load (95 % bootstrap over runs)", fontsize=9)
    ax.legend(fontsize=8, title="schedule", title_fontsize=8)
    path = Path(directory) / "benefit_vs_load.png"
    with AtomicGroup() as group:
        fig.savefig(group.stage(path), format="png", dpi=100)
    return [path]
