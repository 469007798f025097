"""The table and figure of docs/safety.md from ``swarm-eval --json`` outputs (issue 31).

Reads one or more JSON files of ``swarm-eval`` (policies with and without ``+cbf``), prints a
Markdown table (one row per policy: contacts, near-misses, the true minimum separation,
settled fraction, final deviation, convergence time, team distance) and writes a figure of
contacts per episode against deviation, an arrow from each policy to each of its filtered variants (``+cbf``, ``+cbf@PRESET``)::

    PYTHONPATH=$PWD python tools/safety_table.py unfiltered.json filtered.json --figure docs/results/safety_contacts.png
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def _rows(paths: list[str]) -> dict[str, dict]:
    policies: dict[str, dict] = {}
    for path in paths:
        data = json.loads(Path(path).read_text())
        for label, result in data["policies"].items() if isinstance(data["policies"], dict) else ():
            policies[label] = result
    return policies


def _ci(stat: dict, digits: int = 3) -> str:
    low, high = stat["ci95"]
    return f"{stat['mean']:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def table(policies: dict[str, dict]) -> str:
    lines = [
        "| policy | contacts / episode | near-misses / episode | min separation (m), mean; min | settled | deviation (m) | conv. time, KM median (s) | distance, team (m) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for label, r in policies.items():
        conv = r["convergence_time_s"]
        median = conv.get("km_median")
        median_text = ">60" if median is None or median != median else f"{median:.1f}"
        settled = r["success_rate"]
        lines.append(
            f"| `{label}` | {_ci(r['collisions'], 2)} | {_ci(r['near_miss_events'], 1)} | "
            f"{r['min_separation_m']['mean']:.3f}; {r['min_separation_m']['min']:.3f} | "
            f"{settled['n_converged']}/{settled['n_episodes']} | {_ci(r['deviation_m'])} | {median_text} | "
            f"{r['distance_travelled_m']['mean']:.1f} |"
        )
    return "\n".join(lines)


def figure(policies: dict[str, dict], path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    # each filtered variant: "+cbf" (the config's gains) and "+cbf@PRESET" (a named setting)
    variants = sorted({label[label.index("+cbf"):] for label in policies if "+cbf" in label})
    markers = dict(zip(variants, ["s", "^", "D", "v"]))
    colours = dict(zip(variants, ["tab:blue", "tab:green", "tab:purple", "tab:orange"]))
    for label, r in policies.items():
        if "+cbf" in label:
            continue
        x0, y0 = r["deviation_m"]["mean"], r["collisions"]["mean"]
        ax.plot(x0, y0, "o", color="tab:red")
        ax.annotate(label, (x0, y0), textcoords="offset points", xytext=(4, 4), fontsize=8)
        for variant in variants:
            filtered = policies.get(f"{label}{variant}")
            if filtered is not None:
                x1, y1 = filtered["deviation_m"]["mean"], filtered["collisions"]["mean"]
                ax.plot(x1, y1, markers[variant], color=colours[variant])
                ax.annotate("", (x1, y1), (x0, y0), arrowprops={"arrowstyle": "->", "color": "0.5"})
    ax.plot([], [], "o", color="tab:red", label="policy")
    for variant in variants:
        ax.plot([], [], markers[variant], color=colours[variant], label=f"policy {variant}")
    ax.set_xlabel("final deviation from the slots, mean over episodes (m)")
    ax.set_ylabel("contacts per episode")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.legend()
    ax.set_title("four_nodes_10, seeds 10600-10699")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", nargs="+")
    parser.add_argument("--figure")
    args = parser.parse_args()
    policies = _rows(args.json)
    print(table(policies))
    if args.figure:
        figure(policies, args.figure)


if __name__ == "__main__":
    main()
