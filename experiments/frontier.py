"""``swarm-eval frontier``: the potential-field controller's own trade-off frontier (issue 19).

    swarm-eval frontier --json docs/results/frontier.json --markdown docs/results/frontier.md \\
                        --figures docs/results/frontier [--study experiments/grids/study.yml] \\
                        [--workers 2] [--cache DIR] [--episodes K]

The study file (:data:`DEFAULT_STUDY`, declared before any result) names the grid in its
``frontier:`` section: every controller of ``controllers`` (the paper's ``potential-field`` and its
``potential-field-cautious`` variant) at every ``cruise_speed_mps`` x ``clearance_m``, each a
policy spec ``NAME[cruise_speed_mps=V,clearance_m=C]`` (:func:`experiments.policies.gains_spec`:
the other gains keep the controller's own defaults), run on the ``frontier.scenario`` from the
``test.seeds`` (the reported test set; every setting on the same seeds, so settings are paired
seed by seed).  ``frontier.set`` (optional, absent from the declared study) holds config
overrides, as a ``test.scenarios`` entry's ``set`` does.  ``--episodes K`` runs only the first
``K`` seeds (smoke runs; the JSON's ``episodes`` and ``complete`` say how many ran).

Per setting: the mean over episodes, with its two-sided 95 % Student-t interval
(:func:`experiments.stats.stat`), of

- ``deviation_m``: final deviation (fixed assignment, mean over the last second), m;
- ``near_misses``: team near-miss events;
- ``collisions``: team robot-robot contacts;
- ``distance_m``: team distance travelled, m;

and the converged fraction with its Wilson interval.

The frontier.  On each plane (:data:`PLANES`: deviation against distance, near-misses against
distance; both axes are minimised) the frontier is the set of settings whose means no other
setting matches or beats on both axes (:func:`pareto_front`).  A learned policy beats the
controller on a plane only where it lies beyond that frontier (:func:`beyond_frontier`: no
setting is at least as good on both axes); :func:`frontier_points` reads a plane's frontier out
of the JSON for that test.  The frontier is of the means; the intervals are reported beside
them (a point is on the frontier even where its interval overlaps a dominating one's).

Output: JSON ``{"study", "settings": [...], "planes": {PLANE: {"x", "y", "front": [setting
indices, by distance]}}, ...}``, a markdown table of every setting (marking the frontier members
of each plane and the default gains), and one figure per plane (every setting with its interval
bars, a marker per controller, the frontier as a step line, the default gains ringed).  With
``--cache DIR`` every chunk of a setting's episodes is kept there as it finishes (keyed by a hash
of config, policy and seeds, as in ``swarm-eval mechanisms``), and a rerun resumes from it.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shlex
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from swarm_env.config import SwarmConfig
from swarm_env.files import AtomicGroup
from swarm_env.metrics import EPISODE_METRICS as REGISTRY

from .configs import build_config
from .jobs import EPISODE_METRICS, CachedJob, Job, cache_entry_problem, cache_name, cached_numbers, run_jobs
from .outputs import (
    add_report_arguments,
    check_report_arguments,
    clear_outputs,
    interruptible,
    publish,
    remove_stale_temporaries,
    with_provenance,
)
from .policies import gains_spec, policy_gains
from .seeds import seed_range_use, seeds_block
from .stats import estimate, stat, wilson_ci95

__all__ = [
    "DEFAULT_STUDY",
    "METRICS",
    "PLANES",
    "FrontierStudy",
    "Setting",
    "beyond_frontier",
    "format_markdown",
    "frontier_figures",
    "frontier_points",
    "load_study",
    "main",
    "pareto_front",
    "run_frontier",
]

PROG = "swarm-eval frontier"
DEFAULT_STUDY = Path(__file__).parent / "grids" / "study.yml"
METRICS = EPISODE_METRICS
"""The per-episode numbers of a setting with a mean and interval, by name (the study's ``test.metrics``)."""
PLANES: dict[str, tuple[str, str]] = {
    "deviation_vs_distance": (REGISTRY["distance_travelled_m"].key, REGISTRY["deviation_m"].key),
    "near_misses_vs_distance": (REGISTRY["distance_travelled_m"].key, REGISTRY["near_miss_events"].key),
}
"""Each plane's ``(x, y)`` metrics: both minimised; a point is ``(x mean, y mean)``."""
GRID_FIELDS = ("cruise_speed_mps", "clearance_m")
"""The gains the frontier sweeps, in the order they appear in a setting's spec."""
CHUNK_EPISODES = 25
"""Episodes per job (a cache file each): a setting's seeds run in chunks of at most this many."""


# -- the two functions the study report calls ---------------------------------------------


def _pairs(points: Any, what: str) -> list[tuple[float, float]]:
    pairs = []
    for k, point in enumerate(points):
        try:
            x, y = (float(v) for v in point)
        except (TypeError, ValueError):
            raise ValueError(f"{what}[{k}] = {point!r} is not a pair of numbers") from None
        if math.isnan(x) or math.isnan(y):
            raise ValueError(f"{what}[{k}] = {point!r} holds nan")
        pairs.append((x, y))
    return pairs


def pareto_front(points: Sequence[Sequence[float]]) -> list[int]:
    """The indices of the non-dominated ``(a, b)`` points, both objectives minimised, sorted by
    ``a`` (then ``b``, then index).

    A point is off the front when a *distinct* point (another value, not merely another index)
    weakly dominates it: ``a' <= a`` and ``b' <= b``.  So of two points with the same ``a`` only
    the lower ``b`` stays, and duplicates of a front point are all on the front (each is its own
    value; none is beaten).  ``points`` is any sequence of pairs (a list of tuples, an (n, 2)
    array); ``ValueError`` for a point that is not a pair of numbers or holds nan (inf is a
    number).  An empty sequence gives ``[]``.
    """
    pairs = _pairs(points, "points")
    front = [
        i for i, (a, b) in enumerate(pairs)
        if not any((a2, b2) != (a, b) and a2 <= a and b2 <= b for a2, b2 in pairs)
    ]
    return sorted(front, key=lambda i: (*pairs[i], i))


def beyond_frontier(point: Sequence[float], front_points: Sequence[Sequence[float]]) -> bool:
    """Whether ``point = (a, b)`` lies beyond the frontier ``front_points`` (both minimised): True
    iff no frontier point weakly dominates it (``a' <= a`` and ``b' <= b``), i.e. no controller
    setting is at least as good on both axes.  A point equal to a frontier point is not beyond
    it.  ``front_points`` may as well hold every setting's point: any point that one of them
    dominates, a frontier point dominates too, so the answer is the same.  An empty frontier gives
    True; ``ValueError`` as in :func:`pareto_front`."""
    (a, b), = _pairs([point], "point")
    return not any(a2 <= a and b2 <= b for a2, b2 in _pairs(front_points, "front_points"))


def frontier_points(report: dict[str, Any], plane: str) -> list[tuple[float, float]]:
    """The ``(x mean, y mean)`` of the frontier settings of ``plane`` (a key of :data:`PLANES`)
    in a :func:`run_frontier` report (or its JSON), in frontier order: the second argument of
    :func:`beyond_frontier` for a learned policy's ``(distance_m, deviation_m)`` or
    ``(distance_m, near_misses)`` means on the same scenario and seeds."""
    if plane not in report["planes"]:
        raise ValueError(f"unknown plane {plane!r}; the report has {', '.join(report['planes'])}")
    block = report["planes"][plane]
    settings = report["settings"]
    return [(settings[i]["metrics"][block["x"]]["mean"], settings[i]["metrics"][block["y"]]["mean"]) for i in block["front"]]


# -- the study ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Setting:
    """One controller at one cruise speed and clearance."""

    index: int
    controller: str
    cruise_speed_mps: float
    clearance_m: float
    spec: str
    """The policy spec that runs it: ``NAME[cruise_speed_mps=V,clearance_m=C]``."""
    default: bool
    """Its gains are the controller's own defaults (then it runs ``NAME``'s episodes exactly)."""
    reference: bool
    """It is the study's reference: the reference controller at its default gains."""


@dataclass(frozen=True)
class FrontierStudy:
    """The ``frontier`` section of a study file, with the test seeds."""

    path: str
    scenario: str
    overrides: tuple[tuple[str, Any], ...]
    """``frontier.set``: config overrides (none in the declared study)."""
    controllers: tuple[str, ...]
    cruise_speed_mps: tuple[float, ...]
    clearance_m: tuple[float, ...]
    seeds: range
    """The declared test seeds (``test.seeds``)."""
    reference: str | None

    def settings(self) -> list[Setting]:
        """Every controller x cruise speed x clearance, in that nesting order (index = position)."""
        settings = []
        for controller in self.controllers:
            _, defaults = policy_gains(f"{controller}[]")  # its default gains; ValueError if it has none
            for cruise in self.cruise_speed_mps:
                for clearance in self.clearance_m:
                    spec = gains_spec(controller, cruise_speed_mps=cruise, clearance_m=clearance)
                    default = policy_gains(spec)[1] == defaults
                    settings.append(Setting(len(settings), controller, cruise, clearance, spec, default,
                                            default and controller == self.reference))
        return settings

    def config(self) -> SwarmConfig:
        """The env config every setting runs on."""
        return build_config(self.scenario, self.overrides)


def _numbers(where: str, key: str, values: Any) -> tuple[float, ...]:
    if not isinstance(values, list) or not values:
        raise ValueError(f"{where}: frontier.{key} must be a non-empty list of numbers, got {values!r}")
    out = []
    for value in values:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise ValueError(f"{where}: frontier.{key} holds {value!r}: every entry must be a number > 0")
        out.append(float(value))
    if len(set(out)) != len(out):
        raise ValueError(f"{where}: frontier.{key} lists a value twice: {values!r}")
    return tuple(out)


def read_study_file(path: str | Path) -> Any:
    """The parsed YAML of a study file: the one reader of the file, for this section and the
    study's (:func:`experiments.study.spec.load_study`); ``ValueError`` naming the file when it
    cannot be read or parsed."""
    try:
        return yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the study: {exc}") from exc


def load_study(path: str | Path) -> FrontierStudy:
    """Read and check the ``frontier`` and ``test.seeds`` sections of a study file; ``ValueError``
    naming the key and what is allowed.  Every setting's spec and the config are checked here,
    before anything runs."""
    return frontier_section(read_study_file(path), str(path))


def frontier_section(data: Any, where: str) -> FrontierStudy:
    """The checked ``frontier`` and ``test.seeds`` sections of a study file's parsed YAML
    ``data`` (:func:`load_study`); ``where`` names the file in the errors."""
    if not isinstance(data, dict) or not isinstance(data.get("frontier"), dict):
        raise ValueError(f"{where}: expected a mapping with a 'frontier' section (scenario, controllers, "
                         f"cruise_speed_mps, clearance_m) and 'test: {{seeds: {{first, count}}}}'")
    section = data["frontier"]
    allowed = {"scenario", "controllers", "cruise_speed_mps", "clearance_m", "set"}
    unknown = sorted(set(section) - allowed)
    if unknown:
        raise ValueError(f"{where}: frontier has unknown key(s) {unknown}; allowed: {sorted(allowed)}")
    missing = [key for key in ("scenario", "controllers", "cruise_speed_mps", "clearance_m") if key not in section]
    if missing:
        raise ValueError(f"{where}: frontier is missing key(s) {missing}")
    seeds = seeds_block((data.get("test") or {}).get("seeds") if isinstance(data.get("test"), dict) else None,
                        f"{where}: test.seeds")
    controllers = section["controllers"]
    if not isinstance(controllers, list) or not controllers or not all(isinstance(c, str) for c in controllers):
        raise ValueError(f"{where}: frontier.controllers must be a non-empty list of controller names, got {controllers!r}")
    if len(set(controllers)) != len(controllers):
        raise ValueError(f"{where}: frontier.controllers lists a controller twice: {controllers!r}")
    overrides = section.get("set") or {}
    if not isinstance(overrides, dict):
        raise ValueError(f"{where}: frontier.set must map config fields to values, got {overrides!r}")
    reference = data.get("reference")
    study = FrontierStudy(
        path=where,
        scenario=str(section["scenario"]),
        overrides=tuple(overrides.items()),
        controllers=tuple(controllers),
        cruise_speed_mps=_numbers(where, "cruise_speed_mps", section["cruise_speed_mps"]),
        clearance_m=_numbers(where, "clearance_m", section["clearance_m"]),
        seeds=seeds,
        reference=str(reference) if reference is not None else None,
    )
    try:
        study.config()
    except ValueError as exc:
        raise ValueError(f"{where}: frontier: {exc}") from exc
    try:
        study.settings()  # every controller has the two gains, every value passes its dataclass
    except ValueError as exc:
        raise ValueError(f"{where}: frontier: {exc}") from exc
    return study


# -- running ------------------------------------------------------------------------------


def _chunks(config: SwarmConfig, spec: str, seeds: range, cache_dir: Path | None) -> list[CachedJob]:
    chunks = []
    for first in range(seeds.start, seeds.stop, CHUNK_EPISODES):
        job = Job(config, spec, first, None, min(CHUNK_EPISODES, seeds.stop - first))
        chunks.append(CachedJob(job, None if cache_dir is None else str(cache_dir / cache_name(job))))
    return chunks


def setting_block(setting: Setting, numbers: dict[str, list[float]]) -> dict[str, Any]:
    """A setting's JSON block: what it is, its :data:`METRICS` (mean, 95 % t-interval, n) and its
    converged fraction (Wilson interval)."""
    n, k = len(numbers["converged"]), int(sum(numbers["converged"]))
    return {
        **dataclasses.asdict(setting),
        "metrics": {name: stat(numbers[name]) for name in METRICS},
        "converged": {**estimate(k / n if n else math.nan, *wilson_ci95(k, n)), "interval": "wilson",
                      "n_converged": k, "n_episodes": n},
    }


def planes(settings: Sequence[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Each plane of :data:`PLANES` with its frontier: the :func:`pareto_front` of the settings'
    ``(x mean, y mean)``, as setting indices."""
    out = {}
    for name, (x, y) in PLANES.items():
        points = [(s["metrics"][x]["mean"], s["metrics"][y]["mean"]) for s in settings]
        out[name] = {"x": x, "y": y, "front": [settings[i]["index"] for i in pareto_front(points)]}
    return out


def run_frontier(study: FrontierStudy, episodes: int | None = None, workers: int = 1, progress: bool = True,
                 cache_dir: Path | None = None) -> dict[str, Any]:
    """Run every setting on the first ``episodes`` test seeds (all by default) and return the
    report (see the module docstring)."""
    declared = len(study.seeds)
    count = declared if episodes is None else episodes
    if not 1 <= count <= declared:
        raise ValueError(f"episodes = {episodes!r}: must be in 1..{declared} (the study's test seeds)")
    seeds = range(study.seeds.start, study.seeds.start + count)
    config = study.config()
    settings = study.settings()
    chunks = [_chunks(config, setting.spec, seeds, cache_dir) for setting in settings]
    flat = [chunk for group in chunks for chunk in group]
    from_cache = sum(1 for chunk in flat if chunk.cache is not None  # sound entries only, as the workers read them
                     and cache_entry_problem(chunk.cache, chunk.job.seeds)[0] is not None)
    started = time.perf_counter()
    results = iter(run_jobs(flat, workers, progress=progress, desc="frontier episodes", worker=cached_numbers))
    wall_s = time.perf_counter() - started
    blocks = []
    for setting, group in zip(settings, chunks):
        parts = [next(results) for _ in group]
        numbers = {key: [v for part in parts for v in part[key]] for key in parts[0]}
        blocks.append(setting_block(setting, numbers))
    return {
        "study": {
            "path": study.path,
            "scenario": study.scenario,
            "set": dict(study.overrides),
            "reference": study.reference,
            "controllers": list(study.controllers),
            "cruise_speed_mps": list(study.cruise_speed_mps),
            "clearance_m": list(study.clearance_m),
            "seeds": [study.seeds.start, study.seeds.stop - 1],
        },
        "scenario": study.scenario,
        "horizon_s": config.episode.max_cycles * config.physics.dt_s,
        "seeds": [seeds.start, seeds.stop - 1],
        "seed_range": seed_range_use(seeds.start, seeds.stop - 1),
        "episodes": count,
        "episodes_declared": declared,
        "complete": count == declared,
        "metrics": METRICS,
        "planes": planes(blocks),
        "settings": blocks,
        "wall_s": round(wall_s, 1),
        "workers": workers,
        "chunks": len(flat),
        "chunks_from_cache": from_cache,
    }


# -- reporting ----------------------------------------------------------------------------


_DIGITS = {metric.key: metric.digits for metric in REGISTRY.values()}
_SHORT = {"deviation_vs_distance": "dev", "near_misses_vs_distance": "nm"}


def _cell(block: dict[str, Any], digits: int) -> str:
    mean, (low, high) = block["mean"], block["ci95"]
    if mean is None:
        return "n/a"
    ends = "" if low is None or high is None else f" [{low:.{digits}f}, {high:.{digits}f}]"
    return f"{mean:.{digits}f}{ends}"


def format_markdown(report: dict[str, Any]) -> str:
    """One table of every setting: its metrics (mean [95 % CI]), converged fraction, and the
    planes whose frontier it is on."""
    seeds = report["seeds"]
    lines = [
        "# The potential-field controller's trade-off frontier",
        "",
        f"Generated by `{PROG}` from `{report['study']['path']}`; scenario `{report['scenario']}` "
        f"({report['horizon_s']:g} s), seeds {seeds[0]}-{seeds[1]} ({report['seed_range']}), "
        f"{report['episodes']} of the study's {report['episodes_declared']} episodes per setting"
        f"{'' if report['complete'] else ' (an incomplete run: not the study result)'}; "
        f"{len(report['settings'])} settings in {report['wall_s']:.0f} s with {report['workers']} workers "
        f"({report['chunks_from_cache']} of {report['chunks']} chunks read from the cache).",
        "",
        "Each figure is the mean over episodes with its 95 % Student-t interval; converged is the settled "
        "fraction with its Wilson interval.  `front` names the planes on whose frontier the setting lies "
        "(dev: deviation vs distance, nm: near-misses vs distance; both axes minimised, on the means).  "
        "`default` marks a controller's own default gains.",
    ]
    for name, block in report["planes"].items():
        lines.append(f"- frontier, {name.replace('_', ' ')}: " + ", ".join(f"#{i}" for i in block["front"]))
    header = "| # | controller | cruise (m/s) | clearance (m) | " + " | ".join(report["metrics"]) + " | converged | front |"
    lines += ["", header, "|---|---|---|---|" + "---|" * len(report["metrics"]) + "---|---|"]
    members = {name: set(block["front"]) for name, block in report["planes"].items()}
    for s in report["settings"]:
        front = ", ".join(_SHORT.get(name, name) for name in report["planes"] if s["index"] in members[name])
        label = s["controller"] + (" (default)" if s["default"] else "")
        values = " | ".join(_cell(s["metrics"][m], _DIGITS.get(m, 3)) for m in report["metrics"])
        conv = s["converged"]
        low, high = conv["ci95"]
        converged = f"{conv['n_converged']}/{conv['n_episodes']} [{low:.2f}, {high:.2f}]"
        lines.append(f"| {s['index']} | {label} | {s['cruise_speed_mps']:g} | {s['clearance_m']:g} | {values} | "
                     f"{converged} | {front} |")
    return "\n".join(lines) + "\n"


_MARKERS = ("o", "s", "^", "D", "v", "P")
_LABELS = {metric.key: metric.label for metric in REGISTRY.values()}
"""Axis titles by per-episode key: the registry's table labels."""


def _error_bars(block: dict[str, Any]) -> list[list[float]]:
    """``[[below], [above]]`` of a ``{"mean", "ci95"}`` block for matplotlib (no bar for a missing end)."""
    mean, (low, high) = block["mean"], block["ci95"]
    return [[mean - (low if low is not None else mean)], [(high if high is not None else mean) - mean]]


def frontier_figures(report: dict[str, Any], directory: str | Path,
                     others: dict[str, dict[str, dict[str, Any]]] | None = None, prefix: str = "") -> list[Path]:
    """One PNG per plane (``PREFIX + PLANE.png``): every setting at its means with its 95 %
    interval bars on both axes, a marker per controller, a colour per clearance, its index beside
    it; the frontier as a step line; the default gains ringed.  ``others`` (label -> metric ->
    ``{"mean", "ci95"}``, e.g. learned policies' IQM over training seeds) are drawn on top as
    stars with their bars.  Written as one set (atomically)."""
    from matplotlib.figure import Figure

    out_dir = Path(directory)
    settings = report["settings"]
    controllers = list(dict.fromkeys(s["controller"] for s in settings))
    clearances = sorted({s["clearance_m"] for s in settings})
    written = []
    with AtomicGroup() as group:
        for name, plane in report["planes"].items():
            x, y = plane["x"], plane["y"]
            fig = Figure(figsize=(7.5, 5.5), layout="constrained")
            ax = fig.subplots()
            for s in settings:
                mx, my = s["metrics"][x], s["metrics"][y]
                if mx["mean"] is None or my["mean"] is None:
                    continue
                colour = f"C{clearances.index(s['clearance_m']) % 10}"
                marker = _MARKERS[controllers.index(s["controller"]) % len(_MARKERS)]
                ax.errorbar([mx["mean"]], [my["mean"]], xerr=_error_bars(mx), yerr=_error_bars(my), fmt=marker, color=colour,
                            ecolor=colour, elinewidth=0.8, capsize=2, markersize=6, alpha=0.9)
                ax.annotate(str(s["index"]), (mx["mean"], my["mean"]), textcoords="offset points", xytext=(4, 4),
                            fontsize=7)
                if s["default"]:
                    ax.scatter([mx["mean"]], [my["mean"]], s=260, facecolors="none", edgecolors="red", linewidths=1.8,
                               zorder=5)
            front = [settings[i] for i in plane["front"]]
            ax.step([s["metrics"][x]["mean"] for s in front], [s["metrics"][y]["mean"] for s in front], where="post",
                    color="black", linewidth=1.2, zorder=4)
            handles = [ax.plot([], [], _MARKERS[k % len(_MARKERS)], color="grey", label=c)[0]
                       for k, c in enumerate(controllers)]
            handles += [ax.plot([], [], "s", color=f"C{k % 10}", label=f"clearance {c:g} m")[0]
                        for k, c in enumerate(clearances)]
            handles.append(ax.plot([], [], "-", color="black", label="frontier (means)")[0])
            handles.append(ax.scatter([], [], s=160, facecolors="none", edgecolors="red", linewidths=1.8,
                                      label="default gains"))
            for k, (label, metrics) in enumerate((others or {}).items()):
                if metrics.get(x) is None or metrics.get(y) is None:
                    continue
                colour = f"C{(len(clearances) + k) % 10}"
                handles.append(ax.errorbar([metrics[x]["mean"]], [metrics[y]["mean"]], xerr=_error_bars(metrics[x]),
                                           yerr=_error_bars(metrics[y]), fmt="*", markersize=14, color=colour,
                                           ecolor=colour, capsize=3, zorder=6, label=label))
            ax.legend(handles=handles, fontsize=8, loc="best")
            ax.set_xlabel(_LABELS.get(x, x))
            ax.set_ylabel(_LABELS.get(y, y))
            ax.grid(alpha=0.3)
            seeds = report["seeds"]
            ax.set_title(f"{report['scenario']}: {y} vs {x}, seeds {seeds[0]}-{seeds[1]} "
                         f"({report['episodes']} episodes per setting; bars: 95 % CI)", fontsize=9)
            path = out_dir / f"{prefix}{name}.png"
            fig.savefig(group.stage(path), format="png", dpi=100)
            written.append(path)
    return written


# -- CLI ----------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("--study", type=Path, default=DEFAULT_STUDY,
                        help="the study YAML whose frontier and test.seeds sections are run (default: the declared one, "
                        "experiments/grids/study.yml)")
    parser.add_argument("--episodes", type=int, default=None, metavar="K",
                        help="run only the first K of the study's test seeds per setting (smoke runs; default: all of "
                        "them, 100 in the declared study; the JSON's episodes and complete say how many ran)")
    add_report_arguments(parser, figures="the two figures", cache="each chunk's numbers")
    return parser


@interruptible(PROG)
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``swarm-eval frontier``; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        check_report_arguments(args)
        study = load_study(args.study)
        if args.episodes is not None and not 1 <= args.episodes <= len(study.seeds):
            raise ValueError(f"--episodes {args.episodes}: must be in 1..{len(study.seeds)} (the study's test seeds)")
    except ValueError as exc:
        parser.error(str(exc))
    clear_outputs(args.json, args.markdown)
    remove_stale_temporaries(args.figures, args.cache)  # what a SIGKILLed run left mid-write
    count = len(study.seeds) if args.episodes is None else args.episodes
    first = study.seeds.start
    print(f"{PROG}: {len(study.settings())} settings x {count} seeds {first}-{first + count - 1} "
          f"({seed_range_use(first, first + count - 1)}) on {study.scenario}", file=sys.stderr, flush=True)
    report = with_provenance(lambda: run_frontier(study, args.episodes, args.workers, progress=not args.no_progress,
                                                  cache_dir=args.cache))
    report["command"] = " ".join([PROG, shlex.join(argv)]).strip()
    publish(format_markdown(report), report, args.json, args.markdown,
            (lambda: frontier_figures(report, args.figures)) if args.figures else None)
    return 0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``frontier`` to ``swarm-eval``'s commands (:func:`experiments.commands.add_command`)."""
    from .commands import add_command

    add_command(subparsers, "frontier", main, "the potential-field controller's trade-off frontier over its gains")


if __name__ == "__main__":
    sys.exit(main())
