"""How often the IR/RSSI fusion gate rejects correct IR readings, per gate, with ground truth.

Runs the paper's controller on a scenario with default noise, once per gate
(``fusion_gate="rssi"``: IR against the RSSI distance only; ``"history"``: also against the link's
previous IR reading), on the same seeds, and classifies every IR reading the sensors took (in
band and in sight, before the gate) against the true distance:

- *correct*: the target is beyond the fold point and the reading lies within 4 noise sigmas of
  the true centre distance;
- *folded*: the true gap is below the sensor's minimum (the reading folds back and reads far);
- *outlier*: anything else read (a uniform draw over the band).

It reports, for neighbour and beacon links, the fraction of correct readings the gate rejected,
the share of links *locked out* (at least 20 correct readings in the episode, 90 % or more of
them rejected), the fraction of folded and of outlier readings that entered, and the episode
outcomes.  Usage::

    python tools/fusion_gate.py --scenario four_nodes_10 --episodes 20 --seed 10000 --json out.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import swarm_env  # noqa: E402
from baselines import make_controller  # noqa: E402
from experiments.seeds import seed_range_use  # noqa: E402
from swarm_env.files import atomic_write_text  # noqa: E402

GATES = ("rssi", "history")
LOCKOUT_MIN_READINGS = 20
LOCKOUT_REJECTED = 0.9
CORRECT_SIGMAS = 4.0


def _classify(read, ir_m, true_m, surface_m, cfg):
    """(correct, folded, outlier) masks of the IR readings ``read`` against the truth."""
    gap = true_m - surface_m
    folded = read & (gap < cfg.ir_min_range_m)
    near = np.abs(ir_m - true_m) <= CORRECT_SIGMAS * cfg.ir_noise_frac * np.maximum(gap, 0.0)
    correct = read & ~folded & near
    return correct, folded, read & ~folded & ~near


def run_episode(scenario: str, gate: str, seed: int, overrides: dict) -> dict:
    """One episode under ``gate``: reading counts per class and the episode's outcome."""
    env = swarm_env.parallel_env(scenario, fusion_gate=gate, **overrides)
    cfg, radius = env.config.sensors, env.config.robot.radius_m
    ctrl = make_controller("potential-field", env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    ctrl.reset(len(env.agents), seed=seed)
    n = len(env.possible_agents)
    counts = {f"{link}_{kind}": 0 for link in ("nbr", "beacon") for kind in (
        "correct", "correct_rejected", "folded", "folded_entered", "outlier", "outlier_entered")}
    # per directed link (receiver, sender or beacon): correct readings and rejections
    link_correct = np.zeros((n, n + 1), dtype=np.int64)
    link_rejected = np.zeros((n, n + 1), dtype=np.int64)
    rows = np.arange(n)[:, None]
    while env.agents:
        batch = np.stack([obs[a] for a in env.agents])
        obs, *_ = env.step(dict(zip(env.agents, ctrl.act(batch))))
        if not env.agents:
            break
        r, pos = env.readings, env.positions_m
        table = env.sensed_neighbours
        nbr_true = np.linalg.norm(pos[np.maximum(table, 0)] - pos[:, None], axis=2)
        beacon_true = np.linalg.norm(env.ghost_m[env.node_of_robot] - pos, axis=1)
        for link, read, ir_m, true_m, surface_m, entered, cols in (
            ("nbr", r.nbr_ir_read, r.nbr_ir_range_m, nbr_true, 2 * radius, r.nbr_ir_valid, table),
            ("beacon", r.beacon_ir_read[:, None], r.beacon_ir_range_m[:, None], beacon_true[:, None], radius,
             r.beacon_ir_valid[:, None], np.full((n, 1), n)),
        ):
            correct, folded, outlier = _classify(read, ir_m, true_m, surface_m, cfg)
            rejected = correct & ~entered
            counts[f"{link}_correct"] += int(correct.sum())
            counts[f"{link}_correct_rejected"] += int(rejected.sum())
            counts[f"{link}_folded"] += int(folded.sum())
            counts[f"{link}_folded_entered"] += int((folded & entered).sum())
            counts[f"{link}_outlier"] += int(outlier.sum())
            counts[f"{link}_outlier_entered"] += int((outlier & entered).sum())
            np.add.at(link_correct, (np.broadcast_to(rows, cols.shape)[correct], cols[correct]), 1)
            np.add.at(link_rejected, (np.broadcast_to(rows, cols.shape)[rejected], cols[rejected]), 1)
    summary = env.episode_summary()
    seen = link_correct >= LOCKOUT_MIN_READINGS
    locked = seen & (link_rejected >= LOCKOUT_REJECTED * link_correct)
    counts.update(
        nbr_links_seen=int(seen[:, :n].sum()), nbr_links_locked=int(locked[:, :n].sum()),
        beacon_links_seen=int(seen[:, n].sum()), beacon_links_locked=int(locked[:, n].sum()),
        settled=bool(summary.converged), final_deviation_m=float(summary.deviation_m),
        collisions=int(summary.collisions), near_misses=int(summary.near_miss_events),
    )
    env.close()
    return counts


def _ratio(num: int, den: int) -> float | None:
    return num / den if den else None


def summarise(episodes: list[dict]) -> dict:
    """Totals over episodes as the reported fractions."""
    total = {key: sum(e[key] for e in episodes) for key in episodes[0] if isinstance(episodes[0][key], int)}
    out = {}
    for link in ("nbr", "beacon"):
        out[f"{link}_correct_rejected_frac"] = _ratio(total[f"{link}_correct_rejected"], total[f"{link}_correct"])
        out[f"{link}_links_locked_frac"] = _ratio(total[f"{link}_links_locked"], total[f"{link}_links_seen"])
        out[f"{link}_folded_entered_frac"] = _ratio(total[f"{link}_folded_entered"], total[f"{link}_folded"])
        out[f"{link}_outlier_entered_frac"] = _ratio(total[f"{link}_outlier_entered"], total[f"{link}_outlier"])
        out[f"{link}_readings"] = total[f"{link}_correct"] + total[f"{link}_folded"] + total[f"{link}_outlier"]
    out["settled_frac"] = float(np.mean([e["settled"] for e in episodes]))
    out["final_deviation_m"] = float(np.mean([e["final_deviation_m"] for e in episodes]))
    out["collisions_per_episode"] = float(np.mean([e["collisions"] for e in episodes]))
    out["near_misses_per_episode"] = float(np.mean([e["near_misses"] for e in episodes]))
    return out


def markdown(results: dict) -> str:
    def pct(x):
        return "-" if x is None else f"{100 * x:.2f} %"

    lines = [
        "| gate | correct IR rejected (nbr / beacon) | links locked out (nbr / beacon) | folded entered (nbr) "
        "| outliers entered (nbr / beacon) | settled | final deviation | collisions / ep |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for gate, r in results["gates"].items():
        lines.append(
            f"| {gate} | {pct(r['nbr_correct_rejected_frac'])} / {pct(r['beacon_correct_rejected_frac'])} "
            f"| {pct(r['nbr_links_locked_frac'])} / {pct(r['beacon_links_locked_frac'])} "
            f"| {pct(r['nbr_folded_entered_frac'])} "
            f"| {pct(r['nbr_outlier_entered_frac'])} / {pct(r['beacon_outlier_entered_frac'])} "
            f"| {100 * r['settled_frac']:.0f} % | {100 * r['final_deviation_m']:.1f} cm "
            f"| {r['collisions_per_episode']:.2f} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--seed", type=int, default=10000, help="first seed (default 10000: the test range)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="config override (YAML value)")
    parser.add_argument("--json", type=Path, help="write the per-gate results here")
    args = parser.parse_args(argv)
    import yaml

    overrides = {}
    for item in args.set:
        name, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--set {item!r}: expected NAME=VALUE")
        overrides[name] = yaml.safe_load(value)
    seeds = list(range(args.seed, args.seed + args.episodes))
    results = {
        "scenario": args.scenario, "seeds": [seeds[0], seeds[-1]],
        "seed_range": seed_range_use(seeds[0], seeds[-1]), "overrides": overrides,
        "gates": {gate: summarise([run_episode(args.scenario, gate, s, overrides) for s in seeds]) for gate in GATES},
    }
    table = markdown(results)
    print(table, end="")
    if args.json:
        atomic_write_text(args.json, json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
