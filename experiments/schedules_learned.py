"""Learned schedules against the best fixed timer (issue 32, item 4), as declared in
``experiments/grids/schedules_learned.yml`` (committed before any test-seed result).

Stages, each resumable (its results are kept in ``--out``, written atomically, and a rerun skips
what is there):

1. ``tune``: the alternating timer's ``switch_interval_s`` grid on the tuning seeds, per cell;
   the best by the declared objective (lowest mean restricted convergence time, ties by deviation)
   is the *tuned timer*, the bar the learned scheduler must beat.
2. ``train``: one :class:`training.scheduler.BanditScheduler` per cell and candidate decision
   period, on the training seeds (checkpointed after every batch).
3. ``select``: each candidate, greedy (posterior mean), on the selection seeds; the best by the
   objective is the cell's learned scheduler.
4. ``test``: the learned scheduler, the tuned timer, the adaptive rule and the equal-load
   simultaneous swarm on the test seeds (paired seed by seed).
5. ``report``: the declared tests (paired differences, p, Benjamini-Hochberg over the family;
   success with Newcombe's paired interval) as JSON and markdown.

``python -m experiments.schedules_learned --stage all --out runs/schedules_learned`` runs them in
order (``nice -n 10`` on a shared machine); ``--cells 0,2`` restricts stages 1-4 to some cells
(two processes can share the work).
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env.config import SwarmConfig
from training.scheduler import FEATURES, BanditScheduler, SchedulerSettings, run_scheduled_episodes, train_bandit, write_json_atomic

from .mechanisms import episode_numbers
from .mechanisms_v2 import ENDPOINTS, CellV2, comparison_blocks, config_channel_load, load_grid_v2
from .policies import run_episodes
from .seeds import seed_range_use, seeds_block
from .stats import benjamini_hochberg, stat

DEFAULT_DECLARATION = Path(__file__).parent / "grids" / "schedules_learned.yml"
SCHEDULES = ("learned", "tuned_timer", "adaptive", "simultaneous_equal_load")
"""The schedules the declaration compares."""
STAGES = ("tune", "train", "select", "test", "report")


@dataclass(frozen=True)
class Declaration:
    """The declaration file, checked."""

    path: str
    policy: str
    grid_v2: str
    cells: tuple[tuple[str, float, str], ...]
    """(scenario, horizon_s, channel) of each cell."""
    inactive_mode: str
    seeds: dict[str, range]
    """tuning, training, selection, test."""
    intervals_s: tuple[float, ...]
    """The tuned timer's candidate switching intervals, s."""
    periods_s: tuple[float, ...]
    """The learned scheduler's candidate decision periods, s."""
    learned: dict[str, Any]
    tests: tuple[tuple[str, str], ...]
    primary: tuple[str, ...]
    q: float


def load_declaration(path: str | Path = DEFAULT_DECLARATION) -> Declaration:
    """Read and check the declaration; ValueError naming the key and what is allowed."""
    where = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{where}: cannot read the declaration: {exc}") from exc
    required = ("version", "policy", "grid_v2", "cells", "inactive_mode", "seeds", "objective", "schedules", "tests",
                "endpoints", "multiplicity")
    if not isinstance(data, dict) or any(key not in data for key in required):
        raise ValueError(f"{where}: expected a mapping with keys {list(required)}")
    if data["policy"] != "potential-field":
        raise ValueError(f"{where}: policy: {data['policy']!r}; the scheduler runs the robots on 'potential-field'")
    if data["objective"] != "time_s":
        raise ValueError(f"{where}: objective: {data['objective']!r}; allowed: 'time_s'")
    seeds = {use: seeds_block(data["seeds"].get(use), f"{where}: seeds.{use}", min_count=2)
             for use in ("tuning", "training", "selection", "test")}
    schedules = data["schedules"]
    if set(schedules) != set(SCHEDULES):
        raise ValueError(f"{where}: schedules must be {list(SCHEDULES)}, got {list(schedules)}")
    tests = []
    for entry in data["tests"]:
        if not (isinstance(entry, dict) and entry.get("compared") in SCHEDULES and entry.get("baseline") in SCHEDULES):
            raise ValueError(f"{where}: each test must be {{compared: S, baseline: S}} with S in {list(SCHEDULES)}, got {entry!r}")
        tests.append((entry["compared"], entry["baseline"]))
    primary = tuple(data["endpoints"]["primary"])
    if set(primary) != set(ENDPOINTS):
        raise ValueError(f"{where}: endpoints.primary must be {list(ENDPOINTS)}, got {list(primary)}")
    multiplicity = data["multiplicity"]
    if multiplicity.get("method") != "benjamini-hochberg" or not 0 < float(multiplicity.get("q", 0)) < 1:
        raise ValueError(f"{where}: multiplicity must be {{method: benjamini-hochberg, q: Q in (0, 1)}}")
    cells = tuple((str(c["scenario"]), float(c["horizon_s"]), str(c["channel"])) for c in data["cells"])
    learned = dict(schedules["learned"])
    return Declaration(where, data["policy"], str(data["grid_v2"]), cells, str(data["inactive_mode"]), seeds,
                       tuple(float(x) for x in schedules["tuned_timer"]["switch_interval_s"]),
                       tuple(float(x) for x in learned.pop("decision_period_s")), learned, tuple(tests), primary,
                       float(multiplicity["q"]))


def cell_name(cell: tuple[str, float, str]) -> str:
    return f"{cell[0]}_{cell[1]:g}s_{cell[2]}"


def cell_config(declaration: Declaration, cell: tuple[str, float, str], schedule: str) -> SwarmConfig:
    """The config of ``schedule`` in ``cell``: v2's cell config (the learned scheduler and the
    timer start from v2's alternating cell; the scheduler overrides its nodes every step)."""
    grid = load_grid_v2(Path(declaration.path).parent / Path(declaration.grid_v2).name)
    v2_schedule = {"learned": "alternating", "tuned_timer": "alternating"}.get(schedule, schedule)
    mode = declaration.inactive_mode if v2_schedule in ("alternating", "adaptive") else None
    return grid.config(CellV2(cell[0], cell[1], cell[2], v2_schedule, mode))


def numbers_of(summaries: Sequence[Any], horizon_s: float) -> dict[str, list[float]]:
    """Per-episode endpoint numbers (v2's keys) and the packet delivery ratio."""
    numbers = episode_numbers(summaries, horizon_s)
    numbers["packet_delivery_ratio"] = [float(s.packet_delivery_ratio) for s in summaries]
    return numbers


def fixed_numbers(config: SwarmConfig, seeds: range, horizon_s: float) -> dict[str, list[float]]:
    return numbers_of([r.summary for r in run_episodes(config, "potential-field", list(seeds))], horizon_s)


def learned_numbers(config: SwarmConfig, scheduler: BanditScheduler, seeds: range, horizon_s: float) -> dict[str, list[float]]:
    run = run_scheduled_episodes(config, list(seeds), scheduler.choose, decision_period_s=scheduler.settings.decision_period_s)
    return numbers_of(run.summaries, horizon_s)


def objective(numbers: dict[str, list[float]]) -> tuple[float, float]:
    """The declared objective, smaller is better: (mean restricted convergence time s, mean deviation m)."""
    return float(np.mean(numbers["time_s"])), float(np.mean(numbers["deviation_m"]))


def _read(path: Path) -> Any:
    return json.loads(path.read_text()) if path.exists() else None


def _settings(declaration: Declaration, period_s: float) -> SchedulerSettings:
    keys = ("n_active", "near_miss_penalty_m", "prior_precision", "noise_scale")
    return SchedulerSettings(decision_period_s=period_s, **{k: declaration.learned[k] for k in keys})


def stage_tune(declaration: Declaration, out: Path, cells: Sequence[int]) -> None:
    for index in cells:
        cell = declaration.cells[index]
        path = out / f"tune_{cell_name(cell)}.json"
        done = _read(path) or {}
        base = cell_config(declaration, cell, "tuned_timer")
        for interval in declaration.intervals_s:
            if str(interval) in done:
                continue
            started = time.perf_counter()
            numbers = fixed_numbers(base.with_overrides(switch_interval_s=interval), declaration.seeds["tuning"], cell[1])
            done[str(interval)] = {"numbers": numbers, "objective": objective(numbers), "wall_s": time.perf_counter() - started}
            write_json_atomic(path, done)
            print(f"tune {cell_name(cell)} interval {interval:g} s: time {done[str(interval)]['objective'][0]:.2f} s, "
                  f"deviation {done[str(interval)]['objective'][1] * 100:.2f} cm", flush=True)


def tuned_interval(declaration: Declaration, out: Path, cell: tuple[str, float, str]) -> float:
    done = _read(out / f"tune_{cell_name(cell)}.json")
    declared = [str(x) for x in declaration.intervals_s]
    if done is None or any(key not in done for key in declared):
        raise ValueError(f"{cell_name(cell)}: the tuning stage has not finished (run --stage tune)")
    return float(min(declared, key=lambda key: tuple(done[key]["objective"])))


def stage_train(declaration: Declaration, out: Path, cells: Sequence[int], progress: bool) -> None:
    for index in cells:
        cell = declaration.cells[index]
        config = cell_config(declaration, cell, "learned")
        for period in declaration.periods_s:
            name = f"scheduler_{cell_name(cell)}_{period:g}s"
            if (out / f"{name}.json").exists():
                continue
            started = time.perf_counter()
            scheduler, curve = train_bandit(config, _settings(declaration, period), declaration.seeds["training"],
                                            batch=int(declaration.learned["batch"]), seed=int(declaration.learned["training_seed"]),
                                            checkpoint=out / f"{name}.checkpoint.json", progress=progress)
            scheduler.save(out / f"{name}.json")
            write_json_atomic(out / f"{name}.curve.json", {"curve": curve, "wall_s": time.perf_counter() - started})
            print(f"train {name}: mean decision reward per batch {np.round(curve, 5).tolist()} m", flush=True)


def stage_select(declaration: Declaration, out: Path, cells: Sequence[int]) -> None:
    for index in cells:
        cell = declaration.cells[index]
        path = out / f"select_{cell_name(cell)}.json"
        done = _read(path) or {}
        config = cell_config(declaration, cell, "learned")
        for period in declaration.periods_s:
            if str(period) in done:
                continue
            scheduler = BanditScheduler.load(out / f"scheduler_{cell_name(cell)}_{period:g}s.json")
            numbers = learned_numbers(config, scheduler, declaration.seeds["selection"], cell[1])
            done[str(period)] = {"numbers": numbers, "objective": objective(numbers)}
            write_json_atomic(path, done)
            print(f"select {cell_name(cell)} period {period:g} s: time {done[str(period)]['objective'][0]:.2f} s", flush=True)


def selected_period(declaration: Declaration, out: Path, cell: tuple[str, float, str]) -> float:
    done = _read(out / f"select_{cell_name(cell)}.json")
    declared = [str(x) for x in declaration.periods_s]
    if done is None or any(key not in done for key in declared):
        raise ValueError(f"{cell_name(cell)}: the selection stage has not finished (run --stage select)")
    return float(min(declared, key=lambda key: tuple(done[key]["objective"])))


def stage_test(declaration: Declaration, out: Path, cells: Sequence[int]) -> None:
    seeds = declaration.seeds["test"]
    for index in cells:
        cell = declaration.cells[index]
        path = out / f"test_{cell_name(cell)}.json"
        done = _read(path) or {}
        for schedule in SCHEDULES:
            if schedule in done:
                continue
            started = time.perf_counter()
            config = cell_config(declaration, cell, schedule)
            if schedule == "learned":
                period = selected_period(declaration, out, cell)
                scheduler = BanditScheduler.load(out / f"scheduler_{cell_name(cell)}_{period:g}s.json")
                numbers, detail = learned_numbers(config, scheduler, seeds, cell[1]), {"decision_period_s": period}
            elif schedule == "tuned_timer":
                interval = tuned_interval(declaration, out, cell)
                config = config.with_overrides(switch_interval_s=interval)
                numbers, detail = fixed_numbers(config, seeds, cell[1]), {"switch_interval_s": interval}
            else:
                numbers, detail = fixed_numbers(config, seeds, cell[1]), {}
            done[schedule] = {"numbers": numbers, **detail, "load": config_channel_load(config),
                              "wall_s": time.perf_counter() - started}
            write_json_atomic(path, done)
            print(f"test {cell_name(cell)} {schedule}: time {np.mean(numbers['time_s']):.2f} s", flush=True)


def report(declaration: Declaration, out: Path) -> dict[str, Any]:
    """The declared tests on the test seeds, BH over the family, as one JSON-able dict."""
    cells, comparisons = [], []
    for cell in declaration.cells:
        tested = _read(out / f"test_{cell_name(cell)}.json")
        if tested is None or set(tested) != set(SCHEDULES):
            raise ValueError(f"{cell_name(cell)}: the test stage has not finished (run --stage test)")
        tune = _read(out / f"tune_{cell_name(cell)}.json")
        select = _read(out / f"select_{cell_name(cell)}.json")
        block = {"scenario": cell[0], "horizon_s": cell[1], "channel": cell[2],
                 "tuning": {k: {"time_s": tune[k]["objective"][0], "deviation_m": tune[k]["objective"][1]}
                            for k in map(str, declaration.intervals_s)},
                 "selection": {k: {"time_s": select[k]["objective"][0], "deviation_m": select[k]["objective"][1]}
                               for k in map(str, declaration.periods_s)},
                 "switch_interval_s": tested["tuned_timer"]["switch_interval_s"],
                 "decision_period_s": tested["learned"]["decision_period_s"],
                 "weights": dict(zip(FEATURES, BanditScheduler.load(
                     out / f"scheduler_{cell_name(cell)}_{tested['learned']['decision_period_s']:g}s.json").bandit.mean.tolist())),
                 "wall_s": {s: tested[s]["wall_s"] for s in SCHEDULES},
                 "schedules": {s: {"load": tested[s]["load"], "per_seed": tested[s]["numbers"],
                                   "metrics": {m: stat(tested[s]["numbers"][m]) for m in (*declaration.primary, "success",
                                                                                         "packet_delivery_ratio")}}
                               for s in SCHEDULES}}
        cells.append(block)
        for compared, baseline in declaration.tests:
            comparisons.append({"scenario": cell[0], "horizon_s": cell[1], "channel": cell[2], "compared": compared,
                                "baseline": baseline, "difference": comparison_blocks(
                                    tested[compared]["numbers"], tested[baseline]["numbers"], declaration.primary)})
    family = [(c, name) for c in comparisons for name in declaration.primary]
    survives = benjamini_hochberg([c["difference"][name]["p"] for c, name in family], q=declaration.q)
    for (c, name), kept in zip(family, survives):
        c["difference"][name]["bh"] = bool(kept)
    test = declaration.seeds["test"]
    return {"declaration": declaration.path, "policy": declaration.policy, "inactive_mode": declaration.inactive_mode,
            "seeds": {use: [r.start, r.stop - 1, seed_range_use(r.start, r.stop - 1)] for use, r in declaration.seeds.items()},
            "n": len(test), "primary": list(declaration.primary),
            "multiplicity": {"method": "benjamini-hochberg", "q": declaration.q, "tests": len(family),
                             "survive": int(np.sum(survives))},
            "cells": cells, "comparisons": comparisons}


def _difference(block: dict[str, Any], scale: float = 1.0) -> str:
    if block["mean"] is None:
        return "n/a"
    low, high = block["ci95"]
    marks = ("*" if block["significant"] else "") + (" BH" if block.get("bh") else "")
    return f"{block['mean'] * scale:+.2f} [{low * scale:.2f}, {high * scale:.2f}]{marks}"


def format_markdown(result: dict[str, Any]) -> str:
    """The tables of the report (the prose around them is written by hand in docs)."""
    primary = result["primary"]
    scale = {"deviation_m": 100.0}
    lines = ["| cell | compared - baseline | " + " | ".join(primary) + " | success |",
             "|---|---|" + "---|" * (len(primary) + 1)]
    for c in result["comparisons"]:
        values = " | ".join(_difference(c["difference"][m], scale.get(m, 1.0)) for m in primary)
        lines.append(f"| {c['scenario']} {c['horizon_s']:g} s {c['channel']} | {c['compared']} - {c['baseline']} | {values} | "
                     f"{_difference(c['difference']['success'])} |")
    lines += ["", "| cell | schedule | load | time_s | deviation (cm) | distance_m | near_misses | energy_j | settled | delivery |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for cell in result["cells"]:
        for name, block in cell["schedules"].items():
            m = block["metrics"]
            detail = {"learned": f" ({cell['decision_period_s']:g} s decisions)",
                      "tuned_timer": f" ({cell['switch_interval_s']:g} s)"}.get(name, "")
            lines.append(f"| {cell['scenario']} {cell['horizon_s']:g} s {cell['channel']} | {name}{detail} | {block['load']:.2f} | "
                         f"{m['time_s']['mean']:.1f} | {m['deviation_m']['mean'] * 100:.2f} | {m['distance_m']['mean']:.1f} | "
                         f"{m['near_misses']['mean']:.1f} | {m['energy_j']['mean']:.0f} | {m['success']['mean']:.2f} | "
                         f"{m['packet_delivery_ratio']['mean']:.3f} |")
    seeds = result["seeds"]
    lines += ["", f"Tuning (the timer's switching interval, seeds {seeds['tuning'][0]}-{seeds['tuning'][1]}) and selection "
              f"(the learned scheduler's decision period, seeds {seeds['selection'][0]}-{seeds['selection'][1]}): mean "
              "restricted convergence time, s / final deviation, cm; the chosen one in bold.", "",
              "| cell | " + " | ".join(f"timer {k} s" for k in result["cells"][0]["tuning"]) + " | "
              + " | ".join(f"learned {k} s" for k in result["cells"][0]["selection"]) + " |",
              "|---|" + "---|" * (len(result["cells"][0]["tuning"]) + len(result["cells"][0]["selection"]))]
    for cell in result["cells"]:
        def entry(key: str, value: dict[str, float], chosen: float) -> str:
            text = f"{value['time_s']:.1f} / {value['deviation_m'] * 100:.2f}"
            return f"**{text}**" if float(key) == chosen else text
        row = [entry(k, v, cell["switch_interval_s"]) for k, v in cell["tuning"].items()]
        row += [entry(k, v, cell["decision_period_s"]) for k, v in cell["selection"].items()]
        lines.append(f"| {cell['scenario']} {cell['horizon_s']:g} s {cell['channel']} | " + " | ".join(row) + " |")
    names = list(result["cells"][0]["weights"])
    lines += ["", "The learned weights (posterior mean; a node's score is features . weights; `bias` and "
              "`delivery_ratio` are the same for every node of a copy, so they never change a choice):", "",
              "| cell | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for cell in result["cells"]:
        lines.append(f"| {cell['scenario']} {cell['horizon_s']:g} s {cell['channel']} | "
                     + " | ".join(f"{cell['weights'][n]:+.4f}" for n in names) + " |")
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m experiments.schedules_learned", description=__doc__.splitlines()[0])
    parser.add_argument("--declaration", default=str(DEFAULT_DECLARATION))
    parser.add_argument("--out", default="runs/schedules_learned", help="where each stage keeps its results (resume)")
    parser.add_argument("--stage", choices=(*STAGES, "all"), default="all")
    parser.add_argument("--cells", default=None, help="comma-separated cell indices of the declaration (default: all)")
    parser.add_argument("--json", default=None, help="report stage: write the report's JSON here")
    parser.add_argument("--markdown", default=None, help="report stage: write the report's tables here")
    parser.add_argument("--no-progress", action="store_true")
    args = parser.parse_args(argv)
    declaration = load_declaration(args.declaration)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cells = list(range(len(declaration.cells))) if args.cells is None else [int(x) for x in args.cells.split(",")]
    if any(not 0 <= i < len(declaration.cells) for i in cells):
        parser.error(f"--cells: indices must be in 0..{len(declaration.cells) - 1}")
    stages = STAGES if args.stage == "all" else (args.stage,)
    for stage in stages:
        if stage == "tune":
            stage_tune(declaration, out, cells)
        elif stage == "train":
            stage_train(declaration, out, cells, progress=not args.no_progress)
        elif stage == "select":
            stage_select(declaration, out, cells)
        elif stage == "test":
            stage_test(declaration, out, cells)
        else:
            result = report(declaration, out)
            if args.json:
                write_json_atomic(args.json, result)
            text = format_markdown(result)
            if args.markdown:
                Path(args.markdown).write_text(text)
            print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
