"""Grid v2 of swarm-eval mechanisms (issue 32): the channel load by its closed form, the equal-load
control, the declared file checked against its own rule, the dry run, v1's success tables
recovered from its JSON, and v1's report pinned byte for byte."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import pytest

from experiments import mechanisms
from experiments import mechanisms_v2 as v2
from experiments import stats as st
from experiments.configs import build_config
from experiments.evaluate import main as swarm_eval

ROOT = Path(__file__).resolve().parents[1]
V1_JSON = ROOT / "docs" / "results" / "mechanisms.json"
V1_MARKDOWN = ROOT / "docs" / "results" / "mechanisms.md"


def test_v1_report_files_are_unchanged_and_the_code_still_writes_them():
    # v1's report stays as published (issue 32): its bytes, and the markdown the shared code makes of its JSON
    assert hashlib.sha256(V1_JSON.read_bytes()).hexdigest() == "3f896f7d4455b43bd8410203a21970cf4d65ebc938cd57ac3b729211663bd91b"
    assert hashlib.sha256(V1_MARKDOWN.read_bytes()).hexdigest() == "0f96f1fd08918ac3d9fe9a2403639c3bc1d364b80f22f49c814428fa676bd95b"
    assert mechanisms.format_markdown(json.loads(V1_JSON.read_text())) == V1_MARKDOWN.read_text()


def test_channel_load_closed_form():
    # 10 robots + 4 beacons at one packet per step, 3 slots, the whole 3.2 x 2 m arena within 2 m (pi 4 > 6.4)
    assert v2.channel_load(14.0, 3, 2.0, 6.4) == pytest.approx(14 / 3)
    # a 0.5 m range covers pi 0.25 / 6.4 of the arena
    assert v2.channel_load(14.0, 3, 0.5, 6.4) == pytest.approx(math.pi * 0.25 / 6.4 * 14 / 3)
    with pytest.raises(ValueError, match="slots_per_step >= 1"):
        v2.channel_load(14.0, 0, 2.0, 6.4)


def test_config_load_counts_active_and_inactive_robots_and_beacons():
    aloha3 = [("radio_mac", "aloha"), ("radio_slots_per_step", 3)]
    simultaneous = build_config("four_nodes_10", [("activation", "simultaneous"), *aloha3])
    assert v2.packets_per_step(simultaneous) == pytest.approx(14.0)
    # alternating, inactive robots at 2.5 Hz: 0.1 * (10 * (10/4 + 2.5 * 3/4) + 40) = 8.375 packets per step (issue 32's 8.4)
    alternating = build_config("four_nodes_10", [("activation", "alternating"), ("radio_inactive_tx_hz", 2.5), *aloha3])
    assert v2.packets_per_step(alternating) == pytest.approx(8.375)
    assert v2.config_channel_load(alternating) == pytest.approx(8.375 / 3)
    quiet = build_config("four_nodes_10", [("activation", "simultaneous"), ("radio_beacons_share_channel", False), *aloha3])
    assert v2.packets_per_step(quiet) == pytest.approx(10.0)
    assert v2.config_channel_load(build_config("four_nodes_10")) is None  # the ideal channel has no slots


def test_equal_load_rate_loads_the_channel_as_alternation_does():
    assert v2.equal_load_tx_hz(4, 0.25) == pytest.approx(4.375)
    assert v2.equal_load_tx_hz(4, 1.0) == pytest.approx(10.0) and v2.equal_load_tx_hz(1, 0.0) == pytest.approx(10.0)
    grid = v2.load_grid_v2()
    for scenario, horizon, channel in grid.groups:
        loads = {cell.schedule: v2.config_channel_load(grid.config(cell)) for cell in grid.cells()
                 if (cell.scenario, cell.horizon_s, cell.channel) == (scenario, horizon, channel)}
        assert loads["simultaneous_equal_load"] == pytest.approx(loads["alternating"])
        assert loads["simultaneous_equal_load"] < loads["simultaneous"] == pytest.approx(loads["simultaneous_tdma"])


def test_the_declared_grid_is_what_its_rule_and_axes_call_for():
    grid = v2.load_grid_v2()
    assert grid.seeds == range(10200, 10220) and grid.q == 0.05 and grid.duty == 0.25
    assert set(grid.primary) == set(v2.ENDPOINTS) and grid.secondary == ("success",)
    # the rule: simultaneous load >= 2 transmitters per slot picks ALOHA 5 and 3 for 10 robots, 10/5/3 for 20
    assert len(grid.groups) == 11 and ("dense_20", 60.0, "aloha10") in grid.groups
    assert ("four_nodes_10", 60.0, "aloha10") not in grid.groups
    assert len(grid.cells()) == 11 * (3 + 2 * 3)
    assert len(grid.declared_tests()) == 11 * (4 * 3 + 1)
    tdma = grid.config(next(c for c in grid.cells() if c.schedule == "simultaneous_tdma" and c.channel == "aloha3"))
    assert str(tdma.radio.radio_mac.value) == "tdma" and tdma.radio.radio_slots_per_step == 3
    equal = grid.config(next(c for c in grid.cells() if c.schedule == "simultaneous_equal_load"))
    assert equal.radio.radio_active_tx_hz == pytest.approx(4.375) and str(equal.activation.activation.value) == "simultaneous"


@pytest.mark.parametrize("edit, words", [
    (lambda t: t.replace("  - {scenario: dense_20, horizon_s: 60, channel: aloha10}", ""), "are not the candidates"),
    (lambda t: t.replace("    - energy_j ", "    # energy_j "), "endpoints.primary"),
    (lambda t: t.replace("method: benjamini-hochberg", "method: bonferroni"), "multiplicity"),
    (lambda t: t.replace("version: 2", "version: 3"), "version"),
    (lambda t: t.replace("aloha3: tdma3}", "aloha3: tdma5}"), "radio_slots_per_step"),
])
def test_a_grid_that_breaks_its_declaration_is_refused(tmp_path, edit, words):
    path = tmp_path / "v2.yml"
    path.write_text(edit(v2.DEFAULT_GRID_V2.read_text()))
    with pytest.raises(ValueError, match=words):
        v2.load_grid_v2(path)


def test_dry_run_lists_cells_loads_tests_and_hours(capsys):
    assert swarm_eval(["mechanisms", "--grid", str(v2.DEFAULT_GRID_V2), "--dry-run", "--workers", "2"]) == 0
    out = capsys.readouterr().out
    assert "four_nodes_10 60 s aloha3 simultaneous -: load 4.67, saturated" in out
    assert "four_nodes_10 60 s aloha3 simultaneous_equal_load -: load 2.79, near-saturated" in out
    assert "dense_20 60 s aloha3: alternating - simultaneous_equal_load hold" in out
    assert "715 tests under Benjamini-Hochberg, q = 0.05" in out and "h of wall time with 2 worker(s)" in out


def test_a_v2_grid_refuses_the_v1_only_options(capsys):
    for extra in (["--only", "four_nodes_10:60"], ["--seed", "10300"], ["--figures", "figs"]):
        with pytest.raises(SystemExit) as exit_info:
            swarm_eval(["mechanisms", "--grid", str(v2.DEFAULT_GRID_V2), *extra])
        assert exit_info.value.code == 2
        assert "a v2 grid" in capsys.readouterr().err


def test_paired_table_is_recovered_from_a_t_interval_of_flags():
    first = [1, 1, 1, 0, 0, 1, 0, 1, 1, 0, 1, 1]
    second = [1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1]
    block = st.paired_difference(first, second)
    table = v2.paired_table_from_v1(block, sum(first), sum(second))
    assert table == (3, 5, 1, 3)  # both, first only, second only, neither
    with pytest.raises(ValueError, match="no 2 x 2 table"):
        v2.paired_table_from_v1({**block, "mean": block["mean"] + 0.01}, sum(first), sum(second))


def test_every_v1_success_difference_gets_a_newcombe_interval_within_one():
    rows = v2.v1_success_rows(json.loads(V1_JSON.read_text()))
    assert len(rows) == 330
    for row in rows:
        a, b, c, d = row["table"]
        assert a + b + c + d == row["n"] and (a + b, a + c) == row["settled"]
        low, high = row["newcombe_ci95"]
        assert -1.0 <= low <= row["difference"] <= high <= 1.0
    # issue 32's example of a t-interval leaving [-1, 1]: +0.85 [0.62, 1.08]
    assert any(abs(r["difference"] - 0.85) < 1e-9 and r["t_ci95"][1] > 1.0 for r in rows)


def test_the_v1_success_page_is_its_generator_output():
    page = ROOT / "docs" / "results" / "mechanisms_v1_success.md"
    assert page.read_text() == v2.v1_success_markdown(json.loads(V1_JSON.read_text())), \
        "regenerate: PYTHONPATH=. python tools/mechanisms_claims.py --success-markdown docs/results/mechanisms_v1_success.md"


def test_the_claims_tool_reproduces_the_issues_counts(capsys):
    import importlib.util

    spec = importlib.util.spec_from_file_location("mechanisms_claims", ROOT / "tools" / "mechanisms_claims.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert tool.main([]) == 0
    out = capsys.readouterr().out
    # issue 32's counts, recomputed from docs/results/mechanisms.json (BH post hoc)
    assert "1980 tests (330 comparisons x 6 metrics); 1345 with a 95 % interval excluding 0; 1302 survive " \
           "Benjamini-Hochberg (q = 0.05); 932 survive Bonferroni" in out
    assert "all four claims significantly better: 8 of 15 cells (7 of 15 surviving BH)" in out


TINY_V2 = """\
version: 2
policy: potential-field
seeds: {first: 1000, count: 3}
saturation: {saturated_at: 4.0, near_saturated_at: 2.0}
candidates:
  scenarios: [{scenario: four_nodes_10, horizon_s: 0.5}]
  channels: [aloha10, aloha3]
groups: [{scenario: four_nodes_10, horizon_s: 0.5, channel: aloha3}]
channels:
  aloha10: {radio_mac: aloha, radio_slots_per_step: 10}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
  tdma3: {radio_mac: tdma, radio_slots_per_step: 3}
controls: {simultaneous_tdma: {aloha3: tdma3}}
inactive_modes: {hold: {inactive_mode: hold}}
inactive_tx_duty: 0.25
tests:
  - {compared: alternating, baseline: simultaneous}
  - {compared: alternating, baseline: simultaneous_equal_load}
  - {compared: simultaneous_equal_load, baseline: simultaneous}
endpoints: {primary: [time_s, deviation_m, distance_m, near_misses, energy_j], secondary: [success]}
multiplicity: {method: benjamini-hochberg, q: 0.05}
"""


def test_the_v2_report_pairs_the_declared_cells_and_corrects_over_its_tests(tmp_path):
    path = tmp_path / "tiny_v2.yml"
    path.write_text(TINY_V2)
    grid = v2.load_grid_v2(path)
    assert len(grid.cells()) == 5 and len(grid.declared_tests()) == 3
    report = mechanisms.run_grid_v2(grid, progress=False)
    cells = {(c["schedule"], c["inactive_mode"]): c for c in report["cells"]}
    assert cells[("simultaneous", None)]["load"] == pytest.approx(14 / 3)
    assert cells[("simultaneous_equal_load", None)]["load"] == pytest.approx(cells[("alternating", "hold")]["load"])
    assert cells[("simultaneous_tdma", None)]["channel"] == "aloha3"  # the group's; its config is tdma3
    # each difference is the difference of the two cells' means (same seeds, paired)
    for comp in report["comparisons"]:
        mine = cells[(comp["compared"], comp["inactive_mode"] if comp["compared"] == "alternating" else None)]
        base = cells[(comp["baseline"], None)]
        for name in ("deviation_m", "distance_m", "energy_j"):
            expected = mine["metrics"][name]["mean"] - base["metrics"][name]["mean"]
            assert comp["difference"][name]["mean"] == pytest.approx(expected, abs=1e-9)
            assert 0.0 <= comp["difference"][name]["p"] <= 1.0
        assert comp["difference"]["success"]["method"] == st.NEWCOMBE_METHOD
        assert "bh" not in comp["difference"]["success"]  # secondary: outside the family
    assert report["multiplicity"]["tests"] == 3 * 5
    p = [c["difference"][m]["p"] for c in report["comparisons"] for m in grid.primary]
    assert report["multiplicity"]["survive"] == int(st.benjamini_hochberg(p).sum())
    text = v2.format_markdown_v2(report, json.loads(V1_JSON.read_text()))
    assert "## four_nodes_10 0.5 s, aloha3" in text and "| alternating - simultaneous_equal_load | hold |" in text
    assert "## Grid v1's success fractions with an interval for paired proportions" in text


def test_the_cli_runs_a_v2_grid_writes_its_report_and_resumes_from_the_cache(tmp_path, capsys):
    path = tmp_path / "tiny_v2.yml"
    path.write_text(TINY_V2)
    out_json, out_md, cache = tmp_path / "v2.json", tmp_path / "v2.md", tmp_path / "cache"
    argv = ["mechanisms", "--grid", str(path), "--cache", str(cache), "--json", str(out_json), "--markdown", str(out_md),
            "--no-progress"]
    assert swarm_eval(argv) == 0
    report = json.loads(out_json.read_text())
    assert report["grid"]["version"] == 2 and report["cells_from_cache"] == 0 and len(report["cells"]) == 5
    assert report["multiplicity"]["tests"] == 15 and report["provenance"]["source_sha256_16"]
    assert report["wall_s"] > 0 and report["cpu_s"] > 0
    # the markdown is the formatter's text of the JSON written beside it, v1's success section included
    assert out_md.read_text() == v2.format_markdown_v2(report, json.loads(V1_JSON.read_text()))
    assert len(list(cache.glob("*.json"))) == 5
    # a second run reads every cell from the cache and gives the same numbers
    assert swarm_eval(argv) == 0
    again = json.loads(out_json.read_text())
    assert again["cells_from_cache"] == 5
    assert again["comparisons"] == report["comparisons"] and again["cells"] == report["cells"]
    assert "5 of 5 cells read from the cache" in out_md.read_text()
    # the claims tool reads the v2 JSON: its counts are the report's
    tool = _claims_tool()
    capsys.readouterr()
    assert tool.main(["--v2", str(out_json)]) == 0
    out = capsys.readouterr().out
    assert (f"15 tests (3 comparisons x 5 primary endpoints), seeds 1000-1002, n = 3 paired seeds per cell" in out
            and f"{report['multiplicity']['survive']} survive Benjamini-Hochberg (q = 0.05)" in out)
    assert "four_nodes_10 0.5 s, aloha3, hold: fewer packets better" in out


def _claims_tool():
    import importlib.util

    spec = importlib.util.spec_from_file_location("mechanisms_claims", ROOT / "tools" / "mechanisms_claims.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


def test_a_v2_verdict_needs_bh_and_smaller_is_better():
    tool = _claims_tool()
    assert tool.verdict({"mean": -2.0, "bh": True}) == "better"
    assert tool.verdict({"mean": 3.0, "bh": True}) == "worse"
    assert tool.verdict({"mean": -2.0, "bh": False, "significant": True}) == "no BH difference"


def test_the_published_v2_report_is_its_json_formatted_and_counts_its_declared_family():
    report = json.loads((ROOT / "docs" / "results" / "mechanisms_v2.json").read_text())
    page = (ROOT / "docs" / "results" / "mechanisms_v2.md").read_text()
    assert page == v2.format_markdown_v2(report, json.loads(V1_JSON.read_text()))
    grid = v2.load_grid_v2()
    assert report["grid"]["seeds"] == [grid.seeds.start, grid.seeds.stop - 1] and len(report["cells"]) == len(grid.cells())
    # BH over exactly the declared family, recomputed from the stored p-values
    p = [c["difference"][m]["p"] for c in report["comparisons"] for m in grid.primary]
    assert len(p) == report["multiplicity"]["tests"] == 715
    assert report["multiplicity"]["survive"] == int(st.benjamini_hochberg(p, q=grid.q).sum())
    assert not report["sources_changed_during_run"]
