"""``swarm-eval paper``: each numeric claim of the paper's section 5, measured beside its figure.

Usage::

    swarm-eval paper --json paper.json [--episodes 20] [--seed 10000] [--workers 2] \\
                     [--markdown table.md] [--plots DIR] \\
                     [--proposed potential-field] [--behavior-based behavior-based] \\
                     [--leader-follower leader-follower]

A claim is one :class:`Claim` of :data:`CLAIMS`: its cells (which runs it needs), its summary
(how their episodes become the claim's statistic, the JSON's ``ours``) and its rows (the console
and markdown tables).  The paper's figures live in one table, :data:`PAPER`, which the JSON's
``paper`` blocks, the summaries' comparisons, the tables and the plots all read.  What is run,
the statistics and how to read them: docs/results.md, "The paper's experiments".  ``--reduced``
runs a tiny smoke version (few steps, n <= 10) for tests: its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import SwarmConfig
from swarm_env.episodes import EpisodeResult
from swarm_env.files import AtomicGroup
from swarm_env.metrics import EPISODE_METRICS, EpisodeSummary, restricted_convergence_times

from .configs import build_config
from .jobs import Job, run_jobs, split_jobs, use_ray
from .outputs import (
    check_run_args,
    check_writable_dir,
    check_writable_file,
    clear_outputs,
    interruptible,
    provenance,
    sources_changed_since,
    to_json_text,
    write_output,
)
from .policies import policy_load_error, run_episodes
from .seeds import first_seed, seed_range_use, seed_ranges_help
from .stats import (
    censored_convergence,
    estimate,
    finite_or_none,
    km_median_block,
    paired_bootstrap_difference,
    paired_difference,
    restricted_median,
    stat,
)

__all__ = ["CLAIMS", "CLAIM_KEYS", "PAPER", "Claim", "Published", "main", "run_paper"]


# ----------------------------------------------------------------------------------------------
# The paper's figures: the one table of them
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Published:
    """What the paper reports for one claim."""

    text: str
    """The paper's sentence, as the JSON's ``claim``."""
    figures: dict[str, Any]
    """Its numbers, by name with their unit, as the JSON's ``paper`` block."""


PAPER: dict[str, Published] = {
    "static_deviation": Published(
        "static formation, 10 robots: average deviation from the ideal positions 2.3 cm, vs 5.7 cm "
        "for a baseline potential field method without alternating activation",
        {"alternating_cm": 2.3, "simultaneous_cm": 5.7},
    ),
    "square_convergence": Published(
        "10-robot swarm forming a square: convergence time 12.3 s vs 18.7 s for simultaneous activation",
        {"alternating_s": 12.3, "simultaneous_s": 18.7},
    ),
    "distance_5min": Published(
        "22 % reduction in total distance travelled by all robots in a 5-minute simulation, "
        "compared to a non-alternating approach",
        {"reduction_pct": 22.0},
    ),
    "dense_near_miss": Published(
        "only 3 near-miss events in a dense 20-robot scenario vs 12 with a traditional potential field method",
        {"alternating": 3, "simultaneous": 12},
    ),
    "scaling": Published(
        "convergence times increasing sub-linearly with swarm size, from 5.2 s for 4 robots to 12.3 s for 10 robots",
        {"convergence_time_s": {"4": 5.2, "10": 12.3}},
    ),
    "method_comparison": Published(
        "Fig. 9, formation accuracy over time: the proposed method best in all three metrics; "
        "behavior-based lower accuracy, leader-follower good formation but weaker adaptation",
        {"best": "proposed"},
    ),
}
"""The paper's figures (section 5), by claim key: the only place their numbers are written."""

DEFAULT_SEED = first_seed("reported test set")  # 10000
"""First seed of the paper's cells: the start of the reported test set (experiments.seeds)."""

SCHEDULES: tuple[tuple[str, tuple[tuple[str, Any], ...]], ...] = (
    ("alternating", (("activation", "alternating"),)),
    ("simultaneous", (("activation", "simultaneous"),)),
)
"""The two activations every claim compares: (name, config overrides)."""
LONG = 3000  # 300 s at dt = 0.1 s: the paper's "5-minute simulation"
"""Steps of the 300 s cells (``distance_5min``, ``scaling``)."""
SCALING_SIZES = (4, 10, 20, 50, 100)
"""Swarm sizes of ``scaling``, robots (``four_nodes_10`` scaled)."""
ROLES = ("proposed", "behavior_based", "leader_follower")
"""The controllers of ``method_comparison``: the paper's method, then its two baselines."""
CM = 100.0
"""Metres to centimetres: deviations and shape errors are reported in cm, as the paper does."""
IN_CM = ("deviation_m", "deviation_opt_m", "shape_error_m")
"""Registry metrics (:data:`swarm_env.metrics.EPISODE_METRICS`) a cell reports in cm."""
AS_IS = ("distance_travelled_m", "near_miss_events", "collisions", "min_separation_m")
"""Registry metrics a cell reports in their own unit."""
OVER_TIME_CM = "mean_deviation_over_time_cm"
"""The time-averaged deviation, cm (the paper's "formation accuracy over time"; not a registry metric)."""


def cm_key(name: str) -> str:
    """Output key of registry metric ``name`` reported in cm: its unit suffix swapped for ``_cm``."""
    metric = EPISODE_METRICS[name]
    if metric.unit != "m":
        raise ValueError(f"metric {name!r} is in {metric.unit}, not m: it has no cm key")
    return f"{name.removesuffix('_m')}_cm"


# ----------------------------------------------------------------------------------------------
# Cells and their per-episode digests
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Cell:
    """One experimental condition: a scenario, a policy and config overrides."""

    scenario: str
    policy: str
    overrides: tuple[tuple[str, Any], ...] = ()

    def describe(self) -> dict[str, Any]:
        return {"scenario": self.scenario, "policy": self.policy, "overrides": dict(self.overrides)}


@dataclass(frozen=True)
class Digest:
    """What the paper runner keeps of an episode (the full arrays stay in the worker)."""

    seed: int
    summary: EpisodeSummary
    duration_s: float
    n_robots: int
    deviation_t: np.ndarray
    """(T+1,) fixed-assignment deviation, m."""
    near_miss_first_step: int
    """Near-miss events counted in step 1 (pairs spawned closer than the threshold)."""

    @property
    def mean_deviation_m(self) -> float:
        """Time-averaged deviation over the whole episode, m ("formation accuracy over time")."""
        return float(self.deviation_t.mean())


def _digest(result: EpisodeResult) -> Digest:
    return Digest(
        seed=result.seed,
        summary=result.summary,
        duration_s=result.duration_s,
        n_robots=result.n_robots,
        deviation_t=result.deviation_t,
        near_miss_first_step=int(result.near_miss_t[0]) if result.n_steps else 0,
    )


def _run_digests(job: Job) -> list[Digest]:
    return [_digest(result) for result in run_episodes(job.config, job.policy, job.seeds, max_steps=job.max_steps)]


@dataclass(frozen=True)
class Plan:
    """The run parameters every claim's cells are built from."""

    proposed: str
    behavior: str
    leader: str
    long_cycles: int
    """Steps of the 300 s cells (``distance_5min``, ``scaling``)."""
    sizes: tuple[int, ...]
    """Swarm sizes of ``scaling``."""
    short_cycles: int | None
    """Steps of the other cells; None = the preset's 60 s."""

    def short(self, overrides: tuple[tuple[str, Any], ...]) -> tuple[tuple[str, Any], ...]:
        return overrides if self.short_cycles is None else (*overrides, ("max_cycles", self.short_cycles))

    def long(self, overrides: tuple[tuple[str, Any], ...]) -> tuple[tuple[str, Any], ...]:
        return (*overrides, ("max_cycles", self.long_cycles))

    def policy(self, role: str) -> str:
        """The policy spec playing ``role`` (one of :data:`ROLES`)."""
        return {"proposed": self.proposed, "behavior_based": self.behavior, "leader_follower": self.leader}[role]


def _config_of(cell: Cell) -> SwarmConfig:
    return build_config(cell.scenario, cell.overrides)


def _setup(cells: dict[str, Cell], episodes: int, seed: int) -> dict[str, Any]:
    return {
        "cells": {name: cell.describe() for name, cell in cells.items()},
        "episodes": episodes,
        "seeds": [seed, seed + episodes - 1],
        "seed_range": seed_range_use(seed, seed + episodes - 1),
    }


# ----------------------------------------------------------------------------------------------
# A cell's numbers
# ----------------------------------------------------------------------------------------------


def _values(digests: Sequence[Digest], name: str) -> list[float]:
    """Registry metric ``name`` of every episode, as floats (the converged flag as 0 / 1)."""
    metric = EPISODE_METRICS[name]
    return [float(metric.value(d.summary)) for d in digests]


def _restricted_times(digests: Sequence[Digest]) -> np.ndarray:
    return restricted_convergence_times(_values(digests, "convergence_time_s"), _values(digests, "success_rate"),
                                        [d.duration_s for d in digests])


def _convergence(digests: Sequence[Digest]) -> dict[str, Any]:
    horizon = max(d.duration_s for d in digests)
    c = censored_convergence(_values(digests, "convergence_time_s"), _values(digests, "success_rate"),
                             episode_length_s=horizon)
    return {
        "success_rate": {
            **estimate(c["success_fraction"], c["success_ci95_low"], c["success_ci95_high"]),
            "n_converged": c["n_converged"],
            "n_episodes": c["n_episodes"],
        },
        "km_median_s": km_median_block(c),
        "time_converged_s": {
            **estimate(c["time_converged_mean_s"], c["time_converged_ci95_low_s"], c["time_converged_ci95_high_s"]),
            "n": c["n_converged"],
            "interval": "percentile bootstrap",
        },
        "median_s": restricted_median([d.summary for d in digests], horizon),
        "restricted_mean_s": {
            **estimate(c["restricted_mean_time_s"], c["restricted_mean_ci95_low_s"], c["restricted_mean_ci95_high_s"]),
            "n": c["n_episodes"],
            "interval": "percentile bootstrap",
        },
        "horizon_s": horizon,
    }


def _basic(digests: Sequence[Digest]) -> dict[str, Any]:
    """The general metrics of a cell (cm for deviations)."""
    return {
        **{cm_key(name): stat(_values(digests, name), CM) for name in IN_CM},
        OVER_TIME_CM: stat([d.mean_deviation_m for d in digests], CM),
        **_convergence(digests),
        **{name: stat(_values(digests, name)) for name in AS_IS},
    }


def _loglog_slope(sizes: Sequence[int], times: Sequence[float | None]) -> float | None:
    pts = [(n, t) for n, t in zip(sizes, times) if t is not None and t > 0]
    if len(pts) < 2:
        return None
    x = np.log([p[0] for p in pts])
    y = np.log([p[1] for p in pts])
    return finite_or_none(float(np.polyfit(x, y, 1)[0]))


def _published_sizes(figures: dict[str, Any]) -> tuple[list[int], list[float]]:
    """The swarm sizes and convergence times, s, of the paper's scaling claim."""
    times = figures["convergence_time_s"]
    return [int(n) for n in times], list(times.values())


# ----------------------------------------------------------------------------------------------
# Table text
# ----------------------------------------------------------------------------------------------


def _fig(x: float) -> str:
    """A paper figure as the tables print it: shortest form, no trailing zeros (22.0 -> ``22``)."""
    return f"{x:g}"


def _ci(block: dict[str, Any] | None, digits: int = 1, unit: str = "") -> str:
    if not block or block.get("mean") is None:
        return "-"
    lo, hi = block["ci95"]
    if lo is None or hi is None:
        return f"{block['mean']:.{digits}f}{unit}"
    return f"{block['mean']:.{digits}f}{unit} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _km_text(block: dict[str, Any]) -> str:
    """Kaplan-Meier median ``m [low, high] s``, ``>H`` for an end beyond the horizon H."""
    beyond = f">{block['horizon_s']:.0f}"
    low, high = block["ci95"]

    def one(x: float | None) -> str:
        return beyond if x is None else f"{x:.1f}"

    return f"{one(block['median'])} [{one(low)}, {one(high)}] s"


def _conv_text(block: dict[str, Any]) -> str:
    s = block["success_rate"]
    return (
        f"{s['n_converged']}/{s['n_episodes']} conv. {_ci(s, 2)}; KM median {_km_text(block['km_median_s'])}; "
        f"converged-only {_ci(block['time_converged_s'])} s; restricted {_ci(block['restricted_mean_s'])} s"
    )


def _diff(block: dict[str, Any], digits: int = 1, unit: str = "") -> str:
    """A paired difference: ``mean [low, high]``, ``*`` where the interval excludes 0."""
    return f"{_ci(block, digits, unit)}{'*' if block.get('significant') else ''}"


# ----------------------------------------------------------------------------------------------
# The claims
# ----------------------------------------------------------------------------------------------

Data = dict[str, list[Digest]]
"""A claim's episodes: the digests of each of its cells, by cell name (every cell the same seeds)."""
Row = tuple[str, str, str]
"""One table row: (claim, paper, ours)."""


@dataclass(frozen=True)
class Claim:
    """One claim of the paper: what it runs, how its numbers become its statistic, what it shows."""

    key: str
    """Its key in the JSON's ``claims`` and in :data:`PAPER`."""
    cells: Callable[[Plan], dict[str, Cell]]
    """The cells it needs, by name, for the run parameters."""
    summary: Callable[[Data, dict[str, Any]], dict[str, Any]]
    """(its episodes, the paper's figures) -> its ``ours`` block of the JSON."""
    rows: Callable[[dict[str, Any], dict[str, Any]], list[Row]]
    """(its ``ours`` block, the paper's figures) -> its rows of the console and markdown tables."""


def _by_schedule(scenario: str, horizon: str) -> Callable[[Plan], dict[str, Cell]]:
    """Cells ``alternating`` and ``simultaneous``: the proposed method on ``scenario``, ``horizon``
    ``short`` (60 s) or ``long`` (300 s)."""

    def cells(plan: Plan) -> dict[str, Cell]:
        extend = plan.short if horizon == "short" else plan.long
        return {mode: Cell(scenario, plan.proposed, extend(overrides)) for mode, overrides in SCHEDULES}

    return cells


def _two_way(data: Data, name: str, scale: float, paper: tuple[float, float]) -> dict[str, Any]:
    """Both cells' metrics, the paired difference (alternating - simultaneous) of registry metric
    ``name`` times ``scale``, and its direction and ratio beside the paper's ``paper``
    (alternating, simultaneous)."""
    alt, sim = data["alternating"], data["simultaneous"]
    a, s = _values(alt, name), _values(sim, name)
    ours = {
        "alternating": _basic(alt),
        "simultaneous": _basic(sim),
        "paired_difference": paired_difference(a, s, scale),
    }
    mean_a, mean_s = np.mean(a) * scale, np.mean(s) * scale
    ours["comparison"] = {
        "paper_direction": "alternating < simultaneous" if paper[0] < paper[1] else "alternating > simultaneous",
        "same_direction": bool((mean_a < mean_s) == (paper[0] < paper[1])) if mean_a != mean_s else False,
        "paper_ratio": paper[0] / paper[1],
        "our_ratio": finite_or_none(mean_a / mean_s) if mean_s else None,
    }
    return ours


def _static_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    return _two_way(data, "deviation_m", CM, (figures["alternating_cm"], figures["simultaneous_cm"]))


def _static_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    return [(
        "static_deviation: final deviation, four_nodes_10, alternating vs simultaneous",
        f"{_fig(figures['alternating_cm'])} cm vs {_fig(figures['simultaneous_cm'])} cm",
        f"{_ci(c['alternating']['deviation_cm'])} cm vs {_ci(c['simultaneous']['deviation_cm'])} cm; "
        f"paired diff {_diff(c['paired_difference'])} cm",
    )]


STATIC_DEVIATION = Claim("static_deviation", _by_schedule("four_nodes_10", "short"), _static_summary, _static_rows)


def _square_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    alt, sim = data["alternating"], data["simultaneous"]
    ours = {"alternating": _basic(alt), "simultaneous": _basic(sim)}
    ours["paired_difference_restricted_s"] = paired_bootstrap_difference(_restricted_times(alt), _restricted_times(sim))
    ours["paired_difference_success"] = paired_difference(_values(alt, "success_rate"), _values(sim, "success_rate"))
    ta = ours["alternating"]["restricted_mean_s"]["mean"]
    ts = ours["simultaneous"]["restricted_mean_s"]["mean"]
    ours["comparison"] = {
        "paper_direction": "alternating faster",
        "same_direction_restricted_mean": bool(ta < ts) if ta is not None and ts is not None else None,
        "paper_ratio": figures["alternating_s"] / figures["simultaneous_s"],
        "our_ratio_restricted_mean": finite_or_none(ta / ts) if ta and ts else None,
    }
    return ours


def _square_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    alt, sim = figures["alternating_s"], figures["simultaneous_s"]
    return [
        ("square_convergence: square_10 convergence time, alternating", f"{_fig(alt)} s", _conv_text(c["alternating"])),
        ("square_convergence: square_10 convergence time, simultaneous", f"{_fig(sim)} s",
         _conv_text(c["simultaneous"])),
        (
            "square_convergence: alternating - simultaneous, per seed",
            f"{_fig(alt - sim)} s",
            f"restricted time {_diff(c['paired_difference_restricted_s'])} s (paired bootstrap); "
            f"success {_diff(c['paired_difference_success'], 2)}",
        ),
    ]


SQUARE_CONVERGENCE = Claim("square_convergence", _by_schedule("square_10", "short"), _square_summary, _square_rows)


def _distance_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    # the paper's reduction as (alternating, simultaneous) distances relative to simultaneous
    ours = _two_way(data, "distance_travelled_m", 1.0, ((100.0 - figures["reduction_pct"]) / 100.0, 1.0))
    a = np.array(_values(data["alternating"], "distance_travelled_m"))
    s = np.array(_values(data["simultaneous"], "distance_travelled_m"))
    with np.errstate(divide="ignore", invalid="ignore"):
        per_seed = np.where(s > 0, 100.0 * (1.0 - a / s), np.nan)
    ours["reduction_pct_of_means"] = finite_or_none(100.0 * (1.0 - a.mean() / s.mean())) if s.mean() > 0 else None
    ours["reduction_pct_per_seed"] = stat(per_seed)
    return ours


def _distance_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    return [(
        "distance_5min: team distance in 300 s, four_nodes_10, alternating vs simultaneous",
        f"{_fig(figures['reduction_pct'])} % less",
        f"{_ci(c['alternating']['distance_travelled_m'])} m vs {_ci(c['simultaneous']['distance_travelled_m'])} m; "
        f"reduction {c['reduction_pct_of_means']:.1f} % of means, per seed {_ci(c['reduction_pct_per_seed'])} %; "
        f"paired diff {_diff(c['paired_difference'])} m"
        if c["reduction_pct_of_means"] is not None else "-",
    )]


DISTANCE_5MIN = Claim("distance_5min", _by_schedule("four_nodes_10", "long"), _distance_summary, _distance_rows)


def _dense_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    ours = _two_way(data, "near_miss_events", 1.0, (figures["alternating"], figures["simultaneous"]))
    for mode, _ in SCHEDULES:
        ours[mode]["near_miss_events_in_step_1"] = stat([d.near_miss_first_step for d in data[mode]])
    ours["paired_difference_collisions"] = paired_difference(
        _values(data["alternating"], "collisions"), _values(data["simultaneous"], "collisions"))
    return ours


def _dense_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    return [(
        "dense_near_miss: near-miss events, dense_20, alternating vs simultaneous",
        f"{_fig(figures['alternating'])} vs {_fig(figures['simultaneous'])}",
        f"{_ci(c['alternating']['near_miss_events'])} vs {_ci(c['simultaneous']['near_miss_events'])}, "
        f"paired diff {_diff(c['paired_difference'])}; "
        f"collisions {_ci(c['alternating']['collisions'])} vs {_ci(c['simultaneous']['collisions'])}, "
        f"paired diff {_diff(c['paired_difference_collisions'])}",
    )]


DENSE_NEAR_MISS = Claim("dense_near_miss", _by_schedule("dense_20", "short"), _dense_summary, _dense_rows)


def _scaling_cells(plan: Plan) -> dict[str, Cell]:
    cells = {
        f"n{n}_{mode}": Cell("four_nodes_10", plan.proposed, plan.long((*overrides, ("n_robots", n))))
        for n in plan.sizes for mode, overrides in SCHEDULES
    }
    for mode, overrides in SCHEDULES:  # the paper's one-node, 4-robot case
        cells[f"one_node_4_{mode}"] = Cell("one_node_4", plan.proposed, plan.long(overrides))
    return cells


def _scaling_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    ours: dict[str, Any] = {}
    sizes = sorted({d[0].n_robots for name, d in data.items() if name.startswith("n")})
    for mode, _ in SCHEDULES:
        rows = {}
        for n in sizes:
            conv = _convergence(data[f"n{n}_{mode}"])
            conv["deviation_cm"] = stat(_values(data[f"n{n}_{mode}"], "deviation_m"), CM)
            rows[str(n)] = conv
        ours[mode] = rows
        ours[f"{mode}_one_node_4"] = {
            **_convergence(data[f"one_node_4_{mode}"]),
            "deviation_cm": stat(_values(data[f"one_node_4_{mode}"], "deviation_m"), CM),
        }
        ours[f"{mode}_loglog_slope_restricted"] = _loglog_slope(sizes, [rows[str(n)]["restricted_mean_s"]["mean"] for n in sizes])
        ours[f"{mode}_loglog_slope_converged"] = _loglog_slope(sizes, [rows[str(n)]["time_converged_s"]["mean"] for n in sizes])
        ours[f"{mode}_loglog_slope_median"] = _loglog_slope(sizes, [rows[str(n)]["median_s"] for n in sizes])
    # alternating - simultaneous per seed at every size (both run the same horizon and seeds)
    ours["alternating_minus_simultaneous_restricted_s"] = {
        **{str(n): paired_bootstrap_difference(_restricted_times(data[f"n{n}_alternating"]),
                                               _restricted_times(data[f"n{n}_simultaneous"])) for n in sizes},
        "one_node_4": paired_bootstrap_difference(_restricted_times(data["one_node_4_alternating"]),
                                                  _restricted_times(data["one_node_4_simultaneous"])),
    }
    ours["sizes"] = sizes
    ours["paper_loglog_slope_4_to_10"] = _loglog_slope(*_published_sizes(figures))
    ours["note"] = (
        "slope < 1 on log-log axes = sub-linear growth; the restricted mean counts censored runs at the "
        "horizon, so censoring flattens its slope"
    )
    return ours


def _scaling_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    times = figures["convergence_time_s"]
    paper_sizes, _ = _published_sizes(figures)
    rows: list[Row] = [
        ("scaling: one_node_4 (paper's 4-robot case), alternating", f"{_fig(times['4'])} s",
         _conv_text(c["alternating_one_node_4"])),
    ]
    for n in c["sizes"]:
        for mode, _ in SCHEDULES:
            rows.append((
                f"scaling: four_nodes_10 scaled to n={n}, {mode}",
                f"{_fig(times[str(n)])} s" if mode == "alternating" and str(n) in times else "-",
                _conv_text(c[mode][str(n)]),
            ))
        rows.append((
            f"scaling: n={n}, alternating - simultaneous, per seed",
            "-",
            f"restricted time {_diff(c['alternating_minus_simultaneous_restricted_s'][str(n)])} s (paired bootstrap)",
        ))
    for what in ("median", "converged"):
        slope = c[f"alternating_loglog_slope_{what}"]
        rows.append((
            f"scaling: log-log slope of the {what} time vs n, alternating (sizes with a value)",
            f"{c['paper_loglog_slope_4_to_10']:.2f} ({' -> '.join(map(str, paper_sizes))}), 'sub-linear'",
            f"{slope:.2f}" if slope is not None else "-",
        ))
    return rows


SCALING = Claim("scaling", _scaling_cells, _scaling_summary, _scaling_rows)


def _method_cells(plan: Plan) -> dict[str, Cell]:
    return {
        f"{role}_{mode}": Cell("four_nodes_10", plan.policy(role), plan.short(overrides))
        for role in ROLES for mode, overrides in SCHEDULES
    }


RANKED: dict[str, Callable[[Digest], float]] = {
    cm_key("deviation_m"): lambda d: EPISODE_METRICS["deviation_m"].value(d.summary),
    OVER_TIME_CM: lambda d: d.mean_deviation_m,
    cm_key("shape_error_m"): lambda d: EPISODE_METRICS["shape_error_m"].value(d.summary),
}
"""The paper's "three metrics" of ``method_comparison`` (lower is better), by output key: the
per-episode value, m."""


def _method_summary(data: Data, figures: dict[str, Any]) -> dict[str, Any]:
    proposed, others = ROLES[0], ROLES[1:]
    ours: dict[str, Any] = {name: _basic(d) for name, d in data.items()}
    ranking = {}
    for mode, _ in SCHEDULES:
        for metric in RANKED:
            means = {role: ours[f"{role}_{mode}"][metric]["mean"] for role in ROLES}
            valid = {k: v for k, v in means.items() if v is not None}
            ranking[f"{mode}:{metric}"] = sorted(valid, key=valid.get)
    ours["ranking_lowest_first"] = ranking
    # every ranking is a comparison: the proposed method minus each other one, per seed, same activation
    ours["paired_differences_vs_proposed"] = {
        f"{mode}:{metric}": {
            f"{proposed}_minus_{role}": paired_difference(
                [value(d) for d in data[f"{proposed}_{mode}"]], [value(d) for d in data[f"{role}_{mode}"]], CM)
            for role in others
        }
        for mode, _ in SCHEDULES for metric, value in RANKED.items()
    }
    # the paper's framing: its method (alternating) against the baselines as they usually run
    ours_alternating = _values(data[f"{proposed}_alternating"], "deviation_m")
    for role in others:
        other = _values(data[f"{role}_simultaneous"], "deviation_m")
        ours[f"{proposed}_alternating_minus_{role}_simultaneous_cm"] = paired_difference(ours_alternating, other, CM)
    ours["proposed_best_everywhere"] = all(r and r[0] == figures["best"] for r in ranking.values())
    return ours


def _method_rows(c: dict[str, Any], figures: dict[str, Any]) -> list[Row]:
    proposed = ROLES[0]
    rows: list[Row] = []
    for role in ROLES:
        for mode, _ in SCHEDULES:
            b = c[f"{role}_{mode}"]
            versus = "" if role == proposed else (
                f"; proposed - this, final dev "
                f"{_diff(c['paired_differences_vs_proposed'][f'{mode}:deviation_cm'][f'{proposed}_minus_{role}'])} cm"
            )
            rows.append((
                f"method_comparison: {role}, {mode}",
                "best" if (role, mode) == (figures["best"], "alternating") else "-",
                f"final dev {_ci(b['deviation_cm'])} cm; mean over time {_ci(b[OVER_TIME_CM])} cm; "
                f"{b['success_rate']['n_converged']}/{b['success_rate']['n_episodes']} conv.{versus}",
            ))
    rows.append(("method_comparison: proposed best on every ranking", "yes", "yes" if c["proposed_best_everywhere"] else "no"))
    return rows


METHOD_COMPARISON = Claim("method_comparison", _method_cells, _method_summary, _method_rows)

CLAIMS: tuple[Claim, ...] = (STATIC_DEVIATION, SQUARE_CONVERGENCE, DISTANCE_5MIN, DENSE_NEAR_MISS, SCALING,
                              METHOD_COMPARISON)
"""Every claim, in the order of the JSON's ``claims`` and of the tables."""

CLAIM_KEYS = tuple(claim.key for claim in CLAIMS)
"""Claim keys in output order."""


# ----------------------------------------------------------------------------------------------
# Running
# ----------------------------------------------------------------------------------------------


def run_paper(
    *,
    episodes: int = 20,
    seed: int = 0,
    workers: int = 1,
    reduced: bool = False,
    proposed: str = "potential-field",
    behavior: str = "behavior-based",
    leader: str = "leader-follower",
    progress: bool = True,
) -> tuple[dict[str, Any], dict[str, Data]]:
    """Run every claim's cells; returns the JSON-ready ``claims`` dict and the digests.

    ``reduced=True`` is a smoke run for tests: 20-step episodes, sizes 4 and 10 only.
    """
    plan = Plan(
        proposed=proposed,
        behavior=behavior,
        leader=leader,
        long_cycles=30 if reduced else LONG,
        sizes=(4, 10) if reduced else SCALING_SIZES,
        short_cycles=20 if reduced else None,
    )
    cells = {claim.key: claim.cells(plan) for claim in CLAIMS}
    # one job per distinct (config, policy, seed): cells shared between claims run once
    unique: dict[tuple[SwarmConfig, str], int] = {}
    keys: dict[tuple[str, str], tuple[SwarmConfig, str]] = {}
    for claim, named in cells.items():
        for name, cell in named.items():
            key = (_config_of(cell), cell.policy)
            keys[(claim, name)] = key
            unique.setdefault(key, len(unique))
    order = sorted(unique, key=lambda k: -k[0].n_robots * k[0].episode.max_cycles)  # long jobs first
    jobs = [job for cfg, policy in order for job in split_jobs(cfg, policy, seed, episodes, workers)]
    digests = [d for chunk in run_jobs(jobs, workers, progress=progress, desc="paper", worker=_run_digests) for d in chunk]
    by_key = {key: digests[i * episodes : (i + 1) * episodes] for i, key in enumerate(order)}

    claims: dict[str, Any] = {}
    data_out: dict[str, Data] = {}
    for claim in CLAIMS:
        data = {name: by_key[keys[(claim.key, name)]] for name in cells[claim.key]}
        data_out[claim.key] = data
        published = PAPER[claim.key]
        claims[claim.key] = {
            "claim": published.text,
            "setup": _setup(cells[claim.key], episodes, seed),
            "ours": claim.summary(data, published.figures),
            "paper": dict(published.figures),
        }
    return claims, data_out


# ----------------------------------------------------------------------------------------------
# Presentation
# ----------------------------------------------------------------------------------------------


def summary_rows(claims: dict[str, Any]) -> list[Row]:
    """(claim, paper, ours) text rows for the console and for docs/results.md, from the JSON's
    ``claims``: the seeds, then every claim's rows."""
    setup = claims[CLAIM_KEYS[0]]["setup"]  # every claim runs the same seeds
    first, last = setup["seeds"]
    rows: list[Row] = [
        ("seeds of every cell (paired)", "-", f"{first}-{last} ({setup['seed_range']}), {setup['episodes']} per cell"),
    ]
    for claim in CLAIMS:
        rows += claim.rows(claims[claim.key]["ours"], PAPER[claim.key].figures)
    return rows


def format_console(rows: list[Row]) -> str:
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows + [("", "paper", "")])
    lines = [f"{'claim'.ljust(w0)}  {'paper'.ljust(w1)}  ours (mean [95 % CI])", f"{'-' * w0}  {'-' * w1}  {'-' * 22}"]
    lines += [f"{a.ljust(w0)}  {b.ljust(w1)}  {c}" for a, b, c in rows]
    return "\n".join(lines)


def format_markdown(rows: list[Row]) -> str:
    out = ["| claim | paper | ours (mean [95 % CI]) |", "|---|---|---|"]
    out += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(out) + "\n"


def write_plots(data: dict[str, Data], directory: Path) -> list[Path]:
    """Fig. 9-like deviation over time of the method comparison, and convergence vs swarm size."""
    from matplotlib.figure import Figure

    from .plots import band_panels

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    with AtomicGroup() as group:  # both figures or neither
        fig = Figure(figsize=(11, 7), layout="constrained")
        axes = fig.subplots(2, 2, sharex=True)
        for col, (mode, _) in enumerate(SCHEDULES):
            series = {}
            for role in ROLES:
                digests = data["method_comparison"][f"{role}_{mode}"]
                length = min(len(d.deviation_t) for d in digests)
                dt = digests[0].duration_s / (len(digests[0].deviation_t) - 1)
                series[role] = (np.arange(length) * dt, np.stack([d.deviation_t[:length] for d in digests]))
            band_panels(axes[0, col], axes[1, col], series, 0.2)
            axes[0, col].set_title(f"four_nodes_10, {mode} activation", fontsize=10)
            axes[1, col].axhline(0.05, color="0.3", linestyle=":", linewidth=1, label="tolerance 0.05 m")
            axes[1, col].set_xlabel("time (s)")
        axes[0, 0].set_ylabel("deviation, own slot (m)")
        axes[1, 0].set_ylabel("zoom (m)")
        axes[0, 0].legend(fontsize=8)
        fig.suptitle("formation accuracy over time (paper Fig. 9): mean and 95 % CI over seeds", fontsize=10)
        path = directory / "method_comparison.png"
        fig.savefig(group.stage(path), dpi=120)
        written.append(path)

        fig = Figure(figsize=(6, 4.2), layout="constrained")
        ax = fig.subplots()
        scaling = data["scaling"]
        sizes = sorted({d[0].n_robots for name, d in scaling.items() if name.startswith("n")})
        for c, (mode, _) in enumerate(SCHEDULES):
            restricted = [np.mean(_restricted_times(scaling[f"n{n}_{mode}"])) for n in sizes]
            success = [np.mean(_values(scaling[f"n{n}_{mode}"], "success_rate")) for n in sizes]
            ax.plot(sizes, restricted, marker="o", color=f"C{c}", label=f"{mode}, restricted mean")
            for n, r, s in zip(sizes, restricted, success):
                ax.annotate(f"{100 * s:.0f} %", (n, r), textcoords="offset points", xytext=(4, 4), fontsize=7, color=f"C{c}")
        ax.plot(*_published_sizes(PAPER["scaling"].figures), marker="s", color="k", linestyle="--",
                label="paper (alternating)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("robots")
        ax.set_ylabel("convergence time (s)")
        ax.set_title("convergence time vs swarm size (labels: converged share)", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        path = directory / "scaling.png"
        fig.savefig(group.stage(path), dpi=120)
        written.append(path)
    return written


# ----------------------------------------------------------------------------------------------
# CLI
# ----------------------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="swarm-eval paper",
        description="Run the paper's section-5 claims and print our numbers beside the paper's.",
    )
    parser.add_argument("--json", type=Path, required=True, help="write the claims as JSON")
    parser.add_argument("--markdown", type=Path, help="also write the comparison table as Markdown")
    parser.add_argument("--plots", type=Path, metavar="DIR", help="write method_comparison.png and scaling.png into DIR")
    parser.add_argument("--episodes", type=int, default=20, help="paired seeds per cell (default 20)")
    parser.add_argument(
        "--seed", type=int, default=DEFAULT_SEED,
        help=f"first seed; every cell runs seeds SEED .. SEED + EPISODES - 1 (default {DEFAULT_SEED}, the reported "
        f"test set; reserved ranges: {seed_ranges_help()}; experiments/seeds.py)",
    )
    parser.add_argument("--workers", type=int, default=1, help="parallel worker processes (default 1)")
    parser.add_argument("--ray-address", default=None, metavar="ADDRESS",
                        help="run the cells' jobs as Ray tasks: 'local', 'auto' or HOST:PORT")
    parser.add_argument("--proposed", default="potential-field", metavar="SPEC", help="the paper's method (default potential-field)")
    parser.add_argument("--behavior-based", default="behavior-based", metavar="SPEC", dest="behavior")
    parser.add_argument("--leader-follower", default="leader-follower", metavar="SPEC", dest="leader")
    parser.add_argument("--reduced", action="store_true", help="tiny smoke run (tests): 20-30 steps, n <= 10; numbers meaningless")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


@interruptible("swarm-eval paper")
def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = _parser()
    args = parser.parse_args(argv)
    check_run_args(parser, args)
    for spec in (args.proposed, args.behavior, args.leader):
        problem = policy_load_error(spec, build_config("four_nodes_10"))
        if problem:
            parser.error(problem)
    try:
        check_writable_file(args.json)
        if args.markdown:
            check_writable_file(args.markdown)
        if args.plots:
            check_writable_dir(args.plots)
    except ValueError as exc:
        parser.error(str(exc))
    clear_outputs(args.json, args.markdown)

    use_ray(args.ray_address)
    started = provenance()
    claims, data = run_paper(
        episodes=args.episodes, seed=args.seed, workers=args.workers, reduced=args.reduced,
        proposed=args.proposed, behavior=args.behavior, leader=args.leader, progress=not args.no_progress,
    )
    rows = summary_rows(claims)
    seed_range = seed_range_use(args.seed, args.seed + args.episodes - 1)
    print(format_console(rows))
    payload = {
        "command": shlex.join(["swarm-eval", "paper", *argv]),
        "episodes": args.episodes,
        "seed": args.seed,
        "seed_range": seed_range,
        "reduced": args.reduced,
        "provenance": started,
        "claims": claims,
    }
    changed = sources_changed_since(started)
    if changed:
        payload["sources_changed_during_run"] = changed
        print(f"warning: source files changed during the run: {', '.join(changed)}", file=sys.stderr)
    write_output(args.json, to_json_text(payload))
    print(f"wrote {args.json}")
    if args.markdown:
        write_output(args.markdown, format_markdown(rows))
        print(f"wrote {args.markdown}")
    if args.plots:
        for path in write_plots(data, args.plots):
            print(f"wrote {path}")
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``paper`` to ``swarm-eval``'s commands (:func:`experiments.commands.add_command`)."""
    from .commands import add_command

    add_command(subparsers, "paper", main, "the paper's numeric claims (its section 5), each measured beside its figure")


if __name__ == "__main__":
    sys.exit(main())
