"""The paper's controller on the heterogeneous presets beside their homogeneous versions:
settled fraction (of the team, then of each type), deviation, contacts (by type pair) and energy
(by type), on the test seeds 10500-10599 (issue 35 item 6).

Usage::

    PYTHONPATH=. nice -n 10 python tools/hetero_controller.py --episodes 100 --workers 2 \\
        --json docs/results/hetero_controller.json --markdown docs/results/hetero_controller.md

Pairs (heterogeneous preset, its homogeneous version): ``hetero_10`` / ``four_nodes_10`` and
``hetero_dense_20`` / ``dense_20``; the homogeneous one also with the heterogeneous presets'
Hungarian assignment (``@assignment=hungarian``).  Each is run with ``swarm-eval``'s machinery
(:func:`experiments.evaluate.evaluate` and :func:`~experiments.evaluate.aggregate`), the same
seeds for every scenario.  Each scenario's aggregate is kept in ``--cache`` as soon as it is
done (atomically), so an interrupted run resumes with the scenarios left; a cached scenario of
other episodes, seeds or policy is run again.  No gains are tuned here: the controller runs at
its defaults, which were chosen on the tuning seeds 1000-1999.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from experiments.configs import parse_assignments
from experiments.evaluate import PolicyEntry, aggregate, evaluate
from experiments.outputs import provenance, to_json_text, write_output
from experiments.seeds import seed_range_use

PAIRS: tuple[tuple[str, str], ...] = (("hetero_10", "four_nodes_10"), ("hetero_dense_20", "dense_20"))
"""(heterogeneous preset, its homogeneous version)."""
HUNGARIAN = "@assignment=hungarian"
"""Suffix of a homogeneous preset run with the heterogeneous presets' assignment (Hungarian at
reset; the homogeneous presets use index assignment), so that the assignment is not what differs."""
COLUMNS: tuple[tuple[str, ...], ...] = tuple((homo, homo + HUNGARIAN, hetero) for hetero, homo in PAIRS)
"""Each pair's columns: the homogeneous preset as it is, with Hungarian assignment, the heterogeneous one."""
FIRST_TEST_SEED = 10500
"""The first seed of the issue's test set 10500-10599."""
HEADLINE = ("success_rate", "deviation_m", "deviation_opt_m", "collisions", "near_miss_events", "energy_j")
"""The aggregate's metrics in the table, before the ones by type."""


def run_scenario(column: str, policy: str, episodes: int, seed: int, workers: int, cache: Path) -> dict[str, Any]:
    """The aggregate of ``policy`` on ``column`` (a preset, ``@FIELD=VALUE`` overrides after it;
    from ``cache`` when it holds this run)."""
    scenario, _, overrides = column.partition("@")
    path = cache / f"{column.replace('@', '__').replace('=', '-')}.json"
    key = {"scenario": column, "policy": policy, "episodes": episodes, "seed": seed}
    if path.exists():
        stored = json.loads(path.read_text())
        if stored.get("run") == key:
            return stored["aggregate"]
    results = evaluate([PolicyEntry(label=policy, policy=policy)], scenario, episodes=episodes, seed=seed, workers=workers,
                       overrides=parse_assignments(overrides))
    block = aggregate(results[policy])
    write_output(path, to_json_text({"run": key, "aggregate": block}))
    return block


def _cell(block: dict[str, Any], name: str) -> str:
    """``mean [low, high]`` of one aggregate entry (the settled fraction as k/n too)."""
    entry = block[name]
    mean, (low, high) = entry["mean"], entry["ci95"]
    if name == "success_rate" or name.startswith("success_rate_type_"):
        return f"{entry['n_converged']}/{entry['n_episodes']} = {mean:.2f} [{low:.2f}, {high:.2f}]"
    digits = 3 if name.startswith("deviation") else 1 if name.startswith("energy") else 2
    return f"{mean:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def markdown(results: dict[str, dict[str, Any]], episodes: int, seed: int, policy: str, command: str) -> str:
    """One table per pair: a row per metric (by type after the team's), a column per scenario."""
    use = seed_range_use(seed, seed + episodes - 1)
    lines = [f"# {policy} on heterogeneous swarms beside their homogeneous versions", "",
             f"Seeds {seed}-{seed + episodes - 1} ({use}; {episodes} episodes per scenario, the same seeds in every "
             "column), default gains (no tuning here), mean [95 % CI]; settled fraction with the Wilson interval. "
             f"`{HUNGARIAN}`: the homogeneous preset with the heterogeneous ones' Hungarian assignment at reset.", "",
             f"Command: `{command}`", ""]
    for columns in COLUMNS:
        hetero = columns[-1]
        lines += [f"## {hetero} beside {columns[0]}", "", "| metric | " + " | ".join(columns) + " |",
                  "|---|" + "---|" * len(columns)]
        names = [*HEADLINE, *(name for name in results[hetero]
                              if name.startswith(("collisions_type_", "energy_j_type_", "success_rate_type_")))]
        for name in names:
            cells = [_cell(results[column], name) if name in results[column] else "-" for column in columns]
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=100, help="episodes per scenario (default 100)")
    parser.add_argument("--seed", type=int, default=FIRST_TEST_SEED, help="first seed (default 10500)")
    parser.add_argument("--policy", default="potential-field", help="controller (default potential-field)")
    parser.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--cache", type=Path, default=Path("runs/hetero_controller"), help="per-scenario checkpoints")
    parser.add_argument("--json", type=Path, default=Path("docs/results/hetero_controller.json"))
    parser.add_argument("--markdown", type=Path, default=Path("docs/results/hetero_controller.md"))
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes = {args.episodes} must be >= 1")
    command = (f"PYTHONPATH=. python tools/hetero_controller.py --episodes {args.episodes} --seed {args.seed} "
               f"--policy {args.policy} --json {args.json} --markdown {args.markdown}")
    results = {column: run_scenario(column, args.policy, args.episodes, args.seed, args.workers, args.cache)
               for columns in COLUMNS for column in columns}
    out = {"command": command, "policy": args.policy, "seeds": [args.seed, args.seed + args.episodes - 1],
           "episodes": args.episodes, "columns": [list(columns) for columns in COLUMNS], "scenarios": results,
           "provenance": provenance()}
    write_output(args.json, to_json_text(out))
    write_output(args.markdown, markdown(results, args.episodes, args.seed, args.policy, command))
    print(markdown(results, args.episodes, args.seed, args.policy, command))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
