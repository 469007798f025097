"""``swarm-eval paper``: each numeric claim of the paper's section 5, measured beside its figure.

Usage::

    swarm-eval paper --json paper.json [--episodes 20] [--seed 10000] [--workers 2] \\
                     [--markdown table.md] [--plots DIR] \\
                     [--proposed potential-field] [--behavior-based behavior-based] \\
                     [--leader-follower leader-follower]

Claims, in the order of the JSON (``claims``):

====================  ==========================================================  ==============
key                   what is run (every cell: ``--episodes`` paired seeds)       paper
====================  ==========================================================  ==============
static_deviation      four_nodes_10 (static beacons, 60 s): final deviation of    2.3 vs 5.7 cm
                      the proposed method, alternating vs simultaneous activation
square_convergence    square_10 (60 s): convergence time, alternating vs          12.3 vs 18.7 s
                      simultaneous (success fraction, mean over converged
                      episodes, restricted mean)
distance_5min         four_nodes_10, max_cycles = 3000 (300 s): team distance     22 % less
                      travelled, alternating vs simultaneous
dense_near_miss       dense_20 (60 s): near-miss events, alternating vs           3 vs 12
                      simultaneous
scaling               four_nodes_10 scaled to n = 4, 10, 20, 50, 100 robots,      5.2 s (4),
                      max_cycles = 3000 (300 s), both activations; plus           12.3 s (10)
                      one_node_4 (the paper's 4-robot, one-node case)
method_comparison     four_nodes_10 (60 s): proposed vs behavior-based vs         proposed best
                      leader-follower under both activations; final deviation,
                      time-averaged deviation ("formation accuracy over time"),
                      shape error, convergence, distance, near misses
====================  ==========================================================  ==============

"Alternating" is the env's ``activation="alternating"`` (one node active at a time, every
``switch_interval_s``); "simultaneous" is ``activation="simultaneous"`` with the same
controller: the paper's "potential field method without alternating activation".  Nothing is
tuned to the paper: every cell uses the scenario presets and the controllers' defaults.

Every comparison comes with its paired difference (per seed; cells of a claim run the same
seeds) and a 95 % interval: a t-interval (:func:`experiments.stats.paired_difference`) for
deviations, distances and event counts, a paired bootstrap of the times restricted to the horizon
(:func:`experiments.stats.paired_bootstrap_difference`) for convergence times.  A difference is
called significant when its interval excludes 0.  Alternating minus simultaneous for the
two-way claims and for every size of ``scaling``; the proposed method minus each other method,
under each activation, on every ranked metric of ``method_comparison``
(``paired_differences_vs_proposed``).

Convergence times are censored at the horizon: every cell gives the success fraction (Wilson
interval) beside the Kaplan-Meier median and its 95 % interval (``km_median_s``; ``null`` /
"beyond" where it lies past the horizon), the mean over converged episodes only and the
restricted mean (percentile bootstrap intervals, never below 0 s); see :mod:`experiments.stats`.

``--seed`` defaults to 10000, the start of the reported test set (the ranges of
:data:`experiments.seeds.SEED_RANGES` are fixed in advance); the JSON's ``seed_range`` and every
claim's ``setup.seed_range`` say which range the seeds lie in, and so does the first row of the
console and markdown tables.  ``--reduced`` runs a tiny smoke version (few steps, n <= 10) for tests: its
numbers mean nothing.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarm_env import SwarmConfig
from swarm_env.episodes import EpisodeResult
from swarm_env.files import AtomicGroup
from swarm_env.metrics import EpisodeSummary, restricted_convergence_times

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

__all__ = ["CLAIM_KEYS", "PAPER", "main", "run_paper"]

CLAIM_KEYS = (
    "static_deviation",
    "square_convergence",
    "distance_5min",
    "dense_near_miss",
    "scaling",
    "method_comparison",
)
"""Claim keys in output order."""

PAPER: dict[str, dict[str, Any]] = {
    "static_deviation": {
        "text": "static formation, 10 robots: average deviation from the ideal positions 2.3 cm, vs 5.7 cm "
        "for a baseline potential field method without alternating activation",
        "alternating_cm": 2.3,
        "simultaneous_cm": 5.7,
    },
    "square_convergence": {
        "text": "10-robot swarm forming a square: convergence time 12.3 s vs 18.7 s for simultaneous activation",
        "alternating_s": 12.3,
        "simultaneous_s": 18.7,
    },
    "distance_5min": {
        "text": "22 % reduction in total distance travelled by all robots in a 5-minute simulation, "
        "compared to a non-alternating approach",
        "reduction_pct": 22.0,
    },
    "dense_near_miss": {
        "text": "only 3 near-miss events in a dense 20-robot scenario vs 12 with a traditional potential field method",
        "alternating": 3,
        "simultaneous": 12,
    },
    "scaling": {
        "text": "convergence times increasing sub-linearly with swarm size, from 5.2 s for 4 robots to 12.3 s for 10 robots",
        "convergence_time_s": {"4": 5.2, "10": 12.3},
    },
    "method_comparison": {
        "text": "Fig. 9, formation accuracy over time: the proposed method best in all three metrics; "
        "behavior-based lower accuracy, leader-follower good formation but weaker adaptation",
        "best": "proposed",
    },
}
"""The paper's figures (section 5), by claim key."""

DEFAULT_SEED = first_seed("reported test set")  # 10000
"""First seed of the paper's cells: the start of the reported test set (experiments.seeds)."""

ALT: tuple[tuple[str, Any], ...] = (("activation", "alternating"),)
SIM: tuple[tuple[str, Any], ...] = (("activation", "simultaneous"),)
LONG = 3000  # 300 s at dt = 0.1 s: the paper's "5-minute simulation"
SCALING_SIZES = (4, 10, 20, 50, 100)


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


# ----------------------------------------------------------------------------------------------
# Convergence of a cell
# ----------------------------------------------------------------------------------------------


def _convergence(digests: Sequence[Digest]) -> dict[str, Any]:
    horizon = max(d.duration_s for d in digests)
    c = censored_convergence(
        [d.summary.convergence_time_s for d in digests],
        [d.summary.converged for d in digests],
        episode_length_s=horizon,
    )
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


def _restricted_times(digests: Sequence[Digest]) -> np.ndarray:
    return restricted_convergence_times([d.summary.convergence_time_s for d in digests],
                                        [d.summary.converged for d in digests], [d.duration_s for d in digests])


def _converged(digests: Sequence[Digest]) -> list[float]:
    return [1.0 if d.summary.converged else 0.0 for d in digests]


def _summary_values(digests: Sequence[Digest], field: str) -> list[float]:
    return [float(getattr(d.summary, field)) for d in digests]


def _basic(digests: Sequence[Digest]) -> dict[str, Any]:
    """The general metrics of a cell (cm for deviations)."""
    return {
        "deviation_cm": stat(_summary_values(digests, "deviation_m"), 100.0),
        "deviation_opt_cm": stat(_summary_values(digests, "deviation_opt_m"), 100.0),
        "shape_error_cm": stat(_summary_values(digests, "shape_error_m"), 100.0),
        "mean_deviation_over_time_cm": stat([d.mean_deviation_m for d in digests], 100.0),
        **_convergence(digests),
        "distance_travelled_m": stat(_summary_values(digests, "distance_travelled_m")),
        "near_miss_events": stat(_summary_values(digests, "near_miss_events")),
        "collisions": stat(_summary_values(digests, "collisions")),
        "min_separation_m": stat(_summary_values(digests, "min_separation_m")),
    }


# ----------------------------------------------------------------------------------------------
# The experiment plan
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Plan:
    """Every cell of every claim, with the run parameters."""

    proposed: str
    behavior: str
    leader: str
    long_cycles: int
    sizes: tuple[int, ...]
    short_cycles: int | None  # None = the preset's 60 s

    def short(self, overrides: tuple[tuple[str, Any], ...]) -> tuple[tuple[str, Any], ...]:
        return overrides if self.short_cycles is None else (*overrides, ("max_cycles", self.short_cycles))

    def long(self, overrides: tuple[tuple[str, Any], ...]) -> tuple[tuple[str, Any], ...]:
        return (*overrides, ("max_cycles", self.long_cycles))

    def cells(self) -> dict[str, dict[str, Cell]]:
        p = self.proposed
        plan: dict[str, dict[str, Cell]] = {
            "static_deviation": {
                "alternating": Cell("four_nodes_10", p, self.short(ALT)),
                "simultaneous": Cell("four_nodes_10", p, self.short(SIM)),
            },
            "square_convergence": {
                "alternating": Cell("square_10", p, self.short(ALT)),
                "simultaneous": Cell("square_10", p, self.short(SIM)),
            },
            "distance_5min": {
                "alternating": Cell("four_nodes_10", p, self.long(ALT)),
                "simultaneous": Cell("four_nodes_10", p, self.long(SIM)),
            },
            "dense_near_miss": {
                "alternating": Cell("dense_20", p, self.short(ALT)),
                "simultaneous": Cell("dense_20", p, self.short(SIM)),
            },
        }
        scaling: dict[str, Cell] = {}
        for n in self.sizes:
            for mode, ov in (("alternating", ALT), ("simultaneous", SIM)):
                scaling[f"n{n}_{mode}"] = Cell("four_nodes_10", p, self.long((*ov, ("n_robots", n))))
        for mode, ov in (("alternating", ALT), ("simultaneous", SIM)):
            scaling[f"one_node_4_{mode}"] = Cell("one_node_4", p, self.long(ov))
        plan["scaling"] = scaling
        method: dict[str, Cell] = {}
        for role, name in (("proposed", p), ("behavior_based", self.behavior), ("leader_follower", self.leader)):
            for mode, ov in (("alternating", ALT), ("simultaneous", SIM)):
                method[f"{role}_{mode}"] = Cell("four_nodes_10", name, self.short(ov))
        plan["method_comparison"] = method
        return plan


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
# Summaries per claim
# ----------------------------------------------------------------------------------------------


def _two_way(data: dict[str, list[Digest]], field: str, scale: float, paper: tuple[float, float]) -> dict[str, Any]:
    alt, sim = data["alternating"], data["simultaneous"]
    a, s = _summary_values(alt, field), _summary_values(sim, field)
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


def _summarise(key: str, data: dict[str, list[Digest]]) -> dict[str, Any]:
    if key == "static_deviation":
        return _two_way(data, "deviation_m", 100.0, (2.3, 5.7))
    if key == "square_convergence":
        alt, sim = data["alternating"], data["simultaneous"]
        ours = {"alternating": _basic(alt), "simultaneous": _basic(sim)}
        ours["paired_difference_restricted_s"] = paired_bootstrap_difference(_restricted_times(alt), _restricted_times(sim))
        ours["paired_difference_success"] = paired_difference(_converged(alt), _converged(sim))
        ta = ours["alternating"]["restricted_mean_s"]["mean"]
        ts = ours["simultaneous"]["restricted_mean_s"]["mean"]
        ours["comparison"] = {
            "paper_direction": "alternating faster",
            "same_direction_restricted_mean": bool(ta < ts) if ta is not None and ts is not None else None,
            "paper_ratio": 12.3 / 18.7,
            "our_ratio_restricted_mean": finite_or_none(ta / ts) if ta and ts else None,
        }
        return ours
    if key == "distance_5min":
        ours = _two_way(data, "distance_travelled_m", 1.0, (0.78, 1.0))
        a = np.array(_summary_values(data["alternating"], "distance_travelled_m"))
        s = np.array(_summary_values(data["simultaneous"], "distance_travelled_m"))
        with np.errstate(divide="ignore", invalid="ignore"):
            per_seed = np.where(s > 0, 100.0 * (1.0 - a / s), np.nan)
        ours["reduction_pct_of_means"] = finite_or_none(100.0 * (1.0 - a.mean() / s.mean())) if s.mean() > 0 else None
        ours["reduction_pct_per_seed"] = stat(per_seed)
        return ours
    if key == "dense_near_miss":
        ours = _two_way(data, "near_miss_events", 1.0, (3.0, 12.0))
        for mode in ("alternating", "simultaneous"):
            ours[mode]["near_miss_events_in_step_1"] = stat([d.near_miss_first_step for d in data[mode]])
        ours["paired_difference_collisions"] = paired_difference(
            _summary_values(data["alternating"], "collisions"), _summary_values(data["simultaneous"], "collisions"))
        return ours
    if key == "scaling":
        return _summarise_scaling(data)
    if key == "method_comparison":
        return _summarise_methods(data)
    raise KeyError(key)


def _loglog_slope(sizes: Sequence[int], times: Sequence[float | None]) -> float | None:
    pts = [(n, t) for n, t in zip(sizes, times) if t is not None and t > 0]
    if len(pts) < 2:
        return None
    x = np.log([p[0] for p in pts])
    y = np.log([p[1] for p in pts])
    return finite_or_none(float(np.polyfit(x, y, 1)[0]))


def _summarise_scaling(data: dict[str, list[Digest]]) -> dict[str, Any]:
    ours: dict[str, Any] = {}
    sizes = sorted({d[0].n_robots for name, d in data.items() if name.startswith("n")})
    for mode in ("alternating", "simultaneous"):
        rows = {}
        for n in sizes:
            conv = _convergence(data[f"n{n}_{mode}"])
            conv["deviation_cm"] = stat(_summary_values(data[f"n{n}_{mode}"], "deviation_m"), 100.0)
            rows[str(n)] = conv
        ours[mode] = rows
        ours[f"{mode}_one_node_4"] = {
            **_convergence(data[f"one_node_4_{mode}"]),
            "deviation_cm": stat(_summary_values(data[f"one_node_4_{mode}"], "deviation_m"), 100.0),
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
    ours["paper_loglog_slope_4_to_10"] = _loglog_slope([4, 10], [5.2, 12.3])
    ours["note"] = (
        "slope < 1 on log-log axes = sub-linear growth; the restricted mean counts censored runs at the "
        "horizon, so censoring flattens its slope"
    )
    return ours


def _summarise_methods(data: dict[str, list[Digest]]) -> dict[str, Any]:
    ours: dict[str, Any] = {name: _basic(d) for name, d in data.items()}
    ranking = {}
    for mode in ("alternating", "simultaneous"):
        for metric in ("deviation_cm", "mean_deviation_over_time_cm", "shape_error_cm"):
            means = {role: ours[f"{role}_{mode}"][metric]["mean"] for role in ("proposed", "behavior_based", "leader_follower")}
            valid = {k: v for k, v in means.items() if v is not None}
            ranking[f"{mode}:{metric}"] = sorted(valid, key=valid.get)
    ours["ranking_lowest_first"] = ranking
    # every ranking is a comparison: the proposed method minus each other one, per seed, same activation
    fields = {"deviation_cm": lambda d: d.summary.deviation_m, "mean_deviation_over_time_cm": lambda d: d.mean_deviation_m,
              "shape_error_cm": lambda d: d.summary.shape_error_m}
    ours["paired_differences_vs_proposed"] = {
        f"{mode}:{metric}": {
            f"proposed_minus_{role}": paired_difference(
                [value(d) for d in data[f"proposed_{mode}"]], [value(d) for d in data[f"{role}_{mode}"]], 100.0)
            for role in ("behavior_based", "leader_follower")
        }
        for mode in ("alternating", "simultaneous") for metric, value in fields.items()
    }
    # the paper's framing: its method (alternating) against the baselines as they usually run
    proposed = [d.summary.deviation_m for d in data["proposed_alternating"]]
    for role in ("behavior_based", "leader_follower"):
        other = [d.summary.deviation_m for d in data[f"{role}_simultaneous"]]
        ours[f"proposed_alternating_minus_{role}_simultaneous_cm"] = paired_difference(proposed, other, 100.0)
    ours["proposed_best_everywhere"] = all(r and r[0] == "proposed" for r in ranking.values())
    return ours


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
) -> tuple[dict[str, Any], dict[str, dict[str, list[Digest]]]]:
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
    cells = plan.cells()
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
    data_out: dict[str, dict[str, list[Digest]]] = {}
    for claim in CLAIM_KEYS:
        data = {name: by_key[keys[(claim, name)]] for name in cells[claim]}
        data_out[claim] = data
        claims[claim] = {
            "claim": PAPER[claim]["text"],
            "setup": _setup(cells[claim], episodes, seed),
            "ours": _summarise(claim, data),
            "paper": {k: v for k, v in PAPER[claim].items() if k != "text"},
        }
    return claims, data_out


# ----------------------------------------------------------------------------------------------
# Presentation
# ----------------------------------------------------------------------------------------------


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


def summary_rows(claims: dict[str, Any]) -> list[tuple[str, str, str]]:
    """(claim, paper, ours) text rows for the console and for docs/results.md."""
    setup = claims["static_deviation"]["setup"]  # every claim runs the same seeds
    first, last = setup["seeds"]
    rows: list[tuple[str, str, str]] = [
        ("seeds of every cell (paired)", "-", f"{first}-{last} ({setup['seed_range']}), {setup['episodes']} per cell"),
    ]
    c = claims["static_deviation"]["ours"]
    rows.append((
        "static_deviation: final deviation, four_nodes_10, alternating vs simultaneous",
        "2.3 cm vs 5.7 cm",
        f"{_ci(c['alternating']['deviation_cm'])} cm vs {_ci(c['simultaneous']['deviation_cm'])} cm; "
        f"paired diff {_diff(c['paired_difference'])} cm",
    ))
    c = claims["square_convergence"]["ours"]
    rows.append((
        "square_convergence: square_10 convergence time, alternating",
        "12.3 s",
        _conv_text(c["alternating"]),
    ))
    rows.append((
        "square_convergence: square_10 convergence time, simultaneous",
        "18.7 s",
        _conv_text(c["simultaneous"]),
    ))
    rows.append((
        "square_convergence: alternating - simultaneous, per seed",
        "-6.4 s",
        f"restricted time {_diff(c['paired_difference_restricted_s'])} s (paired bootstrap); "
        f"success {_diff(c['paired_difference_success'], 2)}",
    ))
    c = claims["distance_5min"]["ours"]
    rows.append((
        "distance_5min: team distance in 300 s, four_nodes_10, alternating vs simultaneous",
        "22 % less",
        f"{_ci(c['alternating']['distance_travelled_m'])} m vs {_ci(c['simultaneous']['distance_travelled_m'])} m; "
        f"reduction {c['reduction_pct_of_means']:.1f} % of means, per seed {_ci(c['reduction_pct_per_seed'])} %; "
        f"paired diff {_diff(c['paired_difference'])} m"
        if c["reduction_pct_of_means"] is not None else "-",
    ))
    c = claims["dense_near_miss"]["ours"]
    rows.append((
        "dense_near_miss: near-miss events, dense_20, alternating vs simultaneous",
        "3 vs 12",
        f"{_ci(c['alternating']['near_miss_events'])} vs {_ci(c['simultaneous']['near_miss_events'])}, "
        f"paired diff {_diff(c['paired_difference'])}; "
        f"collisions {_ci(c['alternating']['collisions'])} vs {_ci(c['simultaneous']['collisions'])}, "
        f"paired diff {_diff(c['paired_difference_collisions'])}",
    ))
    c = claims["scaling"]["ours"]
    paper_scaling = {4: "5.2 s", 10: "12.3 s"}
    rows.append(("scaling: one_node_4 (paper's 4-robot case), alternating", "5.2 s", _conv_text(c["alternating_one_node_4"])))
    for n in c["sizes"]:
        for mode in ("alternating", "simultaneous"):
            rows.append((
                f"scaling: four_nodes_10 scaled to n={n}, {mode}",
                paper_scaling.get(n, "-") if mode == "alternating" else "-",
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
            f"{c['paper_loglog_slope_4_to_10']:.2f} (4 -> 10), 'sub-linear'",
            f"{slope:.2f}" if slope is not None else "-",
        ))
    c = claims["method_comparison"]["ours"]
    for role in ("proposed", "behavior_based", "leader_follower"):
        for mode in ("alternating", "simultaneous"):
            b = c[f"{role}_{mode}"]
            versus = "" if role == "proposed" else (
                f"; proposed - this, final dev "
                f"{_diff(c['paired_differences_vs_proposed'][f'{mode}:deviation_cm'][f'proposed_minus_{role}'])} cm"
            )
            rows.append((
                f"method_comparison: {role}, {mode}",
                "best" if (role, mode) == ("proposed", "alternating") else "-",
                f"final dev {_ci(b['deviation_cm'])} cm; mean over time {_ci(b['mean_deviation_over_time_cm'])} cm; "
                f"{b['success_rate']['n_converged']}/{b['success_rate']['n_episodes']} conv.{versus}",
            ))
    rows.append(("method_comparison: proposed best on every ranking", "yes", "yes" if c["proposed_best_everywhere"] else "no"))
    return rows


def format_console(rows: list[tuple[str, str, str]]) -> str:
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows + [("", "paper", "")])
    lines = [f"{'claim'.ljust(w0)}  {'paper'.ljust(w1)}  ours (mean [95 % CI])", f"{'-' * w0}  {'-' * w1}  {'-' * 22}"]
    lines += [f"{a.ljust(w0)}  {b.ljust(w1)}  {c}" for a, b, c in rows]
    return "\n".join(lines)


def format_markdown(rows: list[tuple[str, str, str]]) -> str:
    out = ["| claim | paper | ours (mean [95 % CI]) |", "|---|---|---|"]
    out += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(out) + "\n"


def write_plots(data: dict[str, dict[str, list[Digest]]], directory: Path) -> list[Path]:
    """Fig. 9-like deviation over time of the method comparison, and convergence vs swarm size."""
    from matplotlib.figure import Figure

    from .plots import band_panels

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    with AtomicGroup() as group:  # both figures or neither
        fig = Figure(figsize=(11, 7), layout="constrained")
        axes = fig.subplots(2, 2, sharex=True)
        for col, mode in enumerate(("alternating", "simultaneous")):
            series = {}
            for role in ("proposed", "behavior_based", "leader_follower"):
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
        for c, mode in enumerate(("alternating", "simultaneous")):
            restricted = [np.mean(_restricted_times(scaling[f"n{n}_{mode}"])) for n in sizes]
            success = [np.mean([d.summary.converged for d in scaling[f"n{n}_{mode}"]]) for n in sizes]
            ax.plot(sizes, restricted, marker="o", color=f"C{c}", label=f"{mode}, restricted mean")
            for n, r, s in zip(sizes, restricted, success):
                ax.annotate(f"{100 * s:.0f} %", (n, r), textcoords="offset points", xytext=(4, 4), fontsize=7, color=f"C{c}")
        ax.plot([4, 10], [5.2, 12.3], marker="s", color="k", linestyle="--", label="paper (alternating)")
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
