"""Run the fingerprint tool's four CLI commands on the old tree and the new one; compare the JSON.

    python tools/compare_cli.py --old OLD_TREE --new NEW_TREE [--out OUT_DIR]

Old code: ``PYTHONPATH=OLD python -c 'from experiments.evaluate import main ...'`` (cwd OLD; for
trees older than the experiments package, ``training.evaluate``).  New code: the venv's console
scripts (cwd NEW).  A tree to compare with: ``git worktree add /tmp/old COMMIT``.  Prints every differing leaf with its relative
difference, whether it is a CI bound, keys present on one side only, and CSV byte equality.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

BIN = Path(sys.executable).parent
DROP = ("provenance", "wall_s", "cpu_s", "cpu_s_by_group", "command", "sources_changed_during_run", "workers")


def commands(out: Path) -> dict[str, tuple[str, list[str]]]:
    return {
        "eval": ("eval", ["--policy", "potential-field", "--policy", "potential-field@activation=simultaneous",
                          "--policy", "behavior-based", "--policy", "ppo:runs/shipped_v3/best_model.zip", "--scenario",
                          "four_nodes_10", "--episodes", "3", "--seed", "0", "--workers", "2", "--json",
                          str(out / "eval.json"), "--csv", str(out / "eval.csv"), "--no-progress"]),
        "dense": ("eval", ["--policy", "ppo:runs/shipped_v2/best_model.zip", "--policy", "leader-follower",
                           "--scenario", "dense_20", "--episodes", "2", "--seed", "4", "--set", "max_cycles=150",
                           "--json", str(out / "dense.json"), "--no-progress"]),
        "paper": ("eval", ["paper", "--reduced", "--episodes", "2", "--json", str(out / "paper.json"), "--workers", "2",
                           "--no-progress"]),
        "tracking": ("tracking", ["--json", str(out / "tracking.json"), "--episodes", "2", "--formation-episodes", "1",
                                  "--uncertainties", "0,0.2", "--disturbances", "0.3", "--duration-s", "6", "--settle-s",
                                  "2", "--formation-duration-s", "6", "--formation-settle-s", "2", "--workers", "2",
                                  "--no-progress"]),
    }


def run(kind: str, args: list[str], root: Path, old: bool) -> None:
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    if old:
        package = "experiments" if (root / "experiments").is_dir() else "training"
        module = {"eval": f"{package}.evaluate", "tracking": f"{package}.tracking"}[kind]
        if package == "experiments" and kind == "tracking":
            module = "experiments.tracking.cli"
        env["PYTHONPATH"] = str(root)
        cmd = [sys.executable, "-c", f"import sys; from {module} import main; sys.exit(main(sys.argv[1:]))", *args]
    else:
        cmd = [str(BIN / {"eval": "swarm-eval", "tracking": "swarm-tracking"}[kind]), *args]
    result = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
    if result.returncode:
        raise SystemExit(f"{cmd} failed:\n{result.stderr[-3000:]}")


def strip(data):
    if isinstance(data, dict):
        return {k: strip(v) for k, v in data.items() if k not in DROP}
    if isinstance(data, list):
        return [strip(v) for v in data]
    return data


def walk(a, b, path, diffs, only):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in a.keys() | b.keys():
            if k not in b:
                only.append(("old only", f"{path}/{k}"))
            elif k not in a:
                only.append(("new only", f"{path}/{k}"))
            else:
                walk(a[k], b[k], f"{path}/{k}", diffs, only)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", diffs, only)
    elif a != b or type(a) is not type(b):
        rel = math.nan
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
            rel = abs(a - b) / max(abs(a), abs(b))
        diffs.append((path, a, b, rel))


def is_ci_bound(path: str) -> bool:
    return "ci95[" in path


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--old", type=Path, required=True)
    parser.add_argument("--new", type=Path, required=True)
    parser.add_argument("--out", type=Path, default=Path("/tmp/cmp"))
    parser.add_argument("--only", default="eval,dense,paper,tracking")
    args = parser.parse_args()
    wanted = args.only.split(",")
    status = 0
    for side, root in (("old", args.old), ("new", args.new)):
        out = args.out / side
        out.mkdir(parents=True, exist_ok=True)
        for name, (kind, cmd_args) in commands(out).items():
            if name in wanted:
                run(kind, cmd_args, root, side == "old")
    for name in wanted:
        a = strip(json.loads((args.out / "old" / f"{name}.json").read_text()))
        b = strip(json.loads((args.out / "new" / f"{name}.json").read_text()))
        diffs, only = [], []
        walk(a, b, "", diffs, only)
        ci = [d for d in diffs if is_ci_bound(d[0])]
        other = [d for d in diffs if not is_ci_bound(d[0])]
        finite = [d[3] for d in ci if math.isfinite(d[3])]
        worst = max(ci, key=lambda d: d[3] if math.isfinite(d[3]) else -1, default=None)
        print(f"{name}: {len(diffs)} differing leaves, {len(ci)} CI bounds "
              f"(max rel {max(finite, default=0.0):.3g}{' at ' + worst[0] if worst else ''}), "
              f"{len(other)} other, {len(only)} keys on one side")
        big = [d for d in ci if not (d[3] <= 1e-12)]
        for d in big:
            print(f"  CI bound beyond 1e-12: {d[0]}: {d[1]!r} -> {d[2]!r} (rel {d[3]:.3g})")
        for d in other:
            print(f"  NOT a CI bound: {d[0]}: {d[1]!r} -> {d[2]!r}")
            status = 1
        kinds = sorted({(side, p.rsplit('/', 1)[-1]) for side, p in only})
        for side, key in kinds:
            count = sum(1 for s, p in only if s == side and p.rsplit('/', 1)[-1] == key)
            print(f"  {side}: key {key!r} ({count} places)")
    if "eval" in wanted:
        same = (args.out / "old" / "eval.csv").read_bytes() == (args.out / "new" / "eval.csv").read_bytes()
        print(f"eval.csv byte-identical: {same}")
        status |= 0 if same else 1
    return status


if __name__ == "__main__":
    sys.exit(main())
