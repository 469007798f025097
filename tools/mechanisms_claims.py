"""Every figure the claim map of docs/results.md, docs/mechanisms.md and the README quotes from
grid v1 of the mechanisms experiment, printed from docs/results/mechanisms.json (issue 32 item 3).

    PYTHONPATH=. python tools/mechanisms_claims.py [--json docs/results/mechanisms.json]
    PYTHONPATH=. python tools/mechanisms_claims.py --success-markdown docs/results/mechanisms_v1_success.md
    PYTHONPATH=. python tools/mechanisms_claims.py --v2 [docs/results/mechanisms_v2.json]

``--v2`` prints the figures the claims quote from grid v2 instead (blocks V0-V9, see
:func:`v2_main`): there every test and its BH verdict come from the JSON, as declared in
experiments/grids/mechanisms_v2.yml before the run (BH over its 715 tests, q = 0.05).

Each line names its cells (scenario, horizon, channel, inactive transmit duty, inactive mode,
schedule - simultaneous), n seeds, the mean difference and its 95 % interval, ``*`` when the
interval excludes 0 (as v1 reported it) and ``BH`` when the test survives Benjamini-Hochberg at
q = 0.05 over all of v1's tests (6 metrics x 330 comparisons).  That correction is POST HOC: v1
declared no endpoints and no multiplicity rule.  Its p-values are recovered from the JSON's
intervals (:func:`experiments.stats.p_value_from_interval`): exactly for the t-intervals, by the
normal approximation for the bootstrap intervals of ``time_s``.  Success differences are
re-reported with Newcombe's paired interval (:func:`experiments.mechanisms_v2.v1_success_rows`).
A channel's regime is its simultaneous swarm's channel load
(:func:`experiments.mechanisms_v2.config_channel_load`): saturated >= 4, near-saturated >= 2
transmitters per slot, grid v2's declared thresholds.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from experiments import stats as st
from experiments.configs import build_config
from experiments.mechanisms_v2 import ENDPOINTS, config_channel_load, regime, v1_success_markdown, v1_success_rows
from swarm_env.metrics import EPISODE_METRICS as REGISTRY

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_JSON = ROOT / "docs" / "results" / "mechanisms.json"
DEFAULT_V2_JSON = ROOT / "docs" / "results" / "mechanisms_v2.json"
Q = 0.05
CLAIMED = ENDPOINTS[:4]  # every primary endpoint but the energy
"""The paper's four claims for alternation: faster, more accurate, less distance, fewer near-misses."""
SCALE = {"deviation_m": 100.0}
"""Deviation is printed in cm."""
UNIT = {**{m.key: "" if m.unit in ("events", "fraction") else m.unit for m in REGISTRY.values()}, "deviation_m": "cm"}
"""Printed unit by per-episode key: the registry's, counts and fractions bare, deviation in cm."""


def all_tests(report: dict) -> list[dict]:
    """Every (comparison, metric) of v1 with its recovered p-value and its post-hoc BH verdict."""
    tests = []
    for comp in report["comparisons"]:
        for metric, block in comp["difference"].items():
            p = 1.0 if block["mean"] is None else st.p_value_from_interval(
                block["mean"], *block["ci95"], block["n"], "normal" if metric == "time_s" else "t")
            tests.append({"comparison": comp, "metric": metric, "block": block, "p": p})
    survives = st.benjamini_hochberg([t["p"] for t in tests], q=Q)
    for test, kept in zip(tests, survives):
        test["bh"] = bool(kept)
    return tests


def channel_regimes(report: dict) -> dict[tuple[str, str], tuple[float | None, str]]:
    """(scenario, channel) -> (simultaneous swarm's load, regime)."""
    out = {}
    for scenario in {s["scenario"] for s in report["grid"]["scenarios"]}:
        for name, overrides in report["grid"]["channels"].items():
            config = build_config(scenario, [("activation", "simultaneous"), *overrides.items()])
            load = config_channel_load(config)
            out[(scenario, name)] = (load, regime(load, 4.0, 2.0))
    return out


def cell_name(comp: dict) -> str:
    return (f"{comp['scenario']} {comp['horizon_s']:g} s, {comp['channel']}, duty {comp['duty']:g}, "
            f"{comp['inactive_mode']}, {comp['schedule']}")


def value_text(test: dict) -> str:
    block, metric = test["block"], test["metric"]
    scale = SCALE.get(metric, 1.0)
    low, high = block["ci95"]
    marks = ("*" if block["significant"] else "") + (" BH" if test["bh"] else "")
    return (f"{metric} {block['mean'] * scale:+.2f} [{low * scale:.2f}, {high * scale:.2f}] {UNIT[metric]}"
            f" n={block['n']}{(' ' + marks.strip()) if marks else ''}").replace("  ", " ")


def lookup(tests: list[dict], **where) -> list[dict]:
    return [t for t in tests if all(t["comparison"].get(k) == v for k, v in where.items() if k != "metric")
            and t["metric"] == where.get("metric", t["metric"])]


def print_cell(tests: list[dict], metrics=ENDPOINTS, **where) -> None:
    for t in [t for t in lookup(tests, **where) if t["metric"] in metrics]:
        print(f"    {cell_name(t['comparison'])}: {value_text(t)}")


def ranges(tests: list[dict], label: str, metrics=ENDPOINTS, **where) -> None:
    """Range of the means over the matching cells, with how many are significant and survive BH."""
    for metric in metrics:
        chosen = [t for t in lookup(tests, metric=metric, **where)]
        if not chosen:
            continue
        scale = SCALE.get(metric, 1.0)
        means = [t["block"]["mean"] * scale for t in chosen if t["block"]["mean"] is not None]
        print(f"    {label}: {metric} {min(means):+.2f} to {max(means):+.2f} {UNIT[metric]} over {len(chosen)} cells, "
              f"{sum(t['block']['significant'] for t in chosen)} significant, {sum(t['bh'] for t in chosen)} survive BH")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    parser.add_argument("--success-markdown", type=Path, help="write v1's success differences with Newcombe intervals here")
    parser.add_argument("--v2", type=Path, nargs="?", const=DEFAULT_V2_JSON, metavar="JSON",
                        help=f"print grid v2's claim figures from its JSON (default {DEFAULT_V2_JSON.relative_to(ROOT)})")
    args = parser.parse_args(argv)
    if args.v2 is not None:
        return v2_main(json.loads(args.v2.read_text()))
    report = json.loads(args.json.read_text())
    if args.success_markdown:
        args.success_markdown.write_text(v1_success_markdown(report))
        print(f"wrote {args.success_markdown}")
        return 0
    tests = all_tests(report)
    p = np.array([t["p"] for t in tests])
    print("C0 multiplicity (post hoc: v1 declared no rule)")
    print(f"    {len(tests)} tests ({len(report['comparisons'])} comparisons x {len(tests) // len(report['comparisons'])} metrics); "
          f"{sum(t['block']['significant'] for t in tests)} with a 95 % interval excluding 0; "
          f"{sum(t['bh'] for t in tests)} survive Benjamini-Hochberg (q = {Q}); "
          f"{int(np.sum(p <= Q / len(tests)))} survive Bonferroni")
    regimes = channel_regimes(report)
    print("C1 channel regimes by the simultaneous swarm's load (transmitters per slot)")
    for (scenario, channel), (load, name) in sorted(regimes.items()):
        print(f"    {scenario} {channel}: {'-' if load is None else f'{load:.2f}'} {name}")

    print("C2 headline cells: four_nodes_10 300 s, aloha3 (saturated), inactive duty 0.25, alternating - simultaneous, per inactive mode")
    for mode in report["grid"]["inactive_modes"]:
        print_cell(tests, scenario="four_nodes_10", horizon_s=300.0, channel="aloha3", duty=0.25, inactive_mode=mode,
                   schedule="alternating")
    print("C3 'pays on every claim': aloha3, duty 0.25, alternating, 15 cells (5 scenario-horizons x 3 modes)")
    cells = [c for c in report["comparisons"] if c["channel"] == "aloha3" and c["duty"] == 0.25 and c["schedule"] == "alternating"]
    better = {"nominal": 0, "BH": 0}
    energy_better = {"nominal": 0, "BH": 0}
    for comp in cells:
        mine = {t["metric"]: t for t in tests if t["comparison"] is comp}
        ok = [mine[m]["block"]["mean"] < 0 and mine[m]["block"]["significant"] for m in CLAIMED]
        ok_bh = [mine[m]["block"]["mean"] < 0 and mine[m]["bh"] for m in CLAIMED]
        energy = mine["energy_j"]["block"]["mean"] < 0 and mine["energy_j"]["block"]["significant"]
        better["nominal"] += all(ok)
        better["BH"] += all(ok_bh)
        energy_better["nominal"] += energy
        energy_better["BH"] += energy and mine["energy_j"]["bh"]
        print(f"    {cell_name(comp)}: faster, more accurate, less distance, fewer near-misses (nominal) {ok}; BH {ok_bh}; "
              f"less energy {energy}")
    print(f"    all four claims significantly better: {better['nominal']} of {len(cells)} cells "
          f"({better['BH']} of {len(cells)} surviving BH); less energy: {energy_better['nominal']} of {len(cells)} "
          f"({energy_better['BH']} surviving BH)")
    print("C4 dense_20 60 s reversal: aloha3 (saturated), duty 0.25, alternating - simultaneous")
    for mode in report["grid"]["inactive_modes"]:
        print_cell(tests, metrics=("near_misses", "distance_m", "deviation_m", "energy_j"), scenario="dense_20",
                   horizon_s=60.0, channel="aloha3", duty=0.25, inactive_mode=mode, schedule="alternating")
    print("C5 dense_20 60 s aloha5 (saturated by load), duty 0.25")
    for schedule in ("alternating", "adaptive"):
        print_cell(tests, scenario="dense_20", horizon_s=60.0, channel="aloha5", duty=0.25, inactive_mode="scale0.25",
                   schedule=schedule)
    print("C6 'equal accuracy': four_nodes_10 300 s, ideal, scale, alternating - simultaneous")
    print_cell(tests, metrics=("deviation_m", "time_s"), scenario="four_nodes_10", horizon_s=300.0, channel="ideal",
               inactive_mode="scale0.25", schedule="alternating")
    print("C7 turn-taking or fewer packets: saturated channels, alternating at duty 1 against duty 0.25 (scale mode)")
    for scenario, horizon in [(s["scenario"], s["horizon_s"]) for s in report["grid"]["scenarios"]]:
        for channel in [ch for (sc, ch), (_, name) in regimes.items() if sc == scenario and name == "saturated"]:
            for duty in (1.0, 0.25):
                print_cell(tests, metrics=("time_s", "deviation_m"), scenario=scenario, horizon_s=horizon, channel=channel,
                           duty=duty, inactive_mode="scale0.25", schedule="alternating")
    print("C8 the 'first sign of the saturated regime': square_10 300 s, aloha5 (near-saturated), duty 0.25, scale")
    for t in lookup(tests, scenario="square_10", horizon_s=300.0, channel="aloha5", duty=0.25, inactive_mode="scale0.25",
                    schedule="alternating", metric="time_s"):
        print(f"    {cell_name(t['comparison'])}: {value_text(t)}, p = {t['p']:.3f} (normal approximation)")
    print("C9 ranges over the cells of each regime, per inactive mode, alternating - simultaneous (both duties)")
    for scenario, horizon in [(s["scenario"], s["horizon_s"]) for s in report["grid"]["scenarios"]]:
        for mode in report["grid"]["inactive_modes"]:
            for name in ("ideal", "unsaturated", "near-saturated"):
                channels = sorted(ch for (sc, ch), (_, reg) in regimes.items() if sc == scenario and reg == name)
                label = f"{scenario} {horizon:g} s {name} ({', '.join(channels)}), {mode}"
                for metric in ENDPOINTS:
                    picked = [t for t in tests if t["metric"] == metric and t["comparison"]["scenario"] == scenario
                              and t["comparison"]["horizon_s"] == horizon and t["comparison"]["channel"] in channels
                              and t["comparison"]["inactive_mode"] == mode and t["comparison"]["schedule"] == "alternating"]
                    if len(picked) == 1:
                        print(f"    {label}: {value_text(picked[0])}")
                    elif picked:
                        scale = SCALE.get(metric, 1.0)
                        means = [t["block"]["mean"] * scale for t in picked]
                        print(f"    {label}: {metric} {min(means):+.2f} to {max(means):+.2f} {UNIT[metric]} over {len(picked)} cells, "
                              f"{sum(t['block']['significant'] for t in picked)} significant, {sum(t['bh'] for t in picked)} survive BH")
    print("C10 success differences: v1's t-intervals against Newcombe's paired interval")
    rows = v1_success_rows(report)
    print(f"    {len(rows)} differences; {sum(r['t_ci95'][0] < -1 or r['t_ci95'][1] > 1 for r in rows)} t-intervals leave [-1, 1]; "
          f"{sum(r['significant_t'] != r['significant_newcombe'] for r in rows)} change significance")
    for r in rows:
        if r["significant_t"] != r["significant_newcombe"] or (r["channel"] == "aloha3" and r["duty"] == 0.25
                                                               and r["inactive_mode"] == "scale0.25"):
            print(f"    {r['scenario']} {r['horizon_s']:g} s, {r['channel']}, duty {r['duty']:g}, {r['inactive_mode']}, "
                  f"{r['schedule']}: settled {r['settled'][0]}/{r['n']} vs {r['settled'][1]}/{r['n']}, {r['difference']:+.2f} "
                  f"t [{r['t_ci95'][0]:.2f}, {r['t_ci95'][1]:.2f}]{'*' if r['significant_t'] else ''}, Newcombe "
                  f"[{r['newcombe_ci95'][0]:.2f}, {r['newcombe_ci95'][1]:.2f}]{'*' if r['significant_newcombe'] else ''}")
    print("C11 convergence of the cells quoted: settled (Wilson 95 %) and Kaplan-Meier median (s, 95 %)")
    quoted = [("four_nodes_10", 300.0, "ideal"), ("four_nodes_10", 300.0, "aloha3"), ("four_nodes_10", 60.0, "aloha3"),
              ("square_10", 300.0, "aloha3"), ("square_10", 60.0, "aloha3"), ("dense_20", 60.0, "aloha3"),
              ("dense_20", 60.0, "aloha5"), ("dense_20", 60.0, "ideal")]
    for cell in report["cells"]:
        if (cell["scenario"], cell["horizon_s"], cell["channel"]) in quoted and (cell["duty"] == 0.25 or cell["channel"] == "ideal"
                                                                                 or cell["schedule"] == "simultaneous"):
            rate, km = cell["convergence"]["success_rate"], cell["convergence"]["km_median_s"]
            median = "beyond the horizon" if km["median"] is None else f"{km['median']:.1f}"
            ends = ["beyond" if x is None else f"{x:.1f}" for x in km["ci95"]]
            print(f"    {cell['scenario']} {cell['horizon_s']:g} s, {cell['channel']}, duty {cell['duty']:g}, {cell['inactive_mode']}, "
                  f"{cell['schedule']}: settled {rate['n_converged']}/{rate['n_episodes']} [{rate['ci95'][0]:.2f}, {rate['ci95'][1]:.2f}], "
                  f"KM median {median} [{ends[0]}, {ends[1]}], deviation {cell['metrics']['deviation_m']['mean'] * 100:.1f} cm, "
                  f"distance {cell['metrics']['distance_m']['mean']:.1f} m, near-misses {cell['metrics']['near_misses']['mean']:.1f}, "
                  f"delivery {cell['packet_delivery_ratio']['mean']:.3f}")
    return 0


# -- grid v2 --------------------------------------------------------------------------------

EQUAL = "simultaneous_equal_load"
"""The simultaneous swarm at the alternating swarm's mean packet rate (grid v2's control)."""


def v2_group_name(group: dict) -> str:
    return f"{group['scenario']} {group['horizon_s']:g} s, {group['channel']}"


def v2_tests(report: dict, **where) -> list[dict]:
    """The declared tests of a v2 report matching ``where`` (keys of a comparison)."""
    return [c for c in report["comparisons"] if all(c.get(k) == v for k, v in where.items())]


def v2_test_name(comp: dict) -> str:
    mode = f" ({comp['inactive_mode']})" if comp["inactive_mode"] else ""
    return f"{v2_group_name(comp)}: {comp['compared']}{mode} - {comp['baseline']}"


def v2_value_text(block: dict, metric: str) -> str:
    """``metric mean [low, high] unit n=20 * BH p=...`` of one declared test's endpoint."""
    scale = SCALE.get(metric, 1.0)
    low, high = block["ci95"]
    marks = ("*" if block["significant"] else "") + (" BH" if block.get("bh") else "")
    p = f", p = {block['p']:.2g}" if "p" in block else ""
    text = f"{metric} {block['mean'] * scale:+.2f} [{low * scale:.2f}, {high * scale:.2f}] {UNIT.get(metric, '')} n={block['n']}"
    return (text + (f" {marks.strip()}" if marks else "") + p).replace("  ", " ")


def verdict(block: dict) -> str:
    """``better`` / ``worse`` when the test survives BH (smaller is better on every primary
    endpoint), else ``no BH difference``."""
    if not block.get("bh"):
        return "no BH difference"
    return "better" if block["mean"] < 0 else "worse"


def v2_main(report: dict) -> int:
    """The figures the v2 claims quote, by block:

    V0 the family (declared tests, how many survive BH; per kind of test), V1 each group's loads
    and delivery, V2 turn-taking or fewer packets, per group, inactive mode and endpoint:
    ``fewer packets`` is equal load - simultaneous, ``turns at equal load`` is alternating -
    equal load, each ``better``/``worse`` only when it survives BH; V3 v1's comparison replicated
    (alternating - simultaneous: the four claims and energy per cell), V4 the ``dense_20`` 60 s
    cells, V5 adaptive - equal load, V6 alternating - TDMA, V7 success (secondary, Newcombe),
    V8 convergence of each cell, V9 the run's cost."""
    grid, mult = report["grid"], report["multiplicity"]
    primary = grid["primary"]
    n_tests = mult["tests"]
    blocks = [(c, m, c["difference"][m]) for c in report["comparisons"] for m in primary]
    p = np.array([b["p"] for _, _, b in blocks])
    print(f"V0 the family (declared): {n_tests} tests ({len(report['comparisons'])} comparisons x {len(primary)} primary endpoints), "
          f"seeds {grid['seeds'][0]}-{grid['seeds'][1]}, n = {grid['seeds'][1] - grid['seeds'][0] + 1} paired seeds per cell")
    print(f"    {sum(b['significant'] for _, _, b in blocks)} with a 95 % interval excluding 0; {mult['survive']} survive "
          f"Benjamini-Hochberg (q = {mult['q']:g}); {int(np.sum(p <= mult['q'] / n_tests))} survive Bonferroni")
    kinds = list(dict.fromkeys((c["compared"], c["baseline"]) for c in report["comparisons"]))
    for compared, baseline in kinds:
        mine = [(c, m, b) for c, m, b in blocks if (c["compared"], c["baseline"]) == (compared, baseline)]
        print(f"    {compared} - {baseline}: {len(mine)} tests, {sum(b['bh'] for _, _, b in mine)} survive BH "
              f"({sum(b['bh'] and b['mean'] < 0 for _, _, b in mine)} better, {sum(b['bh'] and b['mean'] > 0 for _, _, b in mine)} worse)")
        for metric in primary:
            by_metric = [b for _, m, b in mine if m == metric]
            print(f"        {metric}: {sum(b['bh'] and b['mean'] < 0 for b in by_metric)} better, "
                  f"{sum(b['bh'] and b['mean'] > 0 for b in by_metric)} worse (BH) of {len(by_metric)}")
    cells = {(c["scenario"], c["horizon_s"], c["channel"], c["schedule"], c["inactive_mode"]): c for c in report["cells"]}
    print("V1 channel load (transmitters per slot in range) and packet delivery of each group's cells")
    for group in grid["groups"]:
        key = (group["scenario"], group["horizon_s"], group["channel"])
        parts = []
        for (sc, h, ch, schedule, mode), cell in cells.items():
            if (sc, h, ch) == key:
                name = schedule + (f" {mode}" if mode else "")
                parts.append(f"{name} {cell['load']:.2f} {cell['regime']}, delivery {cell['packet_delivery_ratio']['mean']:.3f}")
        print(f"    {v2_group_name(group)}: " + "; ".join(parts))
    modes = list(dict.fromkeys(c["inactive_mode"] for c in report["comparisons"] if c["inactive_mode"]))
    print("V2 turn-taking or fewer packets? per group: fewer packets = equal load - simultaneous; "
          "turns = alternating - equal load (per inactive mode); better/worse only where BH survives")
    summary = {}
    for group in grid["groups"]:
        where = {k: group[k] for k in ("scenario", "horizon_s", "channel")}
        fewer = v2_tests(report, compared=EQUAL, baseline="simultaneous", **where)[0]
        print(f"  {v2_group_name(group)}")
        for metric in primary:
            print(f"    fewer packets: {v2_value_text(fewer['difference'][metric], metric)} -> {verdict(fewer['difference'][metric])}")
        for mode in modes:
            turns = v2_tests(report, compared="alternating", baseline=EQUAL, inactive_mode=mode, **where)[0]
            for metric in primary:
                print(f"    turns ({mode}): {v2_value_text(turns['difference'][metric], metric)} -> {verdict(turns['difference'][metric])}")
            summary[(v2_group_name(group), mode)] = (
                [m for m in primary if verdict(fewer["difference"][m]) == "better"],
                [m for m in primary if verdict(fewer["difference"][m]) == "worse"],
                [m for m in primary if verdict(turns["difference"][m]) == "better"],
                [m for m in primary if verdict(turns["difference"][m]) == "worse"])
    print("  summary (endpoints surviving BH): fewer packets better / worse; turns at equal load better / worse")
    for (group, mode), (fb, fw, tb, tw) in summary.items():
        print(f"    {group}, {mode}: fewer packets better {fb or '-'}, worse {fw or '-'}; turns better {tb or '-'}, worse {tw or '-'}")
    print("V3 v1's comparison replicated: alternating - simultaneous; the four claims (faster, more accurate, less "
          "distance, fewer near-misses) each better and surviving BH, and energy")
    replicated = 0
    rows = v2_tests(report, compared="alternating", baseline="simultaneous")
    for comp in rows:
        ok = [verdict(comp["difference"][m]) == "better" for m in CLAIMED]
        replicated += all(ok)
        values = "; ".join(v2_value_text(comp["difference"][m], m) for m in primary)
        print(f"    {v2_test_name(comp)}: four claims {ok}, energy {verdict(comp['difference']['energy_j'])}: {values}")
    print(f"    all four claims better (BH): {replicated} of {len(rows)} cells; on the saturated groups (simultaneous load "
          f">= {grid['saturated_at']:g}): " + str(sum(
              all(verdict(c["difference"][m]) == "better" for m in CLAIMED) for c in rows
              if cells[(c["scenario"], c["horizon_s"], c["channel"], "simultaneous", None)]["regime"] == "saturated"))
          + " of " + str(sum(cells[(c["scenario"], c["horizon_s"], c["channel"], "simultaneous", None)]["regime"] == "saturated"
                             for c in rows)))
    print("V4 dense_20 60 s: alternating - simultaneous and alternating - equal load, per channel and inactive mode")
    for comp in [c for c in report["comparisons"] if c["scenario"] == "dense_20" and c["compared"] == "alternating"
                 and c["baseline"] in ("simultaneous", EQUAL)]:
        print(f"    {v2_test_name(comp)}: " + "; ".join(v2_value_text(comp["difference"][m], m) for m in primary))
    for title, compared, baseline in (("V5 the adaptive schedule at equal load", "adaptive", EQUAL),
                                      ("V6 the swarm takes turns against the channel taking turns", "alternating", "simultaneous_tdma")):
        print(f"{title}: {compared} - {baseline}")
        for comp in v2_tests(report, compared=compared, baseline=baseline):
            print(f"    {v2_test_name(comp)}: " + "; ".join(v2_value_text(comp["difference"][m], m) for m in primary))
    print("V7 success (secondary, not in the family): settled fraction difference with Newcombe's paired interval")
    for comp in report["comparisons"]:
        block = comp["difference"]["success"]
        table = block.get("table", {})
        print(f"    {v2_test_name(comp)}: {block['mean']:+.2f} [{block['ci95'][0]:.2f}, {block['ci95'][1]:.2f}]"
              f"{'*' if block['significant'] else ''} (both {table.get('both')}, compared only {table.get('first_only')}, "
              f"baseline only {table.get('second_only')}, neither {table.get('neither')})")
    print("V8 convergence of each cell: settled (Wilson 95 %), Kaplan-Meier median (s, 95 %), means of the endpoints")
    for cell in report["cells"]:
        rate, km = cell["convergence"]["success_rate"], cell["convergence"]["km_median_s"]
        median = "beyond the horizon" if km["median"] is None else f"{km['median']:.1f}"
        ends = ["beyond" if x is None else f"{x:.1f}" for x in km["ci95"]]
        means = cell["metrics"]
        print(f"    {cell['scenario']} {cell['horizon_s']:g} s, {cell['channel']}, {cell['schedule']}"
              f"{' ' + cell['inactive_mode'] if cell['inactive_mode'] else ''}: settled {rate['n_converged']}/{rate['n_episodes']} "
              f"[{rate['ci95'][0]:.2f}, {rate['ci95'][1]:.2f}], KM median {median} [{ends[0]}, {ends[1]}], "
              f"time {means['time_s']['mean']:.1f} s, deviation {means['deviation_m']['mean'] * 100:.1f} cm, "
              f"distance {means['distance_m']['mean']:.1f} m, near-misses {means['near_misses']['mean']:.1f}, "
              f"energy {means['energy_j']['mean']:.0f} J, delivery {cell['packet_delivery_ratio']['mean']:.3f}")
    print("V10 markdown rows quoted by docs/results.md and docs/mechanisms.md: the saturated groups (simultaneous load "
          f">= {grid['saturated_at']:g}), mean [95 %] and BH per endpoint")
    print("| group | test | " + " | ".join(primary) + " |")
    for group in grid["groups"]:
        where = {k: group[k] for k in ("scenario", "horizon_s", "channel")}
        if cells[(*where.values(), "simultaneous", None)]["regime"] != "saturated":
            continue
        rows = [("fewer packets: equal load - simultaneous", v2_tests(report, compared=EQUAL, baseline="simultaneous", **where)[0])]
        rows += [(f"turns: alternating ({mode}) - equal load", v2_tests(report, compared="alternating", baseline=EQUAL,
                                                                        inactive_mode=mode, **where)[0]) for mode in modes]
        rows += [(f"v1's: alternating ({mode}) - simultaneous", v2_tests(report, compared="alternating", baseline="simultaneous",
                                                                         inactive_mode=mode, **where)[0]) for mode in modes]
        for label, comp in rows:
            values = []
            for metric in primary:
                block, scale = comp["difference"][metric], SCALE.get(metric, 1.0)
                digits = 0 if metric == "energy_j" else 1
                values.append(f"{block['mean'] * scale:+.{digits}f} [{block['ci95'][0] * scale:.{digits}f}, "
                              f"{block['ci95'][1] * scale:.{digits}f}]{' BH' if block['bh'] else ''}")
            print(f"| {v2_group_name(group)} | {label} | " + " | ".join(values) + " |")
    print(f"V9 cost: {len(report['cells'])} cells, {report['episodes']} episodes, {report.get('wall_s', float('nan')):.0f} s of wall "
          f"time, {report.get('cpu_s', float('nan')):.0f} CPU-s with {report['workers']} worker(s), "
          f"{report.get('cells_from_cache', 0)} cells read from the cache of an interrupted run; "
          f"sources changed during the run: {report.get('sources_changed_during_run') or 'none'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
