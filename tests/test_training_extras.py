"""Optional extras of ``training``: one exception type and one message (training/extras.py), used
by every install hint of the package and by ``swarm-train``."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

from training.extras import MissingExtraError, install_command, require_extra

TRAINING = Path(__file__).resolve().parents[1] / "training"


def test_the_message_names_what_needs_the_extra_the_extra_and_the_pip_command():
    error = MissingExtraError("the RLlib backend", "rllib", "No module named 'ray'")
    assert isinstance(error, ImportError)
    assert str(error) == ('the RLlib backend needs the optional extra [rllib]: '
                          'pip install -c constraints.txt -e ".[rllib]" (No module named \'ray\')')
    assert (error.needed_by, error.extra) == ("the RLlib backend", "rllib")
    assert install_command("marl") == 'pip install -c constraints.txt -e ".[marl]"'


def test_require_extra_raises_for_the_first_missing_module_and_passes_present_ones(monkeypatch):
    require_extra("nothing", "dev", "json", "math")  # present: no error
    monkeypatch.setitem(sys.modules, "json", None)  # an import of json now fails
    with pytest.raises(MissingExtraError, match=re.escape('pip install -c constraints.txt -e ".[dev]"')) as info:
        require_extra("a test", "dev", "math", "json")
    assert isinstance(info.value.__cause__, ImportError) and "json" in info.value.cause


def test_every_install_hint_of_training_is_the_helper_s():
    """One format: no module of training/ but extras.py spells a pip command itself."""
    spelled = [path.name for path in TRAINING.rglob("*.py")
               if path.name != "extras.py" and "pip install" in path.read_text(encoding="utf-8")]
    assert spelled == []


@pytest.mark.parametrize("backend, module, extra", [("rllib", "ray", "rllib"), ("benchmarl", "benchmarl", "benchmarl")])
def test_swarm_train_stops_with_one_line_naming_the_extra(backend, module, extra, monkeypatch, capsys, tmp_path):
    from training import train as train_cli

    monkeypatch.setitem(sys.modules, module, None)
    algo = ["--algo", "mappo"] if backend == "benchmarl" else []
    with pytest.raises(SystemExit) as stop:
        train_cli.main(["--backend", backend, *algo, "--timesteps", "10", "--out", str(tmp_path / "run")])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"swarm-train: the {'RLlib' if backend == 'rllib' else 'BenchMARL'} backend needs the optional extra "
                   f"[{extra}]: {install_command(extra)} (import of {module} halted; None in sys.modules)"]
    assert not (tmp_path / "run").exists()  # refused before the run folder


def test_the_policy_loaders_raise_the_same_exception(monkeypatch, tmp_path):
    from training.benchmarl_policy import load_policy as load_benchmarl
    from training.rllib_backend import load_policy as load_rllib

    env = None  # the extra is checked before the env is looked at
    # the loader's own module None (an import of it fails even when Ray was imported before)
    monkeypatch.setitem(sys.modules, "ray.rllib.core.rl_module.rl_module", None)
    with pytest.raises(MissingExtraError, match=r"\[rllib\]"):
        load_rllib(tmp_path, env)
    monkeypatch.setitem(sys.modules, "torch", None)
    with pytest.raises(MissingExtraError, match=r"\[benchmarl\]"):
        load_benchmarl(tmp_path, env)
