"""A grid of CBF filter settings against the unfiltered policies, by swarm-eval (issue 31).

Each setting is a filter preset plus ``--set`` overrides of the safety section; every setting
and the unfiltered policies run on the same seeds, each in its own ``swarm-eval --json`` file
under ``--out`` (a file that exists is not run again: the grid resumes where it stopped).  Then
one table: per policy the contacts per episode, the mean final deviation and the Kaplan-Meier
median convergence time, each with its ratio to the unfiltered policy, and the selection rule
committed in docs/safety.md ("The settle2 preset"): among the settings with, for every policy, at
most the base preset's contacts, the smallest largest ratio (deviation or KM median, any
policy); if none, the same among those with at most the base preset's total contacts::

    PYTHONPATH=$PWD nice -n 10 python tools/safety_settle_grid.py --out docs/results/safety_settle2_tuning --episodes 50 --seed 1000
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import subprocess
import sys
from pathlib import Path

POLICIES = ("potential-field", "potential-field@tuned", "ppo:runs/shipped")
"""The goal table's policies (docs/safety.md, "Against the filter's goals")."""

BASE = "settle"
"""The preset every setting starts from (and is compared with)."""

GRID = {"cbf_gamma_per_s": (2.0, 4.0, 8.0), "cbf_speed_weight": (1.0, 4.0, 16.0), "cbf_slot_relax_m": (0.0, 0.15)}
"""The declared grid (docs/safety.md, "The settle2 preset"): every combination on top of ``BASE``."""


def settings() -> dict[str, dict[str, float]]:
    """Name -> overrides of every grid point (the point with the base's own values is the base)."""
    out = {}
    for values in itertools.product(*GRID.values()):
        overrides = dict(zip(GRID, values))
        out["G={cbf_gamma_per_s:g} W={cbf_speed_weight:g} S={cbf_slot_relax_m:g}".format(**overrides)] = overrides
    return out


def _file_name(name: str) -> str:
    return name.replace("=", "").replace(" ", "_").replace(".", "p") + ".json"


def run(path: Path, policies: list[str], episodes: int, seed: int, overrides: dict[str, float]) -> None:
    """One swarm-eval call into ``path`` (atomically: written to a temporary name, then renamed)."""
    if path.exists():
        return
    partial = path.with_suffix(".partial.json")
    command = [sys.executable, "-m", "experiments.evaluate", "--scenario", "four_nodes_10", "--episodes", str(episodes),
               "--seed", str(seed), "--json", str(partial)]
    for policy in policies:
        command += ["--policy", policy]
    for field, value in overrides.items():
        command += ["--set", f"{field}={value:g}" if isinstance(value, float) else f"{field}={value}"]
    print(" ".join(command), file=sys.stderr, flush=True)
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    partial.replace(path)


def _numbers(result: dict) -> tuple[float, float, float]:
    median = result["convergence_time_s"].get("km_median")
    return (result["collisions"]["mean"], result["deviation_m"]["mean"],
            math.inf if median is None or median != median else float(median))


def table(out: Path, names: list[str]) -> tuple[str, str | None]:
    """The Markdown table of the grid in ``out`` and the name the selection rule picks."""
    plain = json.loads((out / "unfiltered.json").read_text())["policies"]
    base = {p: _numbers(plain[p]) for p in POLICIES}
    rows, scores = [], {}
    short = {"potential-field": "PF", "potential-field@tuned": "PF@tuned", "ppo:runs/shipped": "model"}
    header = "| setting | " + " | ".join(f"{short.get(p, p)} contacts | {short.get(p, p)} deviation (m) | {short.get(p, p)} KM median (s)"
                                       for p in POLICIES) + " | largest ratio |"
    rows.append(header)
    rows.append("|---" * (2 + 3 * len(POLICIES)) + "|")
    rows.append("| (unfiltered) | " + " | ".join(f"{c:.2f} | {d:.4f} | {t:.1f}" for c, d, t in base.values()) + " | |")
    results = {}
    for name in names:
        path = out / _file_name(name)
        if not path.exists():
            continue
        policies = json.loads(path.read_text())["policies"]
        results[name] = {p: _numbers(policies[f"{p}+cbf"]) for p in POLICIES}
    for name, numbers in results.items():
        ratios = [numbers[p][1] / base[p][1] for p in POLICIES] + [numbers[p][2] / base[p][2] for p in POLICIES]
        scores[name] = max(ratios)
        cells = " | ".join(f"{c:.2f} | {d:.4f} ({d / base[p][1]:.2f}) | {t:.1f} ({t / base[p][2]:.2f})"
                           for p, (c, d, t) in numbers.items())
        rows.append(f"| {name} | {cells} | {scores[name]:.3f} |")
    reference = next((n for n, o in settings().items() if o == {"cbf_gamma_per_s": 2.0, "cbf_speed_weight": 1.0, "cbf_slot_relax_m": 0.0}), None)
    chosen = None
    if reference in results:
        ref = results[reference]
        # the base is the reference, not a candidate (else it always passes its own contact test)
        others = {n: v for n, v in results.items() if n != reference}
        strict = [n for n, v in others.items() if all(v[p][0] <= ref[p][0] for p in POLICIES)]
        total = [n for n, v in others.items() if sum(v[p][0] for p in POLICIES) <= sum(ref[p][0] for p in POLICIES)]
        pool = strict or total
        chosen = min(pool, key=lambda n: scores[n]) if pool else None
    return "\n".join(rows), chosen


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--only", action="append", default=[], help="run only these setting names (and the unfiltered policies)")
    parser.add_argument("--table", action="store_true", help="print the table of what exists and stop")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    grid = settings()
    names = args.only or list(grid)
    if not args.table:
        run(args.out / "unfiltered.json", list(POLICIES), args.episodes, args.seed, {})
        for name in names:
            # the preset by config (not the suffix), so that the overrides validate against it
            run(args.out / _file_name(name), [f"{p}+cbf" for p in POLICIES], args.episodes, args.seed, {"cbf_preset": BASE, **grid[name]})
    text, chosen = table(args.out, list(grid))
    print(text)
    print(f"chosen by the rule: {chosen}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
