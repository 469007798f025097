"""tools/stage_profile.py: the stage accounting adds up, nesting is exclusive, the engine is restored."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

import swarm_env
from swarm_env import sensors, vector

_SPEC = importlib.util.spec_from_file_location(
    "stage_profile", Path(__file__).resolve().parents[1] / "tools" / "stage_profile.py"
)
stage_profile = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(stage_profile)


class _FakeClock:
    """A perf_counter that moves only when the code under test says it works."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now

    def work(self, seconds: float) -> None:
        self.now += seconds


def test_nested_stages_are_exclusive_and_the_physics_stage_keeps_what_it_calls(monkeypatch):
    fake = _FakeClock()
    monkeypatch.setattr(stage_profile.time, "perf_counter", fake)
    clock = stage_profile.StageClock()
    sensing = clock.timed("sensors", lambda: fake.work(1.0))
    radio_inside = clock.timed("radio", lambda: fake.work(0.25))

    def sensors_with_radio() -> None:
        fake.work(2.0)
        radio_inside()

    outer = clock.timed("sensors", sensors_with_radio)
    physics = clock.timed("physics substeps", lambda: (fake.work(3.0), sensing()))

    def step() -> None:
        fake.work(0.5)
        outer()
        sensing()
        physics()

    sensing()  # outside a step: not counted
    clock.timed_root(step)()
    seconds = dict(clock.seconds)
    assert seconds["radio"] == pytest.approx(0.25)
    assert seconds["sensors"] == pytest.approx(2.0 + 1.0)  # the radio call inside is not the sensors'
    assert seconds["physics substeps"] == pytest.approx(4.0)  # the sensing call inside stays physics
    assert seconds["other"] == pytest.approx(0.5)
    assert seconds["total (profiled)"] == pytest.approx(7.75)


def test_columns_add_up_and_the_engine_is_restored(tmp_path, capsys):
    original = (vector.sense_table, vector.SwarmVectorEnv.step, vector.SwarmVectorEnv._measure, swarm_env.proximity.query)
    out = tmp_path / "stages.json"
    stage_profile.main(["--robots", "3", "--copies", "1", "2", "--seconds", "0.05", "--json", str(out)])
    assert (vector.sense_table, vector.SwarmVectorEnv.step, vector.SwarmVectorEnv._measure,
            swarm_env.proximity.query) == original
    assert vector.sense_table is sensors.sense_table
    data = json.loads(out.read_text())
    assert [c["copies"] for c in data["columns"]] == [1, 2]
    for column in data["columns"]:
        us = column["us_per_copy_step"]
        assert set(us) == set(stage_profile.ROWS)
        parts = [us[s] for s in stage_profile.ROWS if s != stage_profile.C_STEP and not s.startswith("total")]
        assert sum(parts) == pytest.approx(us["total (profiled)"], rel=1e-9)
        assert 0 < us[stage_profile.C_STEP] < us["physics substeps"]
        assert us["sensors"] > 0 and us["proximity"] > 0 and us["observation"] > 0 and us["metrics"] > 0
        assert us["radio"] == 0  # the ideal channel has no radio stage
    table = capsys.readouterr().out
    assert "| us per copy-step (N = 3) | x1 | x2 |" in table and "| of which pymunk C step |" in table


def test_a_radio_channel_shows_in_the_radio_stage():
    column = stage_profile.profile_column(3, 2, "exact", 0.05, {"radio_mac": "tdma", "radio_slots_per_step": 10})
    assert column["us_per_copy_step"]["radio"] > 0


def test_a_function_renamed_by_a_refactor_is_skipped_and_named(monkeypatch, capsys):
    monkeypatch.setitem(stage_profile.STAGES, "sensors",
                        ("swarm_env.sensors:no_such_function", "swarm_env.nowhere:f", "swarm_env.sensors:sense_table"))
    stage_profile.main(["--robots", "2", "--copies", "1", "--seconds", "0.02"])
    printed = capsys.readouterr().out
    assert "swarm_env.sensors:no_such_function" in printed and "swarm_env.nowhere:f" in printed
    assert vector.sense_table is sensors.sense_table


def test_every_listed_stage_function_exists_in_the_engine():
    """A refactor that moves a stage's function (as _SpaceDriver took World's reads) must update
    the table, or its time silently falls into the caller's stage or 'other'."""
    with stage_profile.Instrumented(stage_profile.StageClock()) as instrumented:
        missing = list(instrumented.missing)
    assert missing == []
