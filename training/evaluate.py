"""``swarm-eval``: evaluate controllers on a scenario over paired seeds; tables, JSON, CSV, plots.

Usage::

    swarm-eval --policy potential-field --policy potential-field@activation=simultaneous \\
               --scenario four_nodes_10 --episodes 20 --seed 0 --json out.json --csv out.csv \\
               [--activation alternating|simultaneous] [--set FIELD=VALUE ...] [--workers 2] \\
               [--plots DIR] [--gif out.gif]
    swarm-eval paper --json paper.json [--episodes 20] [--workers 2]   # the paper's claims

Policy specs (``--policy``, repeatable; the label in the table, JSON and CSV is the spec as typed)
-------------------------------------------------------------------------------------------------
``NAME``
    a controller from ``baselines.REGISTRY`` (``zero``, ``random``, ``potential-field``, ...)
``PREFIX:PATH``
    a trained policy, loaded through ``training.rollout.POLICY_LOADERS[PREFIX]`` (``ppo:PATH``)
``SPEC@FIELD=VALUE[,FIELD=VALUE...]``
    the same policy with config overrides for this entry only, applied on top of
    ``--activation`` and ``--set``: ``potential-field@activation=simultaneous`` is the paper's
    baseline beside its method ``potential-field`` in one table.  Fields are the flat
    ``SwarmConfig`` field names (``switch_interval_s``, ``noise``, ``max_cycles``, ...) plus
    ``n_robots``; values are read as YAML scalars (``false``, ``3.0``, ``[0, 2, 1, 3]``).

Seeds are paired: episode ``k`` of every policy uses seed ``--seed + k`` (same initial layout and
sensor noise stream for every policy), so differences between policies can be read per seed.

Metrics (definitions: ``swarm_env.metrics`` and the design notes, section 3): every figure is the
mean over episodes with a two-sided 95 % Student-t interval; the success fraction has a Wilson
interval.  Deviation, optimal deviation and shape error are averaged over the last second of
each episode.  Convergence times are censored data: the table and the JSON show the success
fraction, the mean over converged episodes only, the median (censored episodes counted at the
horizon; shown only when more than half converged, so it is the true median) and the restricted
mean that counts every censored episode at the horizon (the episode length).  ``null`` in the JSON stands for a figure
that does not exist (e.g. a mean time when no episode converged).

Outputs are checked before any episode runs: an unknown policy or scenario, a bad override or an
unwritable output path exits with status 2 and a message listing what is valid.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import re
import shlex
import sys
import tempfile
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from swarm_env import SCENARIOS, SwarmConfig, make_config
from swarm_env.metrics import EpisodeSummary, censored_convergence, mean_ci95

from .rollout import EpisodeResult, policy_forms, run_episode, run_episodes, validate_policy_spec

__all__ = [
    "Job",
    "PolicyEntry",
    "aggregate",
    "build_config",
    "evaluate",
    "format_table",
    "main",
    "parse_assignment",
    "parse_policy",
    "run_jobs",
    "split_jobs",
]

PROG = "swarm-eval"

# ----------------------------------------------------------------------------------------------
# Parsing specs and overrides
# ----------------------------------------------------------------------------------------------

_FIELD_SPLIT = re.compile(r",(?=\s*[A-Za-z_][A-Za-z0-9_]*\s*=)")


def parse_assignment(text: str) -> tuple[str, Any]:
    """``"FIELD=VALUE"`` -> ``(field, value)`` with the value read as a YAML scalar or list."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", key):
        raise ValueError(f"override {text!r} is invalid: use FIELD=VALUE, e.g. activation=simultaneous")
    try:
        value = yaml.safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError as exc:
        raise ValueError(f"override {text!r}: cannot read the value: {exc}") from exc
    if isinstance(value, list):  # config tuples
        value = tuple(tuple(v) if isinstance(v, list) else v for v in value)
    return key, value


@dataclass(frozen=True)
class PolicyEntry:
    """One ``--policy`` argument: a policy spec, its own config overrides, and its label."""

    label: str
    """Unique name in the outputs (the argument as typed)."""
    policy: str
    """Controller name or ``PREFIX:PATH``."""
    overrides: tuple[tuple[str, Any], ...] = ()
    """Config overrides for this entry, in the order given."""


def parse_policy(text: str) -> PolicyEntry:
    """Parse ``SPEC[@FIELD=VALUE[,FIELD=VALUE...]]`` (see the module docstring)."""
    text = text.strip()
    policy, overrides = text, ()
    at = text.rfind("@")
    if at >= 0 and "=" in text[at + 1 :]:
        policy = text[:at]
        parts = [p for p in _FIELD_SPLIT.split(text[at + 1 :]) if p.strip()]
        overrides = tuple(parse_assignment(p) for p in parts)
    if not policy:
        raise ValueError(f"policy {text!r} names no controller before '@'")
    return PolicyEntry(label=text, policy=policy, overrides=overrides)


def build_config(scenario: str, overrides: Sequence[tuple[str, Any]] = ()) -> SwarmConfig:
    """The scenario preset with overrides; ``n_robots`` scales the preset first.

    Later overrides win.  Raises ``ValueError`` for an unknown scenario or field.
    """
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; valid names: {', '.join(sorted(SCENARIOS))}")
    merged = dict(overrides)
    n_robots = merged.pop("n_robots", None)
    if n_robots is not None and (isinstance(n_robots, bool) or not isinstance(n_robots, int) or n_robots < 1):
        raise ValueError(f"n_robots = {n_robots!r} is invalid: must be an integer >= 1")
    return make_config(scenario, n_robots=n_robots, **merged)


# ----------------------------------------------------------------------------------------------
# Running episodes (serially or in worker processes)
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    """Episodes to run, from seeds ``seed``, ``seed + 1``, ... (picklable: it crosses into worker
    processes).  A policy whose rows are independent runs them together in one vector env."""

    config: SwarmConfig
    policy: str
    seed: int
    max_steps: int | None = None
    episodes: int = 1
    """How many episodes, with consecutive seeds."""

    @property
    def seeds(self) -> range:
        return range(self.seed, self.seed + self.episodes)


def split_jobs(config: SwarmConfig, policy: str, seed: int, episodes: int, workers: int, max_steps: int | None = None) -> list[Job]:
    """Episodes ``seed .. seed + episodes - 1`` of one policy as one job per worker process (or
    fewer), consecutive seeds each: few large batches keep the vector env's saving."""
    n_jobs = max(1, min(workers, episodes))
    bounds = [seed + (episodes * k) // n_jobs for k in range(n_jobs + 1)]
    return [Job(config, policy, first, max_steps, stop - first) for first, stop in zip(bounds[:-1], bounds[1:])]


def _run_job(job: Job) -> list[EpisodeResult]:
    return run_episodes(job.config, job.policy, job.seeds, max_steps=job.max_steps)


def run_jobs(
    jobs: Sequence[Job],
    workers: int = 1,
    *,
    progress: bool = True,
    desc: str = "episodes",
    worker: Callable[[Any], Any] = _run_job,
    submit_first: Callable[[Any], bool] | None = None,
) -> list[Any]:
    """Run ``jobs`` and return ``worker(job)`` for each, in job order (the progress bar counts a
    job's ``episodes``, 1 if it has none).

    ``worker`` (default: the job's :class:`EpisodeResult` list) must be a module-level function so it
    pickles; it runs in the worker process, so it can shrink what is sent back.  With worker
    processes, jobs for which ``submit_first`` is true are submitted first (long jobs first pack
    the processes better; the results do not change).
    ``workers > 1`` uses a ``ProcessPoolExecutor`` with the ``spawn`` start method (no state
    inherited from the parent; identical results to a serial run, since every episode is a pure
    function of its config, policy and seed).
    """
    from tqdm import tqdm

    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers = {workers!r} is invalid: must be an integer >= 1")
    results: list[Any] = [None] * len(jobs)
    sizes = [getattr(job, "episodes", 1) for job in jobs]
    bar = tqdm(total=sum(sizes), desc=desc, unit="ep", disable=not progress, file=sys.stderr, dynamic_ncols=True)
    try:
        if workers == 1 or len(jobs) <= 1:
            for i, job in enumerate(jobs):
                results[i] = worker(job)
                bar.update(sizes[i])
        else:
            with ProcessPoolExecutor(max_workers=min(workers, len(jobs)), mp_context=get_context("spawn")) as pool:
                order = range(len(jobs))
                if submit_first is not None:
                    order = sorted(order, key=lambda i: not submit_first(jobs[i]))
                futures = {pool.submit(worker, jobs[i]): i for i in order}
                for future in as_completed(futures):
                    results[futures[future]] = future.result()
                    bar.update(sizes[futures[future]])
    finally:
        bar.close()
    return results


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


def _finite(x: float) -> float | None:
    """JSON has no nan / inf: they become null."""
    return float(x) if x is not None and math.isfinite(x) else None


def _stat(values: Sequence[float]) -> dict[str, Any]:
    mean, low, high = mean_ci95(values)
    return {"mean": _finite(mean), "ci95": [_finite(low), _finite(high)], "n": len(values)}


def restricted_median(summaries: Sequence[EpisodeSummary], horizon_s: float) -> float | None:
    """Median convergence time with censored episodes counted at the horizon, s.

    With every episode censored at the same horizon this is the true median time whenever more
    than half of the episodes converged (robust to the few very late settlings that pull the
    means); ``None`` otherwise (the median lies beyond the horizon).
    """
    times = np.array([x.convergence_time_s if x.converged else math.inf for x in summaries])
    if not times.size or np.sum(np.isfinite(times)) * 2 <= times.size:
        return None
    return float(np.median(np.minimum(times, horizon_s)))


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
    return {
        "deviation_m": _stat([x.deviation_m for x in s]),
        "deviation_opt_m": _stat([x.deviation_opt_m for x in s]),
        "shape_error_m": _stat([x.shape_error_m for x in s]),
        "convergence_time_s": {
            "mean": _finite(conv["time_converged_mean_s"]),
            "ci95": [_finite(conv["time_converged_ci95_low_s"]), _finite(conv["time_converged_ci95_high_s"])],
            "over": "converged episodes only; read with success_rate",
            "n_converged": k,
            "n_episodes": n,
            "median": restricted_median(s, horizon),
            "restricted_mean": _finite(conv["restricted_mean_time_s"]),
            "restricted_ci95": [_finite(conv["restricted_mean_ci95_low_s"]), _finite(conv["restricted_mean_ci95_high_s"])],
            "horizon_s": horizon,
        },
        "success_rate": {
            "mean": _finite(conv["success_fraction"]),
            "ci95": [_finite(conv["success_ci95_low"]), _finite(conv["success_ci95_high"])],
            "interval": "wilson",
            "n_converged": k,
            "n_episodes": n,
        },
        "distance_travelled_m": _stat([x.distance_travelled_m for x in s]),
        "near_miss_events": _stat([x.near_miss_events for x in s]),
        "collisions": _stat([x.collisions for x in s]),
        "min_separation_m": {**_stat(separations), "min": _finite(min(separations))},
        "inter_node_stability_m": _stat([x.inter_node_stability_m for x in s]),
    }


# ----------------------------------------------------------------------------------------------
# Output: table, JSON, CSV
# ----------------------------------------------------------------------------------------------

# (key in the aggregate, sub-key for the mean, sub-key for the interval, row label)
_ROWS: tuple[tuple[str, str, str | None, str], ...] = (
    ("deviation_m", "mean", "ci95", "deviation, own slot (m)"),
    ("deviation_opt_m", "mean", "ci95", "deviation, optimal assignment (m)"),
    ("shape_error_m", "mean", "ci95", "shape error, Kabsch (m)"),
    ("success_rate", "mean", "ci95", "converged fraction (Wilson CI)"),
    ("convergence_time_s", "mean", "ci95", "conv. time, converged only (s)"),
    ("convergence_time_s", "median", None, "conv. time, median (s)"),
    ("convergence_time_s", "restricted_mean", "restricted_ci95", "conv. time, restricted mean (s)"),
    ("distance_travelled_m", "mean", "ci95", "distance travelled, team (m)"),
    ("near_miss_events", "mean", "ci95", "near-miss events"),
    ("collisions", "mean", "ci95", "collisions (contacts)"),
    ("min_separation_m", "mean", "ci95", "min separation (m)"),
    ("inter_node_stability_m", "mean", "ci95", "inter-node stability (m)"),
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


def format_table(aggregates: dict[str, dict[str, Any]]) -> str:
    """Plain-text table: one row per metric, one column per policy, ``mean [95 % CI]``."""
    labels = list(aggregates)
    rows = [["metric", *labels]]
    for key, mean_key, ci_key, title in _ROWS:
        row = [title]
        for label in labels:
            block = aggregates[label][key]
            text = _cell(block[mean_key], block[ci_key]) if ci_key else _num(block[mean_key])
            if key == "success_rate":
                text = f"{block['n_converged']}/{block['n_episodes']} = {text}"
            row.append(text)
        rows.append(row)
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


_CSV_FIELDS = ["policy", "episode", "seed", "steps", "duration_s", *[f.name for f in dataclasses.fields(EpisodeSummary)]]


def write_csv(path: str | Path, results: dict[str, list[EpisodeResult]]) -> None:
    """One row per policy x episode: the episode's :class:`EpisodeSummary` fields."""
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(_CSV_FIELDS)
        for label, episodes in results.items():
            for k, r in enumerate(episodes):
                values = [getattr(r.summary, f.name) for f in dataclasses.fields(EpisodeSummary)]
                writer.writerow([label, k, r.seed, r.n_steps, r.duration_s, *values])


def to_json_text(data: Any) -> str:
    """Strict JSON (nan / inf turned into null)."""
    return json.dumps(_clean(data), indent=2, allow_nan=False) + "\n"


def _clean(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return _clean(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        return _clean(value.item())
    return value


def provenance() -> dict[str, Any]:
    """Which code produced a result: git commit (if any) and sha256 prefixes of every source file.

    The file hashes identify the code even when it is not committed yet; compare them to see
    whether a controller changed after a run.
    """
    import hashlib
    import importlib
    import subprocess

    files: dict[str, str] = {}
    for package in ("swarm_env", "baselines", "training"):
        root = Path(importlib.import_module(package).__file__).parent
        for path in sorted(root.glob("*.py")):
            files[f"{package}/{path.name}"] = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    commit = None
    try:
        repo = Path(__file__).resolve().parents[1]
        out = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
        commit = out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        pass
    return {"git_commit": commit, "python": sys.version.split()[0], "source_sha256_16": files}


# ----------------------------------------------------------------------------------------------
# Checking outputs before anything runs
# ----------------------------------------------------------------------------------------------


def check_run_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """The checks ``swarm-eval`` and ``swarm-eval paper`` share: ``--episodes``, ``--workers``, ``--seed``."""
    if args.episodes < 1:
        parser.error(f"--episodes {args.episodes}: must be >= 1")
    if args.workers < 1:
        parser.error(f"--workers {args.workers}: must be >= 1")
    if args.seed < 0:
        parser.error(f"--seed {args.seed}: must be >= 0")


def check_writable_file(path: str | Path, suffixes: Sequence[str] = ()) -> Path:
    """Raise ``ValueError`` unless ``path`` can be written (parents are created)."""
    p = Path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        raise ValueError(f"{str(p)!r}: the file name must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise ValueError(f"{str(p)!r} is a directory, not a file")
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.exists():
            if not os.access(p, os.W_OK):
                raise PermissionError(f"no write permission for {str(p)!r}")
        else:
            with tempfile.NamedTemporaryFile(dir=p.parent, prefix=".swarm-eval-", delete=True):
                pass
    except OSError as exc:
        raise ValueError(f"cannot write {str(p)!r}: {exc}") from exc
    return p


def check_writable_dir(path: str | Path) -> Path:
    """Raise ``ValueError`` unless ``path`` is (or can be made) a writable directory."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=p, prefix=".swarm-eval-", delete=True):
            pass
    except OSError as exc:
        raise ValueError(f"cannot write into directory {str(p)!r}: {exc}") from exc
    return p


# ----------------------------------------------------------------------------------------------
# CLI
# ----------------------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Evaluate swarm controllers over paired seeds (mean and 95 % CI per policy). "
        "Run 'swarm-eval paper -h' for the paper's experiments.",
        epilog="Policy specs: NAME, PREFIX:PATH, or either followed by @FIELD=VALUE[,FIELD=VALUE...] "
        "for per-policy config overrides, e.g. potential-field@activation=simultaneous.",
    )
    parser.add_argument(
        "--policy", action="append", required=True, metavar="SPEC",
        help="policy to evaluate (repeatable): NAME | PREFIX:PATH, optionally @FIELD=VALUE[,...]",
    )
    parser.add_argument("--scenario", default="four_nodes_10", help=f"scenario preset ({', '.join(sorted(SCENARIOS))})")
    parser.add_argument("--episodes", type=int, default=20, help="episodes per policy (default 20)")
    parser.add_argument("--seed", type=int, default=0, help="episode k uses seed SEED + k for every policy (default 0)")
    parser.add_argument("--activation", choices=["alternating", "simultaneous"], help="activation schedule for every policy")
    parser.add_argument(
        "--set", action="append", default=[], metavar="FIELD=VALUE", dest="overrides",
        help="config override for every policy (repeatable), e.g. --set max_cycles=300 --set noise=false",
    )
    parser.add_argument("--workers", type=int, default=1, help="parallel worker processes (default 1)")
    parser.add_argument("--json", type=Path, help="write the aggregate results as JSON")
    parser.add_argument("--csv", type=Path, help="write one row per policy x episode as CSV")
    parser.add_argument("--plots", type=Path, metavar="DIR", help="write PNG figures into DIR")
    parser.add_argument("--gif", type=Path, help="write an animation (.gif or .mp4) of episode 0 of the first policy")
    parser.add_argument("--gif-stride", type=int, default=1, metavar="K", help="keep every K-th frame of the animation (default 1)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval``; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "paper":
        from .paper import main as paper_main

        return paper_main(argv[1:])
    parser = _parser()
    args = parser.parse_args(argv)

    # -- validate everything before the first episode ----------------------------------------
    check_run_args(parser, args)
    if args.gif_stride < 1:
        parser.error(f"--gif-stride {args.gif_stride}: must be >= 1")
    if args.scenario not in SCENARIOS:
        parser.error(f"unknown scenario {args.scenario!r}; valid names: {', '.join(sorted(SCENARIOS))}")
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
        try:
            validate_policy_spec(entry.policy)
        except (ValueError, FileNotFoundError) as exc:
            parser.error(str(exc) if "valid" in str(exc) else f"{exc}; valid policies: {policy_forms()}")
        try:
            build_config(args.scenario, [*overrides, *entry.overrides])
        except ValueError as exc:
            parser.error(f"policy {entry.label!r}: {exc}")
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

    # -- run -----------------------------------------------------------------------------------
    started = provenance()
    results = evaluate(
        entries, args.scenario, episodes=args.episodes, seed=args.seed, overrides=overrides,
        workers=args.workers, progress=not args.no_progress,
    )
    aggregates = {label: aggregate(eps) for label, eps in results.items()}
    first = results[labels[0]][0]
    print(
        f"scenario {args.scenario}: {args.episodes} episode(s) per policy, seeds {args.seed}..{args.seed + args.episodes - 1}, "
        f"{first.n_steps} steps of {first.dt_s:g} s"
    )
    print(format_table(aggregates))

    command = shlex.join([PROG, *argv])
    if args.json:
        payload = {
            "scenario": args.scenario,
            "episodes": args.episodes,
            "seed": args.seed,
            "command": command,
            "overrides": {k: v for k, v in overrides},
            "provenance": started,
            "policies": {
                e.label: {**aggregates[e.label], "spec": {"policy": e.policy, "overrides": dict(e.overrides)}}
                for e in entries
            },
        }
        args.json.write_text(to_json_text(payload))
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
