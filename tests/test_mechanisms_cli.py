"""swarm-eval mechanisms on a tiny grid: the cells the rules call for, paired differences that
are the differences of the cells' own numbers, a cache that resumes, and clear errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from experiments import mechanisms
from experiments.evaluate import main as swarm_eval

TINY = (Path(__file__).parent / "data" / "tiny_mechanisms.yml").read_text()
"""A tiny grid: 8 cells, 16 episodes of 15 steps."""


@pytest.fixture()
def grid_file(tmp_path):
    path = tmp_path / "grid.yml"
    path.write_text(TINY)
    return path


def test_cells_skip_the_repeats_and_configs_follow_the_axes(grid_file):
    grid = mechanisms.load_grid(grid_file)
    cells = grid.cells()
    # ideal: 1 duty x 2 modes alternating + 1 simultaneous; aloha3: 2 duties x 2 modes + 1
    assert len(cells) == (2 + 1) + (4 + 1)
    assert sum(c.schedule == "simultaneous" for c in cells) == 2
    cell = next(c for c in cells if c.channel == "aloha3" and c.duty == 0.25 and c.inactive_mode == "hold")
    config = grid.config(cell)
    assert config.radio.radio_slots_per_step == 3 and config.radio.radio_inactive_tx_hz == 2.5
    assert config.activation.inactive_mode.value == "hold" and config.episode.max_cycles == 15


def test_the_report_pairs_each_cell_with_its_simultaneous_cell(grid_file, tmp_path):
    out, md, figures, cache = tmp_path / "m.json", tmp_path / "m.md", tmp_path / "fig", tmp_path / "cache"
    args = ["mechanisms", "--grid", str(grid_file), "--json", str(out), "--markdown", str(md),
            "--figures", str(figures), "--cache", str(cache), "--no-progress"]
    assert swarm_eval(args) == 0
    report = json.loads(out.read_text())
    cells = {(c["channel"], c["duty"], c["inactive_mode"], c["schedule"]): c for c in report["cells"]}
    for comparison in report["comparisons"]:
        base = cells[(comparison["channel"], 1.0, "scale0.25", "simultaneous")]
        mine = cells[(comparison["channel"], comparison["duty"], comparison["inactive_mode"], comparison["schedule"])]
        for metric, block in comparison["difference"].items():
            # the mean of paired differences is the difference of the means
            assert block["mean"] == pytest.approx(mine["metrics"][metric]["mean"] - base["metrics"][metric]["mean"], abs=1e-12)
            assert block["n"] == 2
    assert len(report["comparisons"]) == 6
    ideal = cells[("ideal", 1.0, "scale0.25", "simultaneous")]
    assert ideal["packet_delivery_ratio"]["mean"] == 1.0 and ideal["age_of_information_s"]["mean"] == 0.0
    assert "| aloha3 | 0.25 | hold |" in md.read_text()
    assert sorted(p.name for p in figures.iterdir()) == ["one_node_4_1.5s_alternating.png"]
    assert len(list(cache.iterdir())) == 8  # one file per cell
    # a rerun reads every cell from the cache: the same report
    again = tmp_path / "again.json"
    assert swarm_eval([*args[:3], "--json", str(again), "--cache", str(cache), "--no-progress"]) == 0
    rerun = json.loads(again.read_text())
    assert rerun["comparisons"] == report["comparisons"]
    assert (report["cells_from_cache"], rerun["cells_from_cache"]) == (0, 8)
    # a damaged entry (half a file; numbers changed after they were stored) is computed again, not trusted
    entries = sorted(cache.iterdir())
    entries[0].write_text(entries[0].read_text()[:40])
    tampered = json.loads(entries[1].read_text())
    first_metric = next(iter(tampered["numbers"]))
    tampered["numbers"][first_metric][0] += 1.0
    entries[1].write_text(json.dumps(tampered))
    third = tmp_path / "third.json"
    assert swarm_eval([*args[:3], "--json", str(third), "--cache", str(cache), "--no-progress"]) == 0
    repaired = json.loads(third.read_text())
    assert repaired["cells_from_cache"] == 6 and repaired["comparisons"] == report["comparisons"]


@pytest.mark.parametrize("edit, words", [
    (("schedules: [alternating, simultaneous]", "schedules: [alternating]"), "must include 'simultaneous'"),
    (("seeds: {first: 1000, count: 2}", "seeds: {first: 1000, count: 1}"), "seeds must be"),
    (("radio_slots_per_step: 3", "radio_slots_per_step: 0"), "radio_slots_per_step"),
    (("policy: potential-field", "policy: no-such-controller"), "policy"),
])
def test_a_bad_grid_exits_2_naming_what_is_wrong(grid_file, capsys, edit, words):
    grid_file.write_text(TINY.replace(*edit))
    with pytest.raises(SystemExit) as stop:
        swarm_eval(["mechanisms", "--grid", str(grid_file)])
    assert stop.value.code == 2
    assert words in capsys.readouterr().err
