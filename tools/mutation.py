"""Mutation testing in bounded time: mutmut on one group of modules at a time, then the kill rate.

Usage (from the repository root, in the dev venv)::

    python tools/mutation.py rewards activation          # run these groups, then report
    python tools/mutation.py --report                     # report what the last runs found
    python tools/mutation.py --list                       # the groups and their mutant patterns

mutmut (configured in ``pyproject.toml``, ``[tool.mutmut]``) copies the sources to
``mutants/``, records once which selected tests reach which function, and then runs, for each
mutant, only those tests (``-x``), two mutants at a time (``--max-children``).  Results are
kept in ``mutants/`` between runs, so a group that was run stays in the report and is re-run
only where its code or tests changed.  With ``--time-limit`` no new batch of mutants
(``--batch``, default 80, of those not checked yet, in a fixed pseudo-random order so that a
bounded run samples every function alike) starts after that many seconds; the mutants not
reached stay "not checked" for the next run.

The kill rate of a group is ``killed / (mutants - equivalent)``; equivalent survivors are
listed in ``tools/mutation_equivalent.txt`` (``mutant name  reason``), one line each.  Mutant
numbers change when a function's code changes: re-check the list after editing a module.
"""

from __future__ import annotations

import argparse
import fnmatch
import hashlib
import subprocess
import time
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EQUIVALENT_FILE = ROOT / "tools" / "mutation_equivalent.txt"

_VECTOR = "swarm_env.vector.xǁSwarmVectorEnvǁ"
GROUPS: dict[str, tuple[str, ...]] = {
    "rewards": ("swarm_env.rewards.*",),
    "activation": ("swarm_env.activation.*",),
    "env-stages": tuple(
        f"{_VECTOR}{stage}__mutmut_*"
        for stage in ("step", "_actuate", "_simulate", "_measure", "_episode_end", "_reward", "_info",
                      "_start_ledger", "_timed")
    ) + ("swarm_env.actuation.x_commands_from_actions__mutmut_*",),
    "controllers": (
        "baselines.potential_field.xǁPotentialFieldControllerǁ*",
        "baselines.behavior_based.xǁBehaviorBasedControllerǁ*",
        "baselines.leader_follower.xǁLeaderFollowerControllerǁ*",
        "baselines.perception.x_repulsion__mutmut_*",
        "baselines.perception.xǁMotionMappingǁactions__mutmut_*",
    ),
    "lowlevel-control-law": ("swarm_env.lowlevel.xǁTrackingControllerǁ__call____mutmut_*",),
    "near-miss": ("swarm_env.metrics.xǁNearMissTrackerǁ*",),
    "sb3-adapter": ("training.sb3_adapter.xǁ_CopyGroupǁ*", "training.residual.*"),
}
"""Mutant-name patterns (fnmatch) of each group."""

KILLED = {"killed", "caught by type check", "timeout", "segfault"}


def run_group(name: str, max_children: int, time_limit_s: float | None, batch: int) -> None:
    """Run the group's mutants not checked yet, ``batch`` per mutmut run;
    no new batch starts after ``time_limit_s`` (a batch always finishes: mutmut writes its
    results when a run ends, and a killed run can leave them truncated)."""
    start = time.monotonic()
    runs = 0
    tried: set[str] = set()
    while time_limit_s is None or time.monotonic() - start <= time_limit_s:
        known = {k: v for k, v in statuses().items() if any(fnmatch.fnmatch(k, p) for p in GROUPS[name])}
        # mutmut keeps the results of checked mutants whose code and tests did not change; a
        # pattern without any results yet (never run, or its module changed) is run as a whole
        # a fixed pseudo-random order, so that a time-bounded run samples every function alike
        todo = sorted((k for k, v in known.items() if v == "not checked"), key=_shuffled)[:batch]
        unseen = [p for p in GROUPS[name] if p not in tried and not any(fnmatch.fnmatch(k, p) for k in known)]
        tried.update(unseen)
        names = todo + unseen
        if not names:
            break
        runs += 1
        print(f"== {name}: run {runs} ({len(todo)} mutants not checked yet, {len(unseen)} patterns without results)",
              flush=True)
        command = [sys.executable, "-m", "mutmut", "run", "--max-children", str(max_children), *names]
        subprocess.run(command, cwd=ROOT, stdout=subprocess.DEVNULL, check=False)
    else:
        print(f"   time limit reached after {runs} runs", flush=True)


def _shuffled(name: str) -> str:
    return hashlib.sha1(name.encode()).hexdigest()


def statuses() -> dict[str, str]:
    """Every mutant's status from mutmut's results (``name: status`` lines)."""
    out = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    result = {}
    for line in out.splitlines():
        key, sep, status = line.strip().rpartition(": ")
        if sep:
            result[key] = status
    return result


def equivalents() -> dict[str, str]:
    table = {}
    if EQUIVALENT_FILE.exists():
        for line in EQUIVALENT_FILE.read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.startswith("#"):
                name, _, reason = line.strip().partition(" ")
                table[name] = reason.strip()
    return table


def report(groups: list[str]) -> int:
    found, equivalent = statuses(), equivalents()
    print("| group | mutants | killed | equivalent | survived (not equivalent) | not checked | kill rate |")
    print("|---|---|---|---|---|---|---|")
    for name in groups:
        members = {k: v for k, v in found.items() if any(fnmatch.fnmatch(k, p) for p in GROUPS[name])}
        counts = Counter("killed" if v in KILLED else v for v in members.values())
        same = [k for k, v in members.items() if k in equivalent and v not in KILLED and v != "not checked"]
        alive = [k for k, v in members.items() if v not in KILLED and k not in equivalent and v != "not checked"]
        unchecked = counts.get("not checked", 0)
        checked = len(members) - len(same) - unchecked
        rate = f"{100.0 * counts['killed'] / checked:.1f} %" if checked else "-"
        print(f"| {name} | {len(members)} | {counts['killed']} | {len(same)} | {len(alive)} | {unchecked} | {rate} |")
        for key in sorted(alive):
            print(f"    survived: {key} ({members[key]})", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("groups", nargs="*", help=f"groups to run: {', '.join(GROUPS)}")
    parser.add_argument("--report", action="store_true", help="only report the results of earlier runs")
    parser.add_argument("--list", action="store_true", help="list the groups and their patterns")
    parser.add_argument("--max-children", type=int, default=2, help="mutants run in parallel (default 2: the cores)")
    parser.add_argument("--time-limit", type=float, default=None,
                        help="start no new batch of a group after this many s (a batch runs to its end)")
    parser.add_argument("--batch", type=int, default=80, help="mutants per mutmut run (default 80)")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.groups) - set(GROUPS))
    if unknown:
        parser.error(f"unknown groups {unknown}; known: {', '.join(GROUPS)}")
    if args.list:
        for name, patterns in GROUPS.items():
            print(name, *patterns, sep="\n    ")
        return 0
    if not args.report:
        for name in args.groups:
            run_group(name, args.max_children, args.time_limit, args.batch)
    return report(args.groups or list(GROUPS))


if __name__ == "__main__":
    raise SystemExit(main())
