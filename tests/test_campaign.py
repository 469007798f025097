"""tools/campaign.py: lanes take the first free item of the plan, hand on the hours left, skip an
item that had nothing to do until other work ran, never retry a failed item, and interrupt their
children (SIGINT, so they checkpoint) when the campaign is stopped."""

from __future__ import annotations

import importlib.util
import os
import signal
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]


def _campaign():
    spec = importlib.util.spec_from_file_location("campaign", ROOT / "tools" / "campaign.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


campaign = _campaign()


def _item(name: str, record: Path, sleep_s: float, status: int = 0, parallel: bool = False,
          later_sleep_s: float | None = None) -> dict:
    """An item whose command appends 'name max_hours' to ``record``, sleeps ``sleep_s`` (on later
    launches ``later_sleep_s``, if given: the work is done by then), and exits ``status``."""
    later = sleep_s if later_sleep_s is None else later_sleep_s
    code = (f"import sys, time; path = {str(record)!r}; import os; "
            f"before = open(path).read().split() if os.path.exists(path) else []; "
            f"open(path, 'a').write({name!r} + ' ' + sys.argv[-1] + '\\n'); "
            f"time.sleep({later} if {name!r} in before else {sleep_s}); sys.exit({status})")
    return {"name": name, "command": [sys.executable, "-c", code], "parallel": parallel}


def _plan(tmp_path: Path, items: list[dict], **rules) -> object:
    path = tmp_path / "plan.yml"
    path.write_text(yaml.safe_dump({"items": items, "nice": 0, **rules}))
    return campaign.load_plan(path)


def _runs(record: Path) -> list[tuple[str, float]]:
    return [(name, float(hours)) for name, hours in (line.split() for line in record.read_text().splitlines())]


def test_a_lane_freed_early_takes_the_next_item_with_the_hours_left(tmp_path):
    record = tmp_path / "record.txt"
    plan = _plan(tmp_path, [_item("search", record, 0.05), _item("study", record, 1.2, later_sleep_s=0.0),
                            _item("other", record, 0.05)], idle_s=0.5, min_hours=0.0)
    lines: list[str] = []
    status = campaign.run_campaign(plan, time.time() + 3 * 3600 - 30, 2, tmp_path / "logs", poll_s=0.05, echo=lines.append)
    assert status == 0
    runs = _runs(record)
    names = [name for name, _ in runs]
    # the search and the study start at once; the search ends with nothing to do (within idle_s),
    # so its lane takes 'other', which ends as quickly; when the study ends after real work, all
    # three are tried once more, have nothing to do, and the campaign ends
    assert sorted(names[:2]) == ["search", "study"] and names[2] == "other"
    assert sorted(names[3:]) == ["other", "search", "study"]
    assert {hours for _, hours in runs} <= {2.98, 2.99}  # the hours left (2.9917 at the start), rounded down
    assert len(list((tmp_path / "logs").iterdir())) == len(runs)


def test_a_failed_item_is_not_retried_and_the_campaign_says_so(tmp_path):
    record = tmp_path / "record.txt"
    plan = _plan(tmp_path, [_item("broken", record, 0.0, status=3)], idle_s=0.0, min_hours=0.0)
    lines: list[str] = []
    assert campaign.run_campaign(plan, time.time() + 3600, 2, tmp_path / "logs", poll_s=0.05, echo=lines.append) == 1
    assert [name for name, _ in _runs(record)] == ["broken"]
    assert "failed: broken" in lines[-1]


def test_a_parallel_item_runs_in_every_lane_and_a_plain_one_in_one(tmp_path):
    record = tmp_path / "record.txt"
    plan = _plan(tmp_path, [_item("study", record, 0.3, parallel=True)], idle_s=10.0, min_hours=0.0)
    campaign.run_campaign(plan, time.time() + 3600, 2, tmp_path / "logs", poll_s=0.05, echo=lambda line: None)
    assert [name for name, _ in _runs(record)] == ["study", "study"]  # both lanes, then idle: not again
    record.unlink()
    plan = _plan(tmp_path, [_item("search", record, 0.3)], idle_s=10.0, min_hours=0.0)
    campaign.run_campaign(plan, time.time() + 3600, 2, tmp_path / "logs", poll_s=0.05, echo=lambda line: None)
    assert [name for name, _ in _runs(record)] == ["search"]


def test_nothing_starts_with_less_than_min_hours_left(tmp_path):
    record = tmp_path / "record.txt"
    plan = _plan(tmp_path, [_item("study", record, 0.0)], min_hours=0.25)
    lines: list[str] = []
    assert campaign.run_campaign(plan, time.time() + 0.2 * 3600, 2, tmp_path / "logs", poll_s=0.05, echo=lines.append) == 0
    assert not record.exists() and "starting" not in " ".join(lines)


def test_stopping_the_campaign_interrupts_its_children_with_sigint(tmp_path):
    """The child stands for swarm-tune or a study runner: on SIGINT it writes its checkpoint and
    exits 0, as they do at their deadline."""
    marker = tmp_path / "checkpointed"
    code = (f"import time\ntry:\n    time.sleep(60)\nexcept KeyboardInterrupt:\n    open({str(marker)!r}, 'w').write('x')\n")
    plan = _plan(tmp_path, [{"name": "study", "command": [sys.executable, "-c", code]}], min_hours=0.0)
    threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGTERM)).start()
    began = time.time()
    campaign.run_campaign(plan, time.time() + 3600, 1, tmp_path / "logs", poll_s=0.05, echo=lambda line: None)
    assert marker.read_text() == "x" and time.time() - began < 30
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the campaign's handlers are gone


@pytest.mark.parametrize("text, message", [
    ("items: []", "non-empty list 'items'"),
    ("items: [{name: a, command: 'x --max-hours 2'}]", "leave --max-hours out"),
    ("items: [{name: a, command: x}, {name: a, command: y}]", "names must be unique"),
    ("items: [{name: a, command: x, parallel: 2}]", "items[0].parallel"),
    ("items: [{name: a, command: x}]\nidle_s: -1", "idle_s must be a number >= 0"),
    ("items: [{name: a, command: x}]\nlanes: 2", "unknown field(s) lanes"),
    ("items: [{name: a}]", "items[0]: a mapping of name, command"),
])
def test_a_bad_plan_is_refused_naming_the_field(tmp_path, text, message):
    path = tmp_path / "plan.yml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[").replace("]", r"\]")):
        campaign.load_plan(path)


def test_the_packaged_plan_loads_and_names_the_declared_long_runs():
    plan = campaign.load_plan(ROOT / "experiments" / "campaign.yml")
    names = [item.name for item in plan.items]
    assert names[:2] == ["tune_ppo", "study_v2"] and {"tune_ippo", "communication", "hetero_v1"} <= set(names)
    for item in plan.items:  # every item commits what it finished; a study carries its run over
        assert "--commit" in item.command
        assert item.parallel == (item.command[:3] == ("swarm-eval", "study", "run"))
        if item.parallel:
            assert "--carry-over" in item.command


def test_hours_left_rounds_down_and_until_is_the_next_such_time():
    assert campaign.hours_left(3600 * 2 + 35, 0) == 2.0 and campaign.hours_left(0, 10) == 0.0
    import datetime as dt

    now = dt.datetime(2026, 12, 25, 13, 0)
    assert campaign.deadline_of("13:30", now) - now.timestamp() == 1800
    assert campaign.deadline_of("12:00", now) - now.timestamp() == 23 * 3600
    with pytest.raises(ValueError, match="HH:MM"):
        campaign.deadline_of("25:00", now)


def test_a_command_missing_from_path_is_refused_before_anything_starts(tmp_path):
    record = tmp_path / "record.txt"
    plan = _plan(tmp_path, [_item("study", record, 0.0),
                            {"name": "search", "command": ["swarm-no-such-command", "--x"]}])
    with pytest.raises(ValueError, match=r"not found on PATH: search \('swarm-no-such-command'\)"):
        campaign.run_campaign(plan, time.time() + 3600, 2, tmp_path / "logs", poll_s=0.05, echo=lambda line: None)
    assert not record.exists()  # the item whose command exists did not start either


def test_status_reads_each_search_and_study_from_its_folder(tmp_path, capsys):
    optuna = pytest.importorskip("optuna")
    from optuna.trial import TrialState, create_trial

    from experiments.study import DEFAULT_STUDY_V2

    # a search folder: 2 complete trials, 1 pruned, 1 interrupted (not counted), 1 running
    search = ROOT / "training" / "searches" / "ppo.yml"
    out = tmp_path / "tune"
    out.mkdir()
    study = optuna.create_study(study_name=yaml.safe_load(search.read_text())["method"],
                                storage=f"sqlite:///{out / 'study.db'}", direction="minimize")
    for state, value, attrs in ((TrialState.COMPLETE, 0.5, {"wall_s": 1800.0}), (TrialState.COMPLETE, 0.2, {"wall_s": 900.0}),
                                (TrialState.PRUNED, None, {"wall_s": 900.0}),
                                (TrialState.FAIL, None, {"wall_s": 3600.0, "interrupted": True})):
        study.add_trial(create_trial(state=state, value=value, user_attrs=attrs))
    study.ask()  # a trial running now
    # a study of 2 runs (one method, seeds 0 and 1): one finished, one carried over
    data = yaml.safe_load(DEFAULT_STUDY_V2.read_text())
    data["methods"] = {"mappo": {"backend": "benchmarl", "algo": "mappo"}}
    data["training"]["seeds"] = [0, 1]
    del data["ablation"]
    data["tracks"] = {"only": {"train": {"scenario": "one_node_4"}, "test": ["dense_20"]}}
    spec = tmp_path / "study.yml"
    spec.write_text(yaml.safe_dump(data))
    runs = tmp_path / "runs"
    (runs / "only" / "mappo" / "seed_0").mkdir(parents=True)
    (runs / "only" / "mappo" / "seed_0" / "run.yml").write_text(yaml.safe_dump({"timesteps": 512000, "wall_s": 5400.0}))
    carried = runs / "_unfinished" / "only" / "mappo" / "seed_1"
    carried.mkdir(parents=True)
    (carried / "status.yml").write_text(yaml.safe_dump({"state": "interrupted", "timesteps": 70000,
                                                        "checkpoint": {"timesteps": 64000}}))
    (carried / "carry.yml").write_text(yaml.safe_dump({"parts": [{"wall_s": 1800.0}, {"wall_s": 900.0}]}))
    work = runs / ".work" / "only" / "mappo" / "seed_1"  # resumed on this machine, further on
    work.mkdir(parents=True)
    (work / "status.yml").write_text(yaml.safe_dump({"state": "training", "timesteps": 128000}))
    plan = tmp_path / "plan.yml"
    plan.write_text(yaml.safe_dump({"items": [
        {"name": "tune", "command": f"swarm-tune {search} --out {out} --commit"},
        {"name": "study", "command": f"swarm-eval study run --spec {spec} --runs {runs} --commit --carry-over"},
        {"name": "other", "command": "python -c pass"}]}))
    assert campaign.main([str(plan), "--status"]) == 0
    printed = capsys.readouterr().out
    assert "| tune | 3 of 50 | 2 / 1 / 0 | 1 | 1 | 1, 0.2000 | 1.00 |" in printed
    assert "| study | 2 | 1 | 1: only/mappo/seed_1 (64,000) | 0 | 0 | 2.25 | only/mappo/seed_1 (128,000) |" in printed
    assert "study, finished: only/mappo/seed_0 (512,000 robot-steps, 1.5 h)" in printed
    assert "not read (neither a swarm-tune nor a swarm-eval study run command): other" in printed


def test_until_is_required_unless_status_is_asked(tmp_path, capsys):
    with pytest.raises(SystemExit):
        campaign.main([str(ROOT / "experiments" / "campaign.yml")])
    assert "--until HH:MM is required (or --status)" in capsys.readouterr().err
