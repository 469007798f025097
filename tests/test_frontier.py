"""swarm-eval frontier: the Pareto front and the beyond-the-frontier test on hand-built points,
the declared study's settings, and a tiny end-to-end run whose frontier is that of its own means."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from experiments import frontier
from experiments.evaluate import main as swarm_eval
from experiments.policies import policy_gains

# -- pareto_front ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "points, front",
    [
        ([], []),
        ([(3.0, 1.0)], [0]),
        ([(1, 5), (2, 3), (3, 4), (4, 1)], [0, 1, 3]),  # (3, 4) is beaten by (2, 3)
        ([(4, 1), (3, 4), (2, 3), (1, 5)], [3, 2, 0]),  # sorted by the first objective, not the input order
        ([(1, 2), (1, 3)], [0]),  # same first objective: the lower second wins
        ([(2, 2), (1, 2)], [1]),  # same second objective: the lower first wins
        ([(1, 2), (1, 2), (3, 0)], [0, 1, 2]),  # duplicates of a front point are all on the front
        ([(2, 2), (2, 2), (1, 1)], [2]),  # duplicates beaten by a distinct point are all off it
        ([(1, 1), (1, 1)], [0, 1]),
        ([(0, float("inf")), (1, 0)], [0, 1]),
        ([(2, 0), (0, 2), (1, 1), (1, 1), (2, 2)], [1, 2, 3, 0]),
    ],
)
def test_pareto_front_known_answers(points, front):
    assert frontier.pareto_front(points) == front


def test_pareto_front_takes_arrays_and_matches_the_definition_on_random_grids():
    rng = np.random.default_rng(19)
    for _ in range(50):
        points = rng.integers(0, 4, size=(int(rng.integers(1, 9)), 2)).astype(float)  # many ties and duplicates
        front = frontier.pareto_front(points)
        pairs = [tuple(p) for p in points]
        for i, p in enumerate(pairs):
            beaten = any(q != p and q[0] <= p[0] and q[1] <= p[1] for q in pairs)
            assert (i in front) == (not beaten), (pairs, front)
        assert front == sorted(front, key=lambda i: (*pairs[i], i))
        # every point off the front is dominated by a point on it
        for i in set(range(len(pairs))) - set(front):
            assert not frontier.beyond_frontier(pairs[i], [pairs[j] for j in front])


@pytest.mark.parametrize("points", [[(1.0, float("nan"))], [(1.0,)], [(1.0, 2.0, 3.0)], [("a", 1.0)], [None]])
def test_pareto_front_refuses_what_is_not_a_pair_of_numbers(points):
    with pytest.raises(ValueError, match=r"points\[0\]"):
        frontier.pareto_front(points)


# -- beyond_frontier ------------------------------------------------------------------------

FRONT = [(1.0, 2.0), (2.0, 1.0)]


@pytest.mark.parametrize(
    "point, beyond",
    [
        ((0.5, 3.0), True),  # less distance than any setting
        ((3.0, 0.5), True),  # lower deviation than any setting
        ((1.5, 1.5), True),  # in the notch between two settings
        ((1.0, 2.0), False),  # equal to a setting: not beyond it
        ((2.0, 2.0), False),
        ((1.0, 3.0), False),  # as far as a setting, and worse
        ((1.0, 1.999), True),
    ],
)
def test_beyond_frontier(point, beyond):
    assert frontier.beyond_frontier(point, FRONT) is beyond
    # the whole set of settings gives the same answer as its frontier
    everything = [*FRONT, (2.5, 2.5), (1.0, 2.0)]
    assert frontier.beyond_frontier(point, everything) is beyond


def test_beyond_an_empty_frontier_and_bad_points():
    assert frontier.beyond_frontier((5.0, 5.0), []) is True
    with pytest.raises(ValueError, match="point"):
        frontier.beyond_frontier((float("nan"), 1.0), FRONT)
    with pytest.raises(ValueError, match=r"front_points\[1\]"):
        frontier.beyond_frontier((1.0, 1.0), [(1.0, 1.0), (2.0,)])


# -- the study ------------------------------------------------------------------------------


def test_the_declared_study_has_thirty_settings_on_the_test_seeds():
    study = frontier.load_study(frontier.DEFAULT_STUDY)
    assert (study.scenario, study.overrides, study.reference) == ("four_nodes_10", (), "potential-field")
    assert study.seeds == range(10000, 10100)
    settings = study.settings()
    assert len(settings) == 30 and [s.index for s in settings] == list(range(30))
    grid = list(itertools.product(study.controllers, study.cruise_speed_mps, study.clearance_m))
    assert [(s.controller, s.cruise_speed_mps, s.clearance_m) for s in settings] == grid
    defaults = [s for s in settings if s.default]
    assert [(s.controller, s.cruise_speed_mps, s.clearance_m) for s in defaults] == [
        ("potential-field", 0.10, 0.12), ("potential-field-cautious", 0.10, 0.12)]
    assert [s.index for s in settings if s.reference] == [defaults[0].index]
    for s in settings:
        name, gains = policy_gains(s.spec)
        assert name == s.controller and (gains.cruise_speed_mps, gains.clearance_m) == (s.cruise_speed_mps, s.clearance_m)
        assert gains.caution_start_m == (0.35 if s.controller == "potential-field-cautious" else 0.0)


STUDY = (Path(__file__).parent / "data" / "tiny_frontier.yml").read_text()


@pytest.mark.parametrize(
    "change, message",
    [
        (("controllers: [potential-field]", "controllers: [zero]"), "'zero' has no gains"),
        (("controllers: [potential-field]", "controllers: [nope]"), "unknown controller 'nope'"),
        (("cruise_speed_mps: [0.06, 0.16]", "cruise_speed_mps: [0.06, fast]"), "frontier.cruise_speed_mps holds 'fast'"),
        (("clearance_m: [0.12]", "clearance_m: []"), "frontier.clearance_m must be a non-empty list"),
        (("  set: {max_cycles: 30}", "  set: {max_cycle: 30}"), "max_cycle"),
        (("  seeds: {first: 10000, count: 3}", "  seeds: 10000"), "test.seeds must be"),
        (("  scenario: one_node_4", "  scenario: one_node_4\n  horizon_s: 3"), "unknown key(s) ['horizon_s']"),
    ],
)
def test_a_bad_study_is_refused_naming_the_key(tmp_path, change, message):
    path = tmp_path / "study.yml"
    path.write_text(STUDY.replace(*change))
    with pytest.raises(ValueError) as info:
        frontier.load_study(path)
    assert message in str(info.value)


# -- end to end -------------------------------------------------------------------------------


def test_cli_end_to_end_writes_its_own_frontier_and_resumes_from_the_cache(tmp_path, capsys):
    study = tmp_path / "study.yml"
    study.write_text(STUDY)
    out, md, figures, cache = tmp_path / "f.json", tmp_path / "f.md", tmp_path / "figs", tmp_path / "cache"
    argv = ["frontier", "--study", str(study), "--episodes", "2", "--json", str(out), "--markdown", str(md),
            "--figures", str(figures), "--cache", str(cache), "--no-progress"]
    assert swarm_eval(argv) == 0
    report = json.loads(out.read_text())
    assert (report["episodes"], report["episodes_declared"], report["complete"]) == (2, 3, False)
    assert (report["seeds"], report["seed_range"], report["horizon_s"]) == ([10000, 10001], "reported test set", 3.0)
    assert report["command"].startswith("swarm-eval frontier --study")
    settings = report["settings"]
    assert [s["spec"] for s in settings] == ["potential-field[cruise_speed_mps=0.06,clearance_m=0.12]",
                                             "potential-field[cruise_speed_mps=0.16,clearance_m=0.12]"]
    for s in settings:
        assert set(s["metrics"]) == set(frontier.METRICS) == {"deviation_m", "near_misses", "collisions", "distance_m"}
        for block in s["metrics"].values():
            assert block["n"] == 2 and len(block["ci95"]) == 2 and block["mean"] is not None
        assert s["converged"]["n_episodes"] == 2 and s["converged"]["interval"] == "wilson"
        assert s["default"] is False and s["reference"] is False
    assert settings[1]["metrics"]["distance_m"]["mean"] > settings[0]["metrics"]["distance_m"]["mean"]
    assert set(report["planes"]) == {"deviation_vs_distance", "near_misses_vs_distance"}
    for name, plane in report["planes"].items():
        assert (plane["x"], plane["y"]) == frontier.PLANES[name]
        points = [(s["metrics"][plane["x"]]["mean"], s["metrics"][plane["y"]]["mean"]) for s in settings]
        assert plane["front"] == frontier.pareto_front(points) and plane["front"]
        assert frontier.frontier_points(report, name) == [points[i] for i in plane["front"]]
        assert all(not frontier.beyond_frontier(p, frontier.frontier_points(report, name)) for p in points)
    table = md.read_text()
    assert "seeds 10000-10001 (reported test set)" in table and "2 of the study's 3 episodes" in table
    assert table.count("| potential-field |") == 2
    assert sorted(p.name for p in figures.iterdir()) == ["deviation_vs_distance.png", "near_misses_vs_distance.png"]
    assert report["chunks_from_cache"] == 0 and len(list(cache.iterdir())) == report["chunks"] == 2

    # a rerun reads every chunk from the cache and reports the same numbers
    assert swarm_eval(argv) == 0
    again = json.loads(out.read_text())
    assert again["chunks_from_cache"] == 2 and again["settings"] == settings and again["planes"] == report["planes"]
    capsys.readouterr()


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--episodes", "4"], "--episodes 4: must be in 1..3"),
        (["--episodes", "0"], "--episodes 0: must be in 1..3"),
        (["--workers", "0"], "--workers 0"),
        (["--json", "out.txt"], "out.txt"),
    ],
)
def test_cli_bad_input_exits_2_before_running(tmp_path, capsys, monkeypatch, extra, message):
    study = tmp_path / "study.yml"
    study.write_text(STUDY)
    monkeypatch.setattr(frontier, "run_frontier", lambda *a, **k: pytest.fail("episodes ran despite bad input"))
    with pytest.raises(SystemExit) as info:
        swarm_eval(["frontier", "--study", str(study), *extra])
    assert info.value.code == 2
    assert message in capsys.readouterr().err
