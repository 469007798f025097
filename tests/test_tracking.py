"""The trajectory-tracking experiment (``experiments/tracking/``, ``swarm-tracking``)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from experiments.jobs import run_jobs
from experiments.tracking import episodes, grid, references
from experiments.tracking.cli import main

# Short single-robot episodes: 25 s with the first 10 s (turn-around, RLS and gain transient)
# left out, so 15 s = half a lap of the circle is scored.
SHORT = episodes.Settings(duration_s=25.0, settle_s=10.0, formation_duration_s=4.0, formation_settle_s=2.0)


def _scores(result: dict) -> dict:
    return {k: v for k, v in result.items() if k != "cpu_s"}


def test_reduced_run_writes_all_three_trajectories(tmp_path, capsys):
    out = tmp_path / "tracking.json"
    argv = [
        "--json", str(out), "--episodes", "1", "--formation-episodes", "1",
        "--uncertainties", "0.2", "--disturbances", "0.3",
        "--duration-s", "6", "--settle-s", "2", "--formation-duration-s", "3", "--formation-settle-s", "1",
        "--no-extras", "--no-progress",
    ]
    assert main(argv) == 0
    doc = json.loads(out.read_text())
    rows = doc["rows"]
    assert {r["trajectory"] for r in rows} == set(grid.TRAJECTORIES)
    assert len(rows) == len(grid.TRAJECTORIES) * len(grid.LOW_LEVELS)
    for row in rows:
        assert {r["low_level"] for r in rows if r["trajectory"] == row["trajectory"]} == set(grid.LOW_LEVELS)
        assert (row["uncertainty"], row["disturbance"]) == (0.2, 0.3)
        stat = row["error_pct"]
        assert math.isfinite(stat["mean"]) and stat["mean"] > 0
        low, high = stat["ci95"]
        assert low <= stat["mean"] <= high
        assert row["n_episodes"] == 1
    formation = [r for r in rows if r["trajectory"] == "formation"]
    assert all(r["controller"] in ("potential-field", "pursuit") for r in formation)
    for row in rows:  # the final RLS estimates of single-robot runs, where the RLS is in use
        adaptive = row["trajectory"] != "formation" and row["low_level"] != "nominal"
        assert ("estimate_ratio" in row) == adaptive
        if adaptive:
            assert set(row["estimate_ratio"]) == set(episodes.ESTIMATES)
            assert all(0 < stat["mean"] < 5 for stat in row["estimate_ratio"].values())
    assert doc["meta"]["characteristic_length_m"] == {"circle": 0.5, "figure_eight": 0.5, "formation": 0.35}
    assert doc["meta"]["command"].startswith("swarm-tracking --json")
    assert (doc["meta"]["seed"], doc["meta"]["seed_range"]) == (10000, "reported test set")
    printed = capsys.readouterr().out
    assert "circle" in printed and "figure_eight" in printed and "formation" in printed


def test_adaptive_low_level_beats_nominal_under_mismatch_and_disturbance():
    # With 20 % mismatch and 30 % disturbance the nominal low level (feedforward on nominal
    # parameters + P feedback) leaves a steady turn-rate error of about bias / (b + k_p), which
    # the outer law can only cancel with a standing cross-track offset; the sliding surface's
    # integral of the adaptive low level removes it.  The full grid (20 seeds, 30 s scored)
    # gives adaptive / nominal = 0.08-0.58 per seed on the circle (mean 0.24); 0.8 on the mean
    # of 3 seeds leaves room for the shorter episodes here, and a broken integral (ratio ~1)
    # still fails.
    seeds = range(3)
    nominal = [episodes.run_single("circle", 0.2, 0.3, "nominal", s, settings=SHORT)["error_m"] for s in seeds]
    adaptive = [episodes.run_single("circle", 0.2, 0.3, "adaptive", s, settings=SHORT)["error_m"] for s in seeds]
    assert np.mean(adaptive) / np.mean(nominal) < 0.8
    assert all(a < n for a, n in zip(adaptive, nominal))


def test_recorded_estimates_are_final_rls_estimate_over_truth():
    # 20 % mismatch, no disturbance, 25 s of the circle.  Cruising excites the drags, which the
    # RLS pins down (measured within 1.3 % over seeds 0-3); the inertias are excited only by the
    # start, so they stay where the turn-around left them (measured 0.87-1.12).
    result = episodes.run_single("circle", 0.2, 0.0, "adaptive", 1, settings=SHORT)
    ratios = dict(zip(episodes.ESTIMATES, result["estimate_ratio"]))
    assert len(ratios) == 4
    np.testing.assert_allclose([ratios["linear_drag"], ratios["angular_drag"]], 1.0, atol=0.02)
    assert all(0.75 < ratios[name] < 1.3 for name in ("mass", "moment"))


def test_low_levels_agree_without_mismatch_or_disturbance():
    # The gap above must come from the mismatch: on the nominal plant every low level reduces
    # to feedforward + the same P feedback, so the tracking errors agree closely.
    errors = [episodes.run_single("circle", 0.0, 0.0, ll, 0, settings=SHORT)["error_m"] for ll in grid.LOW_LEVELS]
    assert max(errors) / min(errors) < 1.1


@pytest.mark.parametrize("trajectory, bound_pct", [("circle", 1.0), ("figure_eight", 1.5)])
def test_outer_law_alone_tracks_with_kinematic_dynamics(trajectory, bound_pct):
    # Sanity of the outer law: the ideal kinematic model leaves only the discretisation floor
    # (0.29 % on the circle, 0.44 % on the figure-eight over 20 seeds).
    result = episodes.run_single(trajectory, 0.0, 0.0, "kinematic", 3, dynamics="kinematic", settings=SHORT)
    assert result["error_pct"] < bound_pct
    assert result["contour_pct"] <= result["error_pct"] + 1e-9


@pytest.mark.parametrize("name", ["circle", "figure_eight"])
def test_reference_feedforward_matches_its_path(name):
    reference = references.REFERENCES[name]
    t = np.linspace(0.0, 40.0, 40_001)
    s = reference.state(t)
    dt = t[1] - t[0]
    velocity = np.gradient(np.stack([s.x, s.y], axis=1), dt, axis=0)
    heading_rate = np.gradient(np.unwrap(s.theta), dt)
    inner = slice(1, -1)
    assert np.allclose(velocity[inner, 0], (s.v * np.cos(s.theta))[inner], atol=1e-6)
    assert np.allclose(velocity[inner, 1], (s.v * np.sin(s.theta))[inner], atol=1e-6)
    assert np.allclose(heading_rate[inner], s.omega[inner], atol=1e-5)
    assert np.max(reference.path_distance(np.stack([s.x, s.y], axis=1))) < 2e-4
    assert s.v.max() < 0.8 * 0.2  # headroom below the robot's speed limit for the feedback


def test_a_run_is_deterministic_and_independent_of_workers():
    settings = episodes.Settings(duration_s=6.0, settle_s=2.0)
    job = grid.TrackingJob("figure_eight", 0.2, 0.3, "adaptive", 5, settings=settings)
    other = grid.TrackingJob("figure_eight", 0.2, 0.3, "adaptive", 6, settings=job.settings)
    first, again = _scores(grid.run_job(job)), _scores(grid.run_job(job))
    assert first == again
    assert _scores(grid.run_job(other)) != first
    parallel = [_scores(r) for r in run_jobs([job, other], 2, progress=False, worker=grid.run_job)]
    assert parallel[0] == first and parallel[1] == _scores(grid.run_job(other))


def test_ratio_to_nominal_pairs_seeds():
    jobs = [grid.TrackingJob("circle", 0.2, 0.3, ll, s) for ll in ("nominal", "adaptive") for s in (0, 1)]
    errors = {("nominal", 0): 2.0, ("nominal", 1): 4.0, ("adaptive", 0): 1.0, ("adaptive", 1): 3.0}
    results = []
    for job in jobs:
        e = errors[(job.low_level, job.seed)]
        results.append({"error_m": e, "error_pct": 200 * e, "max_error_pct": 300 * e, "contour_pct": 100 * e})
    rows = {r["low_level"]: r for r in grid.aggregate(jobs, results)["rows"]}
    # per seed 1/2 and 3/4, not mean(adaptive) / mean(nominal) = 2/3
    assert rows["adaptive"]["ratio_to_nominal"]["mean"] == pytest.approx(0.625)
    assert "ratio_to_nominal" not in rows["nominal"]
    assert rows["adaptive"]["error_pct"]["mean"] == pytest.approx(400.0)
    assert rows["nominal"]["within_5pct"] == 0.0
