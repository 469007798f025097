"""``swarm-eval study report``'s text and figures, from the report's JSON alone (so the markdown
and figures can be made again from a committed ``study.json``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from swarm_env.files import AtomicGroup

from ..frontier import frontier_figures
from .spec import METRICS

__all__ = ["by_type_markdown", "figures", "format_markdown"]


def _interval_text(block: dict[str, Any] | None, digits: int, signed: bool = False) -> str:
    """``mean [low, high]`` of a :func:`experiments.stats.stat`-shaped block (``n/a`` for None)."""
    if block is None or block.get("mean") is None:
        return "n/a"
    low, high = block["ci95"]
    sign = "+" if signed else ""
    ends = "n/a" if low is None or high is None else f"{low:{sign}.{digits}f}, {high:{sign}.{digits}f}"
    return f"{block['mean']:{sign}.{digits}f} [{ends}]"


def _digits(key: str) -> int:
    """Decimals of a by-type row: deviations in m to the mm, energy to 0.1 J, the rest 2."""
    return 3 if key.startswith("deviation") else 1 if key.startswith("energy") else 2


def _ratio_suffix(method: dict[str, Any], key: str) -> str:
    """`` (x0.85)``: the method's IQM ratio to the reference (nothing where it is undefined)."""
    block = method.get("iqm_ratio", {}).get(key)
    return "" if block is None else f" (x{block['mean']:.2f})"


def by_type_markdown(block: dict[str, Any], reference: str) -> list[str]:
    """The lines of a test scenario's table by robot type (:func:`.report.by_type_block`): a row
    per metric; the reference's mean over episodes, each method's IQM over runs, each later
    method minus the first (IQM, unpaired bootstrap over runs; ``*`` the interval excludes 0); a
    method's IQM ratio to the reference after its IQM, ``(xR)``, where the reference's mean is not 0."""
    methods = list(block["methods"])
    later = list(block["difference"])
    head = ["metric", f"{reference} (mean over episodes)", *(f"{m} (IQM over runs)" for m in methods),
            *(f"{m} - {block['difference_to']}" for m in later)]
    lines = ["By robot type: settled fraction and deviation of the team, then settled fraction and deviation (m) of each type, contacts "
             "of each type pair and energy (J) of each type; 95 % intervals (the reference: t over episodes; the "
             "methods: bootstrap over runs); (xR): the IQM ratio to the reference.", "", "| " + " | ".join(head) + " |", "|---" * len(head) + "|"]
    for key in block["metrics"]:
        digits = _digits(key)
        cells = [_interval_text(block["reference"][key], digits),
                 *(_interval_text(block["methods"][m]["iqm"][key], digits) + _ratio_suffix(block["methods"][m], key)
                   for m in methods)]
        for m in later:
            d = block["difference"][m][key]
            cells.append(_interval_text(d, digits, signed=True) + ("*" if d is not None and d["significant"] else ""))
        lines.append(f"| {key} | " + " | ".join(cells) + " |")
    return [*lines, ""]


def _ratio_text(block: dict[str, Any] | None) -> str:
    if block is None:
        return "n/a"
    low, high = block["ci95"]
    return f"{block['mean']:.2f} [{low:.2f}, {high:.2f}]"


def format_markdown(rep: dict[str, Any]) -> str:
    """Tables of the report, per track: the choice on the selection seeds, the test set per
    scenario, the training cost."""
    study, goal = rep["study"], rep["study"]["goal"]
    lines = [
        f"# Study: learned policies against `{study['reference']}`",
        "",
        f"{study['training']['robot_steps']:,} robot-steps per run, training seeds {study['training']['seeds']}. "
        f"Selection seeds {study['selection_seeds'][0]}-{study['selection_seeds'][1]} ({rep['seed_range']['selection']}); "
        f"test seeds {study['test_seeds'][0]}-{study['test_seeds'][1]} ({rep['seed_range']['test']}).",
        "Ratios are run mean / reference mean on the same seeds; per method the IQM over training seeds with its "
        "bootstrap 95 % interval over runs (rliable's method). Goals (at most): "
        + ", ".join(f"{m} {v:g}x" for m, v in goal.items()) + ".",
        "",
    ]
    for track_name, track in rep["tracks"].items():
        overrides = ", ".join(f"{k}={v}" for k, v in track["train"]["set"].items())
        lines += [f"## Track `{track_name}`: trained on {track['train']['scenario']}" + (f" ({overrides})" if overrides else ""),
                  "", "### Choice, on the selection seeds", "",
                  "| method | " + " | ".join(METRICS) + " | goals met |", "|---|" + "---|" * (len(METRICS) + 1)]
        for name, block in track["selection"]["methods"].items():
            lines.append(f"| {name} | " + " | ".join(_ratio_text(block["iqm_ratio"][m]) for m in METRICS)
                         + f" | {len(block['goals_met'])} of {len(goal)} |")
        lines += ["", f"Best method: **{track['best_method']}**; its best run: `{track['best_run']}`.", ""]
        for scenario, block in track["test"].items():
            lines += [f"### Test: {scenario}", "",
                      "| method | " + " | ".join(METRICS) + " | goals met | worse than the reference | beyond frontier |",
                      "|---|" + "---|" * (len(METRICS) + 3)]
            for name, mb in block["methods"].items():
                beyond = ", ".join(f"{k}: {'yes' if v else 'no'}" for k, v in mb.get("beyond_frontier", {}).items()) or "n/a"
                lines.append(f"| {name} | " + " | ".join(_ratio_text(mb["iqm_ratio"][m]) for m in METRICS)
                             + f" | {len(mb['goals_met'])} of {len(goal)} | {', '.join(mb['worse']) or 'none'} | {beyond} |")
            lines += ["", "Per run, paired difference (run - reference) with its 95 % interval (* excludes 0):", "",
                      "| method | seed | " + " | ".join(METRICS) + " |", "|---|---|" + "---|" * len(METRICS)]
            for name, mb in block["methods"].items():
                for seed, run in mb["runs"].items():
                    cells = []
                    for m in METRICS:
                        d = run["difference"][m]
                        low, high = d["ci95"]
                        cells.append(f"{d['mean']:+.3g} [{low:+.3g}, {high:+.3g}]" + ("*" if d.get("significant") else ""))
                    lines.append(f"| {name} | {seed} | " + " | ".join(cells) + " |")
            lines.append("")
            if "by_type" in block:
                lines += by_type_markdown(block["by_type"], rep["study"]["reference"])
        lines += ["### Training cost", "", "| method | runs | wall time per run (s) | env-steps/s |", "|---|---|---|---|"]
        for name, t in track["timing"].items():
            wall = "n/a" if t["wall_s"] is None else f"{t['wall_s']:.0f}"
            rate = "n/a" if t["env_steps_per_s"] is None else f"{t['env_steps_per_s']:.0f}"
            lines.append(f"| {name} | {t['runs']} | {wall} | {rate} |")
        lines.append("")
    lines.append(f"Shipped run (the first track's best): `{rep['shipped_run']}`.")
    return "\n".join(lines) + "\n"


def figures(rep: dict[str, Any], directory: str | Path, frontier: dict[str, Any] | None = None) -> list[Path]:
    """Learning curves per track: one panel per metric, per method the mean and 95 % band across
    training seeds of the selection-seed evaluations, the reference's mean on the same seeds dashed;
    with a frontier report, every test scenario placed against it gets the frontier's planes with
    each method's IQM point (``frontier_TRACK_SCENARIO_PLANE.png``)."""
    from matplotlib.figure import Figure

    written = []
    with AtomicGroup() as group:
        for track_name, track in rep["tracks"].items():
            fig = Figure(figsize=(3.6 * len(METRICS), 3.2), layout="constrained")
            axes = fig.subplots(1, len(METRICS))
            for name, curve in track["curves"].items():
                steps = np.asarray(curve["robot_steps"], dtype=float)
                for ax, m in zip(axes, METRICS):
                    line = ax.plot(steps, curve[m]["mean"], label=name)[0]
                    ax.fill_between(steps, curve[m]["low"], curve[m]["high"], color=line.get_color(), alpha=0.2)
            reference = track["selection"]["reference_means"]
            for ax, m in zip(axes, METRICS):
                ax.axhline(reference[m], color="k", linestyle="--", linewidth=1, label=rep["study"]["reference"])
                ax.set_xlabel("robot-steps")
                ax.set_title(m, fontsize=9)
            axes[0].legend(fontsize=7)
            fig.suptitle(f"track {track_name}, selection seeds: mean and 95 % band across training seeds", fontsize=10)
            path = Path(directory) / f"learning_curves_{track_name}.png"
            fig.savefig(group.stage(path), format="png", dpi=100)
            written.append(path)
    for track_name, track in rep["tracks"].items():
        for scenario, block in track["test"].items():
            placed = {name: mb["iqm_means"] for name, mb in block["methods"].items() if "beyond_frontier" in mb}
            if frontier is not None and placed:
                written += frontier_figures(frontier, directory, {f"{n} (IQM)": m for n, m in placed.items()},
                                            prefix=f"frontier_{track_name}_{scenario}_")
    return written
