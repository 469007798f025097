"""swarm-eval's commands: each registered command reaches its experiment's main with the rest of
the arguments, the flat form is the command ``run``, and unknown commands and options are named."""

from __future__ import annotations

import json

import pytest

import experiments.frontier
import experiments.mechanisms
import experiments.paper
import experiments.study.cli
from experiments import evaluate
from experiments.commands import did_you_mean

EXPERIMENT_MAINS = {
    "paper": experiments.paper,
    "mechanisms": experiments.mechanisms,
    "frontier": experiments.frontier,
    "study": experiments.study.cli,
}
"""Each command and the module whose ``main`` it must reach."""


def _recorder(calls: list, status: int):
    def main(argv):
        calls.append(list(argv))
        return status
    return main


@pytest.mark.parametrize("name", sorted(EXPERIMENT_MAINS))
def test_each_command_reaches_its_experiment_with_the_rest_of_the_arguments(monkeypatch, name):
    calls: list = []
    for other, module in EXPERIMENT_MAINS.items():  # every other experiment must stay untouched
        monkeypatch.setattr(module, "main", _recorder(calls if other == name else [], 7 if other == name else 99))
    monkeypatch.setattr(evaluate, "_run", lambda argv: pytest.fail(f"{name} went to run"))
    assert evaluate.main([name, "--json", "x.json", "paper"]) == 7
    assert calls == [["--json", "x.json", "paper"]]


def test_the_flat_form_is_the_run_command(monkeypatch):
    calls: list = []
    monkeypatch.setattr(evaluate, "_run", _recorder(calls, 0))
    for module in EXPERIMENT_MAINS.values():
        monkeypatch.setattr(module, "main", lambda argv: pytest.fail("an experiment ran"))
    evaluate.main(["--policy", "zero", "--episodes", "1"])
    evaluate.main(["run", "--policy", "zero", "--episodes", "1"])
    evaluate.main([])
    # run gets the arguments as typed (the JSON's command keeps them so)
    assert calls == [["--policy", "zero", "--episodes", "1"], ["run", "--policy", "zero", "--episodes", "1"], []]


def test_flat_and_run_forms_write_the_same_json(tmp_path):
    args = ["--policy", "zero", "--scenario", "one_node_4", "--episodes", "1", "--set", "max_cycles=10", "--no-progress"]
    flat, named = tmp_path / "flat.json", tmp_path / "run.json"
    assert evaluate.main([*args, "--json", str(flat)]) == 0
    assert evaluate.main(["run", *args, "--json", str(named)]) == 0
    a, b = json.loads(flat.read_text()), json.loads(named.read_text())
    assert a.pop("command") == "swarm-eval " + " ".join([*args, "--json", str(flat)])
    assert b.pop("command") == "swarm-eval run " + " ".join([*args, "--json", str(named)])
    for data in (a, b):
        data.pop("provenance")
    assert a == b


def test_help_lists_every_command(capsys):
    with pytest.raises(SystemExit) as stop:
        evaluate.main(["-h"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: swarm-eval [-h] COMMAND ...")
    parser, subparsers = evaluate.command_parser()
    assert list(subparsers.choices) == ["run", "paper", "mechanisms", "frontier", "study"]
    for name in subparsers.choices:
        assert f"    {name}" in out


def test_a_command_shows_its_own_parsers_help(capsys):
    with pytest.raises(SystemExit) as stop:
        evaluate.main(["frontier", "-h"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.startswith("usage: swarm-eval frontier")


def test_an_unknown_command_is_named_with_the_closest(capsys):
    with pytest.raises(SystemExit) as stop:
        evaluate.main(["papr", "--json", "x.json"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'papr' (choose from run, paper, mechanisms, frontier, study); did you mean 'paper'?" in err


def test_an_unknown_option_of_run_is_named_with_the_closest(monkeypatch, capsys):
    monkeypatch.setattr(evaluate, "evaluate", lambda *a, **k: pytest.fail("episodes ran despite a bad option"))
    with pytest.raises(SystemExit) as stop:
        evaluate.main(["--policy", "zero", "--episdes", "3"])
    assert stop.value.code == 2
    assert "unrecognized arguments: --episdes 3; did you mean '--episodes'?" in capsys.readouterr().err


def test_did_you_mean_only_suggests_a_close_choice():
    assert did_you_mean("frontir", ["paper", "frontier"]) == "; did you mean 'frontier'?"
    assert did_you_mean("xyz", ["paper", "frontier"]) == ""
