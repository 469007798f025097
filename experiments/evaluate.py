"""``swarm-eval``: evaluate controllers on a scenario over paired seeds; tables, JSON, CSV, plots.

Usage::

    swarm-eval --policy potential-field --policy potential-field@activation=simultaneous \\
               --scenario four_nodes_10 --episodes 20 --seed 10000 --json out.json --csv out.csv \\
               [--activation alternating|simultaneous] [--set FIELD=VALUE ...] [--workers 2] \\
               [--plots DIR] [--gif out.gif]
    swarm-eval paper --json paper.json [--episodes 20] [--workers 2]   # the paper's claims
    swarm-eval mechanisms --json mechanisms.json [--workers 2]           # when taking turns pays
    swarm-eval frontier --json frontier.json [--workers 2]               # the controller's trade-off frontier
    swarm-eval study train --runs DIR; swarm-eval study report --runs DIR --json study.json   # learned vs analytic
    swarm-eval -h                                                        # the commands

The first form is the command ``run`` (``swarm-eval run --policy ...`` is the same): arguments
that start with an option go to ``run``.  Every other command is registered by its module
(``register(subparsers)``, :data:`EXPERIMENTS`, :mod:`experiments.commands`) and parses its own
arguments.

Policy specs (``--policy``, repeatable): ``NAME`` (a controller of ``baselines.REGISTRY``),
``NAME[FIELD=VALUE,...]`` (its gains changed), ``NAME@PRESET`` (a named gain setting, e.g.
``potential-field@tuned``), ``PREFIX:PATH`` (a trained policy, by its loader)
and ``SPEC@FIELD=VALUE,...`` (config overrides for that entry only); :mod:`experiments.policies`.
Episode ``k`` of every policy uses seed ``--seed + k`` (default 10000, the test range of
:data:`experiments.seeds.SEED_RANGES`); with two or more policies each after the first gets its
paired differences against the first.  Every figure is a mean with a 95 % interval
(:mod:`experiments.stats`; metric names, units and labels: :data:`swarm_env.metrics.EPISODE_METRICS`).
Bad input exits with status 2 before any episode runs.  The specs, the seeds and how each
metric is summarised (censored convergence times included): docs/usage.md, "swarm-eval".

This module is the CLI and its table, JSON and CSV; the machinery it shares with the other
experiments lives beside it (:mod:`experiments.jobs`, :mod:`experiments.stats`,
:mod:`experiments.outputs`, :mod:`experiments.policies`).
"""

from __future__ import annotations

import argparse
import csv
import re
import shlex
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarm_env import SCENARIOS
from swarm_env.scenarios import unknown_scenario_message
from swarm_env.config import parse_assignment
from swarm_env.episodes import EpisodeResult
from swarm_env.files import atomic_path
from swarm_env.metrics import EPISODE_METRICS, EpisodeMetric, EpisodeSummary, episode_metrics, restricted_convergence_times

from .commands import SuggestingParser, add_command, command_main, did_you_mean
from .configs import build_config, parse_assignments
from .jobs import run_jobs, split_jobs, use_ray
from .outputs import (
    check_run_args,
    check_writable_dir,
    check_writable_file,
    clear_outputs,
    interruptible,
    provenance,
    to_json_text,
    write_output,
)
from .policies import policy_load_error, policy_spec_error, run_episode
from .seeds import first_seed, seed_range_use, seed_ranges_help
from .stats import (
    censored_convergence,
    estimate,
    finite_or_none,
    paired_bootstrap_difference,
    paired_difference,
    restricted_median,
    stat,
    wilson_ci95,
)

__all__ = [
    "PolicyEntry",
    "aggregate",
    "command_parser",
    "evaluate",
    "format_differences",
    "format_table",
    "main",
    "paired_differences",
    "parse_policy",
    "csv_metrics",
    "write_csv",
]

PROG = "swarm-eval"
DEFAULT_SEED = first_seed("reported test set")  # 10000
"""First seed of a reported evaluation: the start of the reported test set (experiments.seeds)."""

# ----------------------------------------------------------------------------------------------
# Parsing policy specs
# ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PolicyEntry:
    """One ``--policy`` argument: a policy spec, its own config overrides, and its label."""

    label: str
    """Unique name in the outputs (the argument as typed)."""
    policy: str
    """Controller name or ``PREFIX:PATH``."""
    overrides: tuple[tuple[str, Any], ...] = ()
    """Config overrides for this entry, in the order given."""


_OVERRIDES_START = re.compile(r"\s*[A-Za-z_][A-Za-z0-9_.]*\s*=")
"""What follows an ``@`` that starts config overrides (``FIELD=``), not a gain preset's name."""


def parse_policy(text: str) -> PolicyEntry:
    """Parse ``SPEC[@FIELD=VALUE[,FIELD=VALUE...]]`` (see the module docstring)."""
    text = text.strip()
    policy, overrides = text, ()
    at = text.rfind("@")
    # "@FIELD=VALUE,..." are overrides; "@PRESET" or "@PRESET[FIELD=VALUE]" names a gain preset
    if at >= 0 and _OVERRIDES_START.match(text[at + 1 :]):
        policy = text[:at]
        overrides = parse_assignments(text[at + 1 :])
    if not policy:
        raise ValueError(f"policy {text!r} names no controller before '@'")
    return PolicyEntry(label=text, policy=policy, overrides=overrides)


# ----------------------------------------------------------------------------------------------
# Running episodes
# ----------------------------------------------------------------------------------------------


def evaluate(
    entries: Sequence[PolicyEntry],
    scenario: str,
    *,
    episodes: int,
    seed: int = 0,
    overrides: Sequence[tuple[str, Any]] = (),
    workers: int = 1,
    progress: bool = True,
) -> dict[str, list[EpisodeResult]]:
    """Run every entry for ``episodes`` paired seeds ``seed + k``; results by label, in order."""
    configs = {e.label: build_config(scenario, [*overrides, *e.overrides]) for e in entries}
    jobs = [job for e in entries for job in split_jobs(configs[e.label], e.policy, seed, episodes, workers)]
    flat = [result for results in run_jobs(jobs, workers, progress=progress, desc=scenario) for result in results]
    return {e.label: flat[i * episodes : (i + 1) * episodes] for i, e in enumerate(entries)}


# ----------------------------------------------------------------------------------------------
# Aggregation over episodes
# ----------------------------------------------------------------------------------------------


def aggregate(results: Sequence[EpisodeResult]) -> dict[str, Any]:
    """Mean and 95 % CI of every team metric over the episodes of one policy (JSON-ready)."""
    if not results:
        raise ValueError("aggregate() needs at least one episode")
    s: list[EpisodeSummary] = [r.summary for r in results]
    horizon = max(r.duration_s for r in results)
    conv = censored_convergence(
        [x.convergence_time_s for x in s], [x.converged for x in s], episode_length_s=horizon
    )
    n, k = conv["n_episodes"], conv["n_converged"]
    separations = [x.min_separation_m for x in s]
    special = {
        "convergence_time_s": {
            **estimate(conv["time_converged_mean_s"], conv["time_converged_ci95_low_s"], conv["time_converged_ci95_high_s"]),
            "over": "converged episodes only; read with success_rate",
            "interval": "percentile bootstrap",
            "n_converged": k,
            "n_episodes": n,
            "km_median": finite_or_none(conv["km_median_time_s"]),
            "km_median_ci95": [
                finite_or_none(conv["km_median_ci95_low_s"]), finite_or_none(conv["km_median_ci95_high_s"])
            ],
            "median": restricted_median(s, horizon),
            "restricted_mean": finite_or_none(conv["restricted_mean_time_s"]),
            "restricted_ci95": [
                finite_or_none(conv["restricted_mean_ci95_low_s"]), finite_or_none(conv["restricted_mean_ci95_high_s"])
            ],
            "horizon_s": horizon,
        },
        "success_rate": {
            **estimate(conv["success_fraction"], conv["success_ci95_low"], conv["success_ci95_high"]),
            "interval": "wilson",
            "n_converged": k,
            "n_episodes": n,
        },
        "min_separation_m": {**stat(separations), "min": finite_or_none(min(separations))},
    }
    # every registry metric, in its order: mean and t-interval unless it has a block of its own
    blocks = {name: special[name] if name in special else stat([metric.value(x) for x in s])
              for name, metric in EPISODE_METRICS.items()}
    # a swarm of several robot types: its metrics by type after them (swarm_env.metrics.typed_episode_metrics);
    # a type's settled fraction gets the team's Wilson block
    settled = f"{EPISODE_METRICS['success_rate'].name}_type_"
    for name in s[0].typed():
        values = [x.typed()[name] for x in s]
        blocks[name] = _settled_block(values) if name.startswith(settled) else stat(values)
    return blocks


def _settled_block(flags: Sequence[float]) -> dict[str, Any]:
    """A settled fraction over episodes (flags 0 / 1): mean and Wilson 95 % interval, with the
    counts, as the aggregate's ``success_rate``."""
    n, k = len(flags), int(round(sum(flags)))
    low, high = wilson_ci95(k, n)
    return {**estimate(k / n, low, high), "interval": "wilson", "n_converged": k, "n_episodes": n}


# ----------------------------------------------------------------------------------------------
# Output: table, JSON, CSV
# ----------------------------------------------------------------------------------------------

def _table_order(names: Sequence[str]) -> list[str]:
    """The registry's names in table order: the converged fraction just before the convergence
    times, which are read beside it."""
    order = [name for name in names if name != "success_rate"]
    order.insert(order.index("convergence_time_s"), "success_rate")
    return order


_TABLE_METRICS = _table_order(list(EPISODE_METRICS))
"""Every registry metric (:data:`swarm_env.metrics.EPISODE_METRICS`), in the order of the tables' rows."""

# the convergence time has three rows: censored data (see the module docstring)
_CONVERGENCE_ROWS: tuple[tuple[str, str, str | None, str], ...] = (
    ("convergence_time_s", "km_median", "km_median_ci95", "conv. time, Kaplan-Meier median (s)"),
    ("convergence_time_s", "mean", "ci95", "conv. time, converged only (s)"),
    ("convergence_time_s", "restricted_mean", "restricted_ci95", "conv. time, restricted mean (s)"),
)

# (key in the aggregate, sub-key for the mean, sub-key for the interval, row label)
_ROWS: tuple[tuple[str, str, str | None, str], ...] = tuple(
    row
    for name in _TABLE_METRICS
    for row in (
        _CONVERGENCE_ROWS if name == "convergence_time_s"
        else [(name, "mean", "ci95", EPISODE_METRICS[name].label + (" (Wilson CI)" if name == "success_rate" else ""))]
    )
)


def _num(x: float | None) -> str:
    if x is None:
        return "-"
    if x == 0:
        return "0"
    if abs(x) >= 100:
        return f"{x:.1f}"
    return f"{x:.3g}" if abs(x) < 0.01 else f"{x:.3f}" if abs(x) < 10 else f"{x:.2f}"


def _cell(mean: float | None, ci: Sequence[float | None]) -> str:
    if mean is None:
        return "-"
    return f"{_num(mean)} [{_num(ci[0])}, {_num(ci[1])}]"


def _km_cell(block: dict[str, Any]) -> str:
    """``median [low, high]`` with ``>H`` for an end beyond the horizon H (a null in the JSON)."""
    beyond = f">{_num(block['horizon_s'])}"
    low, high = block["km_median_ci95"]
    median = block["km_median"]
    return (f"{beyond if median is None else _num(median)} "
            f"[{beyond if low is None else _num(low)}, {beyond if high is None else _num(high)}]")


def _typed_cell(block: dict[str, Any]) -> str:
    """A table cell of a metric by type: ``mean [low, high]``, a settled fraction as ``k/n = ...`` (as the team's)."""
    text = _cell(block["mean"], block["ci95"])
    return f"{block['n_converged']}/{block['n_episodes']} = {text}" if "n_converged" in block else text


def format_table(aggregates: dict[str, dict[str, Any]]) -> str:
    """Plain-text table: one row per metric, one column per policy, ``mean [95 % CI]``."""
    labels = list(aggregates)
    rows = [["metric", *labels]]
    for key, mean_key, ci_key, title in _ROWS:
        row = [title]
        for label in labels:
            block = aggregates[label][key]
            text = _cell(block[mean_key], block[ci_key]) if ci_key else _num(block[mean_key])
            if mean_key == "km_median":
                text = _km_cell(block)
            if key == "success_rate":
                text = f"{block['n_converged']}/{block['n_episodes']} = {text}"
            row.append(text)
        rows.append(row)
    # the metrics by robot type (several types; swarm_env.metrics.typed_episode_metrics), where every column has them
    for name in aggregates[labels[0]]:
        if name not in EPISODE_METRICS and all(name in aggregates[label] for label in labels):
            rows.append([name, *(_typed_cell(aggregates[label][name]) for label in labels)])
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


# (name in paired_differences, per-episode value, row label); "convergence_time_s" is special
_DIFFERENCES: tuple[tuple[str, str, str], ...] = tuple(
    (name, EPISODE_METRICS[name].attribute, EPISODE_METRICS[name].label) for name in _TABLE_METRICS
)


def _restricted_times(results: Sequence[EpisodeResult]) -> list[float]:
    """Convergence time of each episode, the episode's duration where it never converged."""
    return restricted_convergence_times([r.summary.convergence_time_s for r in results],
                                        [r.summary.converged for r in results], [r.duration_s for r in results]).tolist()


def paired_differences(results: dict[str, list[EpisodeResult]]) -> dict[str, Any]:
    """Every policy after the first minus the first, per seed, on every metric (JSON-ready).

    ``{"reference": FIRST, "policies": {LABEL: {METRIC: block}}}``: a block of
    :func:`experiments.stats.paired_difference` (t-interval), or for ``convergence_time_s`` of
    :func:`experiments.stats.paired_bootstrap_difference` on the times restricted to the horizon;
    that block is empty (``mean`` null, ``note``) when the two horizons differ, since restricted
    times are comparable only at equal horizons.  Raises ``ValueError`` when the seeds are not
    paired (episode k of every policy must use the same seed).
    """
    labels = list(results)
    reference = results[labels[0]]
    out: dict[str, Any] = {"reference": labels[0], "policies": {}}
    for label in labels[1:]:
        other = results[label]
        if [r.seed for r in other] != [r.seed for r in reference]:
            raise ValueError(f"paired_differences: policy {label!r} ran other seeds than {labels[0]!r}")
        blocks: dict[str, Any] = {}
        for name, field, _ in _DIFFERENCES:
            if name == "convergence_time_s":
                horizons = {r.duration_s for r in other} | {r.duration_s for r in reference}
                if len(horizons) > 1:
                    blocks[name] = {"mean": None, "ci95": [None, None], "n": len(other), "significant": False,
                                    "method": "paired bootstrap", "note": "horizons differ: restricted times not comparable"}
                else:
                    blocks[name] = paired_bootstrap_difference(_restricted_times(other), _restricted_times(reference))
                continue
            mine = [float(getattr(r.summary, field)) for r in other]
            base = [float(getattr(r.summary, field)) for r in reference]
            blocks[name] = paired_difference(mine, base)
        out["policies"][label] = blocks
    return out


def format_differences(differences: dict[str, Any]) -> str:
    """Plain-text table of :func:`paired_differences`: one row per metric, one column per policy,
    ``mean [95 % CI]`` of (policy - reference) per seed, ``*`` where the interval excludes 0."""
    labels = list(differences["policies"])
    rows = [[f"minus {differences['reference']} (per seed)", *labels]]
    for name, _, title in _DIFFERENCES:
        row = [title]
        for label in labels:
            block = differences["policies"][label][name]
            text = _cell(block["mean"], block["ci95"])
            row.append(f"{text}{'*' if block['significant'] else ''}")
        rows.append(row)
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


_CSV_FIELDS = ["policy", "episode", "seed", "steps", "duration_s", *[m.attribute for m in EPISODE_METRICS.values()]]


def csv_metrics(results: dict[str, list[EpisodeResult]]) -> list[EpisodeMetric]:
    """The metrics of the CSV's columns: the registry's (:data:`EPISODE_METRICS`), then for a swarm
    of several types its metrics by type (:func:`swarm_env.metrics.episode_metrics`: contacts by
    type pair, energy by type), so a homogeneous swarm's CSV is what it was."""
    type_names = next((tuple(r.type_names) for episodes in results.values() for r in episodes), ())
    return list(episode_metrics(type_names).values())


def write_csv(path: str | Path, results: dict[str, list[EpisodeResult]]) -> None:
    """One row per policy x episode: the episode's :class:`EpisodeSummary` fields, in the registry's
    order, then with several robot types the metrics by type (columns ``collisions_type_A_B``,
    ``energy_j_type_A``, ``success_rate_type_A``: :func:`csv_metrics`), atomically."""
    columns = csv_metrics(results)
    with atomic_path(path) as temporary, open(temporary, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow([*_CSV_FIELDS[:5], *(m.name if m.by_type else m.attribute for m in columns)])
        for label, episodes in results.items():
            for k, r in enumerate(episodes):
                values = [m.value(r.summary) for m in columns]
                writer.writerow([label, k, r.seed, r.n_steps, r.duration_s, *values])


# ----------------------------------------------------------------------------------------------
# CLI
# ----------------------------------------------------------------------------------------------


RUN = "run"
"""The default command: ``swarm-eval ARGS`` with ARGS starting with an option is ``swarm-eval run ARGS``."""

EXPERIMENTS = ("experiments.paper", "experiments.mechanisms", "experiments.frontier", "experiments.study")
"""The modules whose ``register(subparsers)`` adds their command to ``swarm-eval`` (each keeps its
own parser and ``main(argv)``: :mod:`experiments.commands`), in the order ``swarm-eval -h`` lists them."""


def command_parser() -> tuple[argparse.ArgumentParser, argparse._SubParsersAction]:
    """``swarm-eval``'s parser and its commands: :data:`RUN` and every :data:`EXPERIMENTS` module's."""
    import importlib

    parser = SuggestingParser(
        prog=PROG,
        description="Evaluate swarm controllers over paired seeds, and run the experiments built on that.",
        epilog=f"Without a command, the arguments are those of '{RUN}': 'swarm-eval --policy SPEC ...' is "
        f"'swarm-eval {RUN} --policy SPEC ...'. 'swarm-eval COMMAND -h' shows a command's options.",
    )
    subparsers = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND")
    add_command(subparsers, RUN, lambda rest: _run([RUN, *rest]),
                "evaluate controllers on a scenario over paired seeds: tables, JSON, CSV, plots, an animation "
                "(the default command)")
    for module in EXPERIMENTS:
        importlib.import_module(module).register(subparsers)
    return parser, subparsers


def _parser() -> argparse.ArgumentParser:
    """The parser of ``swarm-eval run`` (prog ``swarm-eval``: the flat form is the usual one)."""
    parser = SuggestingParser(
        prog=PROG,
        description="Evaluate swarm controllers over paired seeds (mean and 95 % CI per policy). "
        "Run 'swarm-eval -h' for the other commands: the paper's experiments, when taking turns pays, "
        "the potential-field controller's trade-off frontier, the declared study of learned policies against it.",
        epilog="Policy specs: NAME, NAME[GAIN=VALUE,...] (a scripted controller with gains changed, e.g. "
        "potential-field[cruise_speed_mps=0.08,clearance_m=0.15]; fields of its gains dataclass), PREFIX:PATH, "
        "or any of them followed by @FIELD=VALUE[,FIELD=VALUE...] for per-policy config overrides, "
        "e.g. potential-field@activation=simultaneous.",
    )
    parser.add_argument(
        "--policy", action="append", required=True, metavar="SPEC",
        help="policy to evaluate (repeatable): NAME | NAME[GAIN=VALUE,...] (gains of a scripted controller, on top of "
        "its defaults, e.g. potential-field[cruise_speed_mps=0.08,clearance_m=0.15]) | PREFIX:PATH, "
        "optionally followed by @FIELD=VALUE[,...] (config overrides)",
    )
    parser.add_argument("--scenario", default="four_nodes_10", help=f"scenario preset ({', '.join(sorted(SCENARIOS))})")
    parser.add_argument("--episodes", type=int, default=20, help="episodes per policy (default 20)")
    parser.add_argument(
        "--seed", type=int, default=DEFAULT_SEED,
        help=f"episode k uses seed SEED + k for every policy (default {DEFAULT_SEED}, the reported test set; "
        f"reserved ranges: {seed_ranges_help()}; experiments/seeds.py)",
    )
    parser.add_argument("--activation", choices=["alternating", "simultaneous"], help="activation schedule for every policy")
    parser.add_argument(
        "--set", action="append", default=[], metavar="FIELD=VALUE", dest="overrides",
        help="config override for every policy (repeatable), e.g. --set max_cycles=300 --set noise=false",
    )
    parser.add_argument("--workers", type=int, default=1, help="parallel worker processes (default 1)")
    parser.add_argument("--ray-address", default=None, metavar="ADDRESS",
                        help="run the episode jobs as Ray tasks: 'local' (a Ray instance on loopback), 'auto' or HOST:PORT "
                        "(a cluster); --workers jobs per policy")
    parser.add_argument("--json", type=Path, help="write the aggregate results as JSON")
    parser.add_argument("--csv", type=Path, help="write one row per policy x episode as CSV")
    parser.add_argument("--plots", type=Path, metavar="DIR", help="write PNG figures into DIR")
    parser.add_argument("--gif", type=Path, help="write an animation (.gif or .mp4) of episode 0 of the first policy")
    parser.add_argument("--gif-stride", type=int, default=1, metavar="K", help="keep every K-th frame of the animation (default 1)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval``; returns the exit status.  An output that cannot be written
    (disk full, read-only file system) ends it with one line and status 2; the atomic writes leave
    every earlier output as it was."""
    from swarm_env.files import write_failure

    try:
        return _main(argv)
    except OSError as exc:
        message = write_failure(exc)
        if message is None:
            raise
        print(f"{PROG}: {message}", file=sys.stderr, flush=True)
        return 2


def _main(argv: Sequence[str] | None = None) -> int:
    """Dispatch to the command named first (:func:`command_parser`), or to :data:`RUN` when the
    arguments start with an option (the flat form)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("-h", "--help"):
        command_parser()[0].parse_args(argv[:1])  # prints the commands and exits
    if not argv or argv[0].startswith("-"):
        return _run(argv)
    parser, subparsers = command_parser()
    name = argv[0]
    if name not in subparsers.choices:
        parser.error(f"argument COMMAND: invalid choice: {name!r} (choose from {', '.join(subparsers.choices)})"
                     + did_you_mean(name, list(subparsers.choices)))
    return command_main(subparsers, name)(argv[1:])


def _run(argv: list[str]) -> int:
    """``swarm-eval run``: ``argv`` as typed after ``swarm-eval`` (with ``run`` first or not: the
    JSON's ``command`` keeps it as typed)."""
    parser = _parser()
    args = parser.parse_args(argv[1:] if argv and argv[0] == RUN else argv)

    # -- validate everything before the first episode ----------------------------------------
    check_run_args(parser, args)
    if args.gif_stride < 1:
        parser.error(f"--gif-stride {args.gif_stride}: must be >= 1")
    if args.scenario not in SCENARIOS:
        parser.error(unknown_scenario_message(args.scenario))
    try:
        overrides = [parse_assignment(text) for text in args.overrides]
        if args.activation:
            overrides.insert(0, ("activation", args.activation))
        entries = [parse_policy(text) for text in args.policy]
    except ValueError as exc:
        parser.error(str(exc))
    labels = [e.label for e in entries]
    duplicates = sorted({x for x in labels if labels.count(x) > 1})
    if duplicates:
        parser.error(f"policy given more than once: {', '.join(duplicates)} (labels must be distinct)")
    for entry in entries:
        problem = policy_spec_error(entry.policy)
        if problem:
            parser.error(problem)
        try:
            config = build_config(args.scenario, [*overrides, *entry.overrides])
        except ValueError as exc:
            parser.error(f"policy {entry.label!r}: {exc}")
        problem = policy_load_error(entry.policy, config)  # model files, statistics, run folder, layout
        if problem:
            parser.error(problem)
    try:
        if args.json:
            check_writable_file(args.json)
        if args.csv:
            check_writable_file(args.csv)
        if args.gif:
            check_writable_file(args.gif, (".gif", ".mp4"))
        if args.plots:
            check_writable_dir(args.plots)
    except ValueError as exc:
        parser.error(str(exc))
    clear_outputs(args.json, args.csv, args.gif)
    from swarm_env.files import remove_temporaries_of

    for output in (args.json, args.csv, args.gif):  # what a SIGKILLed earlier run left mid-write
        if output:
            remove_temporaries_of(output)
    if args.plots and Path(args.plots).is_dir():  # the figures' set (swarm_env.files.AtomicGroup) likewise
        for stale in Path(args.plots).glob(".*.tmp.png"):
            stale.unlink(missing_ok=True)

    # -- run -----------------------------------------------------------------------------------
    use_ray(args.ray_address)
    started = provenance()
    results = evaluate(
        entries, args.scenario, episodes=args.episodes, seed=args.seed, overrides=overrides,
        workers=args.workers, progress=not args.no_progress,
    )
    aggregates = {label: aggregate(eps) for label, eps in results.items()}
    differences = paired_differences(results) if len(results) > 1 else None
    first = results[labels[0]][0]
    seed_range = seed_range_use(args.seed, args.seed + args.episodes - 1)
    print(
        f"scenario {args.scenario}: {args.episodes} episode(s) per policy, seeds {args.seed}..{args.seed + args.episodes - 1} "
        f"({seed_range}), {first.n_steps} steps of {first.dt_s:g} s"
    )
    print(format_table(aggregates))
    if differences:
        print()
        print(format_differences(differences))

    command = shlex.join([PROG, *argv])
    if args.json:
        payload = {
            "scenario": args.scenario,
            "episodes": args.episodes,
            "seed": args.seed,
            "command": command,
            "overrides": {k: v for k, v in overrides},
            "seed_range": seed_range,
            "provenance": started,
            "policies": {
                e.label: {**aggregates[e.label], "spec": {"policy": e.policy, "overrides": dict(e.overrides)}}
                for e in entries
            },
        }
        if differences:
            payload["paired_differences"] = differences
        write_output(args.json, to_json_text(payload))
        print(f"wrote {args.json}")
    if args.csv:
        write_csv(args.csv, results)
        print(f"wrote {args.csv}")
    if args.plots:
        from .plots import make_all

        written = make_all(results, args.plots)
        print(f"wrote {len(written)} figure(s) into {args.plots}")
    if args.gif:
        from swarm_env.render import save_animation

        entry = entries[0]
        config = build_config(args.scenario, [*overrides, *entry.overrides])
        episode = run_episode(config, entry.policy, args.seed, record_frames=True)
        frames = episode.frames[:: args.gif_stride]
        fps = max(1, round(config.render.render_fps / args.gif_stride))
        save_animation(frames, args.gif, fps=fps)
        print(f"wrote {args.gif} ({len(frames)} frames, {entry.label}, seed {args.seed})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
