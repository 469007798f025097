"""Does the reward rank policies as the evaluation does?  (issue 33, item 1)

Usage::

    nice -n 10 python tools/reward_consistency.py --json docs/results/reward_consistency.json \\
        [--markdown TABLE.md] [--seeds 1000:20] [--presets v1,v2] [--cache /tmp/reward_consistency.pkl]

Per reward preset, every policy of :data:`POLICIES` (the controller's frontier settings, the
study's ``frontier`` grid of ``potential-field`` and ``potential-field-cautious`` over cruise speed
x clearance, written as the frontier writes them; and the degenerate ones: standing still
``zero``, ``random``, and the controller with zero-mean Gaussian action noise, which jitters) runs
on ``four_nodes_10`` from the tuning seeds (default 1000-1019).  Each policy gets

- ``return``: the mean over episodes and robots of the undiscounted episode return (the env's own
  rewards under that preset);
- its study selection score, from the same episodes: the key of ``training.selection`` (the
  checkpoint rule: safety events beyond the budget, then distance beyond the budget, then final
  deviation, then near-misses), the budget being the reference controller (``potential-field`` at
  its default gains) on the same seeds, as ``swarm-train`` computes it;
- ``budget_key``: the score the issue names, deviation under the distance budget
  (distance beyond 1.2 x the reference's, then final deviation), without the safety events.

and the script reports Kendall's tau (``scipy.stats.kendalltau``, tau-b) between the order of the
returns and the order of each score (the ranks of the lexicographic keys), over all policies, per
preset, and whether ``zero``, ``random`` and the jittering controller score below the reference
(``passes``: they do, and tau against ``budget_key`` is at least 0.8, the issue's goal).

The episodes do not depend on the reward (it is not fed back to the scripted policies), so each
preset's run is the same trajectories with different rewards.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pickle
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import kendalltau, rankdata

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from experiments.policies import gains_spec, make_policy  # noqa: E402
from swarm_env import SwarmConfig, scenario_config  # noqa: E402
from swarm_env.env import SwarmEnv  # noqa: E402
from swarm_env.episodes import EpisodeResult, record_episodes  # noqa: E402
from swarm_env.metrics import EPISODE_METRICS as REGISTRY  # noqa: E402
from training.selection import DISTANCE_BUDGET_FACTOR, checkpoint_key  # noqa: E402

SCENARIO = "four_nodes_10"
REFERENCE = "potential-field"
"""The controller at its default gains: the selection budget and the bar of the requirements."""
FRONTIER_CONTROLLERS = ("potential-field", "potential-field-cautious")
FRONTIER_CRUISE_MPS = (0.06, 0.08, 0.10, 0.13, 0.16)
FRONTIER_CLEARANCE_M = (0.09, 0.12, 0.15)
"""The study's frontier grid (experiments/grids/study.yml, ``frontier:``)."""
NOISE_LEVELS = (0.1, 0.3)
"""Standard deviations of the zero-mean Gaussian noise added to the reference's actions (before
the env's clipping to [-1, 1]), in action units."""
DEGENERATE = ("zero", "random", *(f"{REFERENCE}+noise{level}" for level in NOISE_LEVELS))
"""The policies that must score below the reference."""


def frontier_specs() -> list[str]:
    """The frontier settings as the frontier names them (``NAME[cruise_speed_mps=V,clearance_m=C]``)."""
    return [gains_spec(name, cruise_speed_mps=cruise, clearance_m=clearance)
            for name in FRONTIER_CONTROLLERS for cruise in FRONTIER_CRUISE_MPS for clearance in FRONTIER_CLEARANCE_M]


REFERENCE_TWIN = gains_spec(REFERENCE, cruise_speed_mps=0.10, clearance_m=0.12)
"""The frontier setting at the reference's default gains: the same episodes bit for bit, scored once."""
POLICIES = (REFERENCE, *(spec for spec in frontier_specs() if spec != REFERENCE_TWIN), *DEGENERATE)
"""Every scored policy: the reference first, the other 29 frontier settings, the degenerate ones."""


class ActionNoise:
    """A controller plus zero-mean Gaussian action noise of standard deviation ``sigma``; the
    noise is drawn for all rows at once from one generator seeded per run, and each row's noise
    does not change another row's action, so the batch may be stepped together."""

    rows_independent = True

    def __init__(self, inner: Any, sigma: float, seed: int = 0) -> None:
        self.inner, self.sigma, self.seed = inner, float(sigma), int(seed)
        self.name = f"{inner.name}+noise{sigma}"
        self._rng = np.random.default_rng(seed)

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.inner.reset(n_robots, seed)
        self._rng = np.random.default_rng(np.random.SeedSequence([self.seed if seed is None else int(seed), 33]))

    def act(self, obs: np.ndarray) -> np.ndarray:
        actions = np.asarray(self.inner.act(obs), dtype=np.float64)
        noisy = actions + self._rng.normal(0.0, self.sigma, size=actions.shape)
        return np.clip(noisy, -1.0, 1.0).astype(np.float32)


def build_policy(spec: str, env: SwarmEnv) -> Any:
    """The controller of ``spec``; ``BASE+noiseS`` wraps ``BASE`` in :class:`ActionNoise`."""
    base, sep, noise = spec.rpartition("+noise")
    if sep:
        return ActionNoise(make_policy(base, env), float(noise))
    return make_policy(spec, env)


def run_policy(config: SwarmConfig, spec: str, seeds: list[int]) -> list[EpisodeResult]:
    """The recorded episodes of ``spec`` from ``seeds`` (batched when its rows are independent)."""
    env = SwarmEnv(config)
    try:
        return record_episodes(config, build_policy(spec, env), seeds, label=spec, env=env)
    finally:
        env.close()


def mean_return(episodes: list[EpisodeResult]) -> float:
    """Mean over episodes and robots of the undiscounted episode return."""
    return float(np.mean([episode.rewards.sum(axis=0).mean() for episode in episodes]))


def team_means(episodes: list[EpisodeResult]) -> dict[str, float]:
    """The mean team metrics per episode that the selection rule reads."""
    names = ("deviation_m", "distance_travelled_m", "collisions", "near_miss_events")  # SCORED_METRICS, in this JSON's order
    return {name: float(np.mean([REGISTRY[name].value(e.summary) for e in episodes])) for name in names}


def budget_of(reference: dict[str, float]) -> dict[str, float]:
    """The selection budget from the reference's mean team metrics (training.selection's rule)."""
    return {"collisions": reference["collisions"], "near_miss_events": reference["near_miss_events"],
            "distance_travelled_m": DISTANCE_BUDGET_FACTOR * reference["distance_travelled_m"]}


def selection_key(row: dict[str, float], budget: dict[str, float]) -> tuple[float, ...]:
    """The study's checkpoint key (smaller is better)."""
    return tuple(checkpoint_key(row, budget))


def budget_key(row: dict[str, float], budget: dict[str, float]) -> tuple[float, ...]:
    """Deviation under the distance budget (smaller is better): distance excess, then deviation."""
    return (round(max(0.0, row["distance_travelled_m"] - budget["distance_travelled_m"]), 9), row["deviation_m"])


def key_ranks(keys: list[tuple[float, ...]]) -> np.ndarray:
    """Rank 1 = best (smallest key); equal keys share their mean rank."""
    order = sorted(set(keys))
    position = {key: index for index, key in enumerate(order)}
    return rankdata([position[key] for key in keys])


def tau_of(returns: list[float], keys: list[tuple[float, ...]]) -> float:
    """Kendall's tau-b between the return order (higher better) and the key order (lower better)."""
    return float(kendalltau(-np.asarray(returns), key_ranks(keys)).statistic)


def score_preset(rows: dict[str, dict[str, float]], returns: dict[str, float]) -> dict[str, Any]:
    """The consistency figures of one preset from every policy's team means and return."""
    budget = budget_of(rows[REFERENCE])
    names = list(rows)
    sel = [selection_key(rows[name], budget) for name in names]
    bud = [budget_key(rows[name], budget) for name in names]
    ret = [returns[name] for name in names]
    below = {name: returns[name] < returns[REFERENCE] for name in DEGENERATE if name in returns}
    return {
        "tau_selection": tau_of(ret, sel),
        "tau_budget": tau_of(ret, bud),
        "degenerate_below_reference": below,
        # the issue's goal: the degenerate policies below the reference, tau >= 0.8 against its score
        "passes": bool(all(below.values()) and tau_of(ret, bud) >= 0.8),
        "return_rank": dict(zip(names, rankdata(-np.asarray(ret)).tolist())),
        "selection_rank": dict(zip(names, key_ranks(sel).tolist())),
        "budget_rank": dict(zip(names, key_ranks(bud).tolist())),
    }


def short_name(spec: str) -> str:
    """``potential-field[cruise_speed_mps=0.1,clearance_m=0.09]`` -> ``pf 0.1/0.09`` (cautious: ``pfc``)."""
    if "[" not in spec:
        return spec
    name, _, gains = spec.partition("[")
    values = [item.partition("=")[2] for item in gains.rstrip("]").split(",")]
    return f"{'pfc' if name.endswith('cautious') else 'pf'} {'/'.join(values)}"


def markdown_table(out: dict[str, Any]) -> str:
    """One row per policy: each preset's return and rank, the team means and both scores' ranks."""
    presets = list(out["presets"])
    first = out["presets"][presets[0]]
    head = ["policy", *(f"return {p} (rank)" for p in presets), "deviation m", "distance m", "collisions",
            "near-misses", "rank: deviation under distance budget", "rank: checkpoint key"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for spec in out["policies"]:
        row = first["team_means"][spec]
        cells = [short_name(spec)]
        cells += [f"{out['presets'][p]['returns'][spec]:.2f} ({out['presets'][p]['return_rank'][spec]:g})" for p in presets]
        cells += [f"{row['deviation_m']:.3f}", f"{row['distance_travelled_m']:.2f}", f"{row['collisions']:.2f}",
                  f"{row['near_miss_events']:.2f}", f"{first['budget_rank'][spec]:g}", f"{first['selection_rank'][spec]:g}"]
        lines.append("| " + " | ".join(cells) + " |")
    for name, label in (("tau_budget", "deviation under distance budget"), ("tau_selection", "checkpoint key")):
        cells = [f"**Kendall's tau vs {label}**", *(f"**{out['presets'][p][name]:.3f}**" for p in presets)]
        lines.append("| " + " | ".join(cells + [""] * (len(head) - len(cells))) + " |")
    return "\n".join(lines) + "\n"


def parse_seeds(text: str) -> list[int]:
    first, _, count = text.partition(":")
    return list(range(int(first), int(first) + int(count or 1)))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, help="write the results here")
    parser.add_argument("--seeds", default="1000:20", help="FIRST:COUNT of the tuning seeds (default 1000:20)")
    parser.add_argument("--presets", default="v1,v2", help="reward presets, comma-separated")
    parser.add_argument("--policies", default=None, help="comma-separated subset of the policies (default: all)")
    parser.add_argument("--markdown", type=Path, help="write the table of every policy here")
    parser.add_argument("--cache", type=Path, help="pickle of the recorded episodes, reused on a rerun")
    args = parser.parse_args(argv)
    seeds = parse_seeds(args.seeds)
    if min(seeds) < 1000 or max(seeds) > 1999:
        parser.error("use tuning seeds only (1000-1999)")
    policies = POLICIES if args.policies is None else tuple(args.policies.split(","))
    cache: dict[tuple[str, str, tuple[int, ...]], list[EpisodeResult]] = {}
    if args.cache and args.cache.exists():
        cache = pickle.loads(args.cache.read_bytes())
    started = time.time()
    out: dict[str, Any] = {"scenario": SCENARIO, "seeds": [seeds[0], seeds[-1]], "policies": list(policies),
                           "reference": REFERENCE, "noise_levels": list(NOISE_LEVELS), "presets": {}}
    for preset in args.presets.split(","):
        config = scenario_config(SCENARIO).with_overrides(reward_preset=preset) if preset != "v1" else scenario_config(SCENARIO)
        rows, returns = {}, {}
        for index, spec in enumerate(policies):
            key = (preset, spec, tuple(seeds))
            if key not in cache:
                cache[key] = run_policy(config, spec, seeds)
                if args.cache:
                    args.cache.write_bytes(pickle.dumps(cache))
            rows[spec], returns[spec] = team_means(cache[key]), mean_return(cache[key])
            print(f"[{preset} {index + 1}/{len(policies)} {time.time() - started:.0f}s] {spec}: return "
                  f"{returns[spec]:.3f}, deviation {rows[spec]['deviation_m']:.3f} m, distance "
                  f"{rows[spec]['distance_travelled_m']:.2f} m", file=sys.stderr, flush=True)
        out["presets"][preset] = {"returns": returns, "team_means": rows, **score_preset(rows, returns)}
        print(f"{preset}: tau selection {out['presets'][preset]['tau_selection']:.3f}, tau budget "
              f"{out['presets'][preset]['tau_budget']:.3f}, degenerate below: "
              f"{out['presets'][preset]['degenerate_below_reference']}")
    if args.json:
        args.json.write_text(json.dumps(out, indent=1) + "\n")
    if args.markdown:
        args.markdown.write_text(markdown_table(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
