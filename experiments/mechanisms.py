"""``swarm-eval mechanisms``: when does taking turns pay?  A declared grid of channels, inactive
modes, transmit duties and schedules, with paired differences against simultaneous activation.

    swarm-eval mechanisms --json docs/results/mechanisms.json --markdown docs/results/mechanisms.md \\
                          --figures docs/results/mechanisms [--grid experiments/grids/mechanisms.yml] [--workers 2]
    swarm-eval mechanisms --grid experiments/grids/mechanisms_v2.yml --dry-run

``--dry-run`` loads and checks a grid, lists its cells with their channel load, a v2 grid's
declared tests (:mod:`experiments.mechanisms_v2`), and the machine hours it is estimated to take,
and runs nothing.  A v2 grid (``version: 2``) runs as declared (:func:`run_grid_v2`: no ``--only``,
``--seed`` or ``--figures``), its report by :func:`experiments.mechanisms_v2.format_markdown_v2`:

    swarm-eval mechanisms --grid experiments/grids/mechanisms_v2.yml --workers 2 --cache DIR \\
                          --json docs/results/mechanisms_v2.json --markdown docs/results/mechanisms_v2.md

``--ray-address`` (``local``, ``auto`` or ``HOST:PORT``) runs the cells as Ray tasks instead.

The grid (axes, scenarios, seeds) lives in a YAML file committed before its results
(:data:`DEFAULT_GRID`).  Every cell runs the grid's policy on the same seeds, so two cells of a
scenario are paired seed by seed.  For each scenario, channel, inactive transmit duty and
inactive mode, the report gives alternating - simultaneous and adaptive - simultaneous on:

- ``deviation_m``: final deviation (mean over the last second), m;
- ``time_s``: convergence time restricted to the horizon (an episode that never settles counts
  as the horizon), s; with ``success``, the fraction of episodes that settled;
- ``distance_m``: team distance travelled, m;
- ``energy_j``: team energy, J;
- ``near_misses``: team near-miss events.

Each difference is the mean over seeds with its 95 % interval: Student-t
(:func:`experiments.stats.paired_difference`) for every metric but ``time_s``, whose restricted
times are bounded and skewed and get a paired bootstrap
(:func:`experiments.stats.paired_bootstrap_difference`); ``significant`` when the interval
excludes 0.  Every cell also gives its success fraction (Wilson interval) beside the
Kaplan-Meier median convergence time right-censored at the horizon, with its 95 % interval
(``convergence`` in the JSON; a table per scenario in the markdown), and ``time_s`` with a
percentile bootstrap interval (never below 0 s).

Seeds come from the grid file (``seeds: {first, count}``; the declared grid starts at 10000, the
reported test set); ``--seed FIRST`` runs the same grid from another first seed.  The JSON's
``seed_range`` (and ``grid.seed_range``) names the reserved range the seeds lie in
(:data:`experiments.seeds.SEED_RANGES`), as does the markdown's first paragraph.

Cells that would repeat another run once (the grid file says which).  Output: JSON
``{"grid": ..., "cells": [...], "comparisons": [...]}``, markdown tables per scenario, and one
heat-map figure per scenario and comparison (rows channel x duty, columns inactive mode, colour
the mean difference, ``*`` where the interval excludes 0).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import resource
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env.config import SwarmConfig
from swarm_env.files import AtomicGroup
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import restricted_convergence_times

from .configs import build_config
from .jobs import Job, cache_entry_problem, cache_name, read_cache_entry, run_jobs, use_ray, write_cache_entry
from .mechanisms_v2 import (WITH_INACTIVE_ROBOTS, CellV2, MechanismsGridV2, cell_key, check_cell_configs,
                             comparison_blocks, config_channel_load, dry_run_text, dry_run_text_v1, format_markdown_v2,
                             grid_version, load_grid_v2, regime)
from .outputs import (
    add_report_arguments,
    check_report_arguments,
    clear_outputs,
    interruptible,
    publish,
    remove_stale_temporaries,
    with_provenance,
)
from .policies import policy_spec_error, run_episodes
from .seeds import seed_range_use, seed_ranges_help, seeds_block
from .stats import (
    bootstrap_mean_ci95,
    censored_convergence,
    estimate,
    km_median_block,
    paired_bootstrap_difference,
    paired_difference,
    stat,
)

PROG = "swarm-eval mechanisms"
DEFAULT_GRID = Path(__file__).parent / "grids" / "mechanisms.yml"
V1_JSON = Path(__file__).resolve().parents[1] / "docs" / "results" / "mechanisms.json"
"""v1's published report, whose success fractions the v2 report re-reports with Newcombe's interval."""
CELL_METRICS = ("deviation_m", "convergence_time_s", "success_rate", "distance_travelled_m", "energy_j", "near_miss_events")
"""The registry metrics (:data:`swarm_env.metrics.EPISODE_METRICS`) of a cell's per-episode numbers."""
TIME_KEY = REGISTRY["convergence_time_s"].key
"""The per-episode key of the restricted convergence time (a bootstrap interval, not a t one)."""
METRICS: dict[str, str] = {REGISTRY[name].key: REGISTRY[name].short_description for name in CELL_METRICS}
"""The per-episode numbers of a cell, by name (the registry's ``key``; ``time_s`` restricted to the horizon)."""
BASELINE = "simultaneous"
COMPARED = ("alternating", "adaptive")
ACTIVE_TX_HZ = 10.0
"""Packet rate of active robots in every cell (one per 0.1 s step); inactive ones send ``duty`` times it."""


@dataclass(frozen=True)
class Cell:
    """One configuration of the grid."""

    scenario: str
    horizon_s: float
    channel: str
    inactive_mode: str
    duty: float
    schedule: str

    @property
    def key(self) -> tuple[Any, ...]:
        return dataclasses.astuple(self)


@dataclass(frozen=True)
class MechanismsGrid:
    """The experiment as declared in its YAML file."""

    policy: str
    seeds: range
    scenarios: tuple[tuple[str, float], ...]
    channels: dict[str, dict[str, Any]]
    inactive_modes: dict[str, dict[str, Any]]
    duties: tuple[float, ...]
    schedules: tuple[str, ...]

    def cells(self) -> list[Cell]:
        """Every distinct cell: the ideal channel runs duty 1 only (it ignores transmit rates), a
        simultaneous schedule one cell per channel (it has no inactive robots)."""
        first_mode, first_duty = next(iter(self.inactive_modes)), self.duties[0]
        cells = []
        for scenario, horizon in self.scenarios:
            for channel in self.channels:
                duties = self.duties[:1] if _is_ideal(self.channels[channel]) else self.duties
                for schedule in self.schedules:
                    if schedule == BASELINE:
                        cells.append(Cell(scenario, horizon, channel, first_mode, first_duty, schedule))
                        continue
                    for duty in duties:
                        for mode in self.inactive_modes:
                            cells.append(Cell(scenario, horizon, channel, mode, duty, schedule))
        return cells

    def config(self, cell: Cell) -> SwarmConfig:
        """The env config of ``cell``."""
        dt_s = build_config(cell.scenario).physics.dt_s
        overrides: list[tuple[str, Any]] = [
            ("max_cycles", int(round(cell.horizon_s / dt_s))),
            ("activation", cell.schedule),
            ("radio_active_tx_hz", ACTIVE_TX_HZ),
            ("radio_inactive_tx_hz", ACTIVE_TX_HZ * cell.duty),
            *self.channels[cell.channel].items(),
            *self.inactive_modes[cell.inactive_mode].items(),
        ]
        return build_config(cell.scenario, overrides)

    def baseline_of(self, cell: Cell) -> Cell:
        """The simultaneous cell that ``cell`` is compared with."""
        return Cell(cell.scenario, cell.horizon_s, cell.channel, next(iter(self.inactive_modes)), self.duties[0], BASELINE)


def _is_ideal(overrides: dict[str, Any]) -> bool:
    return overrides.get("radio_mac", "ideal") == "ideal"


def load_grid(path: str | Path) -> MechanismsGrid:
    """Read and check a grid file; ``ValueError`` naming the key and what is allowed."""
    where = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{where}: cannot read the grid: {exc}") from exc
    if not isinstance(data, dict):
        raise ValueError(f"{where}: expected a mapping with keys policy, seeds, scenarios, channels, ...")
    required = ("policy", "seeds", "scenarios", "channels", "inactive_modes", "inactive_tx_duty", "schedules")
    missing = [key for key in required if key not in data]
    if missing:
        raise ValueError(f"{where}: missing key(s) {missing}")
    seeds = seeds_block(data["seeds"], f"{where}: seeds", min_count=2)
    scenarios = []
    for entry in data["scenarios"] or []:
        if not (isinstance(entry, dict) and set(entry) == {"scenario", "horizon_s"}):
            raise ValueError(f"{where}: each scenario must be {{scenario: NAME, horizon_s: SECONDS}}, got {entry!r}")
        scenarios.append((str(entry["scenario"]), float(entry["horizon_s"])))
    for key in ("channels", "inactive_modes"):
        if not isinstance(data[key], dict) or not data[key] or not all(isinstance(v, dict) for v in data[key].values()):
            raise ValueError(f"{where}: {key} must map names to config overrides")
    schedules = tuple(data["schedules"])
    if BASELINE not in schedules or not set(schedules) <= {BASELINE, *COMPARED}:
        raise ValueError(f"{where}: schedules must include {BASELINE!r} and be among {[BASELINE, *COMPARED]}")
    duties = tuple(float(d) for d in data["inactive_tx_duty"])
    if not duties or not all(0.0 <= d <= 1.0 for d in duties):
        raise ValueError(f"{where}: inactive_tx_duty must list fractions in [0, 1]")
    problem = policy_spec_error(str(data["policy"]))
    if problem:
        raise ValueError(f"{where}: policy: {problem}")
    grid = MechanismsGrid(
        policy=str(data["policy"]),
        seeds=seeds,
        scenarios=tuple(scenarios),
        channels=dict(data["channels"]),
        inactive_modes=dict(data["inactive_modes"]),
        duties=duties,
        schedules=schedules,
    )
    return check_cell_configs(grid, where)


def restricted(grid: MechanismsGrid, only: Sequence[str]) -> MechanismsGrid:
    """``grid`` with only the scenarios named ``SCENARIO:HORIZON_S`` in ``only`` (all if empty)."""
    if not only:
        return grid
    chosen = []
    for text in only:
        name, _, horizon = text.partition(":")
        try:
            wanted = (name, float(horizon))
        except ValueError:
            raise ValueError(f"--only {text!r}: expected SCENARIO:HORIZON_S, e.g. four_nodes_10:60") from None
        if wanted not in grid.scenarios:
            listed = ", ".join(f"{s}:{h:g}" for s, h in grid.scenarios)
            raise ValueError(f"--only {text!r} is not a scenario of the grid; it has {listed}")
        chosen.append(wanted)
    return dataclasses.replace(grid, scenarios=tuple(s for s in grid.scenarios if s in chosen))


# -- running ------------------------------------------------------------------------------


def episode_numbers(summaries: Sequence[Any], horizon_s: float) -> dict[str, list[float]]:
    """Per-episode values of :data:`METRICS` from episode summaries (floats; the convergence time
    restricted to the horizon)."""
    numbers = {REGISTRY[name].key: [float(REGISTRY[name].value(s)) for s in summaries] for name in CELL_METRICS}
    numbers[TIME_KEY] = restricted_convergence_times([s.convergence_time_s for s in summaries],
                                                     [s.converged for s in summaries], horizon_s).tolist()
    return numbers


@dataclass(frozen=True)
class CellJob:
    """A cell's episodes, and where its numbers are cached (picklable: it crosses into workers)."""

    job: Job
    horizon_s: float
    cache: str | None = None
    """A JSON file holding this cell's numbers from an earlier run, or to hold them."""

    @property
    def episodes(self) -> int:
        return self.job.episodes


def cell_numbers(cell_job: CellJob) -> dict[str, list[float]]:
    """Worker: per-episode numbers of a cell (:data:`METRICS`, the packet delivery ratio and the
    age of information), read from its cache file when one exists, else run and cached."""
    cached = read_cache_entry(cell_job.cache)  # hash checked; a damaged entry is computed again
    if cached is not None:
        return cached
    job = cell_job.job
    summaries = [result.summary for result in run_episodes(job.config, job.policy, job.seeds, max_steps=job.max_steps)]
    numbers = episode_numbers(summaries, cell_job.horizon_s)
    numbers["packet_delivery_ratio"] = [s.packet_delivery_ratio for s in summaries]
    numbers["age_of_information_s"] = [s.age_of_information_s for s in summaries]
    if cell_job.cache is not None:
        write_cache_entry(cell_job.cache, numbers)
    return numbers


def run_grid(grid: MechanismsGrid, workers: int = 1, progress: bool = True, cache_dir: Path | None = None) -> dict[str, Any]:
    """Run every cell and return the report (see the module docstring).  With ``cache_dir`` each
    cell's numbers are kept there as they finish, and a rerun takes them from there (resume)."""
    cells = grid.cells()
    jobs = []
    for cell in cells:
        job = Job(grid.config(cell), grid.policy, grid.seeds.start, None, len(grid.seeds))
        cache = None if cache_dir is None else str(cache_dir / cache_name(job))
        jobs.append(CellJob(job, cell.horizon_s, cache))
    from_cache = sum(1 for cell_job in jobs if cell_job.cache is not None and cache_entry_problem(cell_job.cache)[0] is not None)
    started = time.perf_counter()
    results = run_jobs(jobs, workers, progress=progress, desc="mechanism episodes", worker=cell_numbers,
                       submit_first=lambda cell_job: cell_job.job.config.episode.max_cycles > 1000)
    wall_s = time.perf_counter() - started
    numbers = {cell.key: {m: result[m] for m in METRICS} for cell, result in zip(cells, results)}
    cell_blocks = []
    for cell, result in zip(cells, results):
        block = dataclasses.asdict(cell)
        block["metrics"] = {name: stat(values) for name, values in numbers[cell.key].items()}
        # restricted times are bounded and skewed: a bootstrap interval, never below 0 s
        block["metrics"][TIME_KEY] = {**estimate(*bootstrap_mean_ci95(numbers[cell.key][TIME_KEY])),
                                      "n": len(numbers[cell.key][TIME_KEY]), "interval": "percentile bootstrap"}
        block["convergence"] = _convergence(numbers[cell.key], cell.horizon_s)
        block["packet_delivery_ratio"] = stat(result["packet_delivery_ratio"])
        block["age_of_information_s"] = stat(result["age_of_information_s"])
        cell_blocks.append(block)
    comparisons = []
    for cell in cells:
        if cell.schedule == BASELINE:
            continue
        base = numbers[grid.baseline_of(cell).key]
        mine = numbers[cell.key]
        comparisons.append({
            **dataclasses.asdict(cell),
            "versus": BASELINE,
            "difference": {name: (paired_bootstrap_difference if name == TIME_KEY else paired_difference)(mine[name], base[name])
                           for name in METRICS},
        })
    return {
        "grid": {
            "policy": grid.policy,
            "seeds": [grid.seeds.start, grid.seeds.stop - 1],
            "seed_range": seed_range_use(grid.seeds.start, grid.seeds.stop - 1),
            "scenarios": [{"scenario": s, "horizon_s": h} for s, h in grid.scenarios],
            "channels": grid.channels,
            "inactive_modes": grid.inactive_modes,
            "inactive_tx_duty": list(grid.duties),
            "schedules": list(grid.schedules),
            "active_tx_hz": ACTIVE_TX_HZ,
        },
        "seed_range": seed_range_use(grid.seeds.start, grid.seeds.stop - 1),
        "metrics": METRICS,
        "cells": cell_blocks,
        "comparisons": comparisons,
        "episodes": len(cells) * len(grid.seeds),
        "wall_s": round(wall_s, 1),
        "cells_from_cache": from_cache,
        "workers": workers,
    }


def _convergence(numbers: dict[str, list[float]], horizon_s: float) -> dict[str, Any]:
    """Success fraction and Kaplan-Meier median of a cell from its per-episode numbers (a time
    at the horizon with success 0 is a censored episode)."""
    flags = [value > 0.5 for value in numbers["success"]]
    # the episode lasts max_cycles * dt_s, which can exceed the declared horizon by rounding
    horizon = max([horizon_s, *numbers[TIME_KEY]])
    summary = censored_convergence(numbers[TIME_KEY], flags, episode_length_s=horizon)
    return {
        "success_rate": {**estimate(summary["success_fraction"], summary["success_ci95_low"], summary["success_ci95_high"]),
                         "interval": "wilson", "n_converged": summary["n_converged"], "n_episodes": summary["n_episodes"]},
        "km_median_s": km_median_block(summary),
    }


# -- reporting ----------------------------------------------------------------------------


def _scenario_label(scenario: str, horizon_s: float) -> str:
    return f"{scenario} {horizon_s:g} s"


def _difference_text(block: dict[str, Any], digits: int) -> str:
    mean = block["mean"]
    if mean is None:
        return "n/a"
    return f"{mean:+.{digits}f}{'*' if block['significant'] else ''}"


_DIGITS = {metric.key: metric.digits for metric in REGISTRY.values()}


def format_markdown(report: dict[str, Any]) -> str:
    """Markdown tables of the paired differences, one per scenario and comparison."""
    grid = report["grid"]
    lines = [
        "# Mechanisms: paired differences against simultaneous activation",
        "",
        f"Generated by `{PROG}`; policy `{grid['policy']}`, seeds {grid['seeds'][0]}-{grid['seeds'][1]} "
        f"({grid.get('seed_range') or seed_range_use(*grid['seeds'])}), "
        f"{report['episodes']} episodes in {report['wall_s']:.0f} s with {report['workers']} workers "
        f"({report['cells_from_cache']} of {len(report['cells'])} cells read from the cache).  Each entry is the "
        "mean over seeds of (schedule - simultaneous); `*` marks a 95 % interval that excludes 0 (t-interval; "
        "paired bootstrap for time_s).  "
        "time_s counts an episode that never settles as the horizon; success is the settled fraction.",
    ]
    header = "| channel | duty | inactive mode | " + " | ".join(report["metrics"]) + " |"
    rule = "|---|---|---|" + "---|" * len(report["metrics"])
    for scenario, schedule, rows in _comparison_groups(report):
        lines += ["", f"## {_scenario_label(scenario['scenario'], scenario['horizon_s'])}: {schedule} - simultaneous",
                  "", header, rule]
        for row in rows:
            values = " | ".join(_difference_text(row["difference"][m], _DIGITS[m]) for m in report["metrics"])
            lines.append(f"| {row['channel']} | {row['duty']:g} | {row['inactive_mode']} | {values} |")
    for scenario in grid["scenarios"]:
        cells = [c for c in report["cells"] if "convergence" in c
                 and c["scenario"] == scenario["scenario"] and c["horizon_s"] == scenario["horizon_s"]]
        if not cells:
            continue
        lines += ["", f"## {_scenario_label(scenario['scenario'], scenario['horizon_s'])}: convergence of each cell", "",
                  "Settled fraction (Wilson 95 % interval) and the Kaplan-Meier median time, right-censored at the "
                  "horizon, with its 95 % interval (`>H`: beyond the horizon H).", "",
                  "| channel | duty | inactive mode | schedule | settled | KM median (s) |", "|---|---|---|---|---|---|"]
        for c in cells:
            lines.append(f"| {c['channel']} | {c['duty']:g} | {c['inactive_mode']} | {c['schedule']} | "
                         f"{_success_text(c['convergence']['success_rate'])} | {_km_text(c['convergence']['km_median_s'])} |")
    return "\n".join(lines) + "\n"


def _success_text(block: dict[str, Any]) -> str:
    low, high = block["ci95"]
    return f"{block['n_converged']}/{block['n_episodes']} [{low:.2f}, {high:.2f}]"


def _km_text(block: dict[str, Any]) -> str:
    beyond = f">{block['horizon_s']:g}"

    def one(x: float | None) -> str:
        return beyond if x is None else f"{x:.1f}"

    low, high = block["ci95"]
    return f"{one(block['median'])} [{one(low)}, {one(high)}]"


def _comparison_groups(report: dict[str, Any]) -> list[tuple[dict[str, Any], str, list[dict[str, Any]]]]:
    """(scenario, compared schedule, its comparison rows) for every pair that has rows."""
    groups = []
    for scenario in report["grid"]["scenarios"]:
        for schedule in COMPARED:
            rows = [c for c in report["comparisons"]
                    if c["scenario"] == scenario["scenario"] and c["horizon_s"] == scenario["horizon_s"]
                    and c["schedule"] == schedule]
            if rows:
                groups.append((scenario, schedule, rows))
    return groups


def heat_maps(report: dict[str, Any], directory: str | Path) -> list[Path]:
    """One figure per scenario and compared schedule: a panel per metric, rows channel x duty,
    columns inactive mode; colour the mean difference (diverging, 0 white), ``*`` significant."""
    from matplotlib.figure import Figure

    out_dir = Path(directory)
    metrics = list(report["metrics"])
    modes = list(report["grid"]["inactive_modes"])
    written = []
    with AtomicGroup() as group:
        for scenario, schedule, rows in _comparison_groups(report):
            row_keys = list(dict.fromkeys((c["channel"], c["duty"]) for c in rows))
            fig = Figure(figsize=(3.0 * len(metrics), 0.42 * len(row_keys) + 1.6), layout="constrained")
            axes = fig.subplots(1, len(metrics), sharey=True)
            for ax, metric in zip(np.atleast_1d(axes), metrics):
                values = np.full((len(row_keys), len(modes)), np.nan)
                marks = np.zeros(values.shape, dtype=bool)
                for c in rows:
                    i, j = row_keys.index((c["channel"], c["duty"])), modes.index(c["inactive_mode"])
                    block = c["difference"][metric]
                    values[i, j] = math.nan if block["mean"] is None else block["mean"]
                    marks[i, j] = block["significant"]
                limit = float(np.nanmax(np.abs(values))) if np.isfinite(values).any() else 1.0
                image = ax.imshow(values, cmap="RdBu_r", vmin=-limit or -1, vmax=limit or 1, aspect="auto")
                for i, j in zip(*np.nonzero(marks)):
                    ax.text(j, i, "*", ha="center", va="center", fontsize=12)
                ax.set_xticks(range(len(modes)), modes, rotation=30)
                ax.set_yticks(range(len(row_keys)), [f"{ch} duty {d:g}" for ch, d in row_keys])
                ax.set_title(metric, fontsize=9)
                fig.colorbar(image, ax=ax, shrink=0.8)
            fig.suptitle(f"{_scenario_label(scenario['scenario'], scenario['horizon_s'])}: {schedule} - simultaneous"
                         " (* = 95 % CI excludes 0)", fontsize=10)
            path = out_dir / f"{scenario['scenario']}_{scenario['horizon_s']:g}s_{schedule}.png"
            fig.savefig(group.stage(path), format="png", dpi=90)
            written.append(path)
    return written


# -- CLI ----------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--grid", type=Path, default=DEFAULT_GRID, help="the grid YAML (default: the declared one)")
    parser.add_argument(
        "--seed", type=int, default=None, metavar="FIRST",
        help="first seed, instead of the grid file's seeds.first (default: the grid's; the declared grid starts at "
        f"10000, the reported test set; reserved ranges: {seed_ranges_help()}; experiments/seeds.py)",
    )
    parser.add_argument("--only", action="append", default=[], metavar="SCENARIO:HORIZON_S",
                        help="run only these scenarios of the grid (repeatable; e.g. four_nodes_10:60)")
    parser.add_argument("--dry-run", action="store_true",
                        help="load and check the grid, list its cells with their channel load (and a v2 grid's declared "
                        "tests), estimate its machine hours with --workers workers, and run nothing")
    add_report_arguments(parser, figures="the heat maps (v1 grids)", cache="each cell's numbers")
    parser.add_argument("--ray-address", default=None, metavar="ADDRESS",
                        help="run the cells as Ray tasks: 'local' (a Ray instance on loopback), 'auto' or HOST:PORT "
                        "(a cluster whose nodes have this package installed); the numbers do not change")
    return parser


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval mechanisms``; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        check_report_arguments(args)
        if grid_version(args.grid) == 2:
            grid_v2 = load_grid_v2(args.grid)
            if args.only or args.seed is not None:
                raise ValueError("--only and --seed apply to v1 grids; a v2 grid runs as declared")
            if args.figures:
                raise ValueError("--figures applies to v1 grids; a v2 grid's report is its JSON and markdown")
            if args.dry_run:
                sys.stdout.write(dry_run_text(grid_v2, args.workers))
                return 0
            return _run_v2(grid_v2, args)
        grid = restricted(load_grid(args.grid), args.only)
        if args.seed is not None:
            if args.seed < 0:
                raise ValueError(f"--seed {args.seed}: must be >= 0")
            grid = dataclasses.replace(grid, seeds=range(args.seed, args.seed + len(grid.seeds)))
    except ValueError as exc:
        parser.error(str(exc))
    if args.dry_run:
        sys.stdout.write(dry_run_text_v1(grid, args.workers))
        return 0
    clear_outputs(args.json, args.markdown)
    remove_stale_temporaries(args.figures, args.cache)  # what a SIGKILLed run left mid-write
    print(f"{PROG}: {len(grid.cells())} cells x {len(grid.seeds)} seeds {grid.seeds.start}-{grid.seeds.stop - 1} "
          f"({seed_range_use(grid.seeds.start, grid.seeds.stop - 1)})", file=sys.stderr, flush=True)
    use_ray(args.ray_address)
    report = with_provenance(lambda: run_grid(grid, args.workers, progress=not args.no_progress, cache_dir=args.cache))
    publish(format_markdown(report), report, args.json, args.markdown,
            (lambda: heat_maps(report, args.figures)) if args.figures else None)
    return 0


def _run_v2(grid: MechanismsGridV2, args: argparse.Namespace) -> int:
    """Run a v2 grid as declared and write its JSON and markdown, each atomically; the markdown
    re-reports v1's success fractions (:data:`V1_JSON`) with Newcombe's interval."""
    clear_outputs(args.json, args.markdown)
    remove_stale_temporaries(args.cache)  # what a SIGKILLed run left mid-write
    print(f"{PROG}: grid v2 {grid.path}: {len(grid.cells())} cells x {len(grid.seeds)} seeds {grid.seeds.start}-"
          f"{grid.seeds.stop - 1} ({seed_range_use(grid.seeds.start, grid.seeds.stop - 1)}), "
          f"{len(grid.declared_tests()) * len(grid.primary)} declared tests", file=sys.stderr, flush=True)
    use_ray(args.ray_address)
    report = with_provenance(lambda: run_grid_v2(grid, args.workers, progress=not args.no_progress, cache_dir=args.cache))
    v1_report = json.loads(V1_JSON.read_text()) if V1_JSON.is_file() else None
    publish(format_markdown_v2(report, v1_report), report, args.json, args.markdown)
    return 0


def run_grid_v2(grid: MechanismsGridV2, workers: int = 1, progress: bool = True, cache_dir: Path | None = None) -> dict[str, Any]:
    """Run every cell of ``grid`` and report the declared tests with Benjamini-Hochberg over them.

    Cells run as v1's do (:func:`experiments.mechanisms.cell_numbers`, one job per cell over the
    grid's seeds, cached by config in ``cache_dir``).  Each comparison's primary endpoints carry
    ``p`` and ``bh`` (survives BH at the grid's q over every primary test of the grid); ``success``
    (secondary) carries Newcombe's paired interval and no BH verdict."""
    from .stats import benjamini_hochberg, bootstrap_mean_ci95, estimate, stat

    cells = grid.cells()
    jobs = []
    for cell in cells:
        job = Job(grid.config(cell), grid.policy, grid.seeds.start, None, len(grid.seeds))
        jobs.append(CellJob(job, cell.horizon_s, None if cache_dir is None else str(cache_dir / cache_name(job))))
    from_cache = sum(1 for cell_job in jobs if cell_job.cache is not None and cache_entry_problem(cell_job.cache)[0] is not None)
    started, cpu_started = time.perf_counter(), _cpu_s()
    results = run_jobs(jobs, workers, progress=progress, desc="mechanisms v2 episodes", worker=cell_numbers,
                       submit_first=lambda cell_job: cell_job.job.config.episode.max_cycles > 1000)
    wall_s, cpu_s = time.perf_counter() - started, _cpu_s() - cpu_started
    numbers = {cell_key(cell): result for cell, result in zip(cells, results)}
    cell_blocks = []
    for cell, result in zip(cells, results):
        load = config_channel_load(grid.config(cell))
        block = {**dataclasses.asdict(cell), "load": load, "regime": regime(load, grid.saturated_at, grid.near_saturated_at)}
        block["metrics"] = {name: stat(result[name]) for name in (*grid.primary, "success")}
        block["metrics"][TIME_KEY] = {**estimate(*bootstrap_mean_ci95(result[TIME_KEY])), "n": len(result[TIME_KEY]),
                                      "interval": "percentile bootstrap"}
        block["convergence"] = _convergence(result, cell.horizon_s)
        block["packet_delivery_ratio"] = stat(result["packet_delivery_ratio"])
        cell_blocks.append(block)
    comparisons = []
    for test in grid.declared_tests():
        compared = CellV2(test.scenario, test.horizon_s, test.channel, test.compared, test.inactive_mode)
        base_mode = test.inactive_mode if test.baseline in WITH_INACTIVE_ROBOTS else None
        baseline = CellV2(test.scenario, test.horizon_s, test.channel, test.baseline, base_mode)
        comparisons.append({**dataclasses.asdict(test),
                            "difference": comparison_blocks(numbers[cell_key(compared)], numbers[cell_key(baseline)], grid.primary)})
    family = [(c, name) for c in comparisons for name in grid.primary]
    survives = benjamini_hochberg([c["difference"][name]["p"] for c, name in family], q=grid.q)
    for (c, name), kept in zip(family, survives):
        c["difference"][name]["bh"] = bool(kept)
    return {
        "grid": {"version": 2, "path": grid.path, "policy": grid.policy, "seeds": [grid.seeds.start, grid.seeds.stop - 1],
                 "seed_range": seed_range_use(grid.seeds.start, grid.seeds.stop - 1),
                 "groups": [{"scenario": s, "horizon_s": h, "channel": ch} for s, h, ch in grid.groups],
                 "duty": grid.duty, "primary": list(grid.primary), "secondary": list(grid.secondary),
                 "saturated_at": grid.saturated_at, "near_saturated_at": grid.near_saturated_at},
        "multiplicity": {"method": "benjamini-hochberg", "q": grid.q, "tests": len(family), "survive": int(survives.sum())},
        "cells": cell_blocks,
        "comparisons": comparisons,
        "episodes": len(cells) * len(grid.seeds),
        "workers": workers,
        "wall_s": round(wall_s, 1),
        "cpu_s": round(cpu_s, 1),
        "cells_from_cache": from_cache,
    }


def _cpu_s() -> float:
    """CPU seconds of this process and of its finished child processes (the pool's workers are
    counted once the pool has shut down; Ray's workers are not counted), s."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``mechanisms`` to ``swarm-eval``'s commands (:func:`experiments.commands.add_command`)."""
    from .commands import add_command

    add_command(subparsers, "mechanisms", main, "when taking turns pays: a declared grid of channels and schedules")
