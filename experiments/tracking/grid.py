"""The tracking grid: uncertainty x disturbance x low level per trajectory, run and aggregated.

:func:`build_jobs` lists one :class:`TrackingJob` per episode (the grid and the extra rows, seeds
paired over every cell), :func:`run_job` runs one (the worker of
:func:`experiments.jobs.run_jobs`), :func:`aggregate` turns the results into rows (mean and 95 %
CI over seeds, :func:`experiments.stats.stat`), :func:`run_experiment` does all three and returns
the JSON document, :func:`format_table` prints rows.

Not here: what one episode does (:mod:`experiments.tracking.episodes`) or the command line
(:mod:`experiments.tracking.cli`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from baselines.tracking import OuterGains

from ..jobs import run_jobs
from ..outputs import provenance, sources_changed_since
from ..seeds import seed_range_use
from ..stats import stat
from .episodes import (
    DEFAULT_GAINS,
    ESTIMATES,
    SOFT_GAINS,
    Settings,
    resolve_formation_controller,
    run_formation,
    run_single,
)
from .references import REFERENCES, characteristic_length_m

__all__ = [
    "CLAIM_PCT",
    "DISTURBANCES",
    "EXTRA_D",
    "EXTRA_U",
    "FEEDFORWARD_VARIANTS",
    "FORMATION_VARIANTS",
    "INACTIVE_MODES",
    "LOW_LEVELS",
    "PROG",
    "TRAJECTORIES",
    "UNCERTAINTIES",
    "TrackingJob",
    "aggregate",
    "TrackingGrid",
    "build_jobs",
    "format_table",
    "is_formation",
    "run_experiment",
    "run_job",
]

PROG = "swarm-tracking"
TRAJECTORIES = ("circle", "figure_eight", "formation")
LOW_LEVELS = ("nominal", "nominal+adaptive", "adaptive")
UNCERTAINTIES = (0.0, 0.1, 0.2)
DISTURBANCES = (0.0, 0.15, 0.3)
EXTRA_U, EXTRA_D = 0.2, 0.3
"""The one grid cell the extra rows (sensitivity, formation variants) repeat: the paper's worst case."""
INACTIVE_MODES = ("scale", "hold", "turn_only")
"""The env's ``inactive_mode`` values (docs/mechanisms.md): what the robots of inactive nodes do."""
FORMATION_VARIANTS = (
    *(("potential-field", "alternating", mode) for mode in INACTIVE_MODES),
    ("potential-field", "simultaneous", "scale"),
    ("pursuit", "simultaneous", "scale"),
)
"""Extra formation rows (controller, activation, inactive mode): the paper's controller with
alternation in each inactive mode and without alternation (no robot is inactive, so one mode),
and pursuit on true positions."""
FEEDFORWARD_VARIANTS = (
    {"feedforward_gain": 0.0},
    {"static_beacons": True},
)
"""For each potential-field variant, the ``feedforward_rows`` at u = EXTRA_U, d = EXTRA_D: the
controller without its slot-velocity feed-forward (before it was added), and the error floor
of the same controller with the beacons held still (same spawn, same window)."""
CLAIM_PCT = 5.0
"""The paper's bound on the tracking error, % of the trajectory."""


@dataclass(frozen=True)
class TrackingJob:
    """One episode of the experiment (picklable: it crosses into worker processes)."""

    trajectory: str
    uncertainty: float
    disturbance: float
    low_level: str
    seed: int
    group: str = "rows"
    """Which table of the JSON the episode belongs to: rows, kinematic_rows, sensitivity_rows."""
    dynamics: str = "dynamic"
    gains: OuterGains = DEFAULT_GAINS
    settings: Settings = field(default_factory=Settings)
    controller: str | None = None
    """Formation only: ``potential-field`` or ``pursuit``; None = ``settings.formation_controller``."""
    activation: str | None = None
    """Formation only: activation schedule; None = the preset's (alternating)."""
    inactive_mode: str | None = None
    """Formation only: the env's ``inactive_mode``; None = the preset's (scale)."""
    feedforward_gain: float | None = None
    """Formation only: the scripted controller's ``feedforward_gain``; None = its default."""
    static_beacons: bool = False
    """Formation only: beacons held at their start points (the error floor)."""

    @property
    def cell(self) -> tuple:
        """The aggregation key: everything but the seed."""
        return (
            self.group, self.trajectory, self.uncertainty, self.disturbance, self.low_level, self.gains,
            self.controller, self.activation, self.inactive_mode, self.feedforward_gain, self.static_beacons,
        )

    def with_low_level(self, low_level: str) -> TrackingJob:
        """The same job with another low level."""
        return dataclasses.replace(self, low_level=low_level)


def run_job(job: TrackingJob) -> dict[str, Any]:
    """Run one job (module level, so it pickles for worker processes); adds its CPU time."""
    start = time.process_time()
    if job.trajectory == "formation":
        result = run_formation(
            job.uncertainty,
            job.disturbance,
            job.low_level,
            job.seed,
            dynamics=job.dynamics,
            settings=job.settings,
            controller=job.controller,
            activation=job.activation,
            inactive_mode=job.inactive_mode,
            feedforward_gain=job.feedforward_gain,
            static_beacons=job.static_beacons,
        )
    else:
        result = run_single(
            job.trajectory,
            job.uncertainty,
            job.disturbance,
            job.low_level,
            job.seed,
            dynamics=job.dynamics,
            gains=job.gains,
            settings=job.settings,
        )
    result["cpu_s"] = time.process_time() - start
    return result


def is_formation(job: TrackingJob) -> bool:
    """Formation episodes (about 4x a single-robot one): submitted first to the workers."""
    return job.trajectory == "formation"


@dataclass(frozen=True)
class TrackingGrid:
    """The cells of the experiment and their seeds (the CLI's options; defaults: the paper's grid)."""

    episodes: int = 20
    """Seeds per single-robot cell."""
    formation_episodes: int = 10
    """Seeds per formation cell."""
    seed: int = 0
    """Episode k of every cell uses seed ``seed + k``."""
    trajectories: tuple[str, ...] = TRAJECTORIES
    """Trajectories to run."""
    uncertainties: tuple[float, ...] = UNCERTAINTIES
    """Parameter uncertainties u, 1."""
    disturbances: tuple[float, ...] = DISTURBANCES
    """Disturbance fractions d, 1."""
    low_levels: tuple[str, ...] = LOW_LEVELS
    """Low-level controllers compared."""
    gains: OuterGains = DEFAULT_GAINS
    """Outer tracking law of the main grid."""
    settings: Settings = field(default_factory=Settings)
    """Episode lengths and settling windows."""
    extras: bool = True
    """Also the kinematic, soft-gain and formation-variant rows."""

    def __post_init__(self) -> None:
        for name in self.low_levels:
            if name not in LOW_LEVELS:
                raise ValueError(f"unknown low level {name!r}; valid: {', '.join(LOW_LEVELS)}")
        for name in self.trajectories:
            if name not in TRAJECTORIES:
                raise ValueError(f"unknown trajectory {name!r}; valid: {', '.join(TRAJECTORIES)}")
        if self.episodes < 1 or self.formation_episodes < 1:
            raise ValueError("episodes and formation_episodes must be >= 1")


def build_jobs(grid: TrackingGrid) -> list[TrackingJob]:
    """The grid (and the extras), seeds ``seed .. seed + episodes - 1`` in every cell."""
    jobs: list[TrackingJob] = []
    settings, low_levels = grid.settings, grid.low_levels
    for trajectory in grid.trajectories:
        n = grid.formation_episodes if trajectory == "formation" else grid.episodes
        seeds = range(grid.seed, grid.seed + n)
        common = {"gains": grid.gains, "settings": settings}
        for u in grid.uncertainties:
            for d in grid.disturbances:
                for ll in low_levels:
                    jobs += [TrackingJob(trajectory, float(u), float(d), ll, s, **common) for s in seeds]
        if not grid.extras:
            continue
        jobs += [TrackingJob(trajectory, 0.0, 0.0, "kinematic", s, "kinematic_rows", "kinematic", **common) for s in seeds]
        if trajectory != "formation":
            group, variants = "sensitivity_rows", [{"gains": SOFT_GAINS, "settings": settings}]
        else:
            group = "formation_variant_rows"
            variants = [{**common, "controller": c, "activation": a, "inactive_mode": m} for c, a, m in FORMATION_VARIANTS]
        for variant in variants:
            jobs += [TrackingJob(trajectory, 0.0, 0.0, "kinematic", s, group, "kinematic", **variant) for s in seeds]
            for ll in low_levels:
                jobs += [TrackingJob(trajectory, EXTRA_U, EXTRA_D, ll, s, group, **variant) for s in seeds]
        if trajectory == "formation":
            for variant in variants:
                if variant["controller"] != "potential-field":
                    continue
                for change in FEEDFORWARD_VARIANTS:
                    for ll in low_levels:
                        jobs += [
                            TrackingJob(trajectory, EXTRA_U, EXTRA_D, ll, s, "feedforward_rows", **variant, **change)
                            for s in seeds
                        ]
    return jobs


def aggregate(jobs: Sequence[TrackingJob], results: Sequence[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """Rows per cell (mean and 95 % CI over seeds), grouped by the jobs' ``group``."""
    cells: dict[tuple, list[tuple[TrackingJob, dict[str, Any]]]] = {}
    for job, result in zip(jobs, results):
        cells.setdefault(job.cell, []).append((job, result))
    nominal_by_seed: dict[tuple, float] = {}
    for job, result in zip(jobs, results):
        if job.low_level == "nominal":
            nominal_by_seed[(job.cell, job.seed)] = result["error_m"]
    groups: dict[str, list[dict[str, Any]]] = {}
    for key, members in cells.items():
        job0 = members[0][0]
        errors = [r["error_pct"] for _, r in members]
        row: dict[str, Any] = {
            "trajectory": job0.trajectory,
            "uncertainty": job0.uncertainty,
            "disturbance": job0.disturbance,
            "low_level": job0.low_level,
            "error_pct": stat(errors),
            "error_pct_median": float(np.median(errors)),
            "error_pct_per_seed": errors,
            "error_m": stat([r["error_m"] for _, r in members]),
            "max_error_pct": stat([r["max_error_pct"] for _, r in members]),
            "within_5pct": float(np.mean([e < CLAIM_PCT for e in errors])),
            "n_episodes": len(members),
            "seeds": [j.seed for j, _ in members],
            "dynamics": job0.dynamics,
        }
        if job0.trajectory == "formation":
            for name in ("controller", "activation", "inactive_mode", "feedforward_gain", "beacons"):
                row[name] = members[0][1].get(name)
        else:
            row["contour_pct"] = stat([r["contour_pct"] for _, r in members])
            row["outer_gains"] = job0.gains.label
        if "estimate_ratio" in members[0][1]:
            final = np.array([r["estimate_ratio"] for _, r in members])
            row["estimate_ratio"] = {name: stat(final[:, i]) for i, name in enumerate(ESTIMATES)}
        nominal_key = job0.with_low_level("nominal").cell
        ratios = [
            r["error_m"] / nominal_by_seed[(nominal_key, j.seed)]
            for j, r in members
            if (nominal_key, j.seed) in nominal_by_seed and nominal_by_seed[(nominal_key, j.seed)] > 0
        ]
        if job0.low_level not in ("nominal", "kinematic") and ratios:
            row["ratio_to_nominal"] = stat(ratios)
        groups.setdefault(job0.group, []).append(row)
    return groups


def run_experiment(grid: TrackingGrid, *, workers: int = 1, progress: bool = False) -> dict[str, Any]:
    """Run the grid and return the JSON document (``rows``, extras, ``meta``)."""
    jobs = build_jobs(grid)
    settings, gains, trajectories = grid.settings, grid.gains, grid.trajectories
    source = provenance()
    start = time.perf_counter()
    results = run_jobs(jobs, workers, progress=progress, desc=PROG, worker=run_job, submit_first=is_formation)
    wall = time.perf_counter() - start
    groups = aggregate(jobs, results)
    document: dict[str, Any] = {"rows": groups.get("rows", [])}
    for name in ("kinematic_rows", "sensitivity_rows", "formation_variant_rows", "feedforward_rows"):
        if name in groups:
            document[name] = groups[name]
    document["meta"] = {
        "error_definition": (
            "100 x RMS over samples after the settling window of the tracking error / L; "
            "single robot: distance to the reference point at the same time; formation: mean "
            "distance of the robots to their moving slots"
        ),
        "characteristic_length_m": {t: characteristic_length_m(t) for t in trajectories},
        "settings": dataclasses.asdict(settings),
        "formation_controller": resolve_formation_controller(settings.formation_controller)
        if "formation" in trajectories
        else None,
        "outer_law": "Kanayama et al. 1990 on the true pose",
        "outer_gains": dataclasses.asdict(gains),
        "soft_outer_gains": dataclasses.asdict(SOFT_GAINS),
        "references": {
            "circle": dataclasses.asdict(REFERENCES["circle"]),
            "figure_eight": dataclasses.asdict(REFERENCES["figure_eight"]),
        },
        "episodes": grid.episodes,
        "formation_episodes": grid.formation_episodes,
        "seed": grid.seed,
        "seed_range": seed_range_use(grid.seed, grid.seed + max(grid.episodes, grid.formation_episodes) - 1),
        "workers": workers,
        "n_jobs": len(jobs),
        "wall_s": wall,
        "cpu_s": float(sum(r["cpu_s"] for r in results)),
        "cpu_s_by_group": {
            g: float(sum(r["cpu_s"] for j, r in zip(jobs, results) if j.group == g)) for g in groups
        },
        "provenance": source,
        "sources_changed_during_run": bool(sources_changed_since(source)),
    }
    return document


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------


def _cell(block: dict[str, Any] | None) -> str:
    if block is None or block["mean"] is None or not math.isfinite(block["mean"]):
        return "-"
    low, high = block["ci95"]
    return f"{block['mean']:.2f} [{low:.2f}, {high:.2f}]"


def format_table(rows: Sequence[dict[str, Any]], columns: Sequence[str] = LOW_LEVELS) -> str:
    """Error % (mean [95 % CI]) per trajectory, uncertainty and disturbance; low levels across."""
    by_key: dict[tuple, dict[str, dict[str, Any]]] = {}
    for row in rows:
        label = row["trajectory"]
        if row.get("controller"):
            parts = [row["controller"], row["activation"]]
            if row.get("activation") != "simultaneous" and row.get("inactive_mode"):
                parts.append(row["inactive_mode"])
            if row.get("feedforward_gain") is not None:
                parts.append(f"ff {row['feedforward_gain']:g}")
            if row.get("beacons") == "static":
                parts.append("static beacons")
            label += f" ({', '.join(parts)})"
        key = (label, row["uncertainty"], row["disturbance"])
        by_key.setdefault(key, {})[row["low_level"]] = row["error_pct"]
    present = [c for c in columns if any(c in v for v in by_key.values())]
    header = ["trajectory", "u", "d", *(f"{c} (%)" for c in present)]
    lines = [header]
    for (trajectory, u, d), blocks in by_key.items():
        lines.append([trajectory, f"{u:g}", f"{d:g}", *(_cell(blocks.get(c)) for c in present)])
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    out = ["  ".join(text.ljust(w) for text, w in zip(line, widths)).rstrip() for line in lines]
    out.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(out)
